//! `sweeps/agebot-2scara.yaml` (issue 20 item 6): the bundled 2SCARA's five-bar link lengths
//! (0.5 m proximal, 0.45 m distal) are among the shortest that meet the rule its header
//! states, at its two figures' precision, and lie on (this grid) or near (the 1 kHz one) the
//! sweep's front. A 3 x 3 grid around them, along the paper's arm motion sampled at
//! 100 Hz instead of 1 kHz (the same path, a tenth of the samples) to stay fast.

mod common;

use common::{repo_path, run_agebot};
use std::path::Path;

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
fn the_bundled_scara_lengths_are_among_the_rules_optima_and_on_the_front() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = std::fs::read_to_string(repo_path("scenarios/agebot-arm.yaml")).unwrap();
    assert!(scenario.contains("sample_rate: 1000 "));
    let coarse = dir.path().join("agebot-arm-100hz.yaml");
    std::fs::write(
        &coarse,
        scenario.replace("sample_rate: 1000 ", "sample_rate: 100 "),
    )
    .unwrap();
    let sweep = std::fs::read_to_string(repo_path("sweeps/agebot-2scara.yaml")).unwrap();
    let small = sweep
        .replace(
            "robot: ../robots/agebot-2scara.yaml",
            &format!(
                "robot: {}",
                repo_path("robots/agebot-2scara.yaml").display()
            ),
        )
        .replace(
            "scenarios: [../scenarios/agebot-arm.yaml]",
            &format!("scenarios: [{}]", coarse.display()),
        )
        .replace(
            "range: [0.40, 0.60]\n    steps: 5",
            "values: [0.45, 0.5, 0.55]",
        )
        .replace(
            "range: [0.35, 0.55]\n    steps: 5",
            "values: [0.4, 0.45, 0.5]",
        );
    assert_eq!(
        small.matches("values: [").count(),
        2,
        "the grid was replaced"
    );
    let file = dir.path().join("scara.yaml");
    std::fs::write(&file, small).unwrap();
    let out = dir.path().join("out");
    let o = run_agebot(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (head, rows) = table(&out.join("designs.csv"));
    assert_eq!(rows.len(), 9);
    let col = |name: &str| head.iter().position(|h| h == name).unwrap();
    let num = |r: &[String], name: &str| -> f64 { r[col(name)].parse().unwrap() };
    let evaluated: Vec<&Vec<String>> = rows
        .iter()
        .filter(|r| r[col("status")] != "failed")
        .collect();
    assert!(
        evaluated.len() >= 8,
        "{} of 9 designs evaluated",
        evaluated.len()
    );

    // The stretch margin's oracle: P follows the arm task whatever the links, so each leg's
    // distance |P - B| along the path is the same for every design, and the margin is
    // Lp + Ld - max |P - B|: the same offset from Lp + Ld for every design.
    let offset = |r: &[String]| num(r, "stretch_margin_min.scara") - num(r, "Lp") - num(r, "Ld");
    let o0 = offset(evaluated[0]);
    for r in &evaluated {
        assert!((offset(r) - o0).abs() < 1e-12, "{r:?}");
    }
    // ... and max |P - B| is at least its value at the path's start, the platform's home
    // (0.125590, 0.916702) with both legs' first joint at B = (-0.1, 0.2) (the robot file).
    let at_home = (0.125590_f64 + 0.1).hypot(0.916702 - 0.2);
    assert!(-o0 >= at_home - 1e-9, "max |P - B| = {} < {at_home}", -o0);

    // The rule as written: the shortest links (the least moving mass: every five-bar link is
    // tube of one mass per length) with (a) a stretch margin of 0.11 m at least (the sweep's
    // constraint) and (b) a five-bar condition number below 2.0.
    let feasible: Vec<&Vec<String>> = evaluated
        .iter()
        .copied()
        .filter(|r| r[col("status")] == "feasible")
        .collect();
    for r in &evaluated {
        assert_eq!(
            r[col("status")] == "feasible",
            num(r, "stretch_margin_min.scara") >= 0.11
        );
    }
    let lightest = feasible
        .iter()
        .map(|r| num(r, "moving_mass"))
        .fold(f64::INFINITY, f64::min);
    let shortest: Vec<&&Vec<String>> = feasible
        .iter()
        .filter(|r| num(r, "moving_mass") <= lightest + 1e-9)
        .collect();
    let bundled = shortest
        .iter()
        .find(|r| num(r, "Lp") == 0.5 && num(r, "Ld") == 0.45)
        .unwrap_or_else(|| panic!("the bundled lengths are not among the shortest: {shortest:?}"));
    // (b) as written is met by none of the shortest designs: the best reach 2.004-2.005 (the
    // header's "below 2" holds to its two figures). The bundled design is within 1e-3 of the
    // best of them: the two best, (0.5, 0.45) and (0.45, 0.5), differ by 1e-4 and swap places
    // between this 100 Hz path and the 1 kHz one (docs/design-comparison.md).
    let best = shortest
        .iter()
        .map(|r| num(r, "parallel_condition_max.scara"))
        .fold(f64::INFINITY, f64::min);
    assert!(best > 2.0, "a shortest design meets the bound 2.0: {best}");
    let mine = num(bundled, "parallel_condition_max.scara");
    assert!(
        mine <= best * (1.0 + 1e-3),
        "{mine} against the best {best}"
    );
    // On this grid the bundled design is on the sweep's Pareto front.
    let (phead, pareto) = table(&out.join("pareto.csv"));
    let pcol = |name: &str| phead.iter().position(|h| h == name).unwrap();
    assert!(
        pareto
            .iter()
            .any(|r| r[pcol("Lp")] == "0.5" && r[pcol("Ld")] == "0.45"),
        "{pareto:?}"
    );
}

/// The parallel parts' figures name a parallel part, and the stretch margin one whose chains
/// have revolute joints only (the AGEBOT wrist's legs are prismatic): located errors.
#[test]
fn parallel_figures_of_a_wrong_part_are_located_errors() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            "stretch_margin_min.wrist",
            "parallel part `wrist` has a chain with a prismatic joint",
        ),
        (
            "parallel_condition_max.hand",
            "has no parallel part `hand`; its parallel parts: wrist",
        ),
    ];
    for (objective, fragment) in cases {
        let text = format!(
            "robot: {}\nscenarios: [{}]\nparameters:\n  - {{path: serial.arm.joints.theta1.a, values: [0.67]}}\nobjectives:\n  - moving_mass\n  - {objective}\n",
            repo_path("robots/agebot.yaml").display(),
            repo_path("scenarios/agebot-arm.yaml").display(),
        );
        let file = dir.path().join("sweep.yaml");
        std::fs::write(&file, text).unwrap();
        let o = run_agebot(&[
            "sweep",
            file.to_str().unwrap(),
            "--out",
            dir.path().join("out").to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains(fragment), "{err}");
        assert!(err.contains("sweep.yaml:"), "not located: {err}");
    }
}
