//! Inverse dynamics of parallel parts against physics computed independently of it, on every
//! mechanism of `parallel_common::ORACLE_MECHANISMS` (the AGEBOT wrist with the paper's and
//! with off-centre values, a 3-RUS wrist with rotated chain frames and revolute actuators, and
//! the planar five-bar):
//! - at rest it is the gravity compensation (which `parallel_oracles` pins to the energy);
//! - the power balance `tau . qd = d(T + V)/dt` holds along smooth motions;
//! - the mass matrix in the platform coordinates, from unit accelerations, is the Hessian of
//!   the kinetic energy in the rates (so it is symmetric positive definite);
//! - Lagrange's equations in the platform coordinates hold. Unlike the power balance, they see
//!   every term, the platform's gyroscopic `omega x I omega` included (it does no work).
//!
//! The kinetic and potential energies come from the IGM and the chains' forward kinematics
//! only: every body's centre of gravity and orientation in F_b at nearby poses, differenced
//! (no Jacobian, no IIGM, no Newton–Euler recursion).

mod parallel_common;

use agebot_model::model::ParallelModel;
use agebot_model::runtime::parallel::{ParallelData, compute_igm, evaluate, inverse_dynamics};
use nalgebra::{DMatrix, DVector};
use parallel_common::{
    FIVE_BAR, MAX_DIM, Mechanism, OFFCENTRE_WRIST, ORACLE_MECHANISMS, PAPER_WRIST, Rng, config,
    fd_jacobian, kinetic, model, pose, potential,
};
use proptest::prelude::*;

/// The actuated coordinates of the IGM at `x`.
fn actuated(model: &ParallelModel, data: &mut ParallelData<f64>, x: &[f64]) -> DVector<f64> {
    compute_igm(model, data, x)
        .unwrap_or_else(|e| panic!("IGM at {x:?}: {e}"))
        .clone()
}

/// `dq/dX` by central differences of the IGM.
fn igm_jacobian(model: &ParallelModel, data: &mut ParallelData<f64>, x: &[f64]) -> DMatrix<f64> {
    fd_jacobian(x, 1e-6, |x| actuated(model, data, x))
}

/// A smooth platform motion through a random pose: `x(t) = x0 + a sin(f t + phase)` per
/// coordinate, staying inside the mechanism's test box.
struct Motion {
    x0: Vec<f64>,
    amplitude: Vec<f64>,
    frequency: Vec<f64>,
    phase: Vec<f64>,
}

impl Motion {
    fn random(m: &Mechanism, model: &ParallelModel, rng: &mut Rng) -> Self {
        let dim = model.dim();
        let centre: Vec<f64> = rng.units(dim).iter().map(|u| 0.5 * u).collect();
        Self {
            x0: pose(m, model, &centre),
            amplitude: (0..dim)
                .map(|k| m.span[k] * (0.25 + 0.2 * rng.unit()))
                .collect(),
            frequency: (0..dim).map(|_| 2.5 + 1.5 * rng.unit()).collect(),
            phase: (0..dim).map(|_| 3.0 * rng.unit()).collect(),
        }
    }

    /// `(x, xd, xdd)` at time `t`.
    fn at(&self, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let dim = self.x0.len();
        let arg = |k: usize| self.frequency[k] * t + self.phase[k];
        let a = |k: usize| self.amplitude[k];
        let f = |k: usize| self.frequency[k];
        (
            (0..dim).map(|k| self.x0[k] + a(k) * arg(k).sin()).collect(),
            (0..dim).map(|k| a(k) * f(k) * arg(k).cos()).collect(),
            (0..dim)
                .map(|k| -a(k) * f(k) * f(k) * arg(k).sin())
                .collect(),
        )
    }
}

/// The actuator forces of the code under test.
fn forces(model: &ParallelModel, x: &[f64], xd: &[f64], xdd: &[f64]) -> DVector<f64> {
    let mut data = ParallelData::new(model);
    DVector::from_vec(
        inverse_dynamics(model, &mut data, x, xd, xdd)
            .unwrap_or_else(|e| panic!("inverse dynamics at {x:?}: {e}")),
    )
}

