//! Joint limits (`limits:` of a serial joint, issue 16): `eval` reports the values outside
//! them and never clamps; the IGM prefers, and `--all-solutions` marks, solutions within the
//! position limits; the URDF export writes them; bad limits are located errors. The expected
//! figures are computed by hand from tests/fixtures/two-link-limits.yaml.

use serde_json::Value;
use std::f64::consts::PI;

const FIXTURE: &str = "tests/fixtures/two-link-limits.yaml";

fn agebot(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_agebot"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the agebot binary runs")
}

fn eval(extra: &[&str]) -> Value {
    let mut args = vec!["eval", FIXTURE, "--part", "arm", "--json"];
    args.extend_from_slice(extra);
    let out = agebot(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The violations as `(joint, limit, value, bound)`.
fn violations(v: &Value) -> Vec<(String, String, f64, f64)> {
    v["limit_violations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["joint"].as_str().unwrap().to_string(),
                e["limit"].as_str().unwrap().to_string(),
                e["value"].as_f64().unwrap(),
                e["bound"].as_f64().unwrap(),
            )
        })
        .collect()
}

#[test]
fn values_outside_their_limits_are_reported_not_clamped() {
    // q2 = 2.8 rad is above 150deg, |qd1| = 4 rad/s above 180 deg/s. At q = 0 the static
    // torque of joint 1 is m1 g 0.25 + m2 g (0.5 + 0.2) = 11.772 N m, above its 5 N m.
    let v = eval(&["--q", "0,2.8", "--qd", "-4,1"]);
    assert_eq!(v["within_limits"], Value::Bool(false));
    assert_eq!(
        numbers(&v["q"]),
        [0.0, 2.8],
        "the state is reported as given"
    );
    let found = violations(&v);
    // Joint 1's effort is exceeded too: its value is the reported inverse dynamics.
    let tau1 = numbers(&v["inverse_dynamics"])[0].abs();
    assert!(tau1 > 5.0);
    let expect = [
        ("q1", "velocity", 4.0, PI),
        ("q1", "effort", tau1, 5.0),
        ("q2", "position_upper", 2.8, 150f64.to_radians()),
    ];
    assert_eq!(found.len(), expect.len(), "{found:?}");
    for ((j, l, value, bound), (ej, el, ev, eb)) in found.iter().zip(expect) {
        assert_eq!((j.as_str(), l.as_str()), (ej, el));
        assert!(
            (value - ev).abs() < 1e-12 && (bound - eb).abs() < 1e-12,
            "{found:?}"
        );
    }
    let v = eval(&["--q", "0,0"]);
    let found = violations(&v);
    assert_eq!(found.len(), 1, "{found:?}");
    let (joint, limit, value, bound) = &found[0];
    assert_eq!((joint.as_str(), limit.as_str()), ("q1", "effort"));
    let by_hand = 2.0 * 9.81 * 0.25 + 1.0 * 9.81 * 0.7;
    assert!((value - by_hand).abs() < 1e-9, "{value} vs {by_hand}");
    assert_eq!(*bound, 5.0);
}

#[test]
fn within_its_limits_a_state_is_flagged_so() {
    // Straight up, along gravity: no static torque; slow rates, small accelerations.
    let v = eval(&["--q", "90deg,0", "--qd", "0.1,0.1", "--qdd", "0.1,0.1"]);
    assert_eq!(violations(&v), []);
    assert_eq!(v["within_limits"], Value::Bool(true));
    // An arm without limits is always within them.
    let out = agebot(&[
        "eval",
        "robots/puma560.yaml",
        "--part",
        "arm",
        "--q",
        "3,3,3,3,3,3",
        "--json",
    ]);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["within_limits"], Value::Bool(true));
    assert_eq!(v["limit_violations"], Value::Array(vec![]));
}

/// The planar 2R's forward kinematics, independent of the tool.
fn tip(q: &[f64]) -> [f64; 2] {
    [
        0.5 * q[0].cos() + 0.4 * (q[0] + q[1]).cos(),
        0.5 * q[0].sin() + 0.4 * (q[0] + q[1]).sin(),
    ]
}

