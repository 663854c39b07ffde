//! The DGM of parallel parts: round trips with the IGM, quadratic convergence, honest failure,
//! and the enumeration of assembly modes checked against hand-derived closure conditions.

mod parallel_common;

use agebot_model::model::ChainIgm;
use agebot_model::model::{ParallelModel, PlatformMotion};
use agebot_model::runtime::parallel::{
    DgmSolution, ParallelData, assembly_modes, chain_igm, compute_configuration, compute_igm,
    condition_number, dgm, loop_condition_bound_squared, loop_jacobian, prismatic_distance_branch,
};
use agebot_model::runtime::{KinematicsError, SerialData};
use nalgebra::{Vector2, Vector3};
use parallel_common::{
    FIVE_BAR, MAX_DIM, Mechanism, OFFCENTRE_WRIST, ORACLE_MECHANISMS, PAPER_WRIST, RUS_WRIST, Rng,
    agebot, config, igm, model, pose, rotation_xyz, wrapped,
};
use proptest::prelude::*;
use std::f64::consts::PI;

/// Whether two platform coordinate vectors are the same pose (rotation matrices from
/// AGEBOT.md's `Rx Ry Rz`, or points).
fn same_pose(model: &ParallelModel, a: &[f64], b: &[f64], tol: f64) -> bool {
    match &model.motion {
        PlatformMotion::Spherical { .. } => (rotation_xyz(a) - rotation_xyz(b)).amax() < tol,
        PlatformMotion::Planar | PlatformMotion::Translational { .. } => {
            a.iter().zip(b).all(|(u, v)| (u - v).abs() < tol)
        }
        PlatformMotion::PlanarRotating => {
            a[..2].iter().zip(&b[..2]).all(|(u, v)| (u - v).abs() < tol)
                && wrapped(a[2] - b[2]).abs() < tol
        }
        PlatformMotion::Spatial => {
            a[..3].iter().zip(&b[..3]).all(|(u, v)| (u - v).abs() < tol)
                && (rotation_xyz(&a[3..]) - rotation_xyz(&b[3..])).amax() < tol
        }
        // `PlatformMotion` is `#[non_exhaustive]`: a motion added later fails here until
        // this oracle states it.
        other => panic!("no oracle for platform motion {other:?}: add its pose comparison"),
    }
}

fn check_dgm_of_igm(m: &Mechanism, u: &[f64]) {
    let model = model(m);
    let mut data = ParallelData::new(&model);
    let x = pose(m, &model, u);
    let q = igm(&model, &mut data, &x);
    let sol = dgm(&model, &mut data, q.as_slice(), None)
        .unwrap_or_else(|e| panic!("{}: DGM at q = {q}: {e}", m.label));
    assert!(
        same_pose(&model, &sol.x, &x, 1e-9),
        "{}: DGM gave {:?}, the IGM came from {x:?}",
        m.label,
        sol.x
    );
}

fn check_igm_of_dgm(m: &Mechanism, u: &[f64]) {
    let model = model(m);
    let mut data = ParallelData::new(&model);
    let q0 = igm(&model, &mut data, &model.home);
    let q: Vec<f64> = q0.iter().zip(u).map(|(q, u)| q + m.q_span * u).collect();
    let sol = dgm(&model, &mut data, &q, None)
        .unwrap_or_else(|e| panic!("{}: DGM at q = {q:?}: {e}", m.label));
    let back = compute_igm(&model, &mut data, &sol.x)
        .unwrap_or_else(|e| panic!("{}: {e}", m.label))
        .clone();
    for (a, b) in back.iter().zip(&q) {
        assert!(
            wrapped(a - b).abs() < 1e-9,
            "{}: IGM(DGM(q)) = {back} for q = {q:?}",
            m.label
        );
    }
    for (i, passive) in sol.passive.iter().enumerate() {
        let from_igm = &data.chain_q(i)[model.chains[i].actuated..];
        for (a, b) in passive.iter().zip(from_igm) {
            assert!(
                wrapped(a - b).abs() < 1e-8,
                "{}: chain {i} passive {passive:?} vs IGM {from_igm:?}",
                m.label
            );
        }
    }
}

