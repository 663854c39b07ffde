//! `agebot eval` builds its output through the library's facade (agebot-model `facade`): its
//! stdout and stderr on every bundled robot and part, at several states and for several bad
//! requests, are byte-for-byte what they were before it did, as fingerprints recorded from the
//! binary of then (`tests/data/eval_fingerprints.tsv`, written by `tools/record_eval.py`).
//!
//! A change that alters the output on purpose re-blesses them: `python3 tools/record_eval.py
//! target/debug/agebot /tmp/eval.json tests/data/eval_fingerprints.tsv`, and the diff of the
//! outputs says what changed.

use std::process::Command;

/// FNV-1a, 64 bits, as `tools/record_eval.py` computes it.
fn fnv1a64(data: &[u8]) -> u64 {
    data.iter().fold(0xCBF2_9CE4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01B3)
    })
}

#[test]
fn eval_output_is_what_it_was_before_the_facade() {
    let root = env!("CARGO_MANIFEST_DIR");
    let table = std::fs::read_to_string(format!("{root}/tests/data/eval_fingerprints.tsv"))
        .expect("the fingerprints file");
    let (mut checked, mut succeeded, mut failures) = (0, 0, Vec::new());
    for line in table.lines() {
        let mut fields = line.splitn(3, '\t');
        let (hash, rc, args) = (
            fields.next().unwrap(),
            fields.next().unwrap(),
            fields.next().unwrap(),
        );
        let args: Vec<String> = serde_json::from_str(args).expect("a JSON list of arguments");
        let out = Command::new(env!("CARGO_BIN_EXE_agebot"))
            .current_dir(root)
            .arg("eval")
            .args(&args)
            .output()
            .expect("agebot runs");
        let mut data = out.stdout.clone();
        data.push(0);
        data.extend_from_slice(&out.stderr);
        let code = out.status.code().unwrap_or(-1).to_string();
        if format!("{:016x}", fnv1a64(&data)) != hash || code != rc {
            failures.push(format!(
                "agebot eval {}: exit {code} (was {rc})\n{}{}",
                args.join(" "),
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            ));
        }
        checked += 1;
        succeeded += usize::from(rc == "0");
    }
    // Every bundled robot's parts, serial and parallel, several states each, and their errors.
    assert!(
        checked >= 150 && succeeded >= 90,
        "{checked} requests, {succeeded} succeeding"
    );
    assert!(
        failures.is_empty(),
        "{} changed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
