//! URDF import (issue 16) against oracles that do not share its code:
//!
//! - **round trip**: every serial part of every bundled description, exported by `agebot urdf`
//!   and imported back, has the same pose, Jacobian, its derivative, gravity, inverse dynamics
//!   and mass matrix to 1e-12 (relative to the larger magnitude, floor 1) at random states: the
//!   original is the YAML's model, which the URDF code never touches;
//! - **an independent URDF reader**: the `k` crate (with `urdf-rs`) reads the same URDF and
//!   computes the tip link's pose; ours, from the imported model, must equal it at random
//!   configurations, for `robots/ur5.urdf` and random chains with fixed joints, rotated origins,
//!   oblique axes and branches;
//! - **folding by hand**: a wrist carrying a gripper beyond the tip, two locked fingers and a
//!   sensor off the chain: the link's mass, centre of gravity and inertia about the joint axis
//!   computed here term by term, against the YAML and against gravity and the mass matrix;
//! - **the command line**: `agebot import` prints what `agebot check` accepts, and `agebot eval
//!   FILE.urdf` gives the numbers of the YAML it imports.

mod common;

use agebot_model::backend::{InterpretedSerial, SerialBackend};
use agebot_model::model::{JointKind, Robot, SerialModel};
use agebot_model::urdf::import::{ImportOptions, to_yaml};
use common::{repo_path, run_agebot};
use proptest::prelude::*;
use std::collections::HashMap;

/// A deterministic pseudo-random sequence in [0, 1) (SplitMix64), so that failures reproduce.
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// The serial parts of every bundled description: (file, robot).
fn bundled() -> Vec<(String, Robot)> {
    let mut files: Vec<_> = std::fs::read_dir(repo_path("robots"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let robot = Robot::from_path(&p).unwrap_or_else(|e| panic!("{e}"));
            (p.file_name().unwrap().to_string_lossy().into_owned(), robot)
        })
        .filter(|(_, r)| !r.serial.is_empty())
        .collect()
}

/// The largest difference between `a` and `b`, relative to the larger magnitude (floor 1).
fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / x.abs().max(y.abs()).max(1.0))
        .fold(0.0, f64::max)
}

fn flat<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> Vec<f64> {
    m.iter().copied().collect()
}

/// A random state of `part`: revolute joints in [-pi, pi], prismatic in [-0.5, 0.5] m.
fn random_state(part: &SerialModel, rng: &mut Random) -> [Vec<f64>; 3] {
    let q = part
        .joints
        .iter()
        .map(|j| match j.kind {
            JointKind::Revolute => rng.range(-std::f64::consts::PI, std::f64::consts::PI),
            JointKind::Prismatic => rng.range(-0.5, 0.5),
        })
        .collect();
    let qd = (0..part.nq()).map(|_| rng.range(-2.0, 2.0)).collect();
    let qdd = (0..part.nq()).map(|_| rng.range(-3.0, 3.0)).collect();
    [q, qd, qdd]
}

/// Every quantity of the round trip at one state, flattened, by name.
fn quantities(part: &SerialModel, [q, qd, qdd]: &[Vec<f64>; 3]) -> Vec<(&'static str, Vec<f64>)> {
    let mut b = InterpretedSerial::new(part);
    vec![
        ("pose", b.pose(q).unwrap().iter().copied().collect()),
        ("jacobian", flat(&b.jacobian(q).unwrap())),
        ("jacobian_dot", flat(&b.jacobian_dot(q, qd).unwrap())),
        ("gravity", b.gravity(q).unwrap().iter().copied().collect()),
        (
            "inverse_dynamics",
            b.inverse_dynamics(q, qd, qdd)
                .unwrap()
                .iter()
                .copied()
                .collect(),
        ),
        ("mass_matrix", flat(&b.mass_matrix(q).unwrap())),
    ]
}

