//! Oracle tests of the parallel interpreter, run on every mechanism of
//! `parallel_common::ORACLE_MECHANISMS` (the AGEBOT wrist with the paper's and with off-centre
//! values, a 3-RUS wrist and a planar five-bar): each quantity against something independent
//! of the code that computes it — finite differences of the IGM, of the potential energy, of
//! the platform rotation, and the principle of virtual work.

mod parallel_common;

use agebot_model::model::{ParallelModel, PlatformMotion};
use agebot_model::runtime::parallel::{
    ParallelData, compute_igm, evaluate, platform_forces, potential_energy,
};
use nalgebra::{DMatrix, DVector, Vector3};
use parallel_common::{
    MAX_DIM, Mechanism, OFFCENTRE_WRIST, ORACLE_MECHANISMS, Rng, along, config, euler_matrix,
    fd_jacobian, igm, model, pose, relative_error, rotation_xyz,
};
use proptest::prelude::*;

/// Every chain's full joint coordinates (actuated and passive) at `x`.
fn chain_coordinates(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
) -> DVector<f64> {
    compute_igm(model, data, x).unwrap_or_else(|e| panic!("IGM at {x:?}: {e}"));
    let all: Vec<f64> = (0..model.chains.len())
        .flat_map(|i| data.chain_q(i).to_vec())
        .collect();
    DVector::from_vec(all)
}

