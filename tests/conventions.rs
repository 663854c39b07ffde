//! The three joint conventions describe the same arm: a random standard-DH robot, written
//! again by this test in modified DH and as URDF-style joints (with its own transforms,
//! written here with nalgebra's isometries, not the loader's lowering), gives the same tool
//! pose, Jacobian, its derivative, gravity, potential energy, inverse dynamics and mass matrix
//! on random states, to 1e-12 relative (issue 16, "Each convention against the others").
//!
//! The standard-DH file has a random `base:` and `tool:`; the modified-DH file the same base
//! and the tool moved to its flange; the URDF-style file no base at all (it is folded into the
//! first joint's origin), every joint frame turned by a random rotation and slid along its
//! axis, so axes are not along z and the lowering's common-normal construction is exercised.

mod common;

use agebot_model::backend::{InterpretedSerial, SerialBackend};
use agebot_model::model::Robot;
use common::{RandomJoint, random_joints};
use nalgebra::{DMatrix, Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;

fn rx(a: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_euler_angles(a, 0.0, 0.0),
    )
}
fn rz(a: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_euler_angles(0.0, 0.0, a),
    )
}
fn tx(v: f64) -> Isometry3<f64> {
    Isometry3::translation(v, 0.0, 0.0)
}
fn tz(v: f64) -> Isometry3<f64> {
    Isometry3::translation(0.0, 0.0, v)
}

/// `{xyz: [..], rpy: [..]}` of a transform (URDF's roll-pitch-yaw, nalgebra's Euler angles).
fn frame_yaml(f: &Isometry3<f64>) -> String {
    let (r, p, y) = f.rotation.euler_angles();
    let t = f.translation.vector;
    format!(
        "{{xyz: [{:?}, {:?}, {:?}], rpy: [{r:?}, {p:?}, {y:?}]}}",
        t.x, t.y, t.z
    )
}

/// A body given in frame A, in frame B, where `b_from_a` is A's pose in B: the centre moved,
/// the inertia turned (R I R^T).
fn body_yaml(
    mass: f64,
    cg: Vector3<f64>,
    inertia: Matrix3<f64>,
    b_from_a: &Isometry3<f64>,
) -> String {
    let c = b_from_a * nalgebra::Point3::from(cg);
    let r = b_from_a.rotation.to_rotation_matrix();
    let i = r.matrix() * inertia * r.matrix().transpose();
    format!(
        "{{mass: {mass:?}, cg: [{:?}, {:?}, {:?}], inertia: [[{:?}, {:?}, {:?}], [{:?}, {:?}, {:?}], [{:?}, {:?}, {:?}]]}}",
        c.x,
        c.y,
        c.z,
        i[(0, 0)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 0)],
        i[(1, 1)],
        i[(1, 2)],
        i[(2, 0)],
        i[(2, 1)],
        i[(2, 2)]
    )
}

#[derive(Clone, Debug)]
struct Arm {
    joints: Vec<RandomJoint>,
    base: Isometry3<f64>,
    tool: Isometry3<f64>,
    /// Per joint: the URDF joint frame's rotation and slide along the axis, from the
    /// modified-DH frame.
    turns: Vec<(UnitQuaternion<f64>, f64)>,
}

const GRAVITY: &str = "[0.4, -1.1, -9.7]";
const PAYLOAD_CG: [f64; 3] = [0.01, -0.02, 0.03];

fn payload_inertia() -> Matrix3<f64> {
    Matrix3::new(0.01, 0.001, 0.0, 0.001, 0.02, 0.0, 0.0, 0.0, 0.015)
}

fn inertia_of(j: &RandomJoint) -> Matrix3<f64> {
    let [a, b, c, p] = j.inertia;
    Matrix3::new(a, p, 0.0, p, b, 0.0, 0.0, 0.0, c)
}

fn kind(j: &RandomJoint) -> &'static str {
    if j.prismatic { "prismatic" } else { "revolute" }
}

/// The constant `theta` and `d` of row i (the variable's is the offset).
fn fixed(j: &RandomJoint) -> (f64, f64) {
    if j.prismatic {
        (j.theta, j.offset)
    } else {
        (j.offset, j.d)
    }
}

/// A DH row's constant (`theta: ..` of a prismatic joint, `d: ..` of a revolute one) as
/// YAML, and its variable's offset: the same in standard and modified DH.
fn constant_and_offset(j: &RandomJoint) -> (String, f64) {
    let (theta, d) = fixed(j);
    if j.prismatic {
        (format!("theta: {theta:?}"), d)
    } else {
        (format!("d: {d:?}"), theta)
    }
}