#[test]
fn the_igm_prefers_a_solution_within_the_position_limits() {
    // (0.3, -0.4) below the x axis: the elbow-down branch has q1 = -0.104 rad, outside
    // [0, 350deg] even a turn up (6.18 rad > 6.109); the other branch, a turn up, is within.
    let v = eval(&["--x", "0.3,-0.4", "--all-solutions"]);
    let q = numbers(&v["q"]);
    let within = |q: &[f64]| {
        (0.0..=350f64.to_radians()).contains(&q[0])
            && (-150f64.to_radians()..=150f64.to_radians()).contains(&q[1])
    };
    assert!(within(&q), "q = {q:?}");
    let [x, y] = tip(&q);
    assert!(
        (x - 0.3).abs() < 1e-9 && (y + 0.4).abs() < 1e-9,
        "tip ({x}, {y})"
    );
    let solutions: Vec<Vec<f64>> = v["solutions"]
        .as_array()
        .unwrap()
        .iter()
        .map(numbers)
        .collect();
    let marks: Vec<bool> = v["solutions_within_limits"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b.as_bool().unwrap())
        .collect();
    assert_eq!(solutions.len(), 2);
    assert_eq!(
        marks,
        solutions.iter().map(|s| within(s)).collect::<Vec<_>>()
    );
    assert_eq!(marks.iter().filter(|m| **m).count(), 1);
    for s in &solutions {
        let [x, y] = tip(s);
        assert!((x - 0.3).abs() < 1e-9 && (y + 0.4).abs() < 1e-9, "{s:?}");
    }
}