/// Differences of angles taken modulo 2 pi (the IGM wraps them).
fn unwrap_difference(d: DVector<f64>) -> DVector<f64> {
    d.map(|v| (v + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI)
}

/// Total potential energy at `x` (from the IGM's passive angles).
fn energy(model: &ParallelModel, data: &mut ParallelData<f64>, x: &[f64]) -> f64 {
    compute_igm(model, data, x).unwrap_or_else(|e| panic!("IGM at {x:?}: {e}"));
    potential_energy(model, data)
}

/// `dq/dX` by central differences of the IGM.
fn igm_jacobian(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
    h: f64,
) -> DMatrix<f64> {
    fd_jacobian(x, h, |x| igm(model, data, x))
}

/// The gravity forces implied by the energy: `tau = (dq/dX)^-T dV/dX`.
fn gravity_from_energy(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
) -> DVector<f64> {
    let h = 1e-5;
    let dq_dx = igm_jacobian(model, data, x, h);
    let dv_dx = fd_jacobian(x, h, |x| DVector::from_element(1, energy(model, data, x))).transpose();
    dq_dx
        .transpose()
        .lu()
        .solve(&dv_dx.column(0).into_owned())
        .expect("dq/dX is regular on the test poses")
}

fn zeros(model: &ParallelModel) -> Vec<f64> {
    vec![0.0; model.dim()]
}

fn check_velocities(m: &Mechanism, u: &[f64], v: &[f64]) {
    let model = model(m);
    let mut data = ParallelData::new(&model);
    let x = pose(m, &model, u);
    let xd: Vec<f64> = v[..model.dim()].to_vec();
    let e = evaluate(&model, &mut data, &x, &xd, &zeros(&model))
        .unwrap_or_else(|e| panic!("{}: {e}", m.label));
    let all_qd: DVector<f64> = DVector::from_vec(
        (0..model.chains.len())
            .flat_map(|i| data.chain_qd(i).to_vec())
            .collect(),
    );
    let h = 1e-6;
    let plus = chain_coordinates(&model, &mut data, &along(&x, &xd, &zeros(&model), h));
    let minus = chain_coordinates(&model, &mut data, &along(&x, &xd, &zeros(&model), -h));
    let fd = unwrap_difference(plus - minus) / (2.0 * h);
    let err = relative_error(&all_qd, &fd, 1e-3);
    assert!(
        err < 1e-6,
        "{}: chain velocities {all_qd} vs finite differences {fd} (rel. error {err:e})",
        m.label
    );
    let fd_actuated = (igm(&model, &mut data, &along(&x, &xd, &zeros(&model), h))
        - igm(&model, &mut data, &along(&x, &xd, &zeros(&model), -h)))
        / (2.0 * h);
    let err = relative_error(&DVector::from_vec(e.qd), &fd_actuated, 1e-3);
    assert!(
        err < 1e-6,
        "{}: qd vs finite differences (rel. error {err:e})",
        m.label
    );
}

fn check_accelerations(m: &Mechanism, u: &[f64], v: &[f64], w: &[f64]) {
    let model = model(m);
    let mut data = ParallelData::new(&model);
    let x = pose(m, &model, u);
    let (xd, xdd) = (&v[..model.dim()], &w[..model.dim()]);
    let e = evaluate(&model, &mut data, &x, xd, xdd).unwrap_or_else(|e| panic!("{}: {e}", m.label));
    let all_qdd: DVector<f64> = DVector::from_vec(
        (0..model.chains.len())
            .flat_map(|i| data.chain_qdd(i).to_vec())
            .collect(),
    );
    // q(t) along X(t) = x + t xd + t²/2 xdd: q''(0) is the IIGM's qdd.
    let h = 1e-4;
    let mut at = |t: f64| chain_coordinates(&model, &mut data, &along(&x, xd, xdd, t));
    let (qp, q0, qm) = (at(h), at(0.0), at(-h));
    let fd = (unwrap_difference(qp - &q0) + unwrap_difference(qm - &q0)) / (h * h);
    let err = relative_error(&all_qdd, &fd, 1e-2);
    assert!(
        err < 1e-5,
        "{}: chain accelerations {all_qdd} vs second differences {fd} (rel. error {err:e})",
        m.label
    );
    assert_eq!(e.qdd.len(), model.dim());
}

fn check_jacobian_inverse(m: &Mechanism, u: &[f64]) {
    let model = model(m);
    let mut data = ParallelData::new(&model);
    let x = pose(m, &model, u);
    let z = zeros(&model);
    let e = evaluate(&model, &mut data, &x, &z, &z).unwrap_or_else(|e| panic!("{}: {e}", m.label));
    let n = model.dim();
    let jinv = DMatrix::from_fn(n, n, |r, c| e.jacobian_inverse[r][c]);
    // dq/dX = (J_e^b)^-1 dU/dX: U = omega with E(X) from AGEBOT.md, or the point itself.
    let rates = match model.motion {
        PlatformMotion::Spherical { .. } => {
            let e = euler_matrix(&x);
            DMatrix::from_fn(3, 3, |r, c| e[(r, c)])
        }
        PlatformMotion::Planar => DMatrix::identity(2, 2),
        // U = the origin's velocity: X's own rates.
        PlatformMotion::Translational { .. } => DMatrix::identity(3, 3),
        // U = [v_x, v_y, omega_z] = [x_d, y_d, phi_d].
        PlatformMotion::PlanarRotating => DMatrix::identity(3, 3),
        // U = [v, omega]: the origin's rates, then E(X) of the Euler angles.
        PlatformMotion::Spatial => {
            let e = euler_matrix(&x[3..]);
            DMatrix::from_fn(6, 6, |r, c| match (r, c) {
                (0..3, 0..3) => f64::from(u8::from(r == c)),
                (3.., 3..) => e[(r - 3, c - 3)],
                _ => 0.0,
            })
        }
        // `PlatformMotion` is `#[non_exhaustive]`: a motion added later fails here until
        // this oracle states it.
        other => panic!("no oracle for platform motion {other:?}: add its rates here"),
    };
    let fd = igm_jacobian(&model, &mut data, &x, 1e-6);
    let expected = &jinv * rates;
    let err = (&expected - &fd).amax() / fd.amax();
    assert!(
        err < 1e-7,
        "{}: (J_e^b)^-1 E = {expected} vs dq/dX = {fd} (rel. error {err:e})",
        m.label
    );
}

/// The relative error of the five-step statics against the energy gradient at `x`.
fn statics_error(m: &Mechanism, x: &[f64]) -> f64 {
    let model = model(m);
    let mut data = ParallelData::new(&model);
    let z = zeros(&model);
    let e = evaluate(&model, &mut data, x, &z, &z).unwrap_or_else(|e| panic!("{}: {e}", m.label));
    let expected = gravity_from_energy(&model, &mut data, x);
    relative_error(&DVector::from_vec(e.gravity), &expected, 1e-9)
}

fn check_virtual_work(m: &Mechanism, u: &[f64], v: &[f64], wrench: &[f64]) {
    let model = model(m);
    let mut data = ParallelData::new(&model);
    let x = pose(m, &model, u);
    let w: [f64; 6] = wrench.try_into().expect("6 values");
    let tau = DVector::from_vec(
        platform_forces(&model, &mut data, &x, &w).unwrap_or_else(|e| panic!("{}: {e}", m.label)),
    );
    let dx: Vec<f64> = v[..model.dim()].to_vec();
    let h = 1e-6;
    let z = zeros(&model);
    let dq = (igm(&model, &mut data, &along(&x, &dx, &z, h))
        - igm(&model, &mut data, &along(&x, &dx, &z, -h)))
        / (2.0 * h);
    // The platform's virtual displacement, written out: a rotation (from R(X) of AGEBOT.md)
    // or a translation of the point.
    let (dp, dtheta) = match model.motion {
        PlatformMotion::Spherical { .. } => {
            let dr = (rotation_xyz(&along(&x, &dx, &z, h)) - rotation_xyz(&along(&x, &dx, &z, -h)))
                / (2.0 * h);
            let s = dr * rotation_xyz(&x).transpose();
            (
                Vector3::zeros(),
                Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]),
            )
        }
        PlatformMotion::Planar => (Vector3::new(dx[0], dx[1], 0.0), Vector3::zeros()),
        // The platform does not turn: a moment does no work.
        PlatformMotion::Translational { .. } => {
            (Vector3::new(dx[0], dx[1], dx[2]), Vector3::zeros())
        }
        // The point moves in the plane, the platform turns about z.
        PlatformMotion::PlanarRotating => (
            Vector3::new(dx[0], dx[1], 0.0),
            Vector3::new(0.0, 0.0, dx[2]),
        ),
        PlatformMotion::Spatial => {
            let turn = |t: f64| rotation_xyz(&along(&x, &dx, &z, t)[3..]);
            let s = (turn(h) - turn(-h)) / (2.0 * h) * turn(0.0).transpose();
            (
                Vector3::new(dx[0], dx[1], dx[2]),
                Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]),
            )
        }
        // `PlatformMotion` is `#[non_exhaustive]`: a motion added later fails here until
        // this oracle states it.
        other => panic!("no oracle for platform motion {other:?}: add its displacement here"),
    };
    let work_actuators = tau.dot(&dq);
    let work_platform =
        Vector3::new(w[0], w[1], w[2]).dot(&dp) + Vector3::new(w[3], w[4], w[5]).dot(&dtheta);
    let scale = tau.amax() * dq.amax();
    assert!(
        (work_actuators - work_platform).abs() < 1e-7 * scale.max(1e-9),
        "{}: tau . dq = {work_actuators} vs W . dx = {work_platform}",
        m.label
    );
}

