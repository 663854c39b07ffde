//! `agebot sweep` (issue 20, first slice): the Pareto front is right, a sweep is deterministic
//! whatever the number of threads, each design's objectives are `agebot compare`'s figures for
//! that design written out, and a bad sweep file is a located error.

mod common;

use agebot_model::sweep::{dominates, front};
use common::{repo_path, run_agebot};
use proptest::prelude::*;
use std::path::Path;

proptest! {
    /// On random objective tables (ties included): no row of the front is dominated by any
    /// row, and every row off the front is dominated by a row on it.
    #[test]
    fn the_front_is_exactly_the_non_dominated_rows(
        rows in prop::collection::vec(prop::collection::vec(0..5u8, 3), 1..60)
    ) {
        let rows: Vec<Vec<f64>> = rows.iter().map(|r| r.iter().map(|&v| f64::from(v)).collect()).collect();
        let f = front(&rows);
        for &i in &f {
            prop_assert!(!rows.iter().any(|r| dominates(r, &rows[i])));
        }
        for i in (0..rows.len()).filter(|i| !f.contains(i)) {
            prop_assert!(f.iter().any(|&k| dominates(&rows[k], &rows[i])), "row {i} is off the front but nothing on it dominates it");
        }
    }
}

fn sweep_file(dir: &Path, extra: &str) -> std::path::PathBuf {
    let text = format!(
        "robot: {robot}\nscenarios: [{scenario}]\nparameters:\n  - name: L2\n    path: serial.arm.joints.theta1.a\n    values: [0.64, 0.7]\n    tied: [{{path: serial.arm.joints.theta1.link.mass, per_unit: 158.2}}]\n  - name: L3\n    path: serial.arm.joints.theta2.a\n    values: [0.44]\nobjectives:\n  - moving_mass\n  - peak_static.arm.theta1\n  - peak_total.arm.theta2\n  - {{name: stiffness_min, goal: max}}\n{extra}",
        robot = repo_path("robots/agebot.yaml").display(),
        scenario = repo_path("scenarios/agebot-arm.yaml").display(),
    );
    let file = dir.join("sweep.yaml");
    std::fs::write(&file, text).unwrap();
    file
}

