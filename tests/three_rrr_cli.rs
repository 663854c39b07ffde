//! The command line on the bundled 3-RRR (issue 18 item 2): `check`, `eval` on both backends,
//! `simulate` on its translate-and-turn scenario and `urdf`. The numbers behind them are
//! pinned by `agebot-model/tests/planar_rotating.rs` and `tests/backends_agree_parallel.rs`;
//! here the commands must run and report what they claim.

mod common;

use common::run_agebot;
use serde_json::Value;

fn ok(args: &[&str]) -> String {
    let out = run_agebot(args);
    assert!(
        out.status.success(),
        "agebot {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8")
}

#[test]
fn check_describes_the_3rrr() {
    let out = ok(&["check", "robots/3rrr.yaml"]);
    assert!(
        out.contains("planar_rotating platform, 3 DoF [x, y, phi]"),
        "{out}"
    );
    // By hand from the file: 3 x (0.5 + 0.3) + 0.6 kg.
    assert!(out.contains("moving mass 3.000 kg"), "{out}");
}

#[test]
fn eval_agrees_on_both_backends() {
    let run = |backend: &str, args: &[&str]| -> Value {
        let mut all = vec!["eval", "robots/3rrr.yaml", "--backend", backend, "--json"];
        all.extend_from_slice(args);
        serde_json::from_str(&ok(&all)).expect("JSON")
    };
    let at_x = [
        "--x",
        "0.01,-0.02,0.3",
        "--xd",
        "0.1,0.2,-0.5",
        "--xdd",
        "1,2,3",
    ];
    let (i, g) = (run("interpreted", &at_x), run("generated", &at_x));
    assert_eq!(g["backend"], "generated");
    for key in ["q", "qd", "qdd", "gravity", "inverse_dynamics"] {
        let a = i[key].as_array().expect(key);
        let b = g[key].as_array().expect(key);
        assert_eq!(a.len(), 3, "{key}");
        for (x, y) in a.iter().zip(b) {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-12 * x.abs().max(1.0),
                "{key}: {x} vs {y}"
            );
        }
    }
    // The DGM from those actuator positions returns the pose (phi included).
    let q: Vec<String> = i["q"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| format!("{}", v.as_f64().unwrap()))
        .collect();
    let q = q.join(",");
    for backend in ["interpreted", "generated"] {
        let d = run(backend, &["--q", &q, "--seed", "0,0,0.2"]);
        let x = d["x"].as_array().expect("x");
        for (v, expected) in x.iter().zip([0.01, -0.02, 0.3]) {
            let v = v.as_f64().unwrap();
            assert!((v - expected).abs() < 1e-9, "{backend}: {v} vs {expected}");
        }
    }
}

#[test]
fn simulate_runs_the_translate_and_turn_scenario() {
    let out_dir = format!("{}/3rrr-simulate", env!("CARGO_TARGET_TMPDIR"));
    let text = ok(&[
        "simulate",
        "robots/3rrr.yaml",
        "scenarios/3rrr-translate-turn.yaml",
        "--out",
        &out_dir,
        "--json",
    ]);
    let summaries: Value = serde_json::from_str(&text).expect("JSON");
    let s = &summaries[0];
    assert_eq!(s["scenario"], "3rrr-translate-turn");
    // Three segments, each longer than V² / A = 0.03, so each takes L / V + V / A (bang-bang
    // with a cruise), L the Euclidean length in the mixed coordinates (m and rad), by hand.
    let deg = std::f64::consts::PI / 180.0;
    let lengths = [
        (0.03f64.powi(2) + (20.0 * deg).powi(2)).sqrt(),
        (0.05f64.powi(2) + 0.03f64.powi(2) + (40.0 * deg).powi(2)).sqrt(),
        (0.02f64.powi(2) + 0.03f64.powi(2) + (20.0 * deg).powi(2)).sqrt(),
    ];
    let expected: f64 = lengths.iter().map(|l| l / 0.3 + 0.3 / 3.0).sum();
    let duration = s["duration"].as_f64().expect("duration");
    assert!(
        (duration - expected).abs() < 2e-3,
        "{duration} vs {expected}"
    );
    let actuators = s["actuators"].as_array().expect("actuators");
    assert_eq!(actuators.len(), 3);
    for a in actuators {
        let (st, total) = (
            a["peak_static"].as_f64().unwrap(),
            a["peak_total"].as_f64().unwrap(),
        );
        // The plane is vertical: the motors carry the weight, and the motion adds to it.
        assert!(st.is_finite() && total.is_finite() && st > 0.1, "{a}");
        assert_eq!(a["unit"], "N m");
    }
}

#[test]
fn urdf_exports_the_spanning_tree() {
    let xml = ok(&["urdf", "robots/3rrr.yaml"]);
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let joints: Vec<(&str, &str)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("joint"))
        .filter_map(|n| Some((n.attribute("name")?, n.attribute("type")?)))
        .collect();
    for expected in [
        ("platform_x", "prismatic"),
        ("platform_y", "prismatic"),
        ("platform_phi", "continuous"),
    ] {
        assert!(joints.contains(&expected), "{joints:?}");
    }
    assert_eq!(xml.matches("loop closure:").count(), 3);
    assert_eq!(xml.matches("a revolute joint about z").count(), 3);
}
