//! The Coriolis matrix in actuator coordinates (issue 17): of every bundled parallel part
//! (`runtime::parallel::coriolis_matrix`) and of the whole AGEBOT and 2SCARA
//! (`runtime::whole::coriolis_matrix`), against oracles that do not share its polarisation:
//! - `C_a qd = h_a(qd) - h_a(0)`, the nonlinear effects at the state and at rest;
//! - `Mdot_a - 2 C_a` is skew, with `Mdot_a` from five-point central differences in time of
//!   `M_a` along the motion (`x + t xd`, or the configuration `u + t ud`).
//!
//! Both to 1e-9 relative to the largest entry compared (at least 1: N, kg m²/s). Truncation of
//! the five-point stencil is `h^4 |M^(5)| / 30`: with the rates below the poses move a few box
//! widths per second, so `h = 1e-4` s leaves about 1e-12; rounding `eps |M| / h` about 1e-11.

mod parallel_common;
mod whole_common;

use agebot_model::model::Robot;
use agebot_model::runtime::parallel::{ParallelData, actuator_dynamics, coriolis_matrix, evaluate};
use agebot_model::runtime::whole::{
    self, Configuration, Workspace, coriolis_matrix as whole_coriolis_matrix, igm,
};
use nalgebra::{DMatrix, DVector};
use parallel_common::{ORACLE_MECHANISMS, model, pose};

/// The tolerance of both checks, relative to the largest entry compared (at least 1).
const TOLERANCE: f64 = 1e-9;

/// Time step of the differences of `M_a` (s).
const H: f64 = 1e-4;

/// The least number of states per parallel part and per whole robot.
const LEAST: usize = 30;

/// `dM/dt` at `t = 0` by the five-point central stencil from `M(t)`.
fn five_point(mut m_at: impl FnMut(f64) -> DMatrix<f64>) -> DMatrix<f64> {
    (m_at(-2.0 * H) - m_at(-H) * 8.0 + m_at(H) * 8.0 - m_at(2.0 * H)) / (12.0 * H)
}

/// The largest `|a|` over the largest `|scale|` (at least 1).
fn relative(a: f64, scale: f64) -> f64 {
    a / scale.max(1.0)
}

/// The worst residuals of one state: `|C qd - (h - h0)|` and `|S + S^T|` with
/// `S = Mdot - 2C`, each relative.
fn residuals(
    c: &DMatrix<f64>,
    qd: &DVector<f64>,
    h: &DVector<f64>,
    h0: &DVector<f64>,
    mdot: &DMatrix<f64>,
) -> (f64, f64) {
    let velocity = h - h0;
    let closed = relative((c * qd - &velocity).amax(), velocity.amax());
    let s = mdot - c * 2.0;
    let skew = relative((&s + s.transpose()).amax(), mdot.amax().max(c.amax()));
    (closed, skew)
}

#[test]
fn parallel_coriolis_matrix_closes_the_velocity_terms_and_mdot_minus_2c_is_skew() {
    let mut rng = parallel_common::Rng::new(0x00C0_F10A);
    let mut total = 0;
    for m in ORACLE_MECHANISMS {
        let model = model(m);
        let dim = model.dim();
        let mut data = ParallelData::new(&model);
        let (mut cases, mut worst) = (0, (0.0f64, 0.0f64));
        for _ in 0..LEAST {
            let x = pose(m, &model, &rng.units(dim));
            let xd: Vec<f64> = (0..dim).map(|k| 3.0 * m.span[k] * rng.unit()).collect();
            let c = coriolis_matrix(&model, &mut data, &x, &xd)
                .unwrap_or_else(|e| panic!("{} at {x:?}: {e}", m.label));
            let zero = vec![0.0; dim];
            let h = actuator_dynamics(&model, &mut data, &x, &xd)
                .unwrap()
                .nonlinear_effects;
            let h0 = actuator_dynamics(&model, &mut data, &x, &zero)
                .unwrap()
                .nonlinear_effects;
            // The actuator velocities from the IIGM (eqs. 23–25).
            let qd = DVector::from_vec(evaluate(&model, &mut data, &x, &xd, &zero).unwrap().qd);
            let mdot = five_point(|t| {
                let xt: Vec<f64> = x.iter().zip(&xd).map(|(a, v)| a + t * v).collect();
                actuator_dynamics(&model, &mut data, &xt, &zero)
                    .unwrap()
                    .mass_matrix
            });
            let (closed, skew) = residuals(&c, &qd, &h, &h0, &mdot);
            assert!(
                closed < TOLERANCE,
                "{}: C_a qd - (h_a - h_a(0)) is {closed:.2e} at {x:?}, {xd:?}",
                m.label
            );
            assert!(
                skew < TOLERANCE,
                "{}: Mdot_a - 2 C_a is not skew ({skew:.2e}) at {x:?}, {xd:?}:\nMdot {mdot}C {c}",
                m.label
            );
            worst = (worst.0.max(closed), worst.1.max(skew));
            cases += 1;
        }
        assert!(cases >= LEAST, "{}: {cases} cases", m.label);
        total += cases;
        eprintln!(
            "{}: {cases} cases, |C qd - (h - h0)| {:.1e}, |S + S^T| {:.1e}",
            m.label, worst.0, worst.1
        );
    }
    assert!(total >= LEAST * ORACLE_MECHANISMS.len());
}

