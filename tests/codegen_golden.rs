//! The generated source of `robots/` as reviewable snapshots: `agebot codegen FILE` must print
//! exactly `tests/golden/<robot>.rs`. A change to the generator shows up as a diff in review.
//!
//! Bless deliberately after reviewing the diff: `AGEBOT_BLESS=1 cargo test --test codegen_golden`.

mod common;

use std::process::Command;

fn check(robot: &str) {
    check_snapshot(robot, &[], robot);
}

/// `agebot codegen robots/<robot>.yaml <flags>` against `tests/golden/<golden>.rs`.
fn check_snapshot(robot: &str, flags: &[&str], golden: &str) {
    let out = Command::new(env!("CARGO_BIN_EXE_agebot"))
        .args(["codegen", &format!("robots/{robot}.yaml")])
        .args(flags)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("agebot runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let generated = String::from_utf8(out.stdout).expect("UTF-8");
    let golden_path = common::repo_path(&format!("tests/golden/{golden}.rs"));
    if std::env::var_os("AGEBOT_BLESS").is_some() {
        std::fs::write(&golden_path, &generated).expect("write the golden file");
        return;
    }
    let golden = std::fs::read_to_string(&golden_path).unwrap_or_default();
    if golden != generated {
        let diff = similar::TextDiff::from_lines(&golden, &generated);
        panic!(
            "the generated code of robots/{robot}.yaml {flags:?} changed; review and bless with AGEBOT_BLESS=1\n{}",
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

/// The `no_std` module a controller vendors (`--no-std`): the std snapshot's inherent
/// functions calling `agebot_rt`, without the backend adapters.
#[test]
fn agebot_no_std_code_matches_its_snapshot() {
    check_snapshot("agebot", &["--no-std"], "agebot_no_std");
}

/// Nothing in the `no_std` snapshot names `std`, `agebot_model` (a std crate) or a heap type:
/// the controller crate's build proves it compiles, this says why at a glance in review.
#[test]
fn the_no_std_snapshot_uses_neither_std_nor_the_heap() {
    let golden =
        std::fs::read_to_string(common::repo_path("tests/golden/agebot_no_std.rs")).unwrap();
    for forbidden in [
        "std::",
        "agebot_model",
        "Vec<",
        "Vec::",
        "vec!",
        "String",
        "Box<",
        "Box::",
        "format!",
        "to_vec",
        "to_owned",
        "impl ::agebot_rt::SerialBackend",
        "ParallelBackend",
    ] {
        let line = golden
            .lines()
            .filter(|l| !l.trim_start().starts_with("//"))
            .find(|l| l.contains(forbidden));
        assert!(line.is_none(), "`{forbidden}` in no_std code: {line:?}");
    }
    assert!(golden.contains("use ::agebot_rt::math::Float as _;"));
    assert!(golden.contains("pub fn dgm_from("));
}

#[test]
fn puma560_generated_code_matches_its_snapshot() {
    check("puma560");
}

/// The snapshot's inherent functions (what a controller calls) are straight-line code: no
/// loop over joints or chains, no allocation, no unwrap. The `SerialBackend` and
/// `ParallelBackend` adapters for tools are skipped: they build `Vec`s for the command line.
#[test]
fn the_snapshots_have_no_loops_and_no_heap() {
    no_loops_and_no_heap("agebot", 500);
    no_loops_and_no_heap("puma560", 300);
}

fn no_loops_and_no_heap(robot: &str, lines: usize) {
    let golden =
        std::fs::read_to_string(common::repo_path(&format!("tests/golden/{robot}.rs"))).unwrap();
    let mut in_adapter = false;
    let mut checked = 0;
    for line in golden.lines() {
        let code = line.trim_start();
        if code.starts_with("impl ") {
            in_adapter = code.starts_with("impl ::agebot_model::__private::");
        }
        if in_adapter || code.starts_with("//") {
            continue;
        }
        checked += 1;
        let loops = ["for ", "loop {", "while "]
            .iter()
            .any(|k| code.starts_with(k));
        let heap = [
            "Vec::",
            "vec!",
            "Box::new",
            "String::",
            ".to_vec()",
            ".unwrap()",
            ".expect(",
        ]
        .iter()
        .any(|k| code.contains(k));
        assert!(
            !loops && !heap,
            "not straight-line, allocation-free code: `{code}`"
        );
    }
    assert!(
        checked > lines,
        "the snapshot of {robot} has only {checked} lines of inherent code"
    );
}