proptest! {
    #![proptest_config(config(16))]

    #[test]
    fn dgm_of_igm_returns_the_pose(u in prop::collection::vec(-1.0..1.0f64, MAX_DIM)) {
        for m in ORACLE_MECHANISMS {
            check_dgm_of_igm(m, &u);
        }
    }

    #[test]
    fn igm_of_dgm_returns_the_actuator_positions(u in prop::collection::vec(-1.0..1.0f64, MAX_DIM)) {
        for m in ORACLE_MECHANISMS {
            check_igm_of_dgm(m, &u);
        }
    }
}

/// Near a regular solution each Newton step squares the residual: `r_{k+1} <= K r_k²`.
#[test]
fn dgm_converges_quadratically() {
    for m in ORACLE_MECHANISMS {
        let model = model(m);
        let mut data = ParallelData::new(&model);
        let x = pose(m, &model, &[0.4, -0.3, 0.5, -0.2, 0.3, -0.4]);
        let q = igm(&model, &mut data, &x);
        let seed: Vec<f64> = x.iter().zip(m.span).map(|(x, s)| x + 0.15 * s).collect();
        let sol = dgm(&model, &mut data, q.as_slice(), Some(&seed))
            .unwrap_or_else(|e| panic!("{}: {e}", m.label));
        println!(
            "{}: loop-closure residuals {:?}",
            m.label,
            sol.residuals
                .iter()
                .map(|r| format!("{r:.1e}"))
                .collect::<Vec<_>>()
        );
        assert!(
            sol.iterations <= 8,
            "{}: {} iterations",
            m.label,
            sol.iterations
        );
        for w in sol.residuals.windows(2) {
            if w[0] < 1e-2 && w[1] > 1e-14 {
                assert!(
                    w[1] <= 100.0 * w[0] * w[0],
                    "{}: {:e} after {:e} is not quadratic",
                    m.label,
                    w[1],
                    w[0]
                );
            }
        }
        assert!(*sol.residuals.last().expect("residuals") < 1e-12);
    }
}

/// Sliders at 0.05 m: every point of the platform (radius 0.0584 about z = 0.278) is at least
/// `0.278 - 0.0584 - 0.05 = 0.17 m` above its slider, more than a rod: no assembly exists, and
/// the DGM says so instead of returning a pose.
#[test]
fn dgm_reports_no_convergence_when_no_assembly_exists() {
    let model = model(&PAPER_WRIST);
    let mut data = ParallelData::new(&model);
    match dgm(&model, &mut data, &[0.05; 3], None) {
        Err(KinematicsError::NoConvergence {
            residual,
            iterations,
            ..
        }) => {
            assert!(residual > 1e-3 && residual.is_finite(), "{residual}");
            assert!(iterations <= agebot_model::runtime::parallel::DGM_MAX_ITERATIONS);
        }
        other => panic!("expected no convergence, got {other:?}"),
    }
    assert!(
        assembly_modes(&model, &[0.05; 3])
            .expect("valid input")
            .is_empty()
    );
}

#[test]
fn dgm_rejects_bad_input() {
    let model = model(&PAPER_WRIST);
    let mut data = ParallelData::new(&model);
    assert!(matches!(
        dgm(&model, &mut data, &[0.1, 0.1], None),
        Err(KinematicsError::Unsupported { .. })
    ));
    assert!(matches!(
        dgm(&model, &mut data, &[0.1, f64::NAN, 0.1], None),
        Err(KinematicsError::NonFinite { .. })
    ));
    assert!(matches!(
        dgm(
            &model,
            &mut data,
            &[0.15; 3],
            Some(&[0.0, f64::INFINITY, 0.0])
        ),
        Err(KinematicsError::NonFinite { .. })
    ));
    assert!(matches!(
        assembly_modes(&model, &[0.1]),
        Err(KinematicsError::Unsupported { .. })
    ));
}