proptest! {
    #![proptest_config(config(24))]

    #[test]
    fn qd_matches_finite_differences_of_the_igm(u in prop::collection::vec(-1.0..1.0f64, MAX_DIM), v in prop::collection::vec(-1.0..1.0f64, MAX_DIM)) {
        for m in ORACLE_MECHANISMS {
            check_velocities(m, &u, &v);
        }
    }

    #[test]
    fn qdd_matches_second_differences_of_the_igm(
        u in prop::collection::vec(-1.0..1.0f64, MAX_DIM),
        v in prop::collection::vec(-1.0..1.0f64, MAX_DIM),
        w in prop::collection::vec(-2.0..2.0f64, MAX_DIM),
    ) {
        for m in ORACLE_MECHANISMS {
            check_accelerations(m, &u, &v, &w);
        }
    }

    #[test]
    fn inverse_platform_jacobian_matches_finite_differences(u in prop::collection::vec(-1.0..1.0f64, MAX_DIM)) {
        for m in ORACLE_MECHANISMS {
            check_jacobian_inverse(m, &u);
        }
    }

    #[test]
    fn five_step_statics_match_the_energy_gradient(u in prop::collection::vec(-1.0..1.0f64, MAX_DIM)) {
        for m in ORACLE_MECHANISMS {
            let x = pose(m, &model(m), &u);
            let err = statics_error(m, &x);
            prop_assert!(err < 1e-6, "{}: statics vs energy gradient at {x:?}: rel. error {err:e}", m.label);
        }
    }

    #[test]
    fn actuator_forces_for_a_platform_wrench_do_its_virtual_work(
        u in prop::collection::vec(-1.0..1.0f64, MAX_DIM),
        v in prop::collection::vec(-1.0..1.0f64, MAX_DIM),
        wrench in prop::collection::vec(-10.0..10.0f64, 6),
    ) {
        for m in ORACLE_MECHANISMS {
            check_virtual_work(m, &u, &v, &wrench);
        }
    }
}

