//! A serial part's `base:` frame (issue 16, item 2).
//!
//! Oracles, none of which shares the base code it checks:
//! - rigid-body transformation laws: the UR5 placed by a base `B` (its gravity turned into the
//!   world by `R_B`) has the pose `B T`, the Jacobian and its derivative turned row-block by
//!   row-block by `R_B`, and the same gravity, inverse dynamics and mass matrix as the UR5 without
//!   a base, at every configuration;
//! - the whole robot: the 2SCARA's forearm placed on its carrier by the mount's `xyz`/`rpy`, or
//!   by the same transform written as the forearm's `base:` (mount at identity), gives the same
//!   whole-robot `eval --part all` numbers.
//!
//! On the generated backend, the bundled Panda's model has a base (its modified-DH rows lower
//! to a DH chain whose F_0 sits 0.333 m up joint 1's axis): tests/conventions.rs checks it.

mod common;

use agebot_model::backend::{InterpretedSerial, SerialBackend};
use agebot_model::model::Robot;
use common::*;
use nalgebra::{DMatrix, Matrix3, Matrix4, Rotation3, Vector3};

const XYZ: [f64; 3] = [0.3, -0.2, 1.1];
const RPY: [f64; 3] = [0.4, -0.7, 2.1];

fn ur5_text() -> String {
    std::fs::read_to_string(repo_path("robots/ur5.yaml")).unwrap()
}

#[test]
fn a_base_moves_the_kinematics_and_leaves_the_dynamics_alone() {
    let r = *Rotation3::from_euler_angles(RPY[0], RPY[1], RPY[2]).matrix();
    let g = r * Vector3::new(0.0, 0.0, -9.81);
    let placed = ur5_text().replacen(
        "    gravity: [0, 0, -9.81]\n",
        &format!(
            "    base: {{xyz: [{:?}, {:?}, {:?}], rpy: [{:?}, {:?}, {:?}]}}\n    gravity: [{:?}, {:?}, {:?}]\n",
            XYZ[0], XYZ[1], XYZ[2], RPY[0], RPY[1], RPY[2], g.x, g.y, g.z
        ),
        1,
    );
    assert_ne!(placed, ur5_text(), "the base was written in");
    let plain = Robot::from_str("ur5.yaml", &ur5_text()).unwrap().serial[0].clone();
    let based = Robot::from_str("ur5-placed.yaml", &placed).unwrap().serial[0].clone();
    let mut b = Matrix4::identity();
    b.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    b.fixed_view_mut::<3, 1>(0, 3)
        .copy_from(&Vector3::from(XYZ));
    let turn = |j: &DMatrix<f64>| -> DMatrix<f64> {
        let mut out = j.clone();
        for block in [0, 3] {
            let rows = r * j.rows(block, 3);
            out.rows_mut(block, 3).copy_from(&rows);
        }
        out
    };
    let (mut p, mut w) = (
        InterpretedSerial::new(&plain),
        InterpretedSerial::new(&based),
    );
    let mut cases = 0;
    for case in 0..100 {
        let s = |k: usize| -> Vec<f64> {
            (0..6)
                .map(|i| ((case * 13 + k * 5 + i) as f64 * 0.61).sin() * 2.0)
                .collect()
        };
        let (q, qd, qdd) = (s(0), s(1), s(2));
        let close = |what: &str, a: &DMatrix<f64>, e: &DMatrix<f64>| {
            let err = (a - e).abs().max();
            assert!(
                err < 1e-12 * (1.0 + e.abs().max()),
                "{what} differs by {err:e} at q = {q:?}"
            );
        };
        let dm = |m: Matrix4<f64>| DMatrix::from_iterator(4, 4, m.iter().copied());
        close(
            "pose",
            &dm(w.pose(&q).unwrap()),
            &dm(b * p.pose(&q).unwrap()),
        );
        let j = |m: nalgebra::Matrix6xX<f64>| DMatrix::from_iterator(6, 6, m.iter().copied());
        close(
            "jacobian",
            &j(w.jacobian(&q).unwrap()),
            &turn(&j(p.jacobian(&q).unwrap())),
        );
        close(
            "jacobian_dot",
            &j(w.jacobian_dot(&q, &qd).unwrap()),
            &turn(&j(p.jacobian_dot(&q, &qd).unwrap())),
        );
        let v = |x: nalgebra::DVector<f64>| DMatrix::from_iterator(x.len(), 1, x.iter().copied());
        close(
            "gravity",
            &v(w.gravity(&q).unwrap()),
            &v(p.gravity(&q).unwrap()),
        );
        close(
            "inverse_dynamics",
            &v(w.inverse_dynamics(&q, &qd, &qdd).unwrap()),
            &v(p.inverse_dynamics(&q, &qd, &qdd).unwrap()),
        );
        close(
            "mass_matrix",
            &w.mass_matrix(&q).unwrap(),
            &p.mass_matrix(&q).unwrap(),
        );
        cases += 1;
    }
    assert_eq!(cases, 100);
    // A test of the test: the identity is not what a base gives.
    assert!((b - Matrix4::identity()).abs().max() > 0.5);
    let _ = Matrix3::<f64>::identity();
}

