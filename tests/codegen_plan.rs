//! The tracer, folding and scheduling against the interpreter, on many random robots and with
//! no compilation: each traced graph is evaluated by `Graph::eval` and compared with the
//! interpreter at random configurations. A wrong folding rule or a tracing bug shows here
//! for robots the compiled-in ones do not cover.

mod common;

use agebot_model::codegen::trace;
use agebot_model::model::Robot;
use agebot_model::runtime::{
    SerialData, compute_gravity, compute_jacobian, compute_jacobian_dot, compute_joint_forces,
    forward_kinematics, potential_energy,
};
use common::*;
use proptest::prelude::*;

fn close(a: &[f64], b: &[f64], what: &str) -> Result<(), TestCaseError> {
    let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    let err = max_abs_diff(a, b);
    prop_assert!(
        err <= 1e-12 * scale,
        "{what}: traced and interpreted differ by {err:e} (scale {scale})"
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn traced_graphs_evaluate_like_the_interpreter(joints in random_joints(), q in prop::collection::vec(-3.0..3.0f64, 6), qd in prop::collection::vec(-2.0..2.0f64, 6), w in prop::array::uniform6(-5.0..5.0f64)) {
        let robot = Robot::from_str("random.yaml", &random_robot_yaml(&joints, [0.3, -9.81, 1.2])).unwrap();
        let model = &robot.serial[0];
        let n = model.nq();
        let (q, qd) = (&q[..n], &qd[..n]);
        let mut inputs: Vec<f64> = q.iter().chain(qd).copied().collect();
        inputs.extend(w);
        let mut data = SerialData::new(model);

        let t = trace::pose(model);
        let f = *forward_kinematics(model, &mut data, q);
        let expected: Vec<f64> = (0..3).flat_map(|r| (0..4).map(move |c| if c < 3 { f.rot[(r, c)] } else { f.pos[r] })).collect();
        close(&t.graph.eval(&inputs, &t.outputs), &expected, "pose")?;

        let t = trace::jacobian(model);
        let j = compute_jacobian(model, &mut data, q).clone();
        let expected: Vec<f64> = (0..6).flat_map(|r| (0..n).map(move |c| (r, c))).map(|(r, c)| j[(r, c)]).collect();
        close(&t.graph.eval(&inputs, &t.outputs), &expected, "jacobian")?;

        let t = trace::jacobian_dot(model);
        let jd = compute_jacobian_dot(model, &mut data, q, qd).clone();
        let expected: Vec<f64> = (0..6).flat_map(|r| (0..n).map(move |c| (r, c))).map(|(r, c)| jd[(r, c)]).collect();
        close(&t.graph.eval(&inputs, &t.outputs), &expected, "jacobian_dot")?;

        let t = trace::gravity(model);
        let g: Vec<f64> = compute_gravity(model, &mut data, q).iter().copied().collect();
        close(&t.graph.eval(&inputs, &t.outputs), &g, "gravity")?;

        let t = trace::energy(model);
        close(&t.graph.eval(&inputs, &t.outputs), &[potential_energy(model, &mut data, q)], "energy")?;

        let t = trace::joint_forces(model);
        let tau: Vec<f64> = compute_joint_forces(model, &mut data, q, &w).iter().copied().collect();
        close(&t.graph.eval(&inputs, &t.outputs), &tau, "joint_forces")?;
    }
}

/// Folding must actually fold: the AGEBOT arm's Jacobian has no sine or cosine of the fixed
/// 90° of joint 1 and no multiplication by 0 or 1 left, and the constant rows are constants.
#[test]
fn the_agebot_jacobian_is_folded() {
    use agebot_model::codegen::graph::Node;
    let arm = arm();
    let t = trace::jacobian(&arm);
    for id in 0..t.graph.len() {
        match t.graph.node(u32::try_from(id).unwrap()) {
            Node::Sin(a) | Node::Cos(a) => assert!(
                matches!(t.graph.node(a), Node::Input(1..=3)),
                "sin/cos of a non-joint angle"
            ),
            Node::Mul(a, b) => {
                for x in [a, b] {
                    assert!(
                        !matches!(t.graph.constant(x), Some(v) if v == 0.0 || v.abs() == 1.0),
                        "a product by 0 or ±1 survived"
                    );
                }
            }
            _ => {}
        }
    }
    // Rows 3 and 4 (w_x, w_y) of a planar arm are exactly zero, row 5 (w_z) is [0, 1, 1, 1].
    let consts: Vec<Option<f64>> = t.outputs.iter().map(|&o| t.graph.constant(o)).collect();
    assert_eq!(
        &consts[12..24],
        &[
            Some(0.0),
            Some(0.0),
            Some(0.0),
            Some(0.0),
            Some(0.0),
            Some(0.0),
            Some(0.0),
            Some(0.0),
            Some(0.0),
            Some(1.0),
            Some(1.0),
            Some(1.0)
        ]
    );
}
