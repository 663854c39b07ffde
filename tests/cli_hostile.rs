//! `agebot check` and `agebot eval` keep their promises on hostile inputs (issue 8): exit
//! status 1 or 2, a message on stderr that names the file (and, for a description error, its
//! line and field), nothing on stdout, no panic.
//!
//! Inputs: every file of `tests/hostile/` (the corpus, shared with the fuzzer), big files made
//! at run time (over the 16 MiB limit, just under it and deeply nested, an alias bomb), a
//! directory, a missing file, and seeded random mutations of `robots/*.yaml`. Then the numerical
//! edge cases through the command line, on both backends.

mod common;
mod fuzz;

use common::run_agebot as agebot;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::path::{Path, PathBuf};

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// The promises of one command on one input; returns the exit status.
fn keeps_its_promises(args: &[&str], file: &Path) -> i32 {
    let out = agebot(args);
    let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
    let code = out.status.code().unwrap_or(-1);
    let context = format!("{args:?}\nstatus {code}\nstderr:\n{stderr}\nstdout:\n{stdout}");
    assert!(!stderr.contains("panicked"), "{context}");
    assert!(matches!(code, 0..=2), "{context}");
    if code == 0 {
        if args.contains(&"--json") {
            let v: serde_json::Value = serde_json::from_str(&stdout).expect("one JSON object");
            assert!(!stdout.contains("null"), "{context}");
            assert!(v.is_object(), "{context}");
        }
        return code;
    }
    assert!(
        stdout.is_empty(),
        "JSON or text on stdout on an error: {context}"
    );
    let shown = file.display().to_string();
    assert!(
        stderr.contains(&shown),
        "the message does not name the file: {context}"
    );
    if stderr.contains("is not a valid robot description") {
        // Each description error gives its line (`--> file:line:col`) or field (`= field:`).
        let blocks = stderr
            .split("\nerror: ")
            .map(|b| b.trim_start_matches("error: "));
        for block in blocks.filter(|b| !b.contains("is not a valid robot description")) {
            assert!(
                block.contains(&format!("--> {shown}:")) || block.contains("= field: `"),
                "an error without line or field: {context}"
            );
        }
    }
    code
}

/// Both commands on one file; `check` exits 1 unless the file happens to be valid.
fn both_commands(file: &Path) {
    let f = file.to_str().expect("a UTF-8 path");
    let check = keeps_its_promises(&["check", f], file);
    assert!(matches!(check, 0 | 1), "check exited {check} on {f}");
    let eval = keeps_its_promises(
        &["eval", f, "--part", "arm", "--q", "0,0,0,0", "--json"],
        file,
    );
    if check == 1 {
        assert_eq!(eval, 1, "eval of an invalid file {f}");
    }
}

fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("agebot-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_file_of_the_hostile_corpus_is_refused_cleanly() {
    let files = fuzz::files_under(&fuzz::repo("tests/hostile"));
    assert!(files.len() >= 20, "the corpus is gone: {files:?}");
    let mut urdf = 0;
    for file in files {
        let relative = file.strip_prefix(env!("CARGO_MANIFEST_DIR")).unwrap();
        both_commands(relative);
        // The URDF files (issue 16): `import` refuses each of them too, located.
        if relative.extension().is_some_and(|e| e == "urdf") {
            let f = relative.to_str().unwrap();
            assert_eq!(keeps_its_promises(&["import", f], relative), 1, "{f}");
            urdf += 1;
        }
    }
    assert!(urdf >= 15, "the URDF corpus is gone: {urdf} files");
}

#[test]
fn big_files_a_directory_and_a_missing_file_are_refused_cleanly() {
    let dir = scratch();
    let over = vec![b'#'; (agebot_model::model::MAX_FILE_BYTES + 1) as usize];
    let nested = format!("name: {}x{}\n", "[".repeat(7 << 20), "]".repeat(7 << 20));
    let mut cases: Vec<(&str, Vec<u8>)> = vec![
        ("over-the-limit.yaml", over),
        ("nested-14MiB.yaml", nested.into_bytes()),
    ];
    for (name, text) in fuzz::big_inputs() {
        if text.len() < agebot_model::model::MAX_FILE_BYTES as usize {
            cases.push((name, text.into_bytes()));
        }
    }
    for (i, (_, bytes)) in cases.iter().enumerate() {
        let path = dir.join(format!("big-{i}.yaml"));
        std::fs::write(&path, bytes).unwrap();
        let start = std::time::Instant::now();
        both_commands(&path);
        assert!(
            start.elapsed().as_secs() < 60,
            "{} took {:?}",
            cases[i].0,
            start.elapsed()
        );
        std::fs::remove_file(&path).unwrap();
    }
    // A URDF over the limit is refused when it is read, as a YAML file is.
    let urdf = dir.join("over-the-limit.urdf");
    std::fs::write(
        &urdf,
        vec![b' '; (agebot_model::model::MAX_FILE_BYTES + 1) as usize],
    )
    .unwrap();
    both_commands(&urdf);
    let shown = urdf.to_str().unwrap();
    assert_eq!(keeps_its_promises(&["import", shown], &urdf), 1);
    std::fs::remove_file(&urdf).unwrap();
    let sub = dir.join("a-directory.yaml");
    std::fs::create_dir_all(&sub).unwrap();
    both_commands(&sub);
    both_commands(&dir.join("missing.yaml"));
}

