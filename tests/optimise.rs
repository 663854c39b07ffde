//! `agebot optimise` (issue 20 item 3), on a planar two-link arm whose optimum is known in
//! closed form: with link 2's centre of gravity on joint 2 (`cg[0] = -a2 = -0.4`) and link 1's
//! at `cg[0] = -a1 (1 + m2 / m1) = -0.75` (a counter-mass), the arm is statically balanced and
//! every static torque is zero in every configuration (tests/fixtures/optimise/two-link.yaml).
//! The oracles: that closed form, the best design of a grid (the optimiser never ends worse
//! than where it started), a dense grid for a constrained optimum, and `agebot compare` for
//! the figures of the written description.

mod common;

use common::{repo_path, run_agebot};
use std::path::{Path, PathBuf};

const G: f64 = 9.81;
/// Link 2's mass and length (the fixture's).
const M2: f64 = 1.0;
const A2: f64 = 0.4;
/// The balanced design, in closed form.
const C1_BALANCED: f64 = -0.5 * (1.0 + 1.0 / 2.0);
const C2_BALANCED: f64 = -A2;

fn robot() -> PathBuf {
    repo_path("tests/fixtures/optimise/two-link.yaml")
}

fn scenario() -> PathBuf {
    repo_path("tests/fixtures/optimise/move.yaml")
}

const C1: &str = "  - name: c1\n    path: \"serial.arm.joints.q1.link.cg[0]\"\n";
const C2: &str = "  - name: c2\n    path: \"serial.arm.joints.q2.link.cg[0]\"\n";

/// A sweep file of the fixture with `parameters` (their text), `objectives` and `rest`.
fn sweep_file(dir: &Path, parameters: &str, objectives: &[&str], rest: &str) -> PathBuf {
    let text = format!(
        "robot: {}\nscenarios: [{}]\nparameters:\n{parameters}objectives:\n{}{rest}",
        robot().display(),
        scenario().display(),
        objectives
            .iter()
            .map(|o| format!("  - {o}\n"))
            .collect::<String>(),
    );
    let file = dir.join("sweep.yaml");
    std::fs::write(&file, text).unwrap();
    file
}

fn run(command: &str, file: &Path, out: &Path) -> std::process::Output {
    run_agebot(&[
        command,
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
    ])
}

fn ok(o: &std::process::Output) {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// A CSV file as (header, rows).
fn table(file: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(file).unwrap();
    let head = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect())
        .collect();
    (head, rows)
}

fn number(head: &[String], row: &[String], name: &str) -> f64 {
    let k = head
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {head:?}"));
    row[k]
        .parse()
        .unwrap_or_else(|_| panic!("{name} = `{}`", row[k]))
}

fn text(head: &[String], row: &[String], name: &str) -> String {
    row[head.iter().position(|h| h == name).unwrap()].clone()
}

/// The `row` (`start` or `optimum`) of optimised.csv with the lowest weighted sum among the
/// feasible ones.
fn best(head: &[String], rows: &[Vec<String>], row: &str) -> Vec<String> {
    rows.iter()
        .filter(|r| text(head, r, "row") == row && text(head, r, "status") == "feasible")
        .min_by(|a, b| number(head, a, "weighted_sum").total_cmp(&number(head, b, "weighted_sum")))
        .unwrap_or_else(|| panic!("no feasible {row} row: {rows:?}"))
        .clone()
}