/// A configuration near the one tests/whole_exact_dynamics.rs uses, from the whole IGM;
/// `None` where the perturbed task is out of reach.
fn random_configuration(
    robot: &Robot,
    ws: &mut Workspace,
    rng: &mut whole_common::Rng,
) -> Option<Configuration> {
    let base = [-0.5, 1.7, 0.2, 0.6, 0.2, -0.1, 0.3];
    let x: Vec<f64> = base.iter().map(|v| v + 0.15 * rng.unit()).collect();
    igm(robot, ws, &x, None).ok()
}

#[test]
fn whole_coriolis_matrix_closes_the_velocity_terms_and_mdot_minus_2c_is_skew() {
    let mut rng = whole_common::Rng::new(0x0C0A_11A5);
    for file in ["agebot.yaml", "agebot-2scara.yaml"] {
        let robot = whole_common::robot(file);
        let mut ws = Workspace::new(&robot);
        let (mut cases, mut attempts, mut worst) = (0, 0, (0.0f64, 0.0f64));
        while cases < LEAST {
            attempts += 1;
            assert!(attempts < 10 * LEAST, "{file}: too few reachable tasks");
            let Some(config) = random_configuration(&robot, &mut ws, &mut rng) else {
                continue;
            };
            let n = whole_common::coordinates(&robot, &config).len();
            let ud = rng.units(n, 1.0);
            let zero = vec![0.0; n];
            let c = whole_coriolis_matrix(&robot, &mut ws, &config, &ud)
                .unwrap_or_else(|e| panic!("{file}: {e}"));
            let d = whole::actuator_dynamics(&robot, &mut ws, &config, &ud).unwrap();
            let h0 = whole::actuator_dynamics(&robot, &mut ws, &config, &zero)
                .unwrap()
                .nonlinear_effects;
            let mdot = five_point(|t| {
                let moved = whole_common::moved(&robot, &config, &ud, t);
                whole::actuator_dynamics(&robot, &mut ws, &moved, &zero)
                    .unwrap()
                    .mass_matrix
            });
            let (closed, skew) = residuals(&c, &d.qd, &d.nonlinear_effects, &h0, &mdot);
            assert!(
                closed < TOLERANCE,
                "{file}: C_a qd - (h_a - h_a(0)) is {closed:.2e}"
            );
            assert!(
                skew < TOLERANCE,
                "{file}: Mdot_a - 2 C_a is not skew ({skew:.2e}):\nMdot {mdot}C {c}"
            );
            worst = (worst.0.max(closed), worst.1.max(skew));
            cases += 1;
        }
        eprintln!(
            "{file}: {cases} cases, |C qd - (h - h0)| {:.1e}, |S + S^T| {:.1e}",
            worst.0, worst.1
        );
    }
}

/// The oracles can fail: `C_a^T` passes the skew check (`Mdot - 2 C^T` has the same
/// symmetric part) but does not close the velocity terms; the rank-one
/// `(h - h0) qd^T / |qd|²` closes them but `Mdot - 2 C` is not skew.
#[test]
fn the_oracles_reject_a_transposed_and_a_rank_one_matrix() {
    let m = &parallel_common::PAPER_WRIST;
    let model = model(m);
    let mut data = ParallelData::new(&model);
    let x = pose(m, &model, &[0.3, -0.2, 0.5]);
    let xd = [0.4, -0.3, 0.2];
    let zero = [0.0; 3];
    let c = coriolis_matrix(&model, &mut data, &x, &xd).unwrap();
    let h = actuator_dynamics(&model, &mut data, &x, &xd)
        .unwrap()
        .nonlinear_effects;
    let h0 = actuator_dynamics(&model, &mut data, &x, &zero)
        .unwrap()
        .nonlinear_effects;
    let qd = DVector::from_vec(evaluate(&model, &mut data, &x, &xd, &zero).unwrap().qd);
    let mdot = five_point(|t| {
        let xt: Vec<f64> = x.iter().zip(&xd).map(|(a, v)| a + t * v).collect();
        actuator_dynamics(&model, &mut data, &xt, &zero)
            .unwrap()
            .mass_matrix
    });
    let (closed, _) = residuals(&c.transpose(), &qd, &h, &h0, &mdot);
    assert!(closed > 1e3 * TOLERANCE, "C^T closes too: {closed:.1e}");
    let rank_one = (&h - &h0) * qd.transpose() / qd.norm_squared();
    let (closed, skew) = residuals(&rank_one, &qd, &h, &h0, &mdot);
    assert!(
        closed < TOLERANCE,
        "the rank-one matrix closes: {closed:.1e}"
    );
    assert!(skew > 1e3 * TOLERANCE, "rank-one is skew too: {skew:.1e}");
}