/// For random poses (twice the oracle box), the assembly modes of the IGM's actuator positions
/// include the pose the IGM came from.
#[test]
fn assembly_modes_include_every_pose_the_igm_came_from() {
    let mut rng = Rng::new(0x0A55_E3B1);
    for m in ORACLE_MECHANISMS {
        let model = model(m);
        let mut data = ParallelData::new(&model);
        let mut checked = 0;
        for _ in 0..3 {
            let u: Vec<f64> = rng.units(MAX_DIM).iter().map(|v| 2.0 * v).collect();
            let x = pose(m, &model, &u);
            // Twice the oracle box can leave the workspace: such a pose has no actuators.
            let Ok(q) = compute_igm(&model, &mut data, &x).cloned() else {
                continue;
            };
            checked += 1;
            let modes = assembly_modes(&model, q.as_slice()).expect("valid input");
            println!(
                "{}: q = {:.6?}: {} assembly modes",
                m.label,
                q.as_slice(),
                modes.len()
            );
            assert!(
                modes.iter().any(|s| same_pose(&model, &s.x, &x, 1e-8)),
                "{}: {x:?} not among {modes:?}",
                m.label
            );
        }
        println!("{}: {checked} of 3 poses reachable", m.label);
        assert!(
            checked >= 2,
            "{}: only {checked} of 3 poses reachable",
            m.label
        );
    }
}

/// Every mode the wrist's enumeration returns closes all three loops by eq. 11 written out
/// (`|D_i(X) - C_i| = l` with `C_i = B_i + (0, 0, l_i1)`), the modes are distinct, and there
/// are at most eight (the paper).
#[test]
fn wrist_assembly_modes_close_every_loop_by_hand() {
    let model = model(&PAPER_WRIST);
    for q in [
        [0.148332, 0.148332, 0.148332],
        [0.12, 0.16, 0.14],
        [0.2, 0.2, 0.2],
        [0.17, 0.13, 0.15],
    ] {
        let modes = assembly_modes(&model, &q).expect("valid input");
        println!(
            "wrist q = {q:?}: {} assembly modes: {:.4?}",
            modes.len(),
            modes.iter().map(|s| &s.x).collect::<Vec<_>>()
        );
        assert!(
            !modes.is_empty() && modes.len() <= 8,
            "{} modes",
            modes.len()
        );
        for s in &modes {
            for (i, l) in q.iter().enumerate() {
                let cd = agebot::bd(i, &s.x) - Vector3::new(0.0, 0.0, *l);
                assert!(
                    (cd.norm() - agebot::L).abs() < 1e-9,
                    "chain {}: |CD| = {} at {:?}",
                    i + 1,
                    cd.norm(),
                    s.x
                );
            }
        }
        for (a, b) in modes
            .iter()
            .enumerate()
            .flat_map(|(k, a)| modes[k + 1..].iter().map(move |b| (a, b)))
        {
            assert!(
                !same_pose(&model, &a.x, &b.x, 1e-6),
                "duplicate modes {:?} and {:?}",
                a.x,
                b.x
            );
        }
    }
}

/// The five-bar's assembly modes are the two intersections of the circles of radius L2 about
/// the elbows `E_i = B_i + L1 (cos q_i, sin q_i)`: the enumeration finds exactly those.
#[test]
fn five_bar_assembly_modes_are_the_two_circle_intersections() {
    let model = model(&FIVE_BAR);
    let (b1, b2, l1, l2): (Vector2<f64>, Vector2<f64>, f64, f64) =
        (Vector2::new(-0.1, 0.0), Vector2::new(0.1, 0.0), 0.25, 0.3);
    for q in [[2.1_f64, 0.9_f64], [2.0716, 0.7261], [1.8, 1.2]] {
        let e1 = b1 + l1 * Vector2::new(q[0].cos(), q[0].sin());
        let e2 = b2 + l1 * Vector2::new(q[1].cos(), q[1].sin());
        let d = e2 - e1;
        let half = d.norm() / 2.0;
        let h = (l2 * l2 - half * half).sqrt();
        let normal = Vector2::new(-d.y, d.x) / d.norm();
        let expected = [e1 + d / 2.0 + h * normal, e1 + d / 2.0 - h * normal];
        let modes: Vec<DgmSolution> = assembly_modes(&model, &q).expect("valid input");
        println!("five-bar q = {q:?}: {} assembly modes", modes.len());
        assert_eq!(modes.len(), 2, "{modes:?}");
        for p in expected {
            assert!(
                modes
                    .iter()
                    .any(|s| same_pose(&model, &s.x, &[p.x, p.y], 1e-9)),
                "{p} not among {modes:?}"
            );
        }
    }
}

