//! `agebot simulate` on the paper's two scenarios: the CSV, the figures and the summary are
//! written and readable, the summary's figures are those of the CSV's columns (recomputed here
//! from the definition), the static forces are the paper's (the carriage carries none, the
//! wrist's are the constant of AGEBOT.md), both backends give the same numbers, and a motion
//! that leaves the workspace stops with the time and the segment named.

mod common;

use common::repo_path;
use std::path::Path;
use std::process::Command;

fn agebot() -> Command {
    Command::new(env!("CARGO_BIN_EXE_agebot"))
}

/// Runs `agebot simulate` with `extra` arguments into `out`; returns the stdout JSON.
fn simulate(scenario: &str, out: &Path, extra: &[&str]) -> serde_json::Value {
    let output = agebot()
        .arg("simulate")
        .arg(repo_path("robots/agebot.yaml"))
        .arg(repo_path(scenario))
        .arg("--out")
        .arg(out)
        .arg("--json")
        .args(extra)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let reports: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    reports[0].clone()
}

/// The CSV as its header and its rows of numbers.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let k = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column `{name}` in {header:?}"));
    rows.iter().map(|r| r[k]).collect()
}

fn peak(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |m, v| m.max(v.abs()))
}

/// Checks the files and the summary of a scenario's run against the CSV's columns.
fn check_outputs(
    report: &serde_json::Value,
    name: &str,
    actuators: &[(&str, &str)],
) -> (Vec<String>, Vec<Vec<f64>>) {
    let files = &report["files"];
    let (header, rows) = read_csv(Path::new(files["csv"].as_str().unwrap()));
    assert_eq!(rows.len() as u64, report["samples"].as_u64().unwrap());
    assert_eq!(header[0], "t [s]");
    // Time runs from 0 to the duration at the sample rate.
    let t = column(&header, &rows, "t [s]");
    assert_eq!(t[0], 0.0);
    assert!((t[t.len() - 1] - report["duration"].as_f64().unwrap()).abs() < 1e-12);
    assert!(
        t.windows(2)
            .all(|w| w[1] > w[0] && w[1] - w[0] <= 1e-3 + 1e-12)
    );
    for (k, (actuator, unit)) in actuators.iter().enumerate() {
        let st = column(&header, &rows, &format!("static {actuator} [{unit}]"));
        let to = column(&header, &rows, &format!("total {actuator} [{unit}]"));
        let summary = &report["actuators"][k];
        assert_eq!(summary["name"], *actuator);
        let close = |key: &str, expected: f64| {
            let got = summary[key].as_f64().unwrap();
            assert!(
                (got - expected).abs() <= 1e-9 * expected.abs().max(1.0),
                "{name} {actuator} {key}: {got} vs {expected}"
            );
        };
        close("peak_static", peak(st.iter().copied()));
        close("peak_total", peak(to.iter().copied()));
        let dynamic = peak(st.iter().zip(&to).map(|(s, t)| t - s));
        close("peak_dynamic", dynamic);
        if !summary["dynamic_share"].is_null() {
            close("dynamic_share", dynamic / peak(st.iter().copied()));
        }
    }
    // The SVG is XML with the figure's size; the PNG has the same size.
    let svg = std::fs::read_to_string(files["svg"].as_str().unwrap()).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let height = 40 + 220 * actuators.len() as u32;
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    assert_eq!(doc.root_element().attribute("width"), Some("900"));
    assert_eq!(
        doc.root_element().attribute("height"),
        Some(height.to_string().as_str())
    );
    // One solid total curve and one dashed static curve per actuator.
    let curves = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .count();
    assert!(curves >= actuators.len(), "{curves} polylines");
    let decoder = png::Decoder::new(std::fs::File::open(files["png"].as_str().unwrap()).unwrap());
    let info = decoder.read_info().unwrap();
    assert_eq!((info.info().width, info.info().height), (900, height));
    let markdown = std::fs::read_to_string(files["markdown"].as_str().unwrap()).unwrap();
    assert!(
        markdown.contains(&format!("## Scenario `{name}`")),
        "{markdown}"
    );
    assert!(markdown.contains("| actuator | unit | peak static | peak total |"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(files["json"].as_str().unwrap()).unwrap())
            .unwrap();
    assert_eq!(&json, report);
    (header, rows)
}

#[test]
fn the_arm_scenario_writes_its_figures_and_the_carriage_carries_no_static_load() {
    let out = tempfile::tempdir().unwrap();
    let report = simulate("scenarios/agebot-arm.yaml", out.path(), &[]);
    let actuators = [
        ("d1", "N"),
        ("theta1", "N m"),
        ("theta2", "N m"),
        ("theta3", "N m"),
    ];
    let (header, rows) = check_outputs(&report, "agebot-arm", &actuators);
    // The paper: "the first P joint is not influenced by a gravity" (its axis is horizontal).
    assert!(
        column(&header, &rows, "static d1 [N]")
            .iter()
            .all(|f| *f == 0.0)
    );
    assert!(report["actuators"][0]["dynamic_share"].is_null());
    assert_eq!(report["unloaded_actuators"], serde_json::json!(["d1"]));
    // The carriage moves z at up to 1 m/s² along the path; with more than 500 kg on it the
    // inertial force is hundreds of newtons.
    assert!(report["actuators"][0]["peak_dynamic"].as_f64().unwrap() > 100.0);
    // The task coordinates pass through A and end on F (scenario file, metres and degrees).
    let z = column(&header, &rows, "z [m]");
    assert_eq!((z[0], z[z.len() - 1]), (0.0, 0.0));
    // D (z = 1 m) is passed at rest between two samples: within 1/2 a dt² = 5e-7 m.
    let highest = z.iter().copied().fold(0.0, f64::max);
    assert!((highest - 1.0).abs() < 5e-7 + 1e-15, "{highest}");
    let phi = column(&header, &rows, "phi [rad]");
    assert!((phi[phi.len() - 1] - 23f64.to_radians()).abs() < 1e-15);
}

#[test]
fn the_wrist_scenario_has_the_constant_static_forces_of_agebot_md() {
    let out = tempfile::tempdir().unwrap();
    let report = simulate("scenarios/agebot-wrist.yaml", out.path(), &[]);
    let actuators = [("leg1.l", "N"), ("leg2.l", "N"), ("leg3.l", "N")];
    let (header, rows) = check_outputs(&report, "agebot-wrist", &actuators);
    // AGEBOT.md: with the paper's values V = g (m1 + m3/2) (l11 + l21 + l31) + const, so every
    // actuator holds 9.81 * (1.5 + 1) = 24.525 N at every pose.
    for (a, _) in actuators {
        let st = column(&header, &rows, &format!("static {a} [N]"));
        assert!(st.iter().all(|f| (f - 24.525).abs() < 1e-9), "{a}");
    }
    // The platform's z axis ends upright, gamma stays 0.
    let gamma = column(&header, &rows, "gamma [rad]");
    assert!(gamma.iter().all(|g| *g == 0.0));
}

#[test]
fn both_backends_simulate_the_same_forces() {
    for scenario in ["scenarios/agebot-arm.yaml", "scenarios/agebot-wrist.yaml"] {
        let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let interpreted = simulate(scenario, a.path(), &[]);
        let generated = simulate(scenario, b.path(), &["--backend", "generated"]);
        assert_eq!(generated["backend"], "generated");
        let (_, x) = read_csv(Path::new(interpreted["files"]["csv"].as_str().unwrap()));
        let (_, y) = read_csv(Path::new(generated["files"]["csv"].as_str().unwrap()));
        assert_eq!(x.len(), y.len());
        let scale = x.iter().flatten().fold(1.0_f64, |m, v| m.max(v.abs()));
        for (r, s) in x.iter().zip(&y) {
            for (u, v) in r.iter().zip(s) {
                assert!((u - v).abs() <= 1e-9 * scale, "{scenario}: {u} vs {v}");
            }
        }
    }
}

/// Runs `agebot simulate` on the AGEBOT robot and `scenarios`, expecting exit status 1;
/// returns stdout and stderr.
fn rejected(scenarios: &[&Path], out: &Path) -> (String, String) {
    let output = agebot()
        .arg("simulate")
        .arg(repo_path("robots/agebot.yaml"))
        .args(scenarios)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(1));
    (
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[test]
fn a_motion_out_of_the_workspace_stops_at_its_first_unreachable_sample() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("far.yaml");
    std::fs::write(
        &scenario,
        "name: far\npart: arm\nsample_rate: 100\nlimits: {velocity: 1, acceleration: 1}\npoints:\n  - {name: A, at: [-0.12, 1.98, 0, 0.3]}\n  - {name: Far, at: [-3.0, 1.98, 0, 0.3]}\n",
    )
    .unwrap();
    let (stdout, stderr) = rejected(&[&scenario], dir.path());
    assert!(stderr.contains("scenario `far`: at t = "), "{stderr}");
    assert!(stderr.contains("on the way from `A` to `Far`"), "{stderr}");
    assert!(stderr.contains("out of reach"), "{stderr}");
    assert!(stdout.is_empty());
    assert!(!dir.path().join("far.csv").exists());
}

#[test]
fn a_bad_scenario_is_reported_with_its_file_and_line_before_anything_runs() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("bad.yaml");
    std::fs::write(&scenario, "name: bad\npart: arm\nsample_rate: 100\nlimits: {velocity: 1, acceleration: 1}\npoints:\n  - {name: A, at: [0, 2, 0]}\n  - {name: B, at: [0, 1, 0, 0]}\n").unwrap();
    let wrist = repo_path("scenarios/agebot-wrist.yaml");
    let (_, stderr) = rejected(&[&wrist, &scenario], dir.path());
    assert!(stderr.contains("bad.yaml:6:"), "{stderr}");
    assert!(stderr.contains("points[0].at"), "{stderr}");
    // Checked before the first scenario ran: nothing was written.
    assert!(!dir.path().join("agebot-wrist.csv").exists());
    // Two scenarios of one name would write the same files.
    let (_, stderr) = rejected(&[&wrist, &wrist], dir.path());
    assert!(
        stderr.contains("are both scenario `agebot-wrist`"),
        "{stderr}"
    );
}
