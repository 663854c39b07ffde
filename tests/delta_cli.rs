//! The command line on the bundled Deltas (issue 18): `check`, `eval` on both backends,
//! `simulate` on the pick-and-place cycle, `compare` of the rotary and the linear Delta (with
//! its default scenarios and workspace group) and `urdf`. The numbers behind them are pinned by
//! `agebot-model/tests/delta.rs` and `tests/backends_agree_parallel.rs`; here the commands must
//! run and report what an engineer reads: moving masses written out by hand from the files,
//! peak motor torques and forces on the cycle, the workspace.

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
fn check_describes_both_deltas() {
    for file in ["robots/delta.yaml", "robots/linear-delta.yaml"] {
        let out = ok(&["check", file]);
        assert!(
            out.contains("translational platform, 3 DoF [x, y, z]"),
            "{out}"
        );
    }
}

#[test]
fn eval_agrees_on_both_backends() {
    for file in ["robots/delta.yaml", "robots/linear-delta.yaml"] {
        let run = |backend: &str| -> Value {
            let text = ok(&[
                "eval",
                file,
                "--part",
                "delta",
                "--x",
                "0.1,-0.05,-0.8",
                "--xd",
                "0.3,0.2,-0.1",
                "--xdd",
                "1,2,3",
                "--backend",
                backend,
                "--json",
            ]);
            serde_json::from_str(&text).expect("JSON")
        };
        let (i, g) = (run("interpreted"), run("generated"));
        for key in ["q", "qd", "qdd", "gravity", "inverse_dynamics"] {
            let a = i[key].as_array().expect(key);
            let b = g[key].as_array().expect(key);
            for (x, y) in a.iter().zip(b) {
                let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                assert!(
                    (x - y).abs() <= 1e-12 * x.abs().max(1.0),
                    "{file} {key}: {x} vs {y}"
                );
            }
        }
    }
}

#[test]
fn simulate_runs_the_pick_and_place_cycle() {
    let out_dir = format!("{}/delta-simulate", env!("CARGO_TARGET_TMPDIR"));
    let text = ok(&[
        "simulate",
        "robots/delta.yaml",
        "scenarios/delta-pick-place.yaml",
        "--out",
        &out_dir,
        "--json",
    ]);
    let summaries: Value = serde_json::from_str(&text).expect("JSON");
    let s = &summaries[0];
    assert_eq!(s["scenario"], "delta-pick-place");
    // 25 + 305 + 25 mm and back at 100 m/s², 10 m/s: the bang-bang times by hand,
    // 4 * 2 sqrt(0.025 / 100) + 2 * 2 sqrt(0.305 / 100) = 0.3476 s.
    let expected = 8.0 * (0.025f64 / 100.0).sqrt() + 4.0 * (0.305f64 / 100.0).sqrt();
    let duration = s["duration"].as_f64().expect("duration");
    assert!(
        (duration - expected).abs() < 2e-3,
        "{duration} vs {expected}"
    );
    for a in s["actuators"].as_array().expect("actuators") {
        let (st, total) = (
            a["peak_static"].as_f64().unwrap(),
            a["peak_total"].as_f64().unwrap(),
        );
        assert!(st.is_finite() && total.is_finite() && total > st, "{a}");
        assert_eq!(a["unit"], "N m");
    }
}

#[test]
fn compare_sets_the_rotary_and_the_linear_delta_side_by_side() {
    let out_dir = format!("{}/delta-compare", env!("CARGO_TARGET_TMPDIR"));
    let text = ok(&[
        "compare",
        "robots/delta.yaml",
        "robots/linear-delta.yaml",
        "--out",
        &out_dir,
        "--json",
    ]);
    let report: Value = serde_json::from_str(&text).expect("JSON");
    let designs = report["designs"].as_array().expect("designs");
    // Moving masses by hand from the files: 3 x (1.2 + 0.30) + 1.6 and 3 x (0.30 + 0.06) + 0.30.
    for (d, mass) in designs.iter().zip([6.1, 1.38]) {
        let m = d["moving_mass_kg"].as_f64().expect("moving mass");
        assert!((m - mass).abs() < 1e-12, "{m} vs {mass}");
        assert_eq!(d["workspace"]["group"], "delta");
        assert!(d["workspace"]["area_m2"].as_f64().unwrap() > 0.1);
        let actuators = d["actuators"].as_array().expect("actuators");
        assert_eq!(actuators.len(), 3);
        for a in actuators {
            let cycle = &a["scenarios"]["delta-pick-place"];
            assert!(cycle["peak_total"].as_f64().unwrap() > cycle["peak_static"].as_f64().unwrap());
        }
    }
    assert_eq!(designs[0]["actuators"][0]["unit"], "N m");
    assert_eq!(designs[1]["actuators"][0]["unit"], "N");
}

#[test]
fn urdf_exports_the_spanning_tree() {
    for file in ["robots/delta.yaml", "robots/linear-delta.yaml"] {
        let xml = ok(&["urdf", file]);
        let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
        let links: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("link"))
            .filter_map(|n| n.attribute("name"))
            .collect();
        assert!(links.contains(&"delta_platform"), "{links:?}");
        assert_eq!(xml.matches("loop closure:").count(), 3);
        assert!(xml.contains("fixed joint delta_orientation"));
    }
}