/// `|tau . qd - d(T + V)/dt|` and the power scale `sum |tau_k qd_k|` at time `t`, with `qd`
/// from central differences of the IGM in time and `d(T + V)/dt` from central differences of
/// the energies.
fn power_balance(model: &ParallelModel, motion: &Motion, t: f64) -> (f64, f64) {
    let mut data = ParallelData::new(model);
    let (x, xd, xdd) = motion.at(t);
    let tau = forces(model, &x, &xd, &xdd);
    let h = 1e-6;
    let qd = (actuated(model, &mut data, &motion.at(t + h).0)
        - actuated(model, &mut data, &motion.at(t - h).0))
        / (2.0 * h);
    let mut energy = |t: f64| {
        let (x, xd, _) = motion.at(t);
        kinetic(model, &mut data, &x, &xd) + potential(model, &mut data, &x)
    };
    let d = 1e-4;
    let de = (energy(t + d) - energy(t - d)) / (2.0 * d);
    let power = tau.dot(&qd);
    let scale = tau.iter().zip(&qd).map(|(a, v)| (a * v).abs()).sum::<f64>();
    ((power - de).abs(), scale)
}

/// `df/dt` by the five-point central stencil (error `O(d⁴)`).
fn derivative(mut f: impl FnMut(f64) -> f64, t: f64, d: f64) -> f64 {
    (f(t - 2.0 * d) - 8.0 * f(t - d) + 8.0 * f(t + d) - f(t + 2.0 * d)) / (12.0 * d)
}

/// The kinetic part of Lagrange's equations at time `t`: the generalized forces of the
/// actuators on the platform coordinates beyond those that hold the part still,
/// `(dq/dX)^T (tau - tau_rest)`, and what the equations need, `d/dt dT/dXd - dT/dX` (their
/// potential part `dV/dX` is `(dq/dX)^T tau_rest`: the at-rest test and the statics oracles).
fn lagrange(model: &ParallelModel, motion: &Motion, t: f64) -> (DVector<f64>, DVector<f64>) {
    let mut data = ParallelData::new(model);
    let (x, xd, xdd) = motion.at(t);
    let zero = vec![0.0; model.dim()];
    let dynamic = forces(model, &x, &xd, &xdd) - forces(model, &x, &zero, &zero);
    let generalized = igm_jacobian(model, &mut data, &x).transpose() * dynamic;
    // T is quadratic in Xd: a central difference in Xd is exact up to rounding, so the step
    // can be large.
    let momentum = |data: &mut ParallelData<f64>, t: f64, j: usize| {
        let (x, xd, _) = motion.at(t);
        let (mut p, mut m) = (xd.clone(), xd);
        p[j] += 0.1;
        m[j] -= 0.1;
        (kinetic(model, data, &x, &p) - kinetic(model, data, &x, &m)) / 0.2
    };
    let expected = DVector::from_fn(model.dim(), |j, _| {
        let dp_dt = derivative(|t| momentum(&mut data, t, j), t, 1e-3);
        let h = 1e-4;
        let (mut a, mut c) = (x.clone(), x.clone());
        a[j] += h;
        c[j] -= h;
        let dt_dx =
            (kinetic(model, &mut data, &a, &xd) - kinetic(model, &mut data, &c, &xd)) / (2.0 * h);
        dp_dt - dt_dx
    });
    (generalized, expected)
}

/// The mass matrix in the platform coordinates two ways: `(dq/dX)^T (tau(Xdd = e_j) -
/// tau(0))` from the inverse dynamics at rest, and the Hessian of the kinetic energy in the
/// rates by polarization, `e_i . M e_j = T(e_i + e_j) - T(e_i) - T(e_j)`.
fn mass_matrices(model: &ParallelModel, x: &[f64]) -> (DMatrix<f64>, DMatrix<f64>) {
    let mut data = ParallelData::new(model);
    let dim = model.dim();
    let zero = vec![0.0; dim];
    let unit = |j: usize| -> Vec<f64> { (0..dim).map(|k| f64::from(u8::from(k == j))).collect() };
    let jt = igm_jacobian(model, &mut data, x).transpose();
    let at_rest = forces(model, x, &zero, &zero);
    let from_dynamics = DMatrix::from_columns(
        &(0..dim)
            .map(|j| &jt * (forces(model, x, &zero, &unit(j)) - &at_rest))
            .collect::<Vec<_>>(),
    );
    let mut t = |v: &[f64]| kinetic(model, &mut data, x, v);
    let from_energy = DMatrix::from_fn(dim, dim, |i, j| {
        let both: Vec<f64> = unit(i).iter().zip(unit(j)).map(|(a, b)| a + b).collect();
        if i == j {
            2.0 * t(&unit(i))
        } else {
            t(&both) - t(&unit(i)) - t(&unit(j))
        }
    });
    (from_dynamics, from_energy)
}

