//! `agebot urdf` read back by independent parsers: urdf-rs parses the document and the `k`
//! crate computes its forward kinematics, which must equal ours at random configurations; the
//! links' mass properties are the description's. For a parallel part, the exported spanning
//! tree closes its loops at configurations from our IGM: every chain's flange lands on its
//! platform point.

mod common;

use agebot_model::backend::{InterpretedParallel, ParallelBackend};
use agebot_model::model::{Body, Robot, SerialModel};
use agebot_model::runtime::{SerialData, forward_kinematics};
use common::*;
use proptest::prelude::*;
use std::collections::HashMap;

fn urdf(file: &str, part: &str) -> String {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_agebot"))
        .args([
            "urdf",
            &repo_path(file).display().to_string(),
            "--part",
            part,
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// `k`'s chain with the movable joints set by name.
fn k_chain(text: &str, positions: &HashMap<String, f64>) -> k::Chain<f64> {
    let robot = urdf_rs::read_from_string(text).unwrap();
    let chain = k::Chain::<f64>::from(&robot);
    let q: Vec<f64> = chain
        .iter_joints()
        .map(|j| {
            *positions
                .get(&j.name)
                .unwrap_or_else(|| panic!("unexpected joint `{}`", j.name))
        })
        .collect();
    chain.set_joint_positions(&q).unwrap();
    chain.update_transforms();
    chain
}

/// The world position and rotation (rows) of a link of `chain`.
fn link_pose(chain: &k::Chain<f64>, link: &str) -> ([f64; 3], [[f64; 3]; 3]) {
    let iso = chain
        .find_link(link)
        .unwrap_or_else(|| panic!("no link `{link}`"))
        .world_transform()
        .unwrap();
    let t = iso.translation.vector;
    let r = iso.rotation.to_rotation_matrix();
    let m = r.matrix();
    (
        [t.x, t.y, t.z],
        [
            [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
            [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
            [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
        ],
    )
}

/// Every frame F_1..F_n of our forward kinematics against the URDF's links.
fn check_serial(text: &str, model: &SerialModel, q: &[f64]) {
    let positions = model
        .joints
        .iter()
        .zip(q)
        .map(|(j, v)| (format!("{}_{}", model.name, j.name), *v))
        .collect();
    let chain = k_chain(text, &positions);
    let mut data = SerialData::new(model);
    forward_kinematics(model, &mut data, q);
    for i in 1..=model.nq() {
        let f = data.frame(i);
        let (p, r) = link_pose(&chain, &format!("{}_F{i}", model.name));
        for a in 0..3 {
            assert!(
                (p[a] - f.pos[a]).abs() < 1e-12,
                "F{i} position: {p:?} vs {:?}",
                f.pos
            );
            for (b, value) in r[a].iter().enumerate() {
                assert!((value - f.rot[(a, b)]).abs() < 1e-12, "F{i} rotation");
            }
        }
    }
}

/// The inertial data of link `name` in the URDF against `body`.
fn check_inertial(robot: &urdf_rs::Robot, name: &str, body: &Body) {
    let link = robot
        .links
        .iter()
        .find(|l| l.name == name)
        .unwrap_or_else(|| panic!("no link `{name}`"));
    let i = &link.inertial;
    assert_eq!(i.mass.value, body.mass, "{name}");
    assert_eq!(i.origin.xyz.0, [body.cg.x, body.cg.y, body.cg.z], "{name}");
    assert_eq!(i.origin.rpy.0, [0.0; 3]);
    let m = &body.inertia;
    let got = [
        i.inertia.ixx,
        i.inertia.ixy,
        i.inertia.ixz,
        i.inertia.iyy,
        i.inertia.iyz,
        i.inertia.izz,
    ];
    assert_eq!(
        got,
        [
            m[(0, 0)],
            m[(0, 1)],
            m[(0, 2)],
            m[(1, 1)],
            m[(1, 2)],
            m[(2, 2)]
        ],
        "{name}"
    );
}

#[test]
fn the_arm_reads_back_with_its_kinematics_and_masses() {
    let robot = agebot();
    let arm = robot.serial_part("arm").unwrap();
    let text = urdf("robots/agebot.yaml", "arm");
    let parsed = urdf_rs::read_from_string(&text).unwrap();
    for (i, body) in arm.links.iter().enumerate() {
        check_inertial(&parsed, &format!("arm_F{}", i + 1), body);
    }
    check_inertial(&parsed, "arm_payload", &arm.payload);
    let total: f64 = parsed.links.iter().map(|l| l.inertial.mass.value).sum();
    assert!((total - arm.moving_mass()).abs() < 1e-12);
    for q in [[0.0; 4], [0.3, -0.4, 1.2, 0.5], [-1.0, 2.5, -2.0, 3.0]] {
        check_serial(&text, arm, &q);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn random_robots_read_back_with_their_kinematics(joints in random_joints(), q in prop::collection::vec(-3.0..3.0f64, 6)) {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("random.yaml");
        std::fs::write(&file, random_robot_yaml(&joints, [0.0, 0.0, -9.81])).unwrap();
        let robot = Robot::from_path(&file).unwrap();
        let model = &robot.serial[0];
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_agebot")).arg("urdf").arg(&file).output().unwrap();
        prop_assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        check_serial(&text, model, &q[..model.nq()]);
    }
}

#[test]
fn the_wrist_spanning_tree_closes_its_loops_at_the_igm() {
    let robot = agebot();
    let wrist = robot.parallel_part("wrist").unwrap();
    let text = urdf("robots/agebot.yaml", "wrist");
    assert!(text.contains("loop closure: the origin of link `wrist_leg1_F3`"));
    assert!(text.contains("actuated: wrist_leg1_l"));
    let mut backend = InterpretedParallel::new(wrist);
    for x in [[0.0, 0.0, 0.0], [0.1, -0.2, 0.3], [-0.25, 0.15, -0.4]] {
        let chain_q = backend.igm(&x).unwrap();
        let mut positions: HashMap<String, f64> = ["alpha", "beta", "gamma"]
            .iter()
            .zip(x)
            .map(|(n, v)| (format!("wrist_{n}"), v))
            .collect();
        let mut k = 0;
        for c in &wrist.chains {
            for j in &c.serial.joints {
                positions.insert(format!("wrist_{}_{}", c.name, j.name), chain_q[k]);
                k += 1;
            }
        }
        let chain = k_chain(&text, &positions);
        let (o, r) = link_pose(&chain, "wrist_platform");
        for c in &wrist.chains {
            let (flange, _) = link_pose(&chain, &format!("wrist_{}_F3", c.name));
            for a in 0..3 {
                let point = o[a] + (0..3).map(|b| r[a][b] * c.attach[b]).sum::<f64>();
                assert!(
                    (flange[a] - point).abs() < 1e-12,
                    "{}: {flange:?} vs platform point",
                    c.name
                );
            }
        }
    }
}

#[test]
fn the_five_bar_spanning_tree_closes_its_loops_at_the_igm() {
    let robot = Robot::from_path(repo_path("robots/five-bar.yaml")).unwrap();
    let part = &robot.parallel[0];
    let text = urdf("robots/five-bar.yaml", &part.name);
    let mut backend = InterpretedParallel::new(part);
    let x = part.home.clone();
    let chain_q = backend.igm(&x).unwrap();
    let mut positions: HashMap<String, f64> = [("x", x[0]), ("y", x[1])]
        .iter()
        .map(|(n, v)| (format!("{}_{n}", part.name), *v))
        .collect();
    let mut k = 0;
    for c in &part.chains {
        for j in &c.serial.joints {
            positions.insert(format!("{}_{}_{}", part.name, c.name, j.name), chain_q[k]);
            k += 1;
        }
    }
    let chain = k_chain(&text, &positions);
    let (o, _) = link_pose(&chain, &format!("{}_platform", part.name));
    for c in &part.chains {
        let n = c.nq();
        let (flange, _) = link_pose(&chain, &format!("{}_{}_F{n}", part.name, c.name));
        for a in 0..3 {
            assert!(
                (flange[a] - (o[a] + c.attach[a])).abs() < 1e-12,
                "{}",
                c.name
            );
        }
    }
}
