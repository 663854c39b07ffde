//! The whole robot's dynamics over its configuration written for the tracer
//! (`runtime::whole::{actuator_map, configuration_mass_matrix, configuration_forces}`, generic
//! over the scalar) give, run on `f64`, the interpreter's `actuator_dynamics` and
//! `configuration_inverse_dynamics` on the whole AGEBOT and 2SCARA: `A`, `M_a = A^-T M_u A^-1`,
//! `tau = A^-T f_u` and `qdd = A udd + c`, to rounding. The interpreter is checked against
//! independent oracles in tests/whole_exact_dynamics.rs (finite differences, energy).

mod whole_common;

use agebot_model::model::Robot;
use agebot_model::runtime::whole::{
    Configuration, PartModels, Workspace, actuator_dynamics, actuator_map, configuration_forces,
    configuration_inverse_dynamics, configuration_mass_matrix, igm,
};
use nalgebra::{DMatrix, DVector};
use whole_common::{Rng, coordinates, relative_error, robot};

/// The least number of states per robot.
const LEAST: usize = 100;

fn random_configuration(robot: &Robot, ws: &mut Workspace, rng: &mut Rng) -> Option<Configuration> {
    let base = [-0.5, 1.7, 0.2, 0.6, 0.2, -0.1, 0.3];
    let x: Vec<f64> = base.iter().map(|v| v + 0.15 * rng.unit()).collect();
    igm(robot, ws, &x, None).ok()
}

fn matrix(rows: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), rows.len(), |r, c| rows[r][c])
}

#[test]
fn traced_whole_dynamics_on_f64_are_the_interpreters() {
    let mut rng = Rng::new(0x7ACE);
    for file in ["agebot.yaml", "agebot-2scara.yaml"] {
        let robot = robot(file);
        let models = PartModels::new(&robot);
        let mut ws = Workspace::new(&robot);
        let (mut cases, mut attempts) = (0, 0);
        let mut worst = [0.0f64; 4];
        while cases < LEAST {
            attempts += 1;
            assert!(attempts < 10 * LEAST, "{file}: too few reachable tasks");
            let Some(config) = random_configuration(&robot, &mut ws, &mut rng) else {
                continue;
            };
            let n = coordinates(&robot, &config).len();
            let (ud, udd) = (rng.units(n, 1.0), rng.units(n, 2.0));
            let d = actuator_dynamics(&robot, &mut ws, &config, &ud).unwrap();
            let tau = configuration_inverse_dynamics(&robot, &mut ws, &config, &ud, &udd).unwrap();
            ws.place(&robot, &config).unwrap();
            let c = ws.coordinates();
            let a = matrix(&actuator_map(&robot, &models, &c));
            let e_a = (&a - &d.actuator_jacobian).amax() / d.actuator_jacobian.amax();
            let a_inv = a.clone().try_inverse().unwrap();
            let m_u = matrix(&configuration_mass_matrix(&robot, &models, &c));
            let m_a = a_inv.transpose() * m_u * &a_inv;
            let e_m = (&m_a - &d.mass_matrix).amax() / d.mass_matrix.amax();
            let (f_u, qdd) = configuration_forces(&robot, &models, &c, &ud, &udd);
            let traced_tau = a_inv.transpose() * DVector::from_vec(f_u);
            let e_tau = relative_error(traced_tau.as_slice(), &tau, 1.0);
            let expected_qdd =
                &d.actuator_jacobian * DVector::from_column_slice(&udd) + &d.actuator_bias;
            let e_qdd = relative_error(&qdd, expected_qdd.as_slice(), 1.0);
            for (w, e, what) in [
                (0, e_a, "A"),
                (1, e_m, "M_a"),
                (2, e_tau, "tau"),
                (3, e_qdd, "qdd"),
            ] {
                assert!(e < 1e-12, "{file}: {what} differs by {e:.1e}");
                worst[w] = worst[w].max(e);
            }
            cases += 1;
        }
        eprintln!(
            "{file}: {cases} cases, worst A, M_a, tau, qdd: {:.1e} {:.1e} {:.1e} {:.1e}",
            worst[0], worst[1], worst[2], worst[3]
        );
    }
}