#[test]
fn random_mutations_of_the_bundled_robots_are_handled_cleanly() {
    let dir = scratch();
    let robots = fuzz::files_under(&fuzz::repo("robots"));
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[4; 32]),
    );
    let strategy = (
        proptest::prelude::any::<usize>(),
        proptest::collection::vec(fuzz::mutate::text_mutation(), 1..4),
    );
    for i in 0..40 {
        let (pick, mutations) = strategy.new_tree(&mut runner).unwrap().current();
        let mut bytes = std::fs::read(&robots[pick % robots.len()]).unwrap();
        mutations
            .iter()
            .for_each(|m| fuzz::mutate::apply_text(&mut bytes, m));
        let path = dir.join(format!("mutated-{i}.yaml"));
        std::fs::write(&path, &bytes).unwrap();
        both_commands(&path);
    }
}

/// One command line and what it must give: the exit status and a fragment of stderr (or, for
/// status 0, of the JSON).
fn expect(args: &[String], code: i32, fragment: &str) {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = agebot(&args);
    let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
    let context = format!("{args:?}\nstderr:\n{stderr}\nstdout:\n{stdout}");
    assert_eq!(out.status.code(), Some(code), "{context}");
    assert!(
        !stderr.contains("panicked") && !stderr.contains("internal error"),
        "{context}"
    );
    if code == 0 {
        assert!(stdout.contains(fragment), "{context}");
        assert!(
            !stdout.contains("null") && !stdout.contains("NaN"),
            "{context}"
        );
    } else {
        assert!(stdout.is_empty(), "{context}");
        assert!(stderr.contains(fragment), "{context}");
    }
}

#[test]
fn numerical_edge_cases_through_the_cli_on_both_backends() {
    for backend in ["interpreted", "generated"] {
        let with = |head: &[&str], rest: &[&str]| -> Vec<String> {
            let mut a: Vec<String> = head.iter().map(ToString::to_string).collect();
            a.extend(
                ["--backend", backend, "--json"]
                    .iter()
                    .map(ToString::to_string),
            );
            a.extend(rest.iter().map(ToString::to_string));
            a
        };
        let arm = |rest: &[&str]| with(&["eval", "robots/agebot.yaml", "--part", "arm"], rest);
        let wrist = |rest: &[&str]| with(&["eval", "robots/agebot.yaml", "--part", "wrist"], rest);
        let five = |rest: &[&str]| with(&["eval", "robots/five-bar.yaml"], rest);
        // The stretched elbow: evaluated from q (flagged singular), refused from x with xd.
        expect(&arm(&["--q", "0.1,0.2,0,0.3"]), 0, "\"task_singular\":true");
        expect(
            &arm(&["--x", "0,2.21,0,0", "--xd", "1,0,0,0"]),
            1,
            "singular",
        );
        expect(&arm(&["--x", "0,2.21,0,0"]), 1, "condition number");
        expect(&arm(&["--x", "0,40,0,0"]), 1, "out of reach");
        expect(&arm(&["--x", "1e300,-1e300,0,0"]), 1, "out of reach");
        // Huge and tiny joint values: finite answers; values whose results overflow: a clear
        // error naming the output.
        expect(&arm(&["--q", "1e9,1e300,-1e300,1e15"]), 0, "\"gravity\"");
        expect(
            &arm(&["--q", "1e-300,-1e-320,4.9e-324,0"]),
            0,
            "\"gravity\"",
        );
        expect(
            &arm(&["--q", "0,0,0,0", "--qd", "1e200,1e200,1e200,1e200"]),
            1,
            "too large",
        );
        expect(
            &arm(&["--q", "0,0,0,0", "--wrench", "1e308,1e308,0,0,0,0"]),
            1,
            "too large",
        );
        // NaN and infinity are usage errors (exit 2) naming the value.
        expect(&arm(&["--q", "nan,0,0,0"]), 2, "not finite");
        expect(&arm(&["--q", "0,inf,0,0"]), 2, "not finite");
        expect(&arm(&["--x", "0,1,0,-inf"]), 2, "not finite");
        expect(&arm(&["--q", "0,1e400,0,0"]), 2, "not finite");
        // The wrist (its rods reach every platform point: no pose is out of reach): huge
        // angles, sliders no assembly fits, far DGM seeds.
        expect(&wrist(&["--x", "1e300,0,0"]), 0, "\"jacobian_inverse\"");
        expect(&wrist(&["--q", "10,10,10"]), 1, "no solution found");
        expect(
            &wrist(&[
                "--q",
                "0.148332,0.148332,0.148332",
                "--seed",
                "1e300,-1e300,1e6",
            ]),
            0,
            "\"assembly_modes\"",
        );
        // The five-bar: a stretched leg is a chain singularity.
        let stretched = format!("{},{}", -0.1 + 0.55 * 1.0f64.cos(), 0.55 * 1.0f64.sin());
        expect(&five(&["--x", &stretched]), 1, "singular");
        expect(
            &five(&["--x", "5,5"]),
            1,
            "cannot reach its attachment point",
        );
    }
}
