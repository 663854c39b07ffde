//! Validation of parallel parts: every rule's message, field path and line.

use agebot_model::description::LoadError;
use agebot_model::diagnostics::Diagnostic;
use agebot_model::model::Robot;

/// A valid 3 x P U S wrist; the cases below break it one rule at a time.
const WRIST: &str = "\
name: t
parallel:
  - name: wrist
    gravity: [0, 0, -9.81]
    platform:
      motion: spherical
      centre: [0, 0, 0.278]
      body: {mass: 5}
    chains:
      - name: leg
        repeat: {count: 3, frames: parallel}
        base: [0.0749, 0, 0]
        attach: [0.0584, 0, 0]
        twist: 60deg
        actuated: [l]
        joints:
          - {name: l, type: prismatic, link: {mass: 1.5, cg: [0, 0, 0.08]}}
          - {name: theta1, type: revolute, alpha: 90deg}
          - {name: theta2, type: revolute, a: 0.1465, link: {mass: 2}}
        igm: {method: prismatic_distance, branch: below, passive: positive}
";

/// A valid planar five-bar.
const FIVE_BAR: &str = "\
name: t
parallel:
  - name: five_bar
    gravity: [0, -9.81, 0]
    platform: {motion: planar, home: [0.02, 0.38], body: {mass: 2}}
    chains:
      - name: left
        base: [-0.1, 0, 0]
        attach: [0, 0, 0]
        actuated: [q1]
        joints:
          - {name: q1, type: revolute, a: 0.25}
          - {name: p1, type: revolute, a: 0.3}
        igm: {method: planar_rr, branch: negative}
      - name: right
        base: [0.1, 0, 0]
        attach: [0, 0, 0]
        actuated: [q2]
        joints:
          - {name: q2, type: revolute, a: 0.25}
          - {name: p2, type: revolute, a: 0.3}
        igm: {method: planar_rr, branch: positive}
";

fn replaced(base: &str, from: &str, to: &str) -> String {
    assert_eq!(base.matches(from).count(), 1, "`{from}` must occur once");
    base.replace(from, to)
}

fn diagnostics(text: &str) -> Vec<Diagnostic> {
    match Robot::from_str("t.yaml", text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(LoadError::Invalid { diagnostics, .. }) => diagnostics,
        Err(e) => panic!("{e}"),
    }
}

/// The 1-based line of the first line of `text` containing `marker`.
fn line_of(text: &str, marker: &str) -> u32 {
    let k = text
        .lines()
        .position(|l| l.contains(marker))
        .unwrap_or_else(|| panic!("no `{marker}`"));
    u32::try_from(k + 1).expect("short file")
}

/// Asserts one diagnostic with `message` in its text, at `path`, on the line containing `marker`.
#[track_caller]
fn expect(text: &str, message: &str, path: &str, marker: &str) -> Diagnostic {
    let all = diagnostics(text);
    let d = all
        .iter()
        .find(|d| d.message.contains(message))
        .unwrap_or_else(|| panic!("no diagnostic with `{message}` among {all:#?}"))
        .clone();
    assert_eq!(d.path, path, "{d:?}");
    assert_eq!(
        d.location.map(|l| l.line),
        Some(line_of(text, marker)),
        "{d:?}"
    );
    d
}

#[test]
fn the_base_descriptions_are_valid() {
    for text in [WRIST, FIVE_BAR] {
        Robot::from_str("t.yaml", text).unwrap_or_else(|e| panic!("{e}"));
    }
    let robot = Robot::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robots/agebot.yaml"
    ))
    .expect("agebot");
    assert_eq!(robot.part_names(), ["arm", "wrist"]);
    let wrist = robot.parallel_part("wrist").expect("wrist");
    let names: Vec<&str> = wrist.chains.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["leg1", "leg2", "leg3"]);
    assert_eq!(wrist.actuated_names(), ["leg1.l", "leg2.l", "leg3.l"]);
    assert!(
        (wrist.moving_mass() - 15.5).abs() < 1e-12,
        "AGEBOT.md: 3 x 1.5 + 3 x 2 + 5"
    );
}