/// `agebot compare`'s figures for `design` (written out by the optimiser): each objective of
/// `row` agrees to 1e-12 (relative, or absolute below 1 N m or 1 kg).
fn figures_are_compares(dir: &Path, design: &Path, head: &[String], row: &[String]) -> usize {
    let out = run_agebot(&[
        "compare",
        design.to_str().unwrap(),
        design.to_str().unwrap(),
        "--scenario",
        scenario().to_str().unwrap(),
        "--payload",
        "5",
        "--out",
        dir.join("compare").to_str().unwrap(),
        "--json",
    ]);
    ok(&out);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let d = &v["designs"][0];
    let actuator = |name: &str, figure: &str| -> f64 {
        d["actuators"]
            .as_array()
            .unwrap()
            .iter()
            .find(|a| a["name"] == name)
            .unwrap_or_else(|| panic!("no actuator {name}: {d}"))["scenarios"]["two-link-move"]
            [figure]
            .as_f64()
            .unwrap()
    };
    let mut checked = 0;
    for name in head
        .iter()
        .filter(|h| h.starts_with("peak_") || h.starts_with("rms_") || h.as_str() == "moving_mass")
    {
        let expected = match name.split_once('.') {
            None => d["moving_mass_kg"].as_f64().unwrap(),
            Some((figure, actuator_name)) => actuator(actuator_name, figure),
        };
        let got = number(head, row, name);
        assert!(
            (got - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "{name}: optimise reports {got}, compare gives {expected}"
        );
        checked += 1;
    }
    checked
}

#[test]
fn one_centre_of_gravity_reaches_the_closed_form_balance() {
    let dir = tempfile::tempdir().unwrap();
    let file = sweep_file(
        dir.path(),
        &format!("{C2}    range: [-0.6, 0.0]\n    steps: 2\n"),
        &["peak_static.arm.q2", "moving_mass", "peak_total.arm.q2"],
        "optimise:\n  objectives: [{name: peak_static.arm.q2}]\n  iterations: 80\n",
    );
    let out = dir.path().join("out");
    let o = run("optimise", &file, &out);
    ok(&o);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("starting from the base description"),
        "{stderr}"
    );
    let (head, rows) = table(&out.join("optimised.csv"));
    let start = best(&head, &rows, "start");
    assert_eq!(
        number(&head, &start, "c2"),
        -0.2,
        "the base's cg, mid-length"
    );
    let optimum = best(&head, &rows, "optimum");
    let c2 = number(&head, &optimum, "c2");
    // Tolerance: 1e-6 m, reached in 80 iterations from a simplex of 0.06 m.
    assert!(
        (c2 - C2_BALANCED).abs() < 1e-6,
        "c2 = {c2}, the balance is {C2_BALANCED}"
    );
    // Joint 2's static torque is m2 g (a2 + c2) cos(q1 + q2): at most m2 g |a2 + c2|.
    let peak = number(&head, &optimum, "peak_static.arm.q2");
    assert!(
        peak <= M2 * G * (A2 + c2).abs() * (1.0 + 1e-9) + 1e-12,
        "{peak}"
    );
    assert!(peak <= number(&head, &start, "peak_static.arm.q2"));
    let design = out.join("optimised.yaml");
    ok(&run_agebot(&["check", design.to_str().unwrap()]));
    assert_eq!(
        figures_are_compares(dir.path(), &design, &head, &optimum),
        3
    );
    let summary = String::from_utf8_lossy(&o.stdout);
    assert!(
        summary.contains("optimised.yaml") && summary.contains("peak_static.arm.q2 ="),
        "{summary}"
    );
}

#[test]
fn two_centres_of_gravity_from_a_grid_reach_the_balance_and_beat_the_grid() {
    let dir = tempfile::tempdir().unwrap();
    // A 5 x 5 grid that misses the balanced design (-0.75, -0.4).
    let file = sweep_file(
        dir.path(),
        &format!(
            "{C1}    range: [-1.2, 0.0]\n    steps: 5\n{C2}    range: [-0.6, 0.0]\n    steps: 5\n"
        ),
        &[
            "peak_static.arm.q1",
            "peak_static.arm.q2",
            "moving_mass",
            "peak_total.arm.q1",
        ],
        "optimise:\n  objectives: [{name: peak_static.arm.q1, weight: 1}, {name: peak_static.arm.q2, weight: 2}]\n  iterations: 150\n  starts: 2\n",
    );
    let out = dir.path().join("out");
    ok(&run("sweep", &file, &out));
    let o = run("optimise", &file, &out);
    ok(&o);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("the 2 best feasible design(s)"), "{stderr}");
    // The grid's best by the weighted sum, computed here from designs.csv.
    let (dhead, drows) = table(&out.join("designs.csv"));
    let weighted = |r: &[String]| {
        number(&dhead, r, "peak_static.arm.q1") + 2.0 * number(&dhead, r, "peak_static.arm.q2")
    };
    let grid_best = drows
        .iter()
        .filter(|r| text(&dhead, r, "status") == "feasible")
        .map(|r| weighted(r))
        .fold(f64::INFINITY, f64::min);
    assert_eq!(drows.len(), 25);
    assert!(grid_best.is_finite() && grid_best > 0.1, "{grid_best}");
    let (head, rows) = table(&out.join("optimised.csv"));
    let start = best(&head, &rows, "start");
    assert!(
        (number(&head, &start, "weighted_sum") - grid_best).abs() <= 1e-12 * grid_best,
        "the first start is the grid's best"
    );
    let optimum = best(&head, &rows, "optimum");
    let (c1, c2) = (number(&head, &optimum, "c1"), number(&head, &optimum, "c2"));
    // Tolerance: 1e-4 m on each centre of gravity, for 150 iterations of a 2-D simplex on a
    // cost with a kink (a peak of absolute values) at the optimum.
    assert!(
        (c1 - C1_BALANCED).abs() < 1e-4 && (c2 - C2_BALANCED).abs() < 1e-4,
        "({c1}, {c2}), the balance is ({C1_BALANCED}, {C2_BALANCED})"
    );
    let value = number(&head, &optimum, "weighted_sum");
    assert!(
        value <= grid_best,
        "{value} is worse than the grid's {grid_best}"
    );
    assert!(value < 1e-2 * grid_best, "{value} against {grid_best}");
    // Every start's optimum is no worse than its start.
    for run in ["0", "1"] {
        let of = |row: &str| {
            rows.iter()
                .find(|r| text(&head, r, "run") == run && text(&head, r, "row") == row)
                .map(|r| number(&head, r, "weighted_sum"))
                .unwrap()
        };
        assert!(of("optimum") <= of("start"), "run {run}");
    }
    let design = out.join("optimised.yaml");
    ok(&run_agebot(&["check", design.to_str().unwrap()]));
    assert_eq!(
        figures_are_compares(dir.path(), &design, &head, &optimum),
        4
    );
}