/// The part exported as URDF and imported back, with its gravity and its end effector (the
/// tool link, or the flange F_n).
fn round_trip(robot: &Robot, part: &SerialModel) -> Robot {
    let urdf = agebot_model::urdf::serial_part(&robot.name, part);
    let tip = if part.tool.is_some() {
        format!("{}_tool", part.name)
    } else {
        format!("{}_F{}", part.name, part.nq())
    };
    let g = part.gravity;
    let yaml = to_yaml(
        "exported.urdf",
        &urdf,
        &ImportOptions {
            tip: Some(&tip),
            name: Some(&part.name),
            gravity: Some([g.x, g.y, g.z]),
            ..ImportOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("{}: {e}", part.name));
    Robot::from_str("imported.yaml", &yaml).unwrap_or_else(|e| panic!("{e}\n{yaml}"))
}

#[test]
fn every_bundled_serial_part_survives_the_urdf_round_trip_to_1e_12() {
    let mut rng = Random(16);
    let (mut parts, mut cases, mut worst) = (0, 0, 0.0f64);
    for (file, robot) in bundled() {
        for part in &robot.serial {
            let imported = round_trip(&robot, part);
            let back = &imported.serial[0];
            assert_eq!(back.nq(), part.nq(), "{file} {}", part.name);
            assert!(
                (back.moving_mass() - part.moving_mass()).abs()
                    < 1e-12 * part.moving_mass().max(1.0),
                "{file} {}: moving mass {} vs {}",
                part.name,
                back.moving_mass(),
                part.moving_mass()
            );
            for _ in 0..20 {
                let state = random_state(part, &mut rng);
                for ((name, a), (_, b)) in quantities(part, &state)
                    .iter()
                    .zip(quantities(back, &state))
                {
                    let e = relative_error(a, &b);
                    assert!(
                        e < 1e-12,
                        "{file} part {} {name} differs by {e:e} at {state:?}",
                        part.name
                    );
                    worst = worst.max(e);
                }
                cases += 1;
            }
            parts += 1;
        }
    }
    println!("round trip: {parts} parts, {cases} states, largest relative difference {worst:e}");
    assert!(parts >= 6 && cases >= 120, "{parts} parts, {cases} states");
}

/// `k`'s pose of link `link` with the movable joints set by name (others at zero).
fn k_pose(text: &str, positions: &HashMap<String, f64>, link: &str) -> Vec<f64> {
    let robot = urdf_rs::read_from_string(text).unwrap();
    let chain = k::Chain::<f64>::from(&robot);
    let q: Vec<f64> = chain
        .iter_joints()
        .map(|j| positions.get(&j.name).copied().unwrap_or(0.0))
        .collect();
    chain.set_joint_positions_unchecked(&q);
    chain.update_transforms();
    let iso = chain
        .find_link(link)
        .unwrap_or_else(|| panic!("no link `{link}`"))
        .world_transform()
        .unwrap();
    iso.to_homogeneous().iter().copied().collect()
}

/// Our pose of the imported chain against `k`'s pose of `tip` at `q`.
fn agrees_with_k(text: &str, tip: &str, q: &[f64]) -> f64 {
    let yaml = to_yaml(
        "k.urdf",
        text,
        &ImportOptions {
            tip: Some(tip),
            ..ImportOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let robot = Robot::from_str("k.yaml", &yaml).unwrap_or_else(|e| panic!("{e}\n{yaml}"));
    let part = &robot.serial[0];
    let positions: HashMap<String, f64> = part
        .joints
        .iter()
        .zip(q)
        .map(|(j, v)| (j.name.clone(), *v))
        .collect();
    let ours: Vec<f64> = InterpretedSerial::new(part)
        .pose(&q[..part.nq()])
        .unwrap()
        .iter()
        .copied()
        .collect();
    relative_error(&ours, &k_pose(text, &positions, tip))
}

#[test]
fn the_bundled_ur5_urdf_agrees_with_the_k_crate() {
    let text = std::fs::read_to_string(repo_path("robots/ur5.urdf")).unwrap();
    let mut rng = Random(5);
    let mut worst = 0.0f64;
    for _ in 0..50 {
        let q: Vec<f64> = (0..6).map(|_| rng.range(-6.0, 6.0)).collect();
        for tip in ["tool0", "wrist_3_link", "forearm_link"] {
            let e = agrees_with_k(&text, tip, &q);
            assert!(e < 1e-12, "tip {tip}: {e:e} at {q:?}");
            worst = worst.max(e);
        }
    }
    println!("robots/ur5.urdf against k: 150 poses, largest difference {worst:e}");
}

/// A random URDF chain: `segments` of (a fixed joint or not, then a moving joint), each with a
/// random origin and a random unit axis, a branch with a moving joint off every second link,
/// and two fixed joints after the last moving joint to the tip `tip`.
/// One segment of [`random_urdf`]: (a fixed joint first, the moving joint's kind 0..3, its
/// origin `[x, y, z, roll, pitch, yaw]`, its axis before normalising, its link's mass).
type Segment = (bool, u8, [f64; 6], [f64; 3], f64);

fn random_urdf(segments: &[Segment]) -> String {
    let mut out =
        String::from("<?xml version=\"1.0\"?>\n<robot name=\"random\">\n  <link name=\"root\"/>\n");
    let mut parent = "root".to_string();
    let origin = |o: &[f64; 6]| {
        format!(
            "<origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>",
            o[0], o[1], o[2], o[3], o[4], o[5]
        )
    };
    for (i, (fixed_first, kind, o, axis, mass)) in segments.iter().enumerate() {
        if *fixed_first {
            let link = format!("fixed{i}");
            out += &format!(
                "  <link name=\"{link}\"><inertial><origin xyz=\"0.01 0.02 0.03\" rpy=\"0.3 0.2 0.1\"/><mass value=\"0.4\"/><inertia ixx=\"0.01\" ixy=\"0.001\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.03\"/></inertial></link>\n  <joint name=\"f{i}\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"{link}\"/>{}</joint>\n",
                origin(&[o[2], o[0], o[1], o[5], o[3], o[4]])
            );
            parent = link;
        }
        let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
        let kind = ["revolute", "continuous", "prismatic"][*kind as usize % 3];
        let link = format!("l{i}");
        out += &format!(
            "  <link name=\"{link}\"><inertial><origin xyz=\"0.1 0 0.05\"/><mass value=\"{mass}\"/><inertia ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.03\" iyz=\"0\" izz=\"0.04\"/></inertial></link>\n  <joint name=\"j{i}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{link}\"/>{}<axis xyz=\"{} {} {}\"/><limit lower=\"-3\" upper=\"3\" velocity=\"1\" effort=\"10\"/></joint>\n",
            origin(o),
            axis[0] / n,
            axis[1] / n,
            axis[2] / n
        );
        if i % 2 == 1 {
            out += &format!(
                "  <link name=\"branch{i}\"><inertial><mass value=\"0.2\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial></link>\n  <joint name=\"b{i}\" type=\"revolute\"><parent link=\"{link}\"/><child link=\"branch{i}\"/><origin xyz=\"0 0.1 0\"/><axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>\n"
            );
        }
        parent = link;
    }
    out += &format!(
        "  <link name=\"flange\"/>\n  <joint name=\"to_flange\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"flange\"/><origin xyz=\"0 0 0.1\" rpy=\"0 1.2 0\"/></joint>\n  <link name=\"tip\"/>\n  <joint name=\"to_tip\" type=\"fixed\"><parent link=\"flange\"/><child link=\"tip\"/><origin xyz=\"0.02 -0.03 0.05\" rpy=\"-0.7 0.4 2.9\"/></joint>\n</robot>\n"
    );
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(60))]

    #[test]
    fn random_urdf_chains_agree_with_the_k_crate(
        segments in prop::collection::vec(
            (
                any::<bool>(),
                0u8..3,
                prop::array::uniform6(-1.5..1.5f64),
                prop::array::uniform3(-1.0..1.0f64).prop_filter("an axis", |a| a.iter().map(|x| x * x).sum::<f64>() > 0.01),
                0.1..5.0f64,
            ),
            1..=7,
        ),
        q in prop::collection::vec(-3.0..3.0f64, 7),
    ) {
        let text = random_urdf(&segments);
        // Left out, while proptest still checks 60 accepted chains: a six-joint chain whose
        // pose task is rank-deficient (the loader refuses its task, rightly).
        let yaml = to_yaml("k.urdf", &text, &ImportOptions { tip: Some("tip"), ..ImportOptions::default() })
            .unwrap_or_else(|e| panic!("{e}"));
        prop_assume!(Robot::from_str("k.yaml", &yaml).is_ok());
        let e = agrees_with_k(&text, "tip", &q[..segments.len()]);
        prop_assert!(e < 1e-12, "{e:e}\n{text}");
    }
}

/// The wrist of a one-joint arm carries, beyond the chain's moving joint: a gripper body fixed
/// beyond the tip, two fingers on prismatic joints (locked at zero, one of them a mimic) and a
/// sensor fixed off the chain, each with an inertia in rotated axes. The joint turns about y
/// of the root, through its origin, so its link's static moment and inertia about the axis
/// are sums over the bodies, done here by hand.
const WRIST: &str = r#"<?xml version="1.0"?>
<robot name="wrist">
  <link name="base"><inertial><mass value="7"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="turn" type="continuous"><parent link="base"/><child link="wrist"/><axis xyz="0 1 0"/></joint>
  <link name="wrist"><inertial><origin xyz="0.1 0 0.02"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
  <joint name="to_flange" type="fixed"><parent link="wrist"/><child link="flange"/><origin xyz="0.3 0 0"/></joint>
  <link name="flange"/>
  <joint name="to_gripper" type="fixed"><parent link="flange"/><child link="gripper"/><origin xyz="0.05 0 0" rpy="0 0 1.5707963267948966"/></joint>
  <link name="gripper"><inertial><origin xyz="0 0 0.04" rpy="1.5707963267948966 0 0"/><mass value="1"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.006"/></inertial></link>
  <joint name="finger_a" type="prismatic"><parent link="gripper"/><child link="finger_a"/><origin xyz="0 0.02 0.08"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" velocity="0.1" effort="20"/></joint>
  <link name="finger_a"><inertial><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="finger_b" type="prismatic"><parent link="gripper"/><child link="finger_b"/><origin xyz="0 -0.02 0.08"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.04" velocity="0.1" effort="20"/><mimic joint="finger_a"/></joint>
  <link name="finger_b"><inertial><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="to_sensor" type="fixed"><parent link="wrist"/><child link="sensor"/><origin xyz="0.15 0 -0.05"/></joint>
  <link name="sensor"><inertial><mass value="0.5"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/></inertial></link>
</robot>
"#;

#[test]
fn off_chain_links_fold_with_their_mass_centre_and_inertia_by_hand() {
    let yaml = to_yaml(
        "wrist.urdf",
        WRIST,
        &ImportOptions {
            tip: Some("flange"),
            ..ImportOptions::default()
        },
    )
    .unwrap();
    // By hand, in the wrist link's frame (= the root's at q = 0), (mass, x, y, z):
    // wrist 2 kg at (0.1, 0, 0.02); the gripper frame sits at (0.35, 0, 0) turned 90° about z,
    // its cg 0.04 along its z: (0.35, 0, 0.04); the fingers at (0.35, 0, 0) + Rz(90°)(0, ±0.02,
    // 0.08) = (0.35 ∓ 0.02, 0, 0.08); the sensor at (0.15, 0, -0.05).
    let bodies = [
        (2.0, 0.1, 0.0, 0.02),
        (1.0, 0.35, 0.0, 0.04),
        (0.1, 0.33, 0.0, 0.08),
        (0.1, 0.37, 0.0, 0.08),
        (0.5, 0.15, 0.0, -0.05),
    ];
    let mass: f64 = bodies.iter().map(|b| b.0).sum();
    let cg = [1, 2, 3].map(|k| {
        bodies
            .iter()
            .map(|b| b.0 * [b.1, b.2, b.3][k - 1])
            .sum::<f64>()
            / mass
    });
    // About the y axis through the origin (the joint axis): each body's own I_yy in the wrist
    // frame plus m (x² + z²). The gripper's inertial axes are R = Rz(90°) Rx(90°) in the wrist
    // frame, and Rᵀ e_y = Rx(-90°) Rz(-90°) e_y = e_x: its I_yy is the inertial ixx, 0.004.
    let own_yy = [0.02, 0.004, 0.0001, 0.0001, 0.0003];
    let about_axis: f64 = bodies
        .iter()
        .zip(own_yy)
        .map(|(b, i)| i + b.0 * (b.1 * b.1 + b.3 * b.3))
        .sum();
    let value: serde_json::Value = serde_saphyr::from_str(&yaml).unwrap();
    let link = &value["serial"][0]["joints"][0]["link"];
    let number = |v: &serde_json::Value| v.as_f64().unwrap();
    assert!((number(&link["mass"]) - mass).abs() < 1e-14, "{yaml}");
    for k in 0..3 {
        let got = number(&link["cg"][k]);
        assert!(
            (got - cg[k]).abs() < 1e-14,
            "cg[{k}] {got} vs {}\n{yaml}",
            cg[k]
        );
    }
    assert!(
        yaml.contains("finger_a (prismatic), finger_b (prismatic, mimic)"),
        "{yaml}"
    );
    assert!(yaml.contains("Left out: 7 kg"), "{yaml}");
    // Through the model: gravity and the mass matrix see the folded body.
    let robot = Robot::from_str("wrist.yaml", &yaml).unwrap();
    let part = &robot.serial[0];
    assert!((part.moving_mass() - mass).abs() < 1e-14);
    let mut b = InterpretedSerial::new(part);
    // Rotating about y by q moves (x, z) to z' = -x sin q + z cos q: tau = dV/dq = m g dz'/dq,
    // -9.81 m x at q = 0 and -9.81 m z at q = pi/2 (gravity 9.81 along -z).
    let g0 = b.gravity(&[0.0]).unwrap()[0];
    let g90 = b.gravity(&[std::f64::consts::FRAC_PI_2]).unwrap()[0];
    assert!((g0 - (-9.81 * mass * cg[0])).abs() < 1e-12, "{g0}");
    assert!((g90 - (-9.81 * mass * cg[2])).abs() < 1e-12, "{g90}");
    let m = b.mass_matrix(&[0.7]).unwrap()[(0, 0)];
    assert!((m - about_axis).abs() < 1e-12, "{m} vs {about_axis}");
}

fn agebot_ok(args: &[&str]) -> String {
    let out = run_agebot(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn import_prints_what_check_accepts_and_eval_reads_urdf_directly() {
    let dir = tempfile::tempdir().unwrap();
    let yaml = agebot_ok(&["import", "robots/ur5.urdf"]);
    let file = dir.path().join("ur5-imported.yaml");
    std::fs::write(&file, &yaml).unwrap();
    let summary = agebot_ok(&["check", file.to_str().unwrap()]);
    assert!(summary.contains("6 joints"), "{summary}");
    // `eval FILE.urdf` is `eval` of the YAML `import` prints.
    for q in ["0.1,-1.2,0.8,0.3,-0.5,2.0", "-2,0.4,-1.1,1.9,0.7,-0.3"] {
        let direct: serde_json::Value = serde_json::from_str(&agebot_ok(&[
            "eval",
            "robots/ur5.urdf",
            "--q",
            q,
            "--qd",
            "0.3,0.2,-0.1,0.5,0.4,-0.2",
            "--json",
        ]))
        .unwrap();
        let through: serde_json::Value = serde_json::from_str(&agebot_ok(&[
            "eval",
            file.to_str().unwrap(),
            "--q",
            q,
            "--qd",
            "0.3,0.2,-0.1,0.5,0.4,-0.2",
            "--json",
        ]))
        .unwrap();
        for key in ["pose", "jacobian", "gravity", "inverse_dynamics"] {
            assert_eq!(direct[key], through[key], "{key}");
        }
    }
    // A --tip the file has not.
    let out = run_agebot(&[
        "eval",
        "robots/ur5.urdf",
        "--tip",
        "tool1",
        "--q",
        "0,0,0,0,0,0",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("did you mean `tool0`?"));
    // --tip on a YAML file is refused, not ignored.
    let out = run_agebot(&["check", "robots/ur5.yaml", "--tip", "tool0"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--tip applies to a URDF file"));
}

#[test]
fn a_tip_outside_the_base_subtree_is_an_error_naming_the_link_and_its_line() {
    let out = run_agebot(&[
        "import",
        "robots/ur5.urdf",
        "--base",
        "forearm_link",
        "--tip",
        "upper_arm_link",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(out.stdout.is_empty());
    assert!(
        stderr.contains("--tip `upper_arm_link` is not below the base link `forearm_link`"),
        "{stderr}"
    );
    let line = std::fs::read_to_string(repo_path("robots/ur5.urdf"))
        .unwrap()
        .lines()
        .position(|l| l.contains("<link name=\"upper_arm_link\">"))
        .unwrap()
        + 1;
    assert!(
        stderr.contains(&format!("--> robots/ur5.urdf:{line}:3")),
        "{stderr}"
    );
}