fn standard(arm: &Arm) -> String {
    let mut y = format!(
        "name: std\nserial:\n  - name: arm\n    base: {}\n    gravity: {GRAVITY}\n    tool: {}\n    joints:\n",
        frame_yaml(&arm.base),
        frame_yaml(&arm.tool)
    );
    for (i, j) in arm.joints.iter().enumerate() {
        let (constant, offset) = constant_and_offset(j);
        y += &format!(
            "      - {{name: q{}, type: {}, {constant}, a: {:?}, alpha: {:?}, offset: {offset:?}, link: {}}}\n",
            i + 1,
            kind(j),
            j.a,
            j.alpha,
            body_yaml(
                j.mass,
                Vector3::from(j.cg),
                inertia_of(j),
                &Isometry3::identity()
            )
        );
    }
    y += &format!(
        "    payload: {}\n",
        body_yaml(
            1.5,
            Vector3::from(PAYLOAD_CG),
            payload_inertia(),
            &Isometry3::identity()
        )
    );
    y
}

/// `M_i^-1 F_i = Tx(a_i) Rx(alpha_i)`: the standard frame F_i in the modified frame M_i,
/// which sits on joint i's axis before the row's `a` and `alpha` (Craig §3.4 against
/// Spong §3.2).
fn std_in_modified(j: &RandomJoint) -> Isometry3<f64> {
    tx(j.a) * rx(j.alpha)
}

fn modified(arm: &Arm) -> String {
    let n = arm.joints.len();
    let last = std_in_modified(&arm.joints[n - 1]);
    let mut y = format!(
        "name: mod\nserial:\n  - name: arm\n    convention: modified_dh\n    base: {}\n    gravity: {GRAVITY}\n    tool: {}\n    joints:\n",
        frame_yaml(&arm.base),
        frame_yaml(&(last * arm.tool))
    );
    for (i, j) in arm.joints.iter().enumerate() {
        let (alpha, a) = if i == 0 {
            (0.0, 0.0)
        } else {
            (arm.joints[i - 1].alpha, arm.joints[i - 1].a)
        };
        let (constant, offset) = constant_and_offset(j);
        y += &format!(
            "      - {{name: q{}, type: {}, {constant}, a: {a:?}, alpha: {alpha:?}, offset: {offset:?}, link: {}}}\n",
            i + 1,
            kind(j),
            body_yaml(
                j.mass,
                Vector3::from(j.cg),
                inertia_of(j),
                &std_in_modified(j)
            )
        );
    }
    y += &format!(
        "    payload: {}\n",
        body_yaml(1.5, Vector3::from(PAYLOAD_CG), payload_inertia(), &last)
    );
    y
}

fn urdf_style(arm: &Arm) -> String {
    let n = arm.joints.len();
    // S_i: the URDF joint frame J_i in the modified frame M_i (slid along z, the axis, then turned).
    let s: Vec<Isometry3<f64>> = arm
        .turns
        .iter()
        .map(|(q, slide)| tz(*slide) * Isometry3::from_parts(Translation3::identity(), *q))
        .collect();
    let last = std_in_modified(&arm.joints[n - 1]);
    let mut y = format!(
        "name: urdf\nserial:\n  - name: arm\n    convention: urdf\n    gravity: {GRAVITY}\n    tool: {}\n    joints:\n",
        frame_yaml(&(s[n - 1].inverse() * last * arm.tool))
    );
    for (i, j) in arm.joints.iter().enumerate() {
        let (theta, d) = fixed(j);
        // M_{i-1}^-1 M_i at zero joint values (Craig eq. 3.6), then the turned frames.
        let (alpha, a) = if i == 0 {
            (0.0, 0.0)
        } else {
            (arm.joints[i - 1].alpha, arm.joints[i - 1].a)
        };
        let step = rx(alpha) * tx(a) * rz(theta) * tz(d);
        let before = if i == 0 { arm.base } else { s[i - 1].inverse() };
        let origin = before * step * s[i];
        let axis = s[i].rotation.inverse() * Vector3::z();
        let in_joint = s[i].inverse() * std_in_modified(j);
        y += &format!(
            "      - {{name: q{}, type: {}, origin: {}, axis: [{:?}, {:?}, {:?}], link: {}}}\n",
            i + 1,
            kind(j),
            frame_yaml(&origin),
            axis.x,
            axis.y,
            axis.z,
            body_yaml(j.mass, Vector3::from(j.cg), inertia_of(j), &in_joint)
        );
    }
    y += &format!(
        "    payload: {}\n",
        body_yaml(
            1.5,
            Vector3::from(PAYLOAD_CG),
            payload_inertia(),
            &(s[n - 1].inverse() * last)
        )
    );
    y
}

