//! How the command line reads its files: every file bounded while it is read (an endless
//! stream such as `/dev/zero` or a pipe is refused at the 16 MiB limit, in bounded memory and
//! time), and `-` read as standard input wherever a description or scenario path is taken.
//!
//! The endless-stream cases run under `ulimit -v` (1 GiB of address space): a reader without
//! a bound fails there quickly instead of taking the machine's memory.

mod common;

use common::repo_path;
use std::io::Write as _;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const LIMIT: &str = "16777216";

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// `agebot ARGS` under a 1 GiB address-space limit, stdin from `stdin`.
fn bounded_agebot(args: &[&str], stdin: Stdio) -> (Output, Duration) {
    let start = Instant::now();
    let out = Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 1048576 && exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_agebot"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(stdin)
        .output()
        .expect("sh runs");
    (out, start.elapsed())
}

/// The command refuses the stream with exit status 1, naming it and the limit, quickly.
fn refused_at_the_limit(args: &[&str], stdin: Stdio, shown: &str) {
    let (out, elapsed) = bounded_agebot(args, stdin);
    let stderr = text(&out.stderr);
    let context = format!("{args:?}: status {:?}\n{stderr}", out.status.code());
    assert_eq!(out.status.code(), Some(1), "{context}");
    assert!(
        stderr.contains(&format!("cannot read `{shown}`")),
        "{context}"
    );
    assert!(stderr.contains(LIMIT), "{context}");
    assert!(out.stdout.is_empty(), "{context}");
    assert!(
        elapsed < Duration::from_secs(20),
        "took {elapsed:?}: {context}"
    );
}

#[test]
fn an_endless_device_is_refused_at_the_size_limit_wherever_a_file_is_read() {
    for args in [
        &["check", "/dev/zero"][..],
        &["eval", "/dev/zero", "--q", "0"],
        &["codegen", "/dev/zero"],
        &["urdf", "/dev/zero"],
        &[
            "simulate",
            "robots/agebot.yaml",
            "/dev/zero",
            "--out",
            "/nonexistent",
        ],
        &["compare", "robots/agebot.yaml", "/dev/zero"],
        &[
            "compare",
            "robots/agebot.yaml",
            "robots/agebot-2scara.yaml",
            "--scenario",
            "/dev/zero",
        ],
    ] {
        refused_at_the_limit(args, Stdio::null(), "/dev/zero");
    }
}

/// An endless pipe on standard input: a writer that never stops (until the reader closes).
#[test]
fn an_endless_pipe_on_standard_input_is_refused_at_the_size_limit() {
    let start = Instant::now();
    let mut child = Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 1048576 && exec \"$0\" check -")
        .arg(env!("CARGO_BIN_EXE_agebot"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("sh runs");
    let mut stdin = child.stdin.take().expect("a pipe");
    let writer = std::thread::spawn(move || {
        let block = vec![b'#'; 1 << 16];
        let mut written = 0u64;
        // Stops when the reader closes the pipe (it refused the input).
        while stdin.write_all(&block).is_ok() {
            written += block.len() as u64;
        }
        written
    });
    let out = child.wait_with_output().expect("agebot ends");
    let written = writer.join().expect("the writer");
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("cannot read `<stdin>`"), "{stderr}");
    assert!(stderr.contains(LIMIT), "{stderr}");
    assert!(
        written > 16 << 20,
        "only {written} bytes written before the refusal"
    );
    assert!(
        start.elapsed() < Duration::from_secs(20),
        "{:?}",
        start.elapsed()
    );
}

/// `agebot ARGS` with `input` on standard input.
fn with_stdin(args: &[&str], input: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_agebot"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("agebot runs");
    let mut stdin = child.stdin.take().expect("a pipe");
    stdin.write_all(input).expect("agebot reads its input");
    drop(stdin);
    child.wait_with_output().expect("agebot ends")
}

fn agebot_yaml() -> Vec<u8> {
    std::fs::read(repo_path("robots/agebot.yaml")).expect("robots/agebot.yaml")
}

#[test]
fn a_description_on_standard_input_is_read_like_a_file() {
    let out = with_stdin(&["check", "-"], &agebot_yaml());
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).starts_with("<stdin>: valid robot description `agebot`"),
        "{}",
        text(&out.stdout)
    );
    // eval: the same JSON as from the file, on both backends (the generated one recognises
    // the text it was compiled from).
    for backend in ["interpreted", "generated"] {
        let args = |file| {
            vec![
                "eval",
                file,
                "--part",
                "arm",
                "--q",
                "0.1,0.2,0.3,0.4",
                "--json",
                "--backend",
                backend,
            ]
        };
        let piped = with_stdin(&args("-"), &agebot_yaml());
        let named = common::run_agebot(&args("robots/agebot.yaml"));
        assert!(piped.status.success(), "{}", text(&piped.stderr));
        assert_eq!(text(&piped.stdout), text(&named.stdout), "{backend}");
    }
    // codegen and urdf print what they print for the file (codegen's header names the input).
    let piped = with_stdin(&["urdf", "-", "--part", "arm"], &agebot_yaml());
    let named = common::run_agebot(&["urdf", "robots/agebot.yaml", "--part", "arm"]);
    assert!(piped.status.success(), "{}", text(&piped.stderr));
    assert_eq!(piped.stdout, named.stdout);
    let piped = with_stdin(&["codegen", "-", "--part", "arm"], &agebot_yaml());
    assert!(piped.status.success(), "{}", text(&piped.stderr));
    assert!(text(&piped.stdout).contains("pub fn jacobian"));
    // A scenario on standard input.
    let scenario = std::fs::read(repo_path("scenarios/agebot-arm.yaml")).unwrap();
    let dir = std::env::temp_dir().join(format!("agebot-stdin-{}", std::process::id()));
    let dir_s = dir.to_str().unwrap();
    let out = with_stdin(
        &[
            "simulate",
            "robots/agebot.yaml",
            "-",
            "--out",
            dir_s,
            "--json",
        ],
        &scenario,
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("\"scenario\""),
        "{}",
        text(&out.stdout)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_invalid_description_on_standard_input_is_located_in_it() {
    let out = with_stdin(&["check", "-"], b"name: r\nserail: []\n");
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("--> <stdin>:2:1"), "{stderr}");
    assert!(stderr.contains("did you mean `serial`?"), "{stderr}");
}

#[test]
fn standard_input_is_read_once() {
    let out = with_stdin(&["compare", "-", "-"], &agebot_yaml());
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("standard input (`-`) can be read once"),
        "{stderr}"
    );
}

/// A reader that goes away before reading (`agebot codegen FILE | head -1`) ends the command
/// quietly: no panic (which `print!` gives on a closed pipe), exit status 0. The generated
/// code of the AGEBOT file is far larger than a pipe's buffer, so the write meets the closed
/// pipe.
#[test]
fn a_reader_that_closes_the_pipe_early_is_not_a_panic() {
    let mut checked = 0;
    for args in [
        ["codegen", "robots/agebot.yaml"],
        ["check", "robots/agebot.yaml"],
    ] {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_agebot"))
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "agebot {args:?}: {err}");
        assert!(
            out.status.success(),
            "agebot {args:?}: {:?} {err}",
            out.status
        );
        checked += 1;
    }
    assert_eq!(checked, 2);
}