proptest! {
    #![proptest_config(config(32))]

    #[test]
    fn at_rest_the_inverse_dynamics_is_the_gravity_compensation(u in prop::collection::vec(-1.0..1.0f64, MAX_DIM)) {
        for m in ORACLE_MECHANISMS {
            let model = model(m);
            let mut data = ParallelData::new(&model);
            let x = pose(m, &model, &u);
            let zero = vec![0.0; model.dim()];
            let e = evaluate(&model, &mut data, &x, &zero, &zero).unwrap_or_else(|e| panic!("{}: {e}", m.label));
            let tau = forces(&model, &x, &zero, &zero);
            let error = tau.iter().zip(&e.gravity).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            let scale = e.gravity.iter().fold(1.0f64, |s, g| s.max(g.abs()));
            prop_assert!(error < 1e-12 * scale, "{}: {tau} vs gravity {:?}", m.label, e.gravity);
        }
    }
}

/// The largest relative errors seen, for the report (`cargo test -- --nocapture`).
fn report(label: &str, what: &str, worst: f64) {
    eprintln!("{label}: largest {what} {worst:.2e}");
}

#[test]
fn power_balance_holds_along_smooth_motions() {
    let mut rng = Rng::new(0x0005_D1A6);
    for m in ORACLE_MECHANISMS {
        let model = model(m);
        let mut worst = 0.0f64;
        for _ in 0..12 {
            let motion = Motion::random(m, &model, &mut rng);
            for k in 0..4 {
                let (error, scale) = power_balance(&model, &motion, 0.37 * f64::from(k));
                let relative = error / scale;
                worst = worst.max(relative);
                assert!(
                    relative < 1e-6,
                    "{}: |tau.qd - d(T+V)/dt| = {error:.3e} W of {scale:.3e} W",
                    m.label
                );
            }
        }
        report(m.label, "|tau.qd - d(T+V)/dt| / sum|tau_k qd_k|", worst);
    }
}

#[test]
fn mass_matrix_is_the_hessian_of_the_kinetic_energy() {
    let mut rng = Rng::new(0x0000_A55E);
    for m in ORACLE_MECHANISMS {
        let model = model(m);
        let mut worst = 0.0f64;
        for _ in 0..8 {
            let x = pose(m, &model, &rng.units(model.dim()));
            let (dynamics, energy) = mass_matrices(&model, &x);
            let relative = (&dynamics - &energy).amax() / energy.amax();
            worst = worst.max(relative);
            assert!(
                relative < 1e-6,
                "{}: relative error {relative:.2e}: mass matrix\n{dynamics}\nvs the kinetic energy's\n{energy}",
                m.label
            );
            assert!(
                energy.clone().cholesky().is_some(),
                "{}: not positive definite: {energy}",
                m.label
            );
        }
        report(m.label, "mass matrix error / max |M|", worst);
    }
}

#[test]
fn lagranges_equations_hold_in_the_platform_coordinates() {
    let mut rng = Rng::new(0x001A_6A46);
    for m in ORACLE_MECHANISMS {
        let model = model(m);
        let mut worst = 0.0f64;
        for _ in 0..6 {
            let motion = Motion::random(m, &model, &mut rng);
            for k in 0..3 {
                let (generalized, expected) = lagrange(&model, &motion, 0.41 * f64::from(k));
                let relative = (&generalized - &expected).amax() / expected.amax();
                worst = worst.max(relative);
                assert!(
                    relative < 1e-5,
                    "{}: relative error {relative:.2e}: (dq/dX)^T (tau - tau_rest) = {generalized} vs Lagrange {expected}",
                    m.label
                );
            }
        }
        report(
            m.label,
            "|(dq/dX)^T (tau - tau_rest) - Lagrange| / max |Q_kinetic|",
            worst,
        );
    }
}