fn load(text: &str) -> agebot_model::model::SerialModel {
    Robot::from_str("conventions.yaml", text)
        .unwrap_or_else(|e| panic!("{e}\n{text}"))
        .serial[0]
        .clone()
}

/// A bound of the terms `m_i |g| |p_i|` the potential energy sums (J): every body's mass, the
/// payload's, times gravity, times a bound of every point's distance from the world origin
/// (the base offset, every link's `|a| + |d|` and centre of gravity, the prismatic joints'
/// travel, the tool). The energy's rounding error scales with these, not with the sum, which
/// they can cancel to almost nothing.
fn potential_energy_terms(arm: &Arm, q: &[f64]) -> f64 {
    let mass: f64 = arm.joints.iter().map(|j| j.mass).sum::<f64>() + 1.5;
    let reach: f64 = arm.base.translation.vector.norm()
        + arm.tool.translation.vector.norm()
        + arm
            .joints
            .iter()
            .zip(q)
            .map(|(j, q)| {
                j.a.abs()
                    + j.d.abs()
                    + Vector3::from(j.cg).norm()
                    + if j.prismatic {
                        q.abs() + j.offset.abs()
                    } else {
                        0.0
                    }
            })
            .sum::<f64>();
    mass * 9.77 * (1.0 + reach)
}

/// `|a - b| <= 1e-12 (1 + scale)`, entry by entry.
fn assert_close_to_scale(
    what: &str,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    convention: &str,
    scale: f64,
) {
    let err = (a - b).abs().max();
    assert!(
        err <= 1e-12 * (1.0 + scale),
        "{what} of the {convention} arm differs from the standard-DH arm's by {err:e} (scale {scale:e})"
    );
}

/// `|a - b| <= 1e-12 (1 + max |a|)`, entry by entry.
fn assert_close(what: &str, a: &DMatrix<f64>, b: &DMatrix<f64>, convention: &str) {
    let scale = 1.0 + a.abs().max();
    let err = (a - b).abs().max();
    assert!(
        err <= 1e-12 * scale,
        "{what} of the {convention} arm differs from the standard-DH arm's by {err:e} (scale {scale:e})"
    );
}