/// The reduced DGM's singularity decision rests on `loop_condition_bound_squared`: at random
/// configurations it bounds the loop-closure Jacobian's condition number (exact, by SVD) from
/// above, and loosely only by a modest factor, so away from singularities the reduced solve
/// answers.
#[test]
fn loop_condition_bound_bounds_the_loop_closure_condition_number() {
    let mut rng = Rng::new(0x0B0D_C0DE);
    for m in [&PAPER_WRIST, &OFFCENTRE_WRIST, &RUS_WRIST] {
        let model = model(m);
        let (mut data, mut scratch) = (ParallelData::new(&model), ParallelData::new(&model));
        let (mut loosest, mut checked) = (1.0f64, 0);
        for _ in 0..300 {
            let x = pose(m, &model, &rng.units(3));
            if compute_configuration(&model, &mut data, &x).is_err() {
                continue;
            }
            let chains: Vec<Vec<f64>> = (0..model.chains.len())
                .map(|i| data.chain_q(i).to_vec())
                .collect();
            let exact = condition_number(&loop_jacobian(
                &model,
                &mut scratch,
                data.platform(),
                &chains,
            ));
            let bound = loop_condition_bound_squared(&model, &data).sqrt();
            assert!(
                bound >= exact * (1.0 - 1e-12),
                "{}: bound {bound} below the condition number {exact} at {x:?}",
                m.label
            );
            loosest = loosest.max(bound / exact);
            checked += 1;
        }
        println!("{}: bound / condition number <= {loosest:.1}", m.label);
        assert!(
            checked > 100 && loosest < 100.0,
            "{}: {checked} cases, {loosest}",
            m.label
        );
    }
}

/// The branch test of the reduced DGM's start: the IGM's joints are on the description's
/// branch; the other passive representation (`theta_i1 + pi`, `pi - theta_i2`: the same rod)
/// and the slider above its platform point (the other root of eq. 11) are not.
#[test]
fn prismatic_distance_branch_tells_the_igm_branches_apart() {
    let model = model(&PAPER_WRIST);
    let mut data = ParallelData::new(&model);
    let mut rng = Rng::new(0x00B2_A9C4);
    for _ in 0..50 {
        let x = pose(&PAPER_WRIST, &model, &rng.units(3));
        compute_igm(&model, &mut data, &x).expect("in reach");
        for (i, chain) in model.chains.iter().enumerate() {
            let ChainIgm::PrismaticDistance {
                slider_below,
                passive_positive,
            } = chain.igm
            else {
                panic!("the wrist's chains have the closed form")
            };
            let branch = prismatic_distance_branch(&chain.serial, slider_below, passive_positive);
            let q: [f64; 3] = data.chain_q(i).try_into().expect("three joints");
            assert!(branch.contains(&q), "chain {i}: {q:?}");
            assert!(
                !branch.contains(&[q[0], q[1] + PI, PI - q[2]]),
                "chain {i}: other passive"
            );
            let above = ChainIgm::PrismaticDistance {
                slider_below: !slider_below,
                passive_positive,
            };
            // D_i in F_i0 (= F_b for the wrist), from AGEBOT.md's geometry.
            let target = agebot::bd(i, &x);
            let mut serial = SerialData::new(&chain.serial);
            let other: [f64; 3] = chain_igm(chain, &above, &mut serial, &target)
                .expect("in reach")
                .try_into()
                .expect("three joints");
            assert!(
                !branch.contains(&other),
                "chain {i}: slider above {other:?}"
            );
        }
    }
}
