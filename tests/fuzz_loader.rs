//! Fuzzing the YAML loader and the validator (issue 8): no panic, no hang, bounded memory,
//! every error located, every valid model numerically sound. See `tests/fuzz/mod.rs`.
//!
//! The bounded run below is part of `cargo test`; the long run is ignored by default:
//!
//! ```sh
//! AGEBOT_FUZZ_SECONDS=1800 AGEBOT_FUZZ_SEED=7 AGEBOT_FUZZ_SAVE=target/fuzz-new \
//!     cargo test --release --test fuzz_loader -- --ignored --nocapture
//! ```

mod fuzz;

use std::time::Duration;

fn fail_on_findings(report: &fuzz::Report) {
    for f in report.findings.iter().take(5) {
        eprintln!(
            "FINDING: {}\n--- input ---\n{}\n-------------",
            f.what, f.input
        );
    }
    assert!(report.findings.is_empty(), "{}", report.summary());
}

/// A few seconds of fuzzing on every `cargo test`, from a fixed seed (reproducible), after the
/// whole corpus of `tests/hostile/` and the big generated inputs.
#[test]
fn bounded_fuzz_run_finds_nothing() {
    let report = fuzz::run(&fuzz::Budget {
        time: Duration::from_secs(60),
        executions: 3000,
        seed: 8,
        save: None,
    });
    println!("bounded fuzz run: {}", report.summary());
    fail_on_findings(&report);
    // The run must still reach deep into the validator: a generator that only produced
    // syntax errors would pass the checks above and prove nothing.
    assert!(report.valid > 100, "{}", report.summary());
    assert!(report.signatures.len() > 150, "{}", report.summary());
}

/// The long run: `AGEBOT_FUZZ_SECONDS` (default 600) from `AGEBOT_FUZZ_SEED` (default 1);
/// inputs that reach a new signature are written to `AGEBOT_FUZZ_SAVE`, if set, as candidates
/// for `tests/hostile/`.
#[test]
// Ignored because it runs ten minutes by default (thirty in the documented command), beyond
// CI's budget on two cores; `bounded_fuzz_run_finds_nothing` above is its share of every
// `cargo test`.
#[ignore = "long: run by hand, see the file's docs"]
fn long_fuzz_run_finds_nothing() {
    let env = |k: &str| std::env::var(k).ok();
    let seconds = env("AGEBOT_FUZZ_SECONDS")
        .and_then(|s| s.parse().ok())
        .unwrap_or(600);
    let seed = env("AGEBOT_FUZZ_SEED")
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let report = fuzz::run(&fuzz::Budget {
        time: Duration::from_secs(seconds),
        executions: usize::MAX,
        seed,
        save: env("AGEBOT_FUZZ_SAVE").map(Into::into),
    });
    println!("long fuzz run (seed {seed}): {}", report.summary());
    if env("AGEBOT_FUZZ_LIST").is_some() {
        for (s, n) in &report.signatures {
            println!("{n:>8}  {s}");
        }
    }
    fail_on_findings(&report);
}
