//! The importer on small URDFs written here: the tree, the chain, the folding (against sums
//! done by hand) and every refusal with its line.

use super::chain::select;
use super::fold::fold;
use super::tree::parse;
use super::{ImportOptions, to_yaml};
use crate::description::LoadError;
use crate::diagnostics::Diagnostic;
use nalgebra::{Matrix3, Vector3};

/// A robot: `links` and `joints` are the elements' text, one per line.
fn urdf(body: &str) -> String {
    format!("<?xml version=\"1.0\"?>\n<robot name=\"t\">\n{body}</robot>\n")
}

/// The diagnostics of importing `text` with `base`/`tip`.
fn problems(text: &str, base: Option<&str>, tip: Option<&str>) -> Vec<Diagnostic> {
    let options = ImportOptions {
        base,
        tip,
        ..ImportOptions::default()
    };
    match to_yaml("t.urdf", text, &options) {
        Ok(yaml) => panic!("accepted:\n{yaml}"),
        Err(LoadError::Invalid { diagnostics, .. }) => diagnostics,
        Err(e) => panic!("{e}"),
    }
}

/// The only diagnostic, which must contain `fragment` and sit on `line`.
fn refused(text: &str, tip: Option<&str>, fragment: &str, line: Option<u32>) -> Diagnostic {
    let found = problems(text, None, tip);
    assert_eq!(found.len(), 1, "{found:#?}");
    let d = found.into_iter().next().unwrap();
    assert!(d.message.contains(fragment), "{d:#?}\nwanted: {fragment}");
    assert_eq!(d.location.map(|l| l.line), line, "{d:#?}");
    d
}

const ARM: &str = r#"  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.05"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.2 0 0" rpy="0 0 1.5707963267948966"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
  <link name="flange"/>
  <link name="finger"><inertial><origin xyz="0 0 0.05"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial><visual><geometry><mesh filename="f.stl"/></geometry></visual></link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.4" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="3" effort="0"/></joint>
  <joint name="to_flange" type="fixed"><parent link="l2"/><child link="flange"/><origin xyz="0.5 0 0"/></joint>
  <joint name="finger_joint" type="prismatic"><parent link="flange"/><child link="finger"/><origin xyz="0 0.1 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" velocity="0.1" effort="20"/></joint>
"#;

#[test]
fn the_default_tip_follows_the_last_moving_joint_and_fixed_joints_fold() {
    let tree = parse(&urdf(ARM)).unwrap();
    // The finger's prismatic joint hangs off the flange: with `--tip flange` it is off the
    // chain, locked at zero.
    let chain = select(&tree, None, Some("flange")).unwrap();
    let names: Vec<&str> = chain
        .joints
        .iter()
        .map(|&j| tree.joints[j].name.as_str())
        .collect();
    assert_eq!(names, ["j1", "j2", "to_flange"]);
    let folded = fold(&tree, &chain);
    assert_eq!(folded.joints.len(), 2);
    assert_eq!(folded.fixed_on_chain, ["to_flange"]);
    assert_eq!(folded.locked, ["finger_joint (prismatic)"]);
    assert_eq!(folded.with_geometry, 1);
    // The tool is the flange in l2's frame.
    assert_eq!(folded.tool.pos, Vector3::new(0.5, 0.0, 0.0));
    assert_eq!(folded.tool.rot, Matrix3::identity());
    // Continuous: no position limits; the effort 0 is "not given".
    assert_eq!(folded.joints[0].limits.position, None);
    assert_eq!(folded.joints[1].limits.position, Some((-2.0, 2.0)));
    assert_eq!(folded.joints[1].limits.velocity, Some(3.0));
    assert_eq!(folded.joints[1].limits.effort, None);
}

/// Link 2 carries the finger: by hand, l2 (1 kg at (0.2, 0, 0), its inertial axes turned by
/// 90° about z: diag(0.02, 0.01, 0.03) in l2's axes) and the finger (0.5 kg at
/// (0.5, 0.1, 0.05) in l2: the flange at x = 0.5, the finger 0.1 along y, its cg 0.05 up).
#[test]
fn an_off_chain_finger_folds_into_its_carrier_by_the_parallel_axis_theorem() {
    let tree = parse(&urdf(ARM)).unwrap();
    let chain = select(&tree, None, Some("flange")).unwrap();
    let b = fold(&tree, &chain).joints[1].body;
    assert_eq!(b.mass, 1.5);
    let c = Vector3::new((0.2 + 0.25) / 1.5, 0.05 / 1.5, 0.025 / 1.5);
    assert!((b.cg - c).norm() < 1e-15, "{:?}", b.cg);
    // Steiner by hand: I = sum I_k + m_k (|d_k|² 1 - d_k d_kᵀ), d_k = c_k - c.
    let d1 = Vector3::new(0.2, 0.0, 0.0) - c;
    let d2 = Vector3::new(0.5, 0.1, 0.05) - c;
    let mut expected = [[0.0; 3]; 3];
    let own = [
        [0.02 + 0.001, 0.0, 0.0],
        [0.0, 0.01 + 0.001, 0.0],
        [0.0, 0.0, 0.03 + 0.001],
    ];
    for (r, row) in expected.iter_mut().enumerate() {
        for (k, e) in row.iter_mut().enumerate() {
            let delta = if r == k { 1.0 } else { 0.0 };
            *e = own[r][k]
                + 1.0 * (d1.norm_squared() * delta - d1[r] * d1[k])
                + 0.5 * (d2.norm_squared() * delta - d2[r] * d2[k]);
        }
    }
    for (r, row) in expected.iter().enumerate() {
        for (k, e) in row.iter().enumerate() {
            assert!(
                (b.inertia[(r, k)] - e).abs() < 1e-15,
                "I[{r}][{k}] {} vs {e}",
                b.inertia[(r, k)]
            );
        }
    }
}