#[test]
fn actuated_joints_must_come_first() {
    let text = replaced(WRIST, "actuated: [l]", "actuated: [theta1]");
    expect(
        &text,
        "actuated joint `theta1` comes after the passive joint `l`",
        "parallel[0].chains[0].actuated[0]",
        "actuated:",
    );
}

#[test]
fn an_unknown_actuated_joint_gets_a_suggestion() {
    let text = replaced(WRIST, "actuated: [l]", "actuated: [theta]");
    let d = expect(
        &text,
        "`theta` is not a joint of this chain",
        "parallel[0].chains[0].actuated[0]",
        "actuated:",
    );
    assert!(
        d.help
            .as_deref()
            .is_some_and(|h| h.contains("did you mean `theta")),
        "{d:?}"
    );
}

#[test]
fn the_actuated_joints_must_match_the_platform_motion() {
    let text = replaced(WRIST, "actuated: [l]", "actuated: [l, theta1]");
    expect(
        &text,
        "a spherical platform has 3 degrees of freedom, but the chains have 6 actuated joints",
        "parallel[0].chains",
        "- name: leg",
    );
}

#[test]
fn a_chain_needs_as_many_joints_as_closure_coordinates() {
    let text = replaced(
        WRIST,
        "          - {name: theta2, type: revolute, a: 0.1465, link: {mass: 2}}\n",
        "",
    );
    expect(
        &text,
        "has 3 joints",
        "parallel[0].chains[0].joints",
        "- {name: l, type: prismatic",
    );
}

#[test]
fn a_chain_that_cannot_reach_its_attachment_point_at_home_is_named() {
    let text = replaced(WRIST, "a: 0.1465", "a: 0.05");
    let d = expect(
        &text,
        "chain `leg1` cannot reach its attachment point",
        "parallel[0].chains[0]",
        "- name: leg",
    );
    assert!(d.message.contains("home pose"), "{d:?}");
}

#[test]
fn chain_names_are_unique_after_repeat() {
    let explicit = "      - name: leg2
        base: [0.0749, 0, 0]
        attach: [0.0584, 0, 0]
        actuated: []
        joints:
          - {name: l, type: prismatic}
          - {name: theta1, type: revolute, alpha: 90deg}
          - {name: theta2, type: revolute, a: 0.1465}
        igm: {method: prismatic_distance}
";
    let text = format!("{WRIST}{explicit}");
    expect(
        &text,
        "duplicate chain name `leg2`",
        "parallel[0].chains[1].name",
        "- name: leg2",
    );
}

#[test]
fn part_names_are_unique_across_serial_and_parallel_parts() {
    let text = format!(
        "{WRIST}serial:\n  - name: wrist  # again\n    gravity: [0, 0, -9.81]\n    joints:\n      - {{name: q1, type: revolute, a: 1}}\n"
    );
    let d = expect(
        &text,
        "duplicate part name `wrist`",
        "serial[0].name",
        "# again",
    );
    assert!(d.message.contains("first defined at line 3"), "{d:?}");
}

#[test]
fn a_spherical_platform_needs_its_centre() {
    let text = replaced(WRIST, "      centre: [0, 0, 0.278]\n", "");
    expect(
        &text,
        "a spherical platform needs its rotation centre",
        "parallel[0].platform.motion",
        "motion: spherical",
    );
}

#[test]
fn a_closed_form_igm_must_fit_the_chain() {
    let text = replaced(
        WRIST,
        "method: prismatic_distance, branch: below, passive: positive",
        "method: planar_rr",
    );
    expect(
        &text,
        "the closed form `planar_rr` does not apply",
        "parallel[0].chains[0].igm.method",
        "igm:",
    );
    let text = replaced(WRIST, "alpha: 90deg", "alpha: 45deg");
    expect(
        &text,
        "joint 2 needs `a: 0`, `d: 0` and `alpha: ±90deg`",
        "parallel[0].chains[0].igm.method",
        "igm:",
    );
}