#[test]
fn the_urdf_export_writes_the_limits() {
    let out = agebot(&["urdf", FIXTURE, "--part", "arm"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let robot = urdf_rs::read_from_string(&text).unwrap();
    let joint = |name: &str| robot.joints.iter().find(|j| j.name == name).unwrap();
    let q1 = joint("arm_q1");
    assert!(matches!(q1.joint_type, urdf_rs::JointType::Revolute));
    assert_eq!((q1.limit.lower, q1.limit.effort), (0.0, 5.0));
    assert!((q1.limit.upper - 350f64.to_radians()).abs() < 1e-12);
    assert!((q1.limit.velocity - PI).abs() < 1e-12);
    let q2 = joint("arm_q2");
    assert!((q2.limit.lower + 150f64.to_radians()).abs() < 1e-12);
    assert_eq!((q2.limit.effort, q2.limit.velocity), (50.0, 3.0));
}

#[test]
fn bad_limits_are_located_errors() {
    let text =
        std::fs::read_to_string(format!("{}/{FIXTURE}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let cases = [
        (
            "position: [-150deg, 150deg]",
            "position: [150deg, -150deg]",
            "is not below the upper one",
        ),
        (
            "position: [-150deg, 150deg]",
            "position: [1]",
            "a position limit has 2 values",
        ),
        ("effort: 50", "effort: 0", "is not positive"),
        ("velocity: 3,", "velocity: -3,", "is not positive"),
        ("effort: 50", "effort: .nan", "not a finite number"),
        ("effort: 50", "torque: 50", "unknown field `torque`"),
    ];
    for (from, to, message) in cases {
        assert!(text.contains(from), "{from}");
        let bad = text.replacen(from, to, 1);
        let diagnostics = match agebot_model::model::Robot::from_str("limits.yaml", &bad) {
            Err(agebot_model::description::LoadError::Invalid { diagnostics, .. }) => diagnostics,
            other => panic!("{to}: {other:?}"),
        };
        assert!(
            diagnostics
                .iter()
                .any(|d| d.message.contains(message) && d.location.is_some()),
            "{to}: {diagnostics:?}"
        );
    }
}

/// A chain's actuated joint takes limits; a passive one's would be read and never checked, so
/// it is refused with its joint named.
#[test]
fn limits_on_a_passive_chain_joint_are_refused_and_on_an_actuator_kept() {
    let text = std::fs::read_to_string(format!(
        "{}/robots/five-bar.yaml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let on = |joint: &str| {
        let with = text.replacen(
            &format!("name: {joint}\n            type: revolute"),
            &format!("name: {joint}\n            type: revolute\n            limits: {{effort: 5, position: [-2, 2]}}"),
            1,
        );
        assert_ne!(with, text, "the five-bar has a joint `{joint}`");
        agebot_model::model::Robot::from_str("five-bar.yaml", &with)
    };
    match on("p1") {
        Err(agebot_model::description::LoadError::Invalid { diagnostics, .. }) => assert!(
            diagnostics
                .iter()
                .any(|d| d.path.ends_with("chains[0].joints[1].limits")
                    && d.message.contains("joint `p1` is passive")),
            "{diagnostics:?}"
        ),
        other => panic!("{other:?}"),
    }
    let robot = on("q1").unwrap_or_else(|e| panic!("{e}"));
    let q1 = robot.actuated_joints()[0];
    assert_eq!((q1.name.as_str(), q1.limits.effort), ("q1", Some(5.0)));
    assert_eq!(q1.limits.position, Some((-2.0, 2.0)));
}

/// `simulate` reports each actuator's peaks against its limits. The oracle is the simulation's
/// own CSV, read independently: q's extremes and the peak |total force| exactly, the peak
/// |qd| by finite differences of q (within the sampling error, peak |qdd| x dt).
#[test]
fn simulate_reports_the_margins_to_the_limits() {
    let dir = std::env::temp_dir().join(format!("agebot-limits-{}", std::process::id()));
    let out = agebot(&[
        "simulate",
        FIXTURE,
        "tests/fixtures/two-link-limits-scenario.yaml",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("two-link-move-summary.json")).unwrap(),
    )
    .unwrap();
    let csv = std::fs::read_to_string(dir.join("two-link-move.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() > 100);
    // Columns: t, x, y, q1, q2, static q1, static q2, total q1, total q2.
    let dt = rows[1][0] - rows[0][0];
    let mut checked = 0;
    for (k, actuator) in summary["actuators"].as_array().unwrap().iter().enumerate() {
        let q: Vec<f64> = rows.iter().map(|r| r[3 + k]).collect();
        let (min, max) = q
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let effort = rows.iter().fold(0.0f64, |m, r| m.max(r[7 + k].abs()));
        let speed = q
            .windows(2)
            .fold(0.0f64, |m, w| m.max(((w[1] - w[0]) / dt).abs()));
        let margins = actuator["limit_margins"].as_array().unwrap();
        let peak = |limit: &str| {
            margins
                .iter()
                .find(|m| m["limit"] == limit)
                .map(|m| (m["peak"].as_f64().unwrap(), m["within"].as_bool().unwrap()))
        };
        let (lo, within_lo) = peak("position_lower").unwrap();
        let (hi, _) = peak("position_upper").unwrap();
        assert_eq!((lo, hi), (min, max));
        let (e, within_e) = peak("effort").unwrap();
        assert!((e - effort).abs() < 1e-12, "{e} vs {effort}");
        let (v, _) = peak("velocity").unwrap();
        let sampling = actuator["peak_acceleration"].as_f64().unwrap() * dt;
        assert!(
            (v - speed).abs() <= sampling,
            "{v} vs {speed} (+- {sampling})"
        );
        if k == 0 {
            // By the fixture: joint 1 starts below 0 and carries more than 5 N m.
            assert!(min < 0.0 && !within_lo, "{min}");
            assert!(effort > 5.0 && !within_e, "{effort}");
        }
        checked += 1;
    }
    assert_eq!(checked, 2);
    assert_eq!(summary["within_limits"], Value::Bool(false));
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--part all` checks the whole robot's actuators too: positions, and at rest the statics
/// against the effort limits (here the hand value 11.772 N m of joint 1 over its 5 N m).
#[test]
fn the_whole_robot_reports_its_actuators_limits() {
    let out = agebot(&["eval", FIXTURE, "--part", "all", "--q", "-0.1,0", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["within_limits"], Value::Bool(false));
    let found = violations(&v);
    assert_eq!(found.len(), 2, "{found:?}");
    assert_eq!(
        (found[0].0.as_str(), found[0].1.as_str()),
        ("arm.q1", "position_lower")
    );
    assert_eq!((found[0].2, found[0].3), (-0.1, 0.0));
    assert_eq!(
        (found[1].0.as_str(), found[1].1.as_str()),
        ("arm.q1", "effort")
    );
    let by_hand = (2.0 * 9.81 * 0.25 + 1.0 * 9.81 * 0.7) * 0.1f64.cos();
    assert!(
        (found[1].2 - by_hand).abs() < 1e-9,
        "{} vs {by_hand}",
        found[1].2
    );
}

/// `compare` reports each actuator's peak total force against its effort limit, and agrees
/// with `simulate`'s margin for the same motion (simulate takes the part's own recursive
/// Newton-Euler, compare the whole robot's exact inverse dynamics through its mounts, from the
/// path's roll-pitch-yaw rates: two codes, agreeing to their 1e-6 relative accuracy). A design without limits has no key.
#[test]
fn compare_reports_the_effort_margins_that_simulate_reports() {
    let dir = tempfile::tempdir().unwrap();
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur5.yaml")).unwrap();
    let limited = text
        .replace(
            "        type: revolute\n",
            "        type: revolute\n        limits: {effort: 150}\n",
        )
        .replacen("name: ur5\n", "name: ur5-limited\n", 1);
    assert_eq!(limited.matches("limits: {effort: 150}").count(), 6);
    let file = dir.path().join("ur5-limited.yaml");
    std::fs::write(&file, limited).unwrap();
    let scenario = std::path::Path::new("scenarios/ur5-turn-tool.yaml");
    let out = agebot(&[
        "compare",
        "robots/ur5.yaml",
        file.to_str().unwrap(),
        "--scenario",
        scenario.to_str().unwrap(),
        "--payload",
        "5",
        "--out",
        dir.path().join("compare").to_str().unwrap(),
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let compare: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let out = agebot(&[
        "simulate",
        file.to_str().unwrap(),
        scenario.to_str().unwrap(),
        "--out",
        dir.path().join("simulate").to_str().unwrap(),
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let simulate: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut checked = 0;
    for (k, a) in compare["designs"][1]["actuators"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
    {
        let f = &a["scenarios"]["ur5-turn-tool"];
        assert_eq!(f["effort_limit"], 150.0);
        let ratio = f["peak_total_over_effort"].as_f64().unwrap();
        let margin = &simulate[0]["actuators"][k]["limit_margins"][0];
        assert_eq!(margin["limit"], "effort");
        let expected = margin["ratio"].as_f64().unwrap();
        assert!(
            (ratio - expected).abs() <= 1e-5 * expected.max(1e-3),
            "{}: compare {ratio} against simulate {expected}",
            a["name"]
        );
        assert!(
            compare["designs"][0]["actuators"][k]["scenarios"]["ur5-turn-tool"]
                .get("effort_limit")
                .is_none()
        );
        checked += 1;
    }
    assert_eq!(checked, 6);
}

/// The comparison's workspace keeps a platform pose only where its actuators are within their
/// position limits: a tight limit on the left motor drops poses, a limit a turn wide (`[0, 7]`,
/// which every wrapped angle reaches a turn up) and a wide one drop none.
#[test]
fn the_workspace_keeps_platform_poses_within_the_actuators_position_limits() {
    let text = std::fs::read_to_string(format!(
        "{}/robots/five-bar.yaml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let valid = |limits: Option<&str>| {
        let described = limits.map_or_else(
            || text.clone(),
            |l| {
                text.replacen(
                    "name: q1\n            type: revolute",
                    &format!("name: q1\n            type: revolute\n            limits: {{position: {l}}}"),
                    1,
                )
            },
        );
        let robot = agebot_model::model::Robot::from_str("five-bar.yaml", &described)
            .unwrap_or_else(|e| panic!("{e}"));
        agebot_model::comparison::workspace(&robot, "five_bar", 3000)
            .unwrap_or_else(|e| panic!("{e}"))
            .valid
    };
    let free = valid(None);
    assert!(free > 300, "{free} of 3000 poses assemble");
    assert_eq!(valid(Some("[-10, 10]")), free);
    assert_eq!(valid(Some("[0, 7]")), free);
    // The left motor sits at 2.12 rad at home; poses around it need 1.5 to 2.7 rad and more.
    let tight = valid(Some("[1.9, 2.3]"));
    assert!(tight > 0 && tight < free * 9 / 10, "{tight} of {free} kept");
}

/// A parallel part's eval reports its actuators against their limits: the five-bar's left
/// motor sits at 2.116 rad at home (x = 0.02, 0.38) and holds a torque there; with a position
/// limit of [-2, 2] rad and an effort limit below that torque both are reported, each with the
/// value `q` and `inverse_dynamics` give, and wide limits report nothing.
#[test]
fn a_parallel_part_reports_its_actuators_outside_their_limits() {
    let text = std::fs::read_to_string(format!(
        "{}/robots/five-bar.yaml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let eval_with = |limits: &str| -> Value {
        let file = dir.path().join("five-bar.yaml");
        let with = text.replacen(
            "name: q1\n            type: revolute",
            &format!("name: q1\n            type: revolute\n            limits: {limits}"),
            1,
        );
        std::fs::write(&file, with).unwrap();
        let out = agebot(&["eval", file.to_str().unwrap(), "--x", "0.02,0.38", "--json"]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let wide = eval_with("{position: [-3, 3], effort: 1000}");
    assert_eq!(wide["within_limits"], true);
    assert!(violations(&wide).is_empty());
    let q1 = numbers(&wide["q"])[0];
    let torque = numbers(&wide["inverse_dynamics"])[0].abs();
    assert!(
        (q1 - 2.116).abs() < 1e-3 && torque > 0.1,
        "q1 {q1}, torque {torque}"
    );
    let tight = eval_with(&format!("{{position: [-2, 2], effort: {}}}", torque / 2.0));
    assert_eq!(tight["within_limits"], false);
    let found = violations(&tight);
    assert!(
        found.contains(&("left.q1".into(), "position_upper".into(), q1, 2.0)),
        "{found:?}"
    );
    assert!(
        found.contains(&("left.q1".into(), "effort".into(), torque, torque / 2.0)),
        "{found:?}"
    );
    assert_eq!(found.len(), 2, "{found:?}");
}