/// `eval --part all --q ... --json`'s numbers, flattened in key order.
fn whole_numbers(file: &std::path::Path, q: &str) -> Vec<(String, f64)> {
    let out = run_agebot(&[
        "eval",
        file.to_str().unwrap(),
        "--part",
        "all",
        "--q",
        q,
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut flat = Vec::new();
    fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, f64)>) {
        match v {
            serde_json::Value::Number(n) => out.push((prefix.to_string(), n.as_f64().unwrap())),
            serde_json::Value::Array(a) => a
                .iter()
                .enumerate()
                .for_each(|(i, x)| walk(&format!("{prefix}[{i}]"), x, out)),
            serde_json::Value::Object(o) => o
                .iter()
                .for_each(|(k, x)| walk(&format!("{prefix}.{k}"), x, out)),
            _ => {}
        }
    }
    walk("", &v, &mut flat);
    flat
}

#[test]
fn a_mount_transform_and_the_same_base_give_the_same_whole_robot() {
    let text = std::fs::read_to_string(repo_path("robots/agebot-2scara.yaml")).unwrap();
    let on_mount = text.replacen(
        "  - part: forearm\n    on: scara.left.p1\n",
        "  - part: forearm\n    on: scara.left.p1\n    xyz: [0.05, 0.01, 0]\n    rpy: [0, 0, 10deg]\n",
        1,
    );
    let on_base = text.replacen(
        "  - name: forearm\n",
        "  - name: forearm\n    base: {xyz: [0.05, 0.01, 0], rpy: [0, 0, 10deg]}\n",
        1,
    );
    assert!(on_mount != text && on_base != text, "both edits applied");
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("mount.yaml"), dir.path().join("base.yaml"));
    std::fs::write(&a, on_mount).unwrap();
    std::fs::write(&b, on_base).unwrap();
    let mut compared = 0;
    // The five-bar's cranks put its point at (0.15, 0.9) and (0.05, 0.95) m: assemblies of
    // its stated working mode (others are refused, docs/errors.md `OtherWorkingMode`).
    for q in [
        "0.2,0.5963816003377561,1.8591631724106303,0.5,0.15,0.14,0.16",
        "-0.1,0.7762772271120737,1.970524306777958,-0.3,0.12,0.18,0.15",
    ] {
        let (x, y) = (whole_numbers(&a, q), whole_numbers(&b, q));
        assert_eq!(x.len(), y.len());
        for ((kx, vx), (ky, vy)) in x.iter().zip(&y) {
            assert_eq!(kx, ky);
            // The parts' placement frames differ by design (the mount frame, in which the base
            // is stated, against the moved mount frame), and so does the gravity in them.
            if kx.contains("base_pose") || kx.contains("gravity_in_base") {
                continue;
            }
            assert!(
                (vx - vy).abs() <= 1e-12 * (1.0 + vx.abs()),
                "{kx}: {vx} (mount) against {vy} (base)"
            );
            compared += 1;
        }
    }
    assert!(compared > 40, "only {compared} numbers compared");
    // The edit matters: without it the numbers are not those.
    let plain = dir.path().join("plain.yaml");
    std::fs::write(&plain, &text).unwrap();
    let (x, p) = (
        whole_numbers(
            &a,
            "0.2,0.5963816003377561,1.8591631724106303,0.5,0.15,0.14,0.16",
        ),
        whole_numbers(
            &plain,
            "0.2,0.5963816003377561,1.8591631724106303,0.5,0.15,0.14,0.16",
        ),
    );
    assert!(
        x.iter()
            .zip(&p)
            .any(|((_, u), (_, v))| (u - v).abs() > 1e-3)
    );
}