/// The dynamic part is not negligible on the test motions (else the tests above would only
/// see the statics): at least 0.1 % of the gravity forces somewhere along them.
#[test]
fn the_test_motions_load_the_actuators_dynamically() {
    let mut rng = Rng::new(0x0005_D1A6);
    for m in [&PAPER_WRIST, &OFFCENTRE_WRIST, &FIVE_BAR] {
        let model = model(m);
        let motion = Motion::random(m, &model, &mut rng);
        let (x, xd, xdd) = motion.at(0.3);
        let zero = vec![0.0; model.dim()];
        let dynamic = forces(&model, &x, &xd, &xdd) - forces(&model, &x, &zero, &zero);
        let statics = forces(&model, &x, &zero, &zero);
        let share = dynamic.amax() / statics.amax();
        report(m.label, "dynamic share of the test motion", share);
        assert!(share > 1e-3, "{}: dynamic share {share:.2e}", m.label);
    }
}

/// The power balance along the paper's wrist scenario (`scenarios/agebot-wrist.yaml`), with
/// the total forces as the simulation computes them sample by sample (through the backend
/// trait), `qd` from central differences of the IGM in time and `d(T + V)/dt` from the
/// energies, as [`power_balance`]. Samples within the step of a bang-bang switch are skipped:
/// the acceleration jumps there.
#[test]
fn power_balance_holds_along_the_paper_wrist_scenario() {
    use agebot_model::backend::InterpretedParallel;
    use agebot_model::model::Robot;
    use agebot_model::scenario::Scenario;
    use agebot_model::simulation::simulate_parallel;
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let robot = Robot::from_path(format!("{root}/robots/agebot.yaml")).unwrap();
    let wrist = robot.parallel_part("wrist").unwrap();
    let scenario =
        Scenario::from_path(format!("{root}/scenarios/agebot-wrist.yaml"), &robot).unwrap();
    let mut backend = InterpretedParallel::new(wrist);
    let simulation = simulate_parallel(wrist, &mut backend, &scenario, &mut |_, _| {}).unwrap();
    let mut data = ParallelData::new(wrist);
    let (d, h) = (1e-4, 1e-6);
    let (mut checked, mut worst) = (0, 0.0f64);
    for s in simulation.samples.iter().step_by(3) {
        let t = s.motion.t;
        let path = &scenario.path;
        if t < d || t > path.duration() - d || path.sample(t - d).xdd != path.sample(t + d).xdd {
            continue;
        }
        let qd = (actuated(wrist, &mut data, &path.sample(t + h).x)
            - actuated(wrist, &mut data, &path.sample(t - h).x))
            / (2.0 * h);
        let mut energy = |t: f64| {
            let p = path.sample(t);
            kinetic(wrist, &mut data, &p.x, &p.xd) + potential(wrist, &mut data, &p.x)
        };
        let de = (energy(t + d) - energy(t - d)) / (2.0 * d);
        let power: f64 = s.total_forces.iter().zip(&qd).map(|(f, v)| f * v).sum();
        let scale: f64 = s
            .total_forces
            .iter()
            .zip(&qd)
            .map(|(f, v)| (f * v).abs())
            .sum();
        // Near each stop the power vanishes and the differenced energies (about 10 J, steps of
        // 1e-4 s and 1e-5 s) bound the comparison in absolute terms: 1e-8 W.
        let error = (power - de).abs();
        worst = worst.max(error / scale.max(1e-2));
        assert!(
            error < 1e-6 * scale + 1e-8,
            "t = {t}: tau.qd = {power}, dE/dt = {de}"
        );
        checked += 1;
    }
    assert!(checked > 800, "only {checked} samples checked");
    report(
        "paper wrist scenario",
        "|tau.qd - d(T+V)/dt| / max(sum|tau_k qd_k|, 0.01 W)",
        worst,
    );
}