#[test]
fn an_infeasible_start_is_driven_into_the_constraint_and_meets_the_dense_grid() {
    let dir = tempfile::tempdir().unwrap();
    // Minimise joint 1's peak over link 2's cg, with joint 2's peak at most 0.05 N m: the
    // base (cg mid-length, 1.09 N m at joint 2) violates it, and so does the unconstrained
    // optimum (cg near -0.38, about 0.1 N m at joint 2): the constraint binds.
    let constraint = "constraints:\n  - {objective: peak_static.arm.q2, max: 0.05}\n";
    let optimise = "optimise:\n  objectives: [{name: peak_static.arm.q1}]\n  iterations: 80\n";
    let objectives = ["peak_static.arm.q1", "peak_static.arm.q2"];
    let file = sweep_file(
        dir.path(),
        &format!("{C2}    range: [-0.6, 0.0]\n    steps: 2\n"),
        &objectives,
        &format!("{constraint}{optimise}"),
    );
    let out = dir.path().join("out");
    let o = run("optimise", &file, &out);
    ok(&o);
    let (head, rows) = table(&out.join("optimised.csv"));
    let start = rows
        .iter()
        .find(|r| text(&head, r, "row") == "start")
        .unwrap();
    assert_eq!(text(&head, start, "status"), "infeasible");
    let optimum = best(&head, &rows, "optimum");
    let margin = number(&head, &optimum, "margin:peak_static.arm.q2");
    assert!(
        (0.0..1e-3).contains(&margin),
        "the constraint binds: margin {margin}"
    );
    // The dense grid: 241 designs, 0.0025 m apart.
    let dense = dir.path().join("dense");
    std::fs::create_dir_all(&dense).unwrap();
    let grid = sweep_file(
        &dense,
        &format!("{C2}    range: [-0.6, 0.0]\n    steps: 241\n"),
        &objectives,
        constraint,
    );
    ok(&run("sweep", &grid, &dense.join("out")));
    let (dhead, drows) = table(&dense.join("out/designs.csv"));
    let feasible: Vec<&Vec<String>> = drows
        .iter()
        .filter(|r| text(&dhead, r, "status") == "feasible")
        .collect();
    assert!(
        feasible.len() >= 5,
        "{} feasible grid designs",
        feasible.len()
    );
    let grid_best = feasible
        .iter()
        .min_by(|a, b| {
            number(&dhead, a, "peak_static.arm.q1").total_cmp(&number(
                &dhead,
                b,
                "peak_static.arm.q1",
            ))
        })
        .unwrap();
    let value = number(&head, &optimum, "peak_static.arm.q1");
    let grid_value = number(&dhead, grid_best, "peak_static.arm.q1");
    assert!(
        value <= grid_value * (1.0 + 1e-9),
        "{value} is worse than the dense grid's {grid_value}"
    );
    // Within a grid spacing of the grid's best design.
    let (c2, grid_c2) = (
        number(&head, &optimum, "c2"),
        number(&dhead, grid_best, "c2"),
    );
    assert!(
        (c2 - grid_c2).abs() <= 0.0025 + 1e-12,
        "{c2} against {grid_c2}"
    );
}