#[test]
fn the_yaml_names_what_was_folded_and_ignored() {
    let yaml = to_yaml(
        "t.urdf",
        &urdf(ARM),
        &ImportOptions {
            tip: Some("flange"),
            ..ImportOptions::default()
        },
    )
    .unwrap();
    for fragment in [
        "convention: urdf",
        "gravity: [0, 0, -9.81]",
        "REP 103",
        "Fixed joints folded into the next joint's origin",
        "j2 carries l2 + flange + finger",
        "locked at zero: finger_joint (prismatic)",
        "geometry (meshes, shapes) of 1 link",
        "tool: {xyz: [0.5, 0, 0]}",
        "limits: {position: [-2, 2], velocity: 3}",
        "origin: {xyz: [0, 0, 0.4], rpy: [1.5707963267948966, 0, 0]}",
    ] {
        assert!(yaml.contains(fragment), "no `{fragment}` in\n{yaml}");
    }
}

#[test]
fn several_chains_of_moving_joints_ask_for_the_tip() {
    let two_fingers = format!(
        "{ARM}  <link name=\"finger2\"/>\n  <joint name=\"finger_joint2\" type=\"prismatic\"><parent link=\"flange\"/><child link=\"finger2\"/><axis xyz=\"0 -1 0\"/></joint>\n"
    );
    let d = refused(
        &urdf(&two_fingers),
        None,
        "2 chains of moving joints, ending at the links `finger`, `finger2`",
        Some(3),
    );
    assert_eq!(d.path, "--tip");
    // With one finger, the default tip is the finger (the only last moving joint).
    let tree = parse(&urdf(ARM)).unwrap();
    let chain = select(&tree, None, None).unwrap();
    assert_eq!(tree.links[chain.tip].name, "finger");
}

#[test]
fn a_tip_outside_the_base_subtree_is_refused_at_the_tip_link() {
    let d = problems(&urdf(ARM), Some("l2"), Some("l1"));
    assert_eq!(d.len(), 1);
    assert!(
        d[0].message
            .contains("--tip `l1` is not below the base link `l2`"),
        "{d:?}"
    );
    assert_eq!(d[0].location.map(|l| l.line), Some(4));
    let unknown = problems(&urdf(ARM), None, Some("flang"));
    assert!(
        unknown[0].message.contains("did you mean `flange`?"),
        "{unknown:?}"
    );
}

#[test]
fn base_link_pose_becomes_the_base_frame() {
    let yaml = to_yaml(
        "t.urdf",
        &urdf(ARM),
        &ImportOptions {
            base: Some("l1"),
            tip: Some("flange"),
            name: Some("upper"),
            gravity: Some([0.0, -9.81, 0.0]),
        },
    )
    .unwrap();
    assert!(yaml.contains("base: {xyz: [0, 0, 0.3]}"), "{yaml}");
    assert!(yaml.contains("  - name: upper"), "{yaml}");
    assert!(yaml.contains("Left out: 2 kg"), "{yaml}");
    assert!(yaml.contains("gravity: [0, -9.81, 0]"), "{yaml}");
}

#[test]
fn malformed_xml_is_located() {
    let d = refused(
        "<robot name=\"t\">\n  <link name=\"a\">\n</robot>\n",
        None,
        "malformed XML",
        Some(3),
    );
    assert!(!d.message.contains(" at 3:"), "{d:?}");
}

#[test]
fn a_link_with_two_parents_is_a_loop() {
    let text = urdf(&format!(
        "{ARM}  <joint name=\"closing\" type=\"fixed\"><parent link=\"l1\"/><child link=\"flange\"/></joint>\n"
    ));
    refused(
        &text,
        None,
        "link `flange` is the child of two joints, `to_flange` and `closing`: a loop",
        Some(12),
    );
}

#[test]
fn a_cycle_of_joints_is_a_loop() {
    let text = urdf(
        "  <link name=\"r\"/>\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n  <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n  <joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n",
    );
    refused(&text, None, "form a loop", Some(6));
}

#[test]
fn two_roots_are_refused_at_the_second() {
    let text = urdf(&format!("{ARM}  <link name=\"stray\"/>\n"));
    refused(
        &text,
        None,
        "the URDF has 2 root links (`base`, `stray`)",
        Some(12),
    );
}

