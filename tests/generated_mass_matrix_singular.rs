//! Generated `forward_dynamics` refuses a singular mass matrix as the interpreter does:
//! `MassMatrixSingular` naming the same joint, never NaN. Its `L D L^T` is straight-line code
//! that cannot branch, so the pivots are judged after the factorisation
//! (`check_mass_pivots`); these chains make that judgement fail at the last joint, once with
//! `M_jj = 0` (a massless link) and once with `M_jj > 0` and a vanishing pivot (two sliders
//! along one axis).

mod common;

use agebot_model::backend::{InterpretedSerial, SerialBackend};
use agebot_model::model::Robot;
use agebot_model::runtime::KinematicsError;
use common::repo_path;

#[derive(agebot_derive::Robot)]
#[robot(
    path = "tests/fixtures/singular-mass-matrix.yaml",
    part = "massless_tip"
)]
struct MasslessTip;

#[derive(agebot_derive::Robot)]
#[robot(
    path = "tests/fixtures/singular-mass-matrix.yaml",
    part = "twin_sliders"
)]
struct TwinSliders;

fn joint_of(e: &KinematicsError) -> usize {
    match e {
        KinematicsError::MassMatrixSingular { joint, ratio } => {
            assert!(!ratio.is_nan() && *ratio <= 1e-12, "ratio {ratio}");
            *joint
        }
        other => panic!("expected MassMatrixSingular, got {other}"),
    }
}

#[test]
fn generated_forward_dynamics_names_the_joint_of_a_singular_mass_matrix() {
    let mut cases = 0;
    let robot = Robot::from_path(repo_path("tests/fixtures/singular-mass-matrix.yaml")).unwrap();
    let mut tip = InterpretedSerial::new(robot.serial_part("massless_tip").unwrap());
    let mut sliders = InterpretedSerial::new(robot.serial_part("twin_sliders").unwrap());
    for k in 0..50 {
        let t = f64::from(k) * 0.13 - 3.0;
        let (q, qd, tau) = ([t, 0.5 - t, 2.0 * t], [0.3, -t, 0.1], [1.0, t, -2.0]);
        let generated: KinematicsError = MasslessTip::forward_dynamics(&q, &qd, &tau)
            .unwrap_err()
            .into();
        let reference = tip.forward_dynamics(&q, &qd, &tau).unwrap_err();
        assert_eq!(joint_of(&generated), 3);
        assert_eq!(joint_of(&reference), 3);
        let (q, qd, tau) = ([t, 0.2 * t], [0.1, t], [5.0, -t]);
        let generated: KinematicsError = TwinSliders::forward_dynamics(&q, &qd, &tau)
            .unwrap_err()
            .into();
        let reference = sliders.forward_dynamics(&q, &qd, &tau).unwrap_err();
        assert_eq!(joint_of(&generated), 2);
        assert_eq!(joint_of(&reference), 2);
        cases += 2;
    }
    assert_eq!(cases, 100);
}
