//! The AGEBOT wrist with the paper's values (robots/agebot.yaml, part `wrist`) against the
//! closed forms of AGEBOT.md, written out in `parallel_common::agebot` independently of the
//! YAML and of the interpreter.

mod parallel_common;

use agebot_model::runtime::KinematicsError;
use agebot_model::runtime::parallel::{ParallelData, compute_igm, evaluate};
use nalgebra::DMatrix;
use parallel_common::{PAPER_WRIST, agebot, config, model, pose, workspace_path};
use proptest::prelude::*;
use std::f64::consts::{PI, TAU};

const G: f64 = 9.81;

fn same_angle(a: f64, b: f64) -> bool {
    ((a - b + PI).rem_euclid(TAU) - PI).abs() < 1e-10
}

/// AGEBOT.md: at X = 0 every slider is at l_i1 ≈ 0.148332 (with twist 60°). By hand, chain 1:
/// `B_1 = (0.0749401, 0, 0)`, `D_1 = 0.0583586 (cos 60°, sin 60°, 0) = (0.0291793, 0.0505400,
/// 0)`, `BD = (-0.0457608, 0.0505400, 0.278)`, `l_11 = 0.278 - sqrt(0.1465² - 0.0457608² -
/// 0.0505400²) = 0.278 - 0.1296685 = 0.1483315`; chains 2 and 3 are the same turned by 120°.
#[test]
fn sliders_are_at_0_148332_in_the_home_pose() {
    let model = model(&PAPER_WRIST);
    let mut data = ParallelData::new(&model);
    let q = compute_igm(&model, &mut data, &[0.0; 3])
        .expect("home is reachable")
        .clone();
    for (i, l) in q.iter().enumerate() {
        assert!((l - 0.148332).abs() < 5e-7, "chain {}: l = {l}", i + 1);
        assert!((l - agebot::slider(i, &[0.0; 3])).abs() < 1e-14);
    }
    assert!((agebot::slider(0, &[0.0; 3]) - 0.148_331_5).abs() < 1e-7);
}

/// The inverse platform Jacobian at home: condition number about 1.4 (AGEBOT.md); the wrist is
/// regular there only because of the 60° twist (see `zero_twist_makes_the_home_pose_singular`).
#[test]
fn home_pose_is_well_conditioned() {
    let model = model(&PAPER_WRIST);
    let mut data = ParallelData::new(&model);
    let e = evaluate(&model, &mut data, &[0.0; 3], &[0.0; 3], &[0.0; 3]).expect("home");
    let j = DMatrix::from_fn(3, 3, |r, c| e.jacobian_inverse[r][c]);
    let sv = j.svd(false, false).singular_values;
    let condition = sv.max() / sv.min();
    assert!(
        (1.35..1.45).contains(&condition),
        "condition number {condition}"
    );
}

