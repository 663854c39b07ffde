//! The generated source of `robots/` as reviewable snapshots: `agebot codegen FILE` must print
//! exactly `tests/golden/<robot>.rs`. A change to the generator shows up as a diff in review.
//!
//! Bless deliberately after reviewing the diff: `AGEBOT_BLESS=1 cargo test --test codegen_golden`.

mod common;

use std::process::Command;

fn check(robot: &str) {
    let out = Command::new(env!("CARGO_BIN_EXE_agebot"))
        .args(["codegen", &format!("robots/{robot}.yaml")])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("agebot runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let generated = String::from_utf8(out.stdout).expect("UTF-8");
    let golden_path = common::repo_path(&format!("tests/golden/{robot}.rs"));
    if std::env::var_os("AGEBOT_BLESS").is_some() {
        std::fs::write(&golden_path, &generated).expect("write the golden file");
        return;
    }
    let golden = std::fs::read_to_string(&golden_path).unwrap_or_default();
    if golden != generated {
        let diff = similar::TextDiff::from_lines(&golden, &generated);
        panic!(
            "the generated code of robots/{robot}.yaml changed; review and bless with AGEBOT_BLESS=1\n{}",
            diff.unified_diff()
                .context_radius(3)
                .header("golden", "generated")
        );
    }
}

#[test]
fn agebot_generated_code_matches_its_snapshot() {
    check("agebot");
}

/// The snapshot is straight-line code: no loop over joints or chains, no allocation.
#[test]
fn the_snapshot_has_no_loops_and_no_heap() {
    let golden = std::fs::read_to_string(common::repo_path("tests/golden/agebot.rs")).unwrap();
    let body: String = golden
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n");
    for word in [
        "for ",
        "loop {",
        "while ",
        "Vec::",
        "vec!",
        "Box::new",
        "String::",
        ".unwrap()",
        ".expect(",
    ] {
        let allowed = [
            "fn task_coordinates(&mut self",
            "fn igm(&mut self",
            "to_vec()",
            "impl ::agebot_model::__private::SerialBackend",
        ];
        let hits: Vec<&str> = body
            .lines()
            .filter(|l| l.contains(word) && !allowed.iter().any(|a| l.contains(a)))
            .collect();
        assert!(
            hits.is_empty(),
            "`{word}` in the generated inherent functions: {hits:?}"
        );
    }
}
