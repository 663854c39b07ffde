//! Validation of `mounts:` and `task:`: each rule rejects its example with its message at its
//! line, and the bundled designs compose as documented.

use agebot_model::description::LoadError;
use agebot_model::model::{PartId, Robot, Site, TaskSource};

/// Two parts: a 2-joint planar arm, and a 1-joint tool to mount on it (13 lines).
const BASE: &str = "name: r
serial:
  - name: arm
    gravity: [0, -9.81, 0]
    joints:
      - {name: q1, type: revolute, a: 0.5, link: {mass: 2}}
      - {name: q2, type: revolute, a: 0.4, link: {mass: 1}}
    payload: {mass: 3}
    task: [{axis: x}, {axis: y}]
  - name: tool
    gravity: [0, -9.81, 0]
    joints:
      - {name: q3, type: revolute, a: 0.1, link: {mass: 0.5}}
";

/// The first diagnostic's message and line for `BASE` followed by `tail`.
fn first_error(tail: &str) -> (String, u32) {
    let text = format!("{BASE}{tail}");
    match Robot::from_str("t.yaml", &text) {
        Err(LoadError::Invalid { diagnostics, .. }) => {
            let d = &diagnostics[0];
            (d.message.clone(), d.location.map_or(0, |l| l.line))
        }
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("accepted:\n{tail}"),
    }
}

#[test]
fn a_valid_mount_builds_the_tree() {
    let text = format!(
        "{BASE}mounts:\n  - {{part: tool, on: arm.flange, xyz: [0, 0, 0.1], replaces_payload: true}}\n"
    );
    let robot = Robot::from_str("t.yaml", &text).expect("valid");
    let m = &robot.composition.mounts[0];
    assert_eq!(
        (m.part, m.parent, m.site),
        (PartId::Serial(1), PartId::Serial(0), Site::SerialFrame(2))
    );
    assert!(m.replaces_payload);
    assert_eq!(
        robot.composition.order,
        vec![PartId::Serial(0), PartId::Serial(1)]
    );
    // 2 + 1 link masses; the 3 kg payload is replaced by the tool.
    assert!((robot.moving_mass() - 3.5).abs() < 1e-12);
    assert_eq!(robot.actuated_names(), ["arm.q1", "arm.q2", "tool.q3"]);
}

#[test]
fn each_composition_rule_rejects_its_example_at_its_line() {
    let cases: &[(&str, &str, u32)] = &[
        (
            "mounts:\n  - {part: tol, on: arm.flange}\n",
            "no part named `tol`",
            15,
        ),
        (
            "mounts:\n  - {part: tool, on: arm.flang}\n",
            "`arm.flang` is not a frame of `arm`",
            15,
        ),
        (
            "mounts:\n  - {part: tool, on: arm.q1}\n  - {part: tool, on: arm.q2}\n",
            "part `tool` is mounted twice",
            16,
        ),
        (
            "mounts:\n  - {part: arm, on: arm.q2}\n",
            "part `arm` would carry itself",
            15,
        ),
        (
            "mounts:\n  - {part: tool, on: arm.flange, rpy: [0, 1]}\n",
            "`rpy` needs 3 angles (roll, pitch, yaw), found 2",
            15,
        ),
        (
            "mounts:\n  - {part: tool, on: arm.q1, replaces_payload: true}\n",
            "`arm.q1` carries no payload to replace",
            15,
        ),
        (
            "task:\n  - {name: a}\n",
            "a task group has either `part:` or `frame:`",
            15,
        ),
        (
            "task:\n  - {name: a, frame: tool.flange}\n",
            "a `frame` group lists its `coordinates`",
            15,
        ),
        (
            "task:\n  - {name: a, part: tool}\n",
            "part `tool` has 0 task coordinates for 1 joints",
            15,
        ),
        (
            "task:\n  - {name: a, part: arm, home: [1]}\n",
            "the group has 2 coordinates, `home` has 1",
            15,
        ),
        (
            "task:\n  - {name: a, part: arm}\n",
            "no task group determines part `tool`",
            15,
        ),
    ];
    for (tail, message, line) in cases {
        let (got, at) = first_error(tail);
        assert!(got.contains(message), "{tail}: `{got}` lacks `{message}`");
        assert_eq!(at, *line, "{tail}: `{got}` at line {at}");
    }
}

#[test]
fn a_frame_group_must_match_its_unknowns() {
    let tail = "mounts:\n  - {part: tool, on: arm.flange}\ntask:\n  - name: a\n    frame: tool.flange\n    coordinates: [{axis: x}, {axis: y}]\n";
    let (got, _) = first_error(tail);
    assert!(
        got.contains("the `frame` groups have 2 coordinates for 3 unknowns"),
        "{got}"
    );
}

#[test]
fn the_bundled_designs_compose_as_documented() {
    let dir = format!("{}/../robots", env!("CARGO_MANIFEST_DIR"));
    let standard = Robot::from_path(format!("{dir}/agebot.yaml")).expect("standard");
    assert_eq!(standard.composition.mounts.len(), 1);
    assert!(standard.payload_replaced(PartId::Serial(0)));
    // 282 + 106 + 52 + 84 (arm links) + 3 x (1.5 + 2) + 5 (wrist): the 15 kg payload is gone.
    assert!((standard.moving_mass() - 539.5).abs() < 1e-9);
    let scara = Robot::from_path(format!("{dir}/agebot-2scara.yaml")).expect("2scara");
    let names = scara.actuated_names();
    assert_eq!(
        names[..4],
        [
            "carriage.d1",
            "scara.left.q1",
            "scara.right.q2",
            "forearm.theta3"
        ]
    );
    assert!(matches!(
        scara.composition.task[0].source,
        TaskSource::Frame { .. }
    ));
}
