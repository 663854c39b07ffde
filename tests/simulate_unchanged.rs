//! `agebot simulate` without `--controller` writes byte for byte what it wrote before the
//! torque-driven simulation existed (issue 17 item 6): every file of the bundled scenarios
//! (CSV, SVG, PNG, summaries) and the printed summaries, both backends, against fingerprints
//! recorded from the binary of the commit before `--controller` was added.
//!
//! The fingerprint is 64-bit FNV-1a over the file's bytes (computed here, no dependency). A
//! change to the numbers of the prescribed-motion simulation that is meant (a fixed model, a
//! changed scenario) re-records them: `AGEBOT_BLESS=1 cargo test --test simulate_unchanged`,
//! and the diff of tests/golden/simulate-unchanged.txt shows which files changed.

mod common;

use common::repo_path;
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

/// 64-bit FNV-1a (Fowler–Noll–Vo): offset basis 0xcbf29ce484222325, prime 0x100000001b3.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The runs: (label, robot, scenario, extra arguments).
const RUNS: [(&str, &str, &str, &[&str]); 4] = [
    (
        "arm",
        "robots/agebot.yaml",
        "scenarios/agebot-arm.yaml",
        &[],
    ),
    (
        "wrist",
        "robots/agebot.yaml",
        "scenarios/agebot-wrist.yaml",
        &[],
    ),
    (
        "wrist-generated-json",
        "robots/agebot.yaml",
        "scenarios/agebot-wrist.yaml",
        &["--backend", "generated", "--json"],
    ),
    (
        "ur5",
        "robots/ur5.yaml",
        "scenarios/ur5-turn-tool.yaml",
        &[],
    ),
];

/// Runs every case in its own directory (the summaries name the files relative to it) and
/// fingerprints stdout and every file written.
fn fingerprints() -> BTreeMap<String, u64> {
    let mut out = BTreeMap::new();
    for (label, robot, scenario, extra) in RUNS {
        let dir = tempfile::tempdir().unwrap();
        let output = Command::new(env!("CARGO_BIN_EXE_agebot"))
            .current_dir(dir.path())
            .arg("simulate")
            .arg(repo_path(robot))
            .arg(repo_path(scenario))
            .args(["--out", "out"])
            .args(extra)
            .output()
            .unwrap();
        assert!(
            output.status.success(),
            "{label}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        out.insert(format!("{label}/stdout"), fnv1a(&output.stdout));
        let mut files: Vec<_> = std::fs::read_dir(dir.path().join("out"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        files.sort();
        for f in files {
            let name = f.file_name().unwrap().to_string_lossy().to_string();
            out.insert(
                format!("{label}/{name}"),
                fnv1a(&std::fs::read(&f).unwrap()),
            );
        }
    }
    out
}

#[test]
fn simulate_without_a_controller_writes_the_recorded_bytes() {
    let golden = repo_path("tests/golden/simulate-unchanged.txt");
    let got = fingerprints();
    let text: String = got
        .iter()
        .map(|(k, v)| format!("{v:016x}  {k}\n"))
        .collect();
    if std::env::var_os("AGEBOT_BLESS").is_some() {
        std::fs::write(&golden, &text).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&golden).unwrap();
    // Bad fingerprints listed by file, so a failure says which output changed.
    let changed: Vec<_> = similar::TextDiff::from_lines(expected.as_str(), text.as_str())
        .iter_all_changes()
        .filter(|c| c.tag() != similar::ChangeTag::Equal)
        .map(|c| format!("{}{}", c.tag(), c.value().trim_end()))
        .collect();
    assert!(
        changed.is_empty(),
        "the prescribed-motion output changed ({} of {} files and streams):\n{}",
        changed.len() / 2,
        got.len(),
        changed.join("\n")
    );
    // A sanity check of the recording itself: every case wrote its five files and stdout.
    assert_eq!(got.len(), RUNS.len() * 6);
    assert!(Path::new(&golden).exists());
}