fn quantities(
    b: &mut dyn SerialBackend,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> Vec<(&'static str, DMatrix<f64>)> {
    let n = q.len();
    let col = |v: Vec<f64>| DMatrix::from_vec(v.len(), 1, v);
    let pose = b.pose(q).unwrap();
    vec![
        ("pose", DMatrix::from_iterator(4, 4, pose.iter().copied())),
        (
            "jacobian",
            DMatrix::from_iterator(6, n, b.jacobian(q).unwrap().iter().copied()),
        ),
        (
            "jacobian_dot",
            DMatrix::from_iterator(6, n, b.jacobian_dot(q, qd).unwrap().iter().copied()),
        ),
        (
            "gravity",
            col(b.gravity(q).unwrap().iter().copied().collect()),
        ),
        (
            "potential_energy",
            col(vec![b.potential_energy(q).unwrap()]),
        ),
        (
            "inverse_dynamics",
            col(b
                .inverse_dynamics(q, qd, qdd)
                .unwrap()
                .iter()
                .copied()
                .collect()),
        ),
        ("mass_matrix", b.mass_matrix(q).unwrap()),
    ]
}

fn isometry() -> impl Strategy<Value = Isometry3<f64>> {
    (
        prop::array::uniform3(-0.5..0.5f64),
        prop::array::uniform3(-3.0..3.0f64),
    )
        .prop_map(|(t, r)| {
            Isometry3::from_parts(
                Translation3::new(t[0], t[1], t[2]),
                UnitQuaternion::from_euler_angles(r[0], r[1], r[2]),
            )
        })
}

fn arm() -> impl Strategy<Value = Arm> {
    (random_joints(), isometry(), isometry()).prop_flat_map(|(joints, base, tool)| {
        let n = joints.len();
        let turn = (prop::array::uniform3(-3.0..3.0f64), -0.4..0.4f64)
            .prop_map(|(r, s)| (UnitQuaternion::from_euler_angles(r[0], r[1], r[2]), s));
        prop::collection::vec(turn, n).prop_map(move |turns| Arm {
            joints: joints.clone(),
            base,
            tool,
            turns,
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn the_three_conventions_give_the_same_numbers(arm in arm(), seed in prop::array::uniform3(-2.0..2.0f64)) {
        let n = arm.joints.len();
        let state = |k: usize| -> Vec<f64> { (0..n).map(|i| (seed[k] * (i as f64 + 1.3)).sin() * 1.5).collect() };
        let (q, qd, qdd) = (state(0), state(1), state(2));
        let models = [("standard DH", load(&standard(&arm))), ("modified DH", load(&modified(&arm))), ("URDF-style", load(&urdf_style(&arm)))];
        let mut reference = InterpretedSerial::new(&models[0].1);
        let expected = quantities(&mut reference, &q, &qd, &qdd);
        let energy_scale = potential_energy_terms(&arm, &q);
        for (name, model) in &models[1..] {
            let mut b = InterpretedSerial::new(model);
            for ((what, a), (_, b)) in expected.iter().zip(quantities(&mut b, &q, &qd, &qdd)) {
                if *what == "potential_energy" {
                    assert_close_to_scale(what, a, &b, name, energy_scale);
                } else {
                    assert_close(what, a, &b, name);
                }
            }
        }
    }
}

/// A test of the test: moving one joint origin by 1 mm in the URDF-style text is seen.
#[test]
fn a_wrong_origin_is_seen() {
    let joints = vec![
        RandomJoint {
            prismatic: false,
            theta: 0.0,
            d: 0.3,
            a: 0.4,
            alpha: 0.7,
            offset: 0.2,
            mass: 2.0,
            cg: [0.1, 0.0, 0.0],
            inertia: [0.1, 0.2, 0.3, 0.01],
        },
        RandomJoint {
            prismatic: true,
            theta: 0.5,
            d: 0.0,
            a: 0.2,
            alpha: -0.4,
            offset: 0.1,
            mass: 1.0,
            cg: [0.0, 0.1, 0.0],
            inertia: [0.1, 0.1, 0.1, 0.0],
        },
    ];
    let arm = Arm {
        joints,
        base: Isometry3::identity(),
        tool: Isometry3::identity(),
        turns: vec![(UnitQuaternion::identity(), 0.0); 2],
    };
    let good = urdf_style(&arm);
    let q = vec![0.3, 0.1];
    let std = load(&standard(&arm));
    let pose = |m: &agebot_model::model::SerialModel| InterpretedSerial::new(m).pose(&q).unwrap();
    assert!((pose(&std) - pose(&load(&good))).abs().max() < 1e-12);
    // The first joint origin's x, moved by 1 mm.
    let start = good.find("origin: {xyz: [").expect("a joint origin") + "origin: {xyz: [".len();
    let end = start + good[start..].find(',').expect("three numbers");
    let x: f64 = good[start..end].parse().expect("a number");
    let bad = format!("{}{:?}{}", &good[..start], x + 0.001, &good[end..]);
    assert!((pose(&std) - pose(&load(&bad))).abs().max() > 5e-4);
}

/// The bundled Panda (modified DH) and the same arm as URDF-style joints
/// (tests/fixtures/panda-urdf-style.yaml, franka_description's joint origins), on both
/// backends: generated code from each file against the interpreter of the other.
#[derive(agebot_derive::Robot)]
#[robot(path = "tests/fixtures/panda-urdf-style.yaml", part = "arm")]
struct PandaUrdfStyle;

#[test]
fn the_panda_in_modified_dh_and_urdf_style_joints_agrees_on_both_backends() {
    let modified = Robot::from_path(common::repo_path("robots/panda.yaml"))
        .unwrap()
        .serial[0]
        .clone();
    let urdf = Robot::from_path(common::repo_path("tests/fixtures/panda-urdf-style.yaml"))
        .unwrap()
        .serial[0]
        .clone();
    let mut backends: Vec<(&str, Box<dyn SerialBackend + '_>)> = vec![
        (
            "generated modified DH",
            Box::new(agebot::generated::PandaArm),
        ),
        ("generated URDF-style", Box::new(PandaUrdfStyle)),
        (
            "interpreted URDF-style",
            Box::new(InterpretedSerial::new(&urdf)),
        ),
    ];
    let mut reference = InterpretedSerial::new(&modified);
    let mut cases = 0;
    for case in 0..200 {
        let state = |k: usize| -> Vec<f64> {
            (0..7)
                .map(|i| ((case * 31 + k * 7 + i * 3) as f64 * 0.377).sin() * 2.5)
                .collect()
        };
        let (q, qd, qdd) = (state(0), state(1), state(2));
        let expected = quantities(&mut reference, &q, &qd, &qdd);
        for (name, b) in &mut backends {
            for ((what, a), (_, got)) in expected.iter().zip(quantities(b.as_mut(), &q, &qd, &qdd))
            {
                assert_close(what, a, &got, name);
            }
        }
        cases += 1;
    }
    assert_eq!(cases, 200);
}