fn run(file: &Path, out: &Path, jobs: &str) {
    let o = run_agebot(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        jobs,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// `designs.csv` as a header and rows of strings.
fn table(file: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(file).unwrap();
    let head = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect())
        .collect();
    (head, rows)
}

#[test]
fn a_sweep_is_deterministic_its_front_is_right_and_its_figures_are_compares() {
    let dir = tempfile::tempdir().unwrap();
    let file = sweep_file(
        dir.path(),
        "constraints:\n  - {objective: peak_static.arm.theta1, max: 1710}\n",
    );
    let (one, two) = (dir.path().join("one"), dir.path().join("two"));
    run(&file, &one, "1");
    run(&file, &two, "2");
    for name in ["designs.csv", "pareto.csv", "summary.md"] {
        assert_eq!(
            std::fs::read_to_string(one.join(name)).unwrap(),
            std::fs::read_to_string(two.join(name)).unwrap(),
            "{name} differs between 1 and 2 threads"
        );
    }
    resumed_sweeps_write_the_same_files(&file, &one, &dir.path().join("resumed"));
    for figure in ["front", "scatter"] {
        let png = std::fs::read(one.join(format!("{figure}.png"))).unwrap();
        assert!(png.starts_with(b"\x89PNG"), "{figure}.png is a PNG");
        let svg = std::fs::read_to_string(one.join(format!("{figure}.svg"))).unwrap();
        assert!(
            svg.contains("<svg") && svg.contains("moving_mass"),
            "{figure}.svg"
        );
    }
    let html = std::fs::read_to_string(one.join("summary.html")).unwrap();
    assert!(html.contains("<table>") && html.contains("<img src=\"front.svg\""));
    let (head, rows) = table(&one.join("designs.csv"));
    assert_eq!(rows.len(), 2, "a 2 x 1 grid");
    let col = |name: &str| {
        head.iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };
    let objectives = [
        "moving_mass",
        "peak_static.arm.theta1",
        "peak_total.arm.theta2",
        "stiffness_min",
    ];
    let minimised = |row: &[String]| -> Vec<f64> {
        objectives
            .iter()
            .map(|o| {
                let v: f64 = row[col(o)].parse().unwrap();
                if *o == "stiffness_min" { -v } else { v }
            })
            .collect()
    };
    let feasible: Vec<&Vec<String>> = rows
        .iter()
        .filter(|r| r[col("status")] == "feasible")
        .collect();
    let infeasible = rows
        .iter()
        .filter(|r| r[col("status")] == "infeasible")
        .count();
    assert!(
        !feasible.is_empty() && infeasible > 0,
        "the constraint splits the grid: {rows:?}"
    );
    for r in &rows {
        let margin: f64 = r[col("margin:peak_static.arm.theta1")].parse().unwrap();
        let peak: f64 = r[col("peak_static.arm.theta1")].parse().unwrap();
        assert!((margin - (1710.0 - peak)).abs() < 1e-9);
        assert_eq!(r[col("status")] == "feasible", margin >= 0.0);
    }
    let (_, pareto) = table(&one.join("pareto.csv"));
    assert!(!pareto.is_empty());
    for p in &pareto {
        assert_eq!(p[col("status")], "feasible");
        let dominated = feasible
            .iter()
            .any(|f| dominates(&minimised(f), &minimised(p)));
        assert!(!dominated, "Pareto design {} is dominated", p[0]);
    }
    // The first Pareto design, written out, through `agebot compare`.
    let p = &pareto[0];
    let design = one.join(format!("pareto/design-{}.yaml", p[0]));
    let out = run_agebot(&[
        "compare",
        design.to_str().unwrap(),
        design.to_str().unwrap(),
        "--scenario",
        repo_path("scenarios/agebot-arm.yaml").to_str().unwrap(),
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
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let d = &v["designs"][0];
    let actuator = |name: &str, figure: &str| -> f64 {
        d["actuators"]
            .as_array()
            .unwrap()
            .iter()
            .find(|a| a["name"] == name)
            .unwrap()["scenarios"]["agebot-arm"][figure]
            .as_f64()
            .unwrap()
    };
    let expected = [
        ("moving_mass", d["moving_mass_kg"].as_f64().unwrap()),
        (
            "peak_static.arm.theta1",
            actuator("arm.theta1", "peak_static"),
        ),
        (
            "peak_total.arm.theta2",
            actuator("arm.theta2", "peak_total"),
        ),
        (
            "stiffness_min",
            d["scenarios"][0]["stiffness_min_n_per_m"].as_f64().unwrap(),
        ),
    ];
    for (name, e) in expected {
        let got: f64 = p[col(name)].parse().unwrap();
        assert!(
            (got - e).abs() <= 1e-12 * e.abs(),
            "{name}: the sweep says {got}, compare says {e}"
        );
    }
}

/// A sweep interrupted after its first design (the journal cut there, with half of the next
/// line written) and resumed runs only the rest and writes the files of the whole sweep
/// (`done`), byte for byte; a changed sweep file is refused.
fn resumed_sweeps_write_the_same_files(file: &Path, done: &Path, out: &Path) {
    std::fs::create_dir_all(out).unwrap();
    let journal = std::fs::read_to_string(done.join("journal.jsonl")).unwrap();
    let lines: Vec<&str> = journal.lines().collect();
    assert_eq!(lines.len(), 3, "a header and two designs: {journal}");
    let cut = format!(
        "{}\n{}\n{}",
        lines[0],
        lines[1],
        &lines[2][..lines[2].len() / 2]
    );
    std::fs::write(out.join("journal.jsonl"), cut).unwrap();
    let resume = || {
        run_agebot(&[
            "sweep",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--jobs",
            "1",
            "--resume",
        ])
    };
    let o = resume();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("resuming: 1 of 2 designs"), "{stderr}");
    let mut files = vec![
        "designs.csv".to_string(),
        "pareto.csv".into(),
        "summary.md".into(),
        "summary.html".into(),
    ];
    for entry in std::fs::read_dir(done.join("pareto")).unwrap() {
        files.push(format!(
            "pareto/{}",
            entry.unwrap().file_name().to_string_lossy()
        ));
    }
    for name in &files {
        assert_eq!(
            std::fs::read_to_string(done.join(name)).unwrap(),
            std::fs::read_to_string(out.join(name)).unwrap(),
            "{name}: the resumed sweep's differs"
        );
    }
    // The journal is whole again: resuming now runs nothing.
    let o = resume();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("resuming: 2 of 2 designs") && stderr.contains(", 0 to run"),
        "{stderr}"
    );
    let original = std::fs::read_to_string(file).unwrap();
    std::fs::write(file, format!("{original}# changed\n")).unwrap();
    let o = resume();
    std::fs::write(file, original).unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("is the journal of another sweep"),
        "{stderr}"
    );
}

#[test]
fn bad_sweep_files_are_located_errors() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            "objectives:\n  - moving_mass\n",
            "peak_static.arm.thetaX",
            "no actuator `arm.thetaX`",
        ),
        ("", "serial.arm.joints.theta9.a", "no entry named `theta9`"),
    ];
    let mut seen = 0;
    for (_, bad_path, fragment) in cases {
        let file = sweep_file(dir.path(), "");
        let text = std::fs::read_to_string(&file).unwrap();
        let text = if bad_path.starts_with("peak") {
            text.replace("  - peak_static.arm.theta1\n", &format!("  - {bad_path}\n"))
        } else {
            text.replace("serial.arm.joints.theta2.a", bad_path)
        };
        std::fs::write(&file, text).unwrap();
        let o = run_agebot(&[
            "sweep",
            file.to_str().unwrap(),
            "--out",
            dir.path().join("x").to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains(fragment), "{err}");
        assert!(err.contains("sweep.yaml:"), "not located: {err}");
        seen += 1;
    }
    assert_eq!(seen, 2);
}
