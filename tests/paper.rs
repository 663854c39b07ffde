//! The AGEBOT arm against the paper's closed forms (shared AGEBOT.md, copied to docs/agebot.md):
//! expected values are written out by hand from the paper's formulas and parameter tables.

mod common;

use agebot_model::runtime::{
    KinematicsError, SerialData, compute_gravity, forward_kinematics, igm_planar_prrr,
    task_coordinates, task_velocities,
};
use common::*;
use proptest::prelude::*;

const L1: f64 = 0.26;
const L2: f64 = 0.67;
const L3: f64 = 0.44;
const L4: f64 = 0.84;

/// AGEBOT.md's DGM: x = -L2 s1 - L3 s12 - L4 s123, y = L1 + L2 c1 + L3 c12 + L4 c123, z = d1,
/// phi = theta1 + theta2 + theta3.
fn paper_dgm(q: &[f64; 4]) -> [f64; 4] {
    let [d1, t1, t2, t3] = *q;
    let (s1, s12, s123) = (t1.sin(), (t1 + t2).sin(), (t1 + t2 + t3).sin());
    let (c1, c12, c123) = (t1.cos(), (t1 + t2).cos(), (t1 + t2 + t3).cos());
    [
        -L2 * s1 - L3 * s12 - L4 * s123,
        L1 + L2 * c1 + L3 * c12 + L4 * c123,
        d1,
        t1 + t2 + t3,
    ]
}

fn task_of(q: &[f64; 4]) -> [f64; 4] {
    let arm = arm();
    let mut data = SerialData::new(&arm);
    let flange = *forward_kinematics(&arm, &mut data, q);
    let mut x = [0.0; 4];
    task_coordinates(&arm, &flange, &mut x);
    x
}

#[test]
fn at_q_zero_the_arm_points_straight_up() {
    let x = task_of(&[0.0; 4]);
    assert!(
        max_abs_diff(&x, &[0.0, L1 + L2 + L3 + L4, 0.0, 0.0]) < 1e-15,
        "{x:?}"
    );
    let arm = arm();
    let mut data = SerialData::new(&arm);
    let rot = forward_kinematics(&arm, &mut data, &[0.0; 4]).rot;
    // AGEBOT.md: the flange's rotation about z0 is pi/2 + phi.
    assert!((rot[(1, 0)].atan2(rot[(0, 0)]) - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
}

proptest! {
    #[test]
    fn dgm_matches_the_paper_closed_form(q in prop::array::uniform4(-3.0..3.0f64)) {
        let x = task_of(&q);
        let expected = paper_dgm(&q);
        prop_assert!(max_abs_diff(&x[..3], &expected[..3]) < 1e-14);
        prop_assert!(angle_diff(x[3], expected[3]).abs() < 1e-14);
    }

    /// IGM∘DGM = identity on both elbow branches (eqs. 5–8): the branch is the sign of sin theta2.
    #[test]
    fn igm_inverts_dgm_on_both_branches(q in prop::array::uniform4(-3.0..3.0f64)) {
        prop_assume!(q[2].sin().abs() > 1e-3);
        let x = paper_dgm(&q);
        let back = igm_planar_prrr(&arm(), &x, q[2].sin() > 0.0).unwrap();
        prop_assert!((back[0] - q[0]).abs() < 1e-12);
        for k in 1..4 {
            prop_assert!(angle_diff(back[k], q[k]).abs() < 1e-9, "joint {k}: {back:?} vs {q:?}");
        }
    }

    /// The carriage axis z0 is horizontal: gravity never loads joint 1.
    #[test]
    fn joint_1_force_is_zero_in_every_configuration(q in prop::array::uniform4(-3.0..3.0f64)) {
        let arm = arm();
        let mut data = SerialData::new(&arm);
        prop_assert_eq!(compute_gravity(&arm, &mut data, &q)[0], 0.0);
    }
}

/// Arm horizontal (theta1 = -pi/2 turns link 2 from +y0 to +x0; theta2 = theta3 = 0): every
/// link frame is aligned with F_0, so each weight's moment about joint j is
/// 9.81 m (x_cg - x_j) with x_cg = x of the link's frame origin + its cg x (AGEBOT.md values).
#[test]
fn horizontal_arm_gravity_matches_a_hand_computation() {
    let g = 9.81;
    let (x2, x3, x4) = (L2, L2 + L3, L2 + L3 + L4); // origins of F2, F3, F4 along x0
    let (m2, m3, m4, me) = (106.0, 52.0, 84.0, 15.0);
    let (p2, p3, p4) = (x2 - 0.19414, x3 - 0.13227, x4 - 0.51987);
    let m_theta1 = g * (m2 * p2 + m3 * p3 + m4 * p4 + me * x4);
    let m_theta2 = g * (m3 * (p3 - x2) + m4 * (p4 - x2) + me * (x4 - x2));
    let m_theta3 = g * (m4 * (p4 - x3) + me * (x4 - x3));
    let arm = arm();
    let mut data = SerialData::new(&arm);
    let tau = compute_gravity(
        &arm,
        &mut data,
        &[0.4, -std::f64::consts::FRAC_PI_2, 0.0, 0.0],
    );
    let expected = [0.0, m_theta1, m_theta2, m_theta3];
    assert!(
        max_abs_diff(tau.iter(), &expected) < 1e-9,
        "{tau} vs {expected:?}"
    );
    // For scale: 9.81 * (106 * 0.47586 + 52 * 0.97773 + 84 * 1.43013 + 15 * 1.95) = 2459.0 N m.
    assert!((m_theta1 - 2459.0).abs() < 0.1, "{m_theta1}");
}

#[test]
fn an_unreachable_target_says_how_far_out_of_reach_it_is() {
    // phi = 0 puts the wrist point L4 below the flange; y = 4 m puts it 4 - L1 - L4 = 2.9 m
    // above joint 2, beyond L2 + L3 = 1.11 m by 1.79 m.
    let err = igm_planar_prrr(&arm(), &[0.0, 4.0, 0.0, 0.0], true).unwrap_err();
    match err {
        KinematicsError::Unreachable { margin, .. } => {
            assert!((margin - (4.0 - L1 - L4 - L2 - L3)).abs() < 1e-12)
        }
        other => panic!("expected Unreachable, got {other}"),
    }
}

#[test]
fn a_stretched_elbow_is_reported_singular_with_its_condition_number() {
    let arm = arm();
    let mut data = SerialData::new(&arm);
    // theta2 = 0: links 2 and 3 aligned, the arm loses the radial direction.
    let err = task_velocities(
        &arm,
        &mut data,
        &[0.0, 0.3, 0.0, 0.5],
        &[0.1, 0.0, 0.0, 0.0],
    )
    .unwrap_err();
    match err {
        KinematicsError::Singular { condition } => assert!(condition > 1e8, "{condition}"),
        other => panic!("expected Singular, got {other}"),
    }
}
