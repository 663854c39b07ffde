//! What `agebot compare` runs on (issue 20, item 7): nothing is assumed for designs that state
//! nothing (the message says what to pass); the bundled pairs state their scenarios, payload
//! and workspace group in `comparisons/*.yaml`; a comparison file is validated with located
//! errors like every other file. (The bundled AGEBOT pair's report itself is tests/compare.rs,
//! the Deltas' tests/delta_cli.rs: both run the two-file command that finds its file.)

mod common;

use agebot_model::comparison::ComparisonFile;
use common::{repo_path, run_agebot};
use serde_json::Value;

fn fails(args: &[&str]) -> String {
    let o = run_agebot(args);
    assert_eq!(o.status.code(), Some(1), "{args:?} should fail");
    assert!(
        o.stdout.is_empty(),
        "nothing on stdout for a refused comparison"
    );
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn out_dir(name: &str) -> String {
    format!("{}/compare-settings-{name}", env!("CARGO_TARGET_TMPDIR"))
}

#[test]
fn designs_without_a_comparison_file_are_told_what_to_pass() {
    // The five-bar and the 2SCARA: no file of comparisons/ names them.
    let out = out_dir("none");
    let e = fails(&[
        "compare",
        "robots/five-bar.yaml",
        "robots/agebot-2scara.yaml",
        "--out",
        &out,
    ]);
    assert!(
        e.contains(
            "no scenarios to compare `robots/five-bar.yaml` and `robots/agebot-2scara.yaml` on"
        ),
        "{e}"
    );
    for what in [
        "--scenario FILE",
        "--payload KG",
        "--workspace-group GROUP",
        "--comparison FILE",
        "docs/comparison-format.md",
    ] {
        assert!(e.contains(what), "the message names {what}: {e}");
    }
    // Scenarios given, no payload: the 5 kg of the paper is not assumed any more.
    let e = fails(&[
        "compare",
        "robots/agebot.yaml",
        "robots/agebot-2scara.yaml",
        "--scenario",
        "scenarios/agebot-arm.yaml",
        "--out",
        &out,
    ]);
    assert!(
        e.contains("no payload for the payload-to-moving-mass ratio: pass --payload KG"),
        "{e}"
    );
}

#[test]
fn the_bundled_comparison_files_state_what_the_defaults_were() {
    let f = ComparisonFile::from_path(repo_path("comparisons/agebot-2scara.yaml")).unwrap();
    let names = |v: &[std::path::PathBuf]| -> Vec<String> {
        v.iter()
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect()
    };
    assert_eq!(names(&f.designs), ["agebot.yaml", "agebot-2scara.yaml"]);
    assert_eq!(
        names(&f.scenarios),
        ["agebot-arm.yaml", "agebot-wrist.yaml"]
    );
    assert_eq!(f.payload, 5.0);
    assert_eq!(f.payload_source.as_deref(), Some("the paper's"));
    assert_eq!(f.workspace_group.as_deref(), Some("arm"));
    for p in f.designs.iter().chain(&f.scenarios) {
        assert!(p.is_file(), "{} exists", p.display());
    }
    let f = ComparisonFile::from_path(repo_path("comparisons/deltas.yaml")).unwrap();
    assert_eq!(names(&f.designs), ["delta.yaml", "linear-delta.yaml"]);
    assert_eq!(
        names(&f.scenarios),
        ["delta-pick-place.yaml", "linear-delta-square.yaml"]
    );
    assert_eq!(f.payload, 1.0);
    assert_eq!(f.workspace_group.as_deref(), Some("delta"));
}

#[test]
fn a_comparison_file_with_flags_that_override_it() {
    // The Deltas through --comparison, the payload overridden: the ratio is the flag's payload
    // over the moving masses summed by hand from the files (tests/delta_cli.rs: 6.1 and 1.38 kg).
    let out = out_dir("override");
    let o = run_agebot(&[
        "compare",
        "--comparison",
        "comparisons/deltas.yaml",
        "--payload",
        "2",
        "--out",
        &out,
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(report["assumptions"]["payload_kg"], 2.0);
    let designs = report["designs"].as_array().unwrap();
    assert_eq!(designs.len(), 2);
    for (d, mass) in designs.iter().zip([6.1, 1.38]) {
        let ratio = d["payload_to_moving_mass"].as_f64().unwrap();
        assert!((ratio - 2.0 / mass).abs() < 1e-12, "{ratio} vs 2 / {mass}");
        assert_eq!(d["workspace"]["group"], "delta");
        let scenarios: Vec<&str> = d["scenarios"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["name"].as_str().unwrap())
            .collect();
        assert_eq!(scenarios, ["delta-pick-place", "linear-delta-square"]);
    }
    // The designs resolved against the comparison file's directory.
    assert!(
        designs[0]["file"]
            .as_str()
            .unwrap()
            .ends_with("robots/delta.yaml")
    );
    let md = std::fs::read_to_string(format!("{out}/comparison.md")).unwrap();
    assert!(md.contains("- payload: 2.0 kg (--payload)"), "{md}");
}

#[test]
fn a_bad_comparison_file_is_a_located_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.yaml");
    std::fs::write(
        &file,
        "designs: [../robots/agebot.yaml]\nscenarios: []\npayload: {mass: -1}\n",
    )
    .unwrap();
    let e = fails(&["compare", "--comparison", file.to_str().unwrap()]);
    let shown = file.display().to_string();
    for (place, message) in [
        (
            ":1:10",
            "a comparison sets 2 to 16 designs side by side, not 1",
        ),
        (":2:12", "a comparison runs 1 to 64 scenarios, not 0"),
        (":3:17", "the payload -1 kg is not positive"),
    ] {
        assert!(e.contains(&format!("{shown}{place}")), "{place}: {e}");
        assert!(e.contains(message), "{message}: {e}");
    }
    assert!(e.contains("is not a valid comparison (3 errors)"), "{e}");
    // A misspelt field: the parser's did-you-mean, at its line.
    std::fs::write(&file, "designs: [a.yaml, b.yaml]\nscenario: []\n").unwrap();
    let e = fails(&["compare", "--comparison", file.to_str().unwrap()]);
    assert!(e.contains(&format!("{shown}:2:1")), "{e}");
    assert!(e.contains("did you mean `scenarios`?"), "{e}");
    // A workspace group a design lacks: at `workspace_group:`, with the groups it has.
    std::fs::write(
        &file,
        format!(
            "designs: [{a}, {b}]\nscenarios: [{s}]\npayload: {{mass: 5}}\nworkspace_group: hand\n",
            a = repo_path("robots/agebot.yaml").display(),
            b = repo_path("robots/agebot-2scara.yaml").display(),
            s = repo_path("scenarios/agebot-arm.yaml").display(),
        ),
    )
    .unwrap();
    let e = fails(&["compare", "--comparison", file.to_str().unwrap()]);
    assert!(e.contains(&format!("{shown}:4:18")), "{e}");
    assert!(e.contains("robot `agebot` has no task group `hand`"), "{e}");
    assert!(e.contains("`agebot` has `arm`, `wrist`"), "{e}");
}

#[test]
fn two_scenarios_of_one_name_are_refused() {
    let out = out_dir("twice");
    let e = fails(&[
        "compare",
        "robots/agebot.yaml",
        "robots/agebot-2scara.yaml",
        "--scenario",
        "scenarios/agebot-arm.yaml",
        "scenarios/agebot-arm.yaml",
        "--payload",
        "5",
        "--out",
        &out,
    ]);
    assert!(
        e.contains(
            "are both scenario `agebot-arm`; their figures and columns would overwrite each other"
        ),
        "{e}"
    );
}