/// The agreement figure of the issue: max relative error of the five-step statics against the
/// energy gradient over 200 seeded poses per mechanism (printed with `--nocapture`).
#[test]
fn statics_agree_with_the_energy_to_1e_6_over_many_poses() {
    for m in ORACLE_MECHANISMS {
        let model = model(m);
        let mut rng = Rng::new(0x5EED_0003);
        let worst = (0..200)
            .map(|_| statics_error(m, &pose(m, &model, &rng.units(MAX_DIM))))
            .fold(0.0, f64::max);
        println!(
            "{}: max relative error of the five-step statics vs dV/dq over 200 poses: {worst:.2e}",
            m.label
        );
        assert!(worst < 1e-6, "{}: {worst:e}", m.label);
    }
}

/// The off-centre fixture is a real test of the statics: its forces change with the pose
/// (unlike the paper's values, AGEBOT.md).
#[test]
fn off_centre_gravity_forces_vary_with_the_pose() {
    let model = model(&OFFCENTRE_WRIST);
    let mut data = ParallelData::new(&model);
    let z = [0.0; 3];
    let home = evaluate(&model, &mut data, &[0.0; 3], &z, &z).expect("home");
    let tilted = evaluate(&model, &mut data, &[0.3, -0.2, 0.4], &z, &z).expect("tilted");
    let change = home
        .gravity
        .iter()
        .zip(&tilted.gravity)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(change > 1.0, "{:?} vs {:?}", home.gravity, tilted.gravity);
}

/// The left five-bar leg stretched (its platform point at `L1 + L2 = 0.55 m` from its motor):
/// its closure Jacobian loses rank; the evaluation names the chain and gives the condition
/// number instead of infinite velocities.
#[test]
fn a_stretched_leg_is_a_chain_singularity() {
    let model = model(&parallel_common::FIVE_BAR);
    let mut data = ParallelData::new(&model);
    let x = [
        -0.1 + 0.55 * 60f64.to_radians().cos(),
        0.55 * 60f64.to_radians().sin(),
    ];
    match evaluate(&model, &mut data, &x, &[0.1, 0.0], &[0.0, 0.0]) {
        Err(agebot_model::runtime::KinematicsError::ChainSingular { chain, condition }) => {
            assert_eq!(chain, "left");
            assert!(condition > 1e10, "{condition}");
        }
        other => panic!("expected a chain singularity, got {other:?}"),
    }
}