#[test]
fn an_infeasible_design_is_never_reported_as_the_optimum() {
    let dir = tempfile::tempdir().unwrap();
    // No design meets a negative peak: every one is infeasible.
    let file = sweep_file(
        dir.path(),
        &format!("{C2}    range: [-0.6, 0.0]\n    steps: 2\n"),
        &["peak_static.arm.q1"],
        "constraints:\n  - {objective: peak_static.arm.q2, max: -1}\noptimise:\n  objectives: [{name: peak_static.arm.q1}]\n  iterations: 10\n",
    );
    let out = dir.path().join("out");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("optimised.yaml"), "left from an earlier run").unwrap();
    let o = run("optimise", &file, &out);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("no feasible design found from 1 start(s)"),
        "{stderr}"
    );
    assert!(
        !out.join("optimised.yaml").exists(),
        "a stale optimum is left"
    );
    let (head, rows) = table(&out.join("optimised.csv"));
    assert_eq!(rows.len(), 2, "the start and the least violated design");
    for r in &rows {
        assert_eq!(text(&head, r, "status"), "infeasible");
    }
}

#[test]
fn bad_optimise_sections_are_located_errors() {
    let dir = tempfile::tempdir().unwrap();
    let head = "optimise:\n  objectives: [{name: peak_static.arm.q1}]\n";
    // (the section, the text on the line the error points at, a fragment of the message)
    let cases = [
        (
            "optimise:\n  objectives: [{name: moving_mass}]\n",
            "moving_mass",
            "`moving_mass` is not an objective of the sweep",
        ),
        (
            "optimise:\n  objectives: [{name: peak_static.arm.q1, weight: 0}]\n",
            "weight: 0",
            "the weight 0 is not a positive number",
        ),
        (
            "optimise:\n  objectives:\n    - {name: peak_static.arm.q1}\n    - {name: peak_static.arm.q1}\n",
            "    - {name: peak_static.arm.q1}\n\n",
            "is in `optimise.objectives` twice",
        ),
        (
            &format!("{head}  iterations: 0\n"),
            "iterations: 0",
            "`iterations` is the budget per start, 1 to 100000",
        ),
        (
            &format!("{head}  starts: 0\n"),
            "starts: 0",
            "`starts` is how many designs to refine",
        ),
        (
            &format!("{head}  step: 2\n"),
            "step: 2",
            "`step` 2 is not a fraction of the ranges in (0, 1]",
        ),
        (
            "optimise:\n  objectives: []\n",
            "objectives: []",
            "`optimise` needs at least one objective",
        ),
        (&format!("{head}  budget: 3\n"), "budget: 3", "budget"),
    ];
    let mut checked = 0;
    for (section, marker, fragment) in &cases {
        let file = sweep_file(
            dir.path(),
            &format!("{C2}    range: [-0.6, 0.0]\n    steps: 2\n"),
            &["peak_static.arm.q1"],
            section,
        );
        let written = std::fs::read_to_string(&file).unwrap();
        // The line of the marker (for the twice-listed objective: its second occurrence).
        let offset = if marker.ends_with("\n\n") {
            let m = marker.trim_end_matches('\n');
            written.rfind(m).unwrap()
        } else {
            written.find(marker).unwrap()
        };
        let line = written[..offset].matches('\n').count() + 1;
        let o = run("optimise", &file, &dir.path().join("x"));
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{section}: {err}");
        assert!(err.contains(fragment), "{section}: {err}");
        assert!(
            err.contains(&format!("sweep.yaml:{line}:")),
            "{section}: not located at line {line}: {err}"
        );
        checked += 1;
    }
    assert_eq!(checked, cases.len());
    // A sweep without the section: the message says what to add.
    let file = sweep_file(
        dir.path(),
        &format!("{C2}    range: [-0.6, 0.0]\n    steps: 2\n"),
        &["peak_static.arm.q1"],
        "",
    );
    let o = run("optimise", &file, &dir.path().join("x"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("has no `optimise:` section"), "{err}");
}