#[test]
fn a_branch_must_belong_to_the_method() {
    let text = replaced(WRIST, "branch: below", "branch: positive");
    expect(
        &text,
        "this method's branches are `below` and `above`",
        "parallel[0].chains[0].igm.branch",
        "igm:",
    );
    let text = replaced(
        FIVE_BAR,
        "{method: planar_rr, branch: negative}",
        "{method: planar_rr, branch: negative, passive: positive}",
    );
    expect(
        &text,
        "`passive` only applies to `method: prismatic_distance`",
        "parallel[0].chains[0].igm.passive",
        "passive: positive",
    );
}

#[test]
fn a_numeric_seed_has_one_value_per_joint() {
    let text = replaced(
        WRIST,
        "{method: prismatic_distance, branch: below, passive: positive}",
        "{method: numeric, seed: [0.1, 0]}",
    );
    expect(
        &text,
        "the seed has 2 values for 3 joints",
        "parallel[0].chains[0].igm.seed",
        "seed:",
    );
}

#[test]
fn link_checks_are_the_serial_ones() {
    let text = replaced(WRIST, "mass: 1.5", "mass: -1.5");
    expect(
        &text,
        "mass -1.5 kg is negative",
        "parallel[0].chains[0].joints[0].link.mass",
        "mass: -1.5",
    );
}

#[test]
fn unknown_fields_in_a_chain_get_a_suggestion() {
    let text = replaced(WRIST, "twist: 60deg", "twsit: 60deg");
    let d = expect(
        &text,
        "unknown field `twsit`",
        "parallel[0].chains[0].twsit",
        "twsit",
    );
    assert_eq!(d.help.as_deref(), Some("did you mean `twist`?"));
}

#[test]
fn home_has_one_value_per_platform_coordinate() {
    let text = replaced(
        WRIST,
        "      body: {mass: 5}\n",
        "      home: [0, 0]\n      body: {mass: 5}\n",
    );
    expect(
        &text,
        "a spherical platform has 3 coordinates, `home` has 2",
        "parallel[0].platform.home",
        "home:",
    );
}

#[test]
fn repeat_needs_at_least_one_copy() {
    let text = replaced(WRIST, "count: 3", "count: 0");
    expect(
        &text,
        "`count: 0` is not between 1 and 64",
        "parallel[0].chains[0].repeat.count",
        "repeat:",
    );
}

#[test]
fn planar_chains_stay_in_the_plane_and_meet_in_the_platform_point() {
    let text = replaced(
        FIVE_BAR,
        "{name: p1, type: revolute, a: 0.3}",
        "{name: p1, type: revolute, a: 0.3, alpha: 90deg}",
    );
    expect(
        &text,
        "joint `p1` leaves the plane of a planar platform",
        "parallel[0].chains[0].joints[1]",
        "name: p1",
    );
    let text = replaced(
        FIVE_BAR,
        "base: [0.1, 0, 0]\n        attach: [0, 0, 0]",
        "base: [0.1, 0, 0]\n        attach: [0.01, 0, 0]",
    );
    expect(
        &text,
        "the chains of a planar platform meet in its point",
        "parallel[0].chains[1].attach",
        "attach: [0.01",
    );
    let text = replaced(
        FIVE_BAR,
        "platform: {motion: planar,",
        "platform: {motion: planar, centre: [0, 0, 0],",
    );
    expect(
        &text,
        "`centre` only applies to spherical platforms",
        "parallel[0].platform.centre",
        "centre:",
    );
}

/// One mistake, one message: a chain rejected for its own reasons is not also counted as
/// missing actuators.
#[test]
fn a_broken_chain_does_not_cascade() {
    let text = replaced(WRIST, "actuated: [l]", "actuated: [ll]");
    let all = diagnostics(&text);
    assert_eq!(all.len(), 1, "{all:#?}");
}