/// AGEBOT.md: with twist 0 the home pose is singular. The interpreter says so, with the
/// condition number, instead of returning huge or NaN forces.
#[test]
fn zero_twist_makes_the_home_pose_singular() {
    let text = std::fs::read_to_string(workspace_path("robots/agebot.yaml")).expect("robot file");
    assert_eq!(text.matches("twist: 60deg").count(), 1);
    let robot = agebot_model::model::Robot::from_str(
        "agebot-twist0.yaml",
        &text.replace("twist: 60deg", "twist: 0deg"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let wrist = robot.parallel_part("wrist").expect("wrist");
    let mut data = ParallelData::new(wrist);
    match evaluate(wrist, &mut data, &[0.0; 3], &[0.0; 3], &[0.0; 3]) {
        Err(KinematicsError::Singular { condition }) => assert!(condition > 1e10, "{condition}"),
        other => panic!("expected a singular configuration, got {other:?}"),
    }
}

/// With the paper's rod every orientation is reachable (the rod, 0.1465 m, is longer than
/// the largest horizontal offset `a1/sqrt3 + a2/sqrt3 = 0.133 m` of a platform point from its
/// slider axis). With rods of 0.085 m a strong tilt takes a platform point out of reach; the
/// error names the first chain that cannot reach it, found here by eq. 11 written out.
#[test]
fn unreachable_orientation_names_the_chain() {
    let text = std::fs::read_to_string(workspace_path("robots/agebot.yaml")).expect("robot file");
    assert_eq!(text.matches("a: 0.1465").count(), 1);
    let short = text
        .replace("a: 0.1465", "a: 0.085")
        .replace("cg: [-0.07325, 0, 0]", "cg: [-0.0425, 0, 0]");
    let robot = agebot_model::model::Robot::from_str("agebot-short-rods.yaml", &short)
        .unwrap_or_else(|e| panic!("{e}"));
    let model = robot.parallel_part("wrist").expect("wrist");
    let mut data = ParallelData::new(model);
    let mut failures = 0;
    for direction in [
        [0.0, 1.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.2, -0.9, 1.0],
        [0.0, 0.0, 1.0],
    ] {
        let x = (1..200)
            .map(|k| direction.map(|d| d * 0.01 * f64::from(k)))
            .find(|x| (0..3).any(|i| agebot::radicand_with_rod(0.085, i, x) < -1e-6))
            .expect("a rotation of 2 rad in these directions is out of reach of 0.085 m rods");
        let first = (0..3)
            .find(|&i| agebot::radicand_with_rod(0.085, i, &x) < 0.0)
            .expect("one chain fails");
        match compute_igm(model, &mut data, &x) {
            Err(KinematicsError::ChainUnreachable {
                chain,
                margin,
                reason,
            }) => {
                assert_eq!(chain, format!("leg{}", first + 1), "{reason}");
                assert!(margin > 0.0 && margin.is_finite());
                failures += 1;
            }
            other => panic!(
                "at {x:?} expected chain `leg{}` unreachable, got {other:?}",
                first + 1
            ),
        }
        assert!(evaluate(model, &mut data, &x, &[0.0; 3], &[0.0; 3]).is_err());
    }
    assert_eq!(failures, 4);
}

proptest! {
    #![proptest_config(config(64))]

    /// Eq. 11, slider below: `l_i1 = BD_z - sqrt(l² - BD_x² - BD_y²)`.
    #[test]
    fn sliders_follow_eq_11(u in prop::collection::vec(-1.0..1.0f64, 3)) {
        let model = model(&PAPER_WRIST);
        let mut data = ParallelData::new(&model);
        let x = pose(&PAPER_WRIST, &model, &u);
        let q = compute_igm(&model, &mut data, &x).expect("reachable").clone();
        for i in 0..3 {
            prop_assert!((q[i] - agebot::slider(i, &x)).abs() < 1e-13, "chain {}", i + 1);
        }
    }

    /// Eq. 22, branch `c_i2 >= 0`: the azimuth and elevation of `CD = BD - (0, 0, l_i1)`.
    #[test]
    fn passive_angles_follow_eq_22(u in prop::collection::vec(-1.0..1.0f64, 3)) {
        let model = model(&PAPER_WRIST);
        let mut data = ParallelData::new(&model);
        let x = pose(&PAPER_WRIST, &model, &u);
        let e = evaluate(&model, &mut data, &x, &[0.0; 3], &[0.0; 3]).expect("regular");
        for i in 0..3 {
            let mut cd = agebot::bd(i, &x);
            cd.z -= agebot::slider(i, &x);
            let (th1, th2) = (cd.y.atan2(cd.x), cd.z.atan2(cd.x.hypot(cd.y)));
            prop_assert!(same_angle(e.passive[i][0], th1), "chain {}: theta_i1 {} vs {th1}", i + 1, e.passive[i][0]);
            prop_assert!(same_angle(e.passive[i][1], th2), "chain {}: theta_i2 {} vs {th2}", i + 1, e.passive[i][1]);
        }
    }

    /// AGEBOT.md: with the paper's values `V = g (m1 + m3/2) (l11 + l21 + l31) + const`, so
    /// every actuator carries `9.81 (1.5 + 1) = 24.525 N` at every pose.
    #[test]
    fn gravity_is_the_constant_24_525_n(u in prop::collection::vec(-1.0..1.0f64, 3)) {
        let model = model(&PAPER_WRIST);
        let mut data = ParallelData::new(&model);
        let x = pose(&PAPER_WRIST, &model, &u);
        let e = evaluate(&model, &mut data, &x, &[0.0; 3], &[0.0; 3]).expect("regular");
        for (i, f) in e.gravity.iter().enumerate() {
            prop_assert!((f - G * (1.5 + 1.0)).abs() < 1e-9, "chain {}: {f} N", i + 1);
        }
    }

    /// The energy by hand: slider `1.5 g (l + 0.08)`, rod at the middle of C D
    /// `2 g (l + D_z) / 2`, platform `5 g v`, and `sum D_z = 3 v` (the platform points sum to
    /// zero): `V = g (2.5 sum l + 3 * 0.12 + 3 v + 5 v)`.
    #[test]
    fn potential_energy_has_the_closed_form(u in prop::collection::vec(-1.0..1.0f64, 3)) {
        let model = model(&PAPER_WRIST);
        let mut data = ParallelData::new(&model);
        let x = pose(&PAPER_WRIST, &model, &u);
        let e = evaluate(&model, &mut data, &x, &[0.0; 3], &[0.0; 3]).expect("regular");
        let sum_l: f64 = (0..3).map(|i| agebot::slider(i, &x)).sum();
        let expected = G * (2.5 * sum_l + 3.0 * 1.5 * 0.08 + 3.0 * agebot::V + 5.0 * agebot::V);
        prop_assert!((e.potential_energy - expected).abs() < 1e-11, "{} vs {expected}", e.potential_energy);
    }
}