#[test]
fn a_joint_naming_a_missing_link_is_refused_with_a_suggestion() {
    let text = urdf(&ARM.replace("<child link=\"l2\"/>", "<child link=\"l3\"/>"));
    let d = problems(&text, None, None);
    assert!(
        d[0].message
            .contains("joint `j2` names child link `l3`, which is not defined"),
        "{d:?}"
    );
    assert_eq!(d[0].location.map(|l| l.line), Some(9));
}

#[test]
fn bad_axes_masses_and_inertias_are_refused_at_their_attribute() {
    let zero = urdf(&ARM.replace("<axis xyz=\"0 0 1\"/><limit", "<axis xyz=\"0 0 0\"/><limit"));
    refused(
        &zero,
        None,
        "the axis of joint `j2` has length 0, not 1",
        Some(9),
    );
    let long = urdf(&ARM.replace("<axis xyz=\"0 0 1\"/><limit", "<axis xyz=\"0 0 2\"/><limit"));
    let d = refused(&long, None, "has length 2, not 1", Some(9));
    assert!(d.help.unwrap().contains("xyz=\"0 0 1\""));
    let negative = urdf(&ARM.replace("<mass value=\"1\"/>", "<mass value=\"-1\"/>"));
    refused(&negative, None, "mass -1 kg is negative", Some(5));
    let indefinite = urdf(&ARM.replace("izz=\"0.03\"", "izz=\"-0.03\""));
    refused(
        &indefinite,
        None,
        "the inertia of link `l2` is not positive semi-definite",
        Some(5),
    );
    let words = urdf(&ARM.replace("xyz=\"0 0 0.3\"", "xyz=\"0 0 high\""));
    refused(
        &words,
        None,
        "`xyz=\"0 0 high\"` is not three numbers",
        Some(8),
    );
}

#[test]
fn mimic_floating_and_planar_joints_are_refused_on_the_chain_only() {
    let mimic = urdf(&ARM.replace(
        "velocity=\"3\" effort=\"0\"/>",
        "velocity=\"3\" effort=\"0\"/><mimic joint=\"j1\"/>",
    ));
    refused(
        &mimic,
        Some("flange"),
        "joint `j2` is a `<mimic>` joint",
        Some(9),
    );
    let floating = urdf(&ARM.replace(
        "name=\"j1\" type=\"continuous\"",
        "name=\"j1\" type=\"floating\"",
    ));
    refused(
        &floating,
        Some("flange"),
        "joint `j1` is `floating`",
        Some(8),
    );
    let planar = urdf(&ARM.replace(
        "name=\"j1\" type=\"continuous\"",
        "name=\"j1\" type=\"planar\"",
    ));
    refused(&planar, Some("flange"), "joint `j1` is `planar`", Some(8));
    // Off the chain, a mimic finger is locked at zero like any other.
    let finger = urdf(&ARM.replace("effort=\"20\"/>", "effort=\"20\"/><mimic joint=\"j2\"/>"));
    let yaml = to_yaml(
        "t.urdf",
        &finger,
        &ImportOptions {
            tip: Some("flange"),
            ..ImportOptions::default()
        },
    )
    .unwrap();
    assert!(yaml.contains("finger_joint (prismatic, mimic)"), "{yaml}");
}

#[test]
fn every_problem_of_a_file_is_reported_at_once() {
    let text = urdf(
        &ARM.replace("<mass value=\"1\"/>", "<mass value=\"-1\"/>")
            .replace("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1 1\"/>"),
    );
    let d = problems(&text, None, None);
    assert_eq!(d.len(), 2, "{d:#?}");
    assert!(d[0].location < d[1].location);
}

/// `<inertial><origin rpy>` turns the inertia into the link's axes, `I = R D Rᵀ`: for
/// `D = diag(1, 2, 3)` turned by 30° about z, `I_xy = (1 - 2) cos 30° sin 30° = -0.4330`
/// (with `Rᵀ D R` by mistake it would be +0.4330), `I_xx = cos² + 2 sin² = 1.25`.
#[test]
fn the_inertial_rotation_turns_the_inertia_into_the_link_axes() {
    let text = urdf(
        "  <link name=\"a\"><inertial><origin xyz=\"0.1 0.2 0.3\" rpy=\"0 0 0.5235987755982988\"/><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"2\" iyz=\"0\" izz=\"3\"/></inertial></link>\n",
    );
    let tree = parse(&text).unwrap();
    let b = tree.links[0].body;
    let (s, c) = (0.5f64, 3f64.sqrt() / 2.0);
    let expected = Matrix3::new(
        c * c + 2.0 * s * s,
        -c * s,
        0.0,
        -c * s,
        s * s + 2.0 * c * c,
        0.0,
        0.0,
        0.0,
        3.0,
    );
    assert!((b.inertia - expected).abs().max() < 1e-15, "{}", b.inertia);
    assert_eq!(b.cg, Vector3::new(0.1, 0.2, 0.3));
}
