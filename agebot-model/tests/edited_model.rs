//! A model edited after loading (its fields are public) is refused by the closed-form IGM
//! with the loader's reason, never by a panic or an index out of bounds (issue 19: setting
//! `igm = PlanarPrrr` on a chain it does not fit used to panic in the closed form).

use agebot_model::model::{IgmMethod, Robot};
use agebot_model::runtime::{KinematicsError, SerialData, igm, igm_all_solutions};

fn robot(file: &str) -> Robot {
    Robot::from_path(format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn refused(e: &KinematicsError) -> String {
    match e {
        KinematicsError::Unsupported { reason } => reason.clone(),
        other => panic!("expected Unsupported, got {other:?}"),
    }
}

#[test]
fn the_closed_form_igm_refuses_a_chain_it_does_not_fit() {
    let closed_form = IgmMethod::PlanarPrrr {
        elbow_positive: true,
    };
    let mut cases = Vec::new();
    // Six revolute joints with twisted axes.
    let mut puma = robot("puma560.yaml").serial[0].clone();
    puma.igm = closed_form;
    cases.push((
        puma,
        vec![0.4, 0.1, 0.3, 0.0, 0.0, 0.0],
        "prismatic, revolute",
    ));
    // The AGEBOT arm with one joint axis tilted.
    let mut tilted = robot("agebot.yaml").serial[0].clone();
    tilted.joints[2].sin_cos_alpha = (0.5f64.sin(), 0.5f64.cos());
    cases.push((tilted, vec![0.5, 1.2, 0.3, 0.1], "`alpha` to be zero"));
    // The AGEBOT arm with its task cut to three coordinates.
    let mut short_task = robot("agebot.yaml").serial[0].clone();
    short_task.task.truncate(3);
    cases.push((
        short_task,
        vec![0.5, 1.2, 0.3],
        "task coordinates x, y, z and rz",
    ));
    for (model, x, why) in &cases {
        let mut data = SerialData::new(model);
        let one = igm(model, &mut data, x, None, None).unwrap_err();
        let all = igm_all_solutions(model, &mut data, x, None).unwrap_err();
        for e in [&one, &all] {
            let reason = refused(e);
            assert!(
                reason.contains("does not apply") && reason.contains(why),
                "{reason}"
            );
        }
    }
    assert_eq!(cases.len(), 3);
}

#[test]
fn the_loaded_arm_still_uses_its_closed_form() {
    let arm = &robot("agebot.yaml").serial[0];
    let mut data = SerialData::new(arm);
    let q = igm(arm, &mut data, &[0.5, 1.2, 0.3, 0.1], None, None).unwrap();
    assert_eq!(q.len(), 4);
}
