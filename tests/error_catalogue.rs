//! `docs/errors.md` covers every error the tool can report (issue 8).
//!
//! - every variant of `KinematicsError` (the list is read from `runtime/error.rs`, so a new
//!   variant fails here until it is documented) with its exact message for an example;
//! - every diagnostic message of the validator: the message arguments of `Diagnostic::new` and
//!   `reject` in `agebot-model/src/model/`, `scenario/`, `sweep/` and `comparison/` (and of the URDF importer,
//!   `urdf/import/`) are read
//!   from the source, and each of their fixed fragments must appear in the catalogue;
//! - every request error of the command line (`Failure::Request(format!(...))` in `src/`);
//! - the parser's messages, one example input each, with the exact first line printed.

mod common;

use agebot_model::model::Robot;
use agebot_model::runtime::KinematicsError;
use common::repo_path;
use std::path::Path;

fn catalogue() -> String {
    std::fs::read_to_string(repo_path("docs/errors.md")).expect("docs/errors.md")
}

/// One example of each variant (exhaustive: a new variant does not compile until it is here).
fn example(name: &str) -> KinematicsError {
    let e = match name {
        "Unreachable" => KinematicsError::Unreachable {
            reason: "the wrist point (joint 4 axis) is 2.900000 m from joint 2, joints 2-3 reach 0.230000 to 1.110000 m".into(),
            margin: 1.79,
        },
        "Singular" => KinematicsError::Singular { condition: f64::INFINITY },
        "NoConvergence" => KinematicsError::NoConvergence {
            reason: "the loop-closure residual stopped decreasing (no assembly near the seed, or none for these actuator positions)".into(),
            iterations: 8,
            residual: 16.59,
        },
        "Unsupported" => KinematicsError::Unsupported {
            reason: "generated code's numeric IGM gives the solution nearest the seed (`igm`); every solution: use the interpreted backend".into(),
        },
        "ChainUnreachable" => KinematicsError::ChainUnreachable {
            chain: "left".into(),
            reason: "the point is 7.142129 m from joint 1, the links reach 0.050000 to 0.550000 m".into(),
            margin: 6.592129,
        },
        "ChainSingular" => KinematicsError::ChainSingular {
            chain: "left".into(),
            condition: f64::INFINITY,
        },
        "NonFinite" => KinematicsError::NonFinite { name: "x".into() },
        "MassMatrixSingular" => KinematicsError::MassMatrixSingular {
            joint: 1,
            ratio: 0.0,
        },
        "OtherWorkingMode" => KinematicsError::OtherWorkingMode {
            chains: "`right`".into(),
        },
        "InputLength" => KinematicsError::InputLength {
            name: "q".into(),
            expected: 4,
            found: 3,
        },
        other => panic!("no example for `{other}`"),
    };
    // Every variant by name (the enum is `#[non_exhaustive]`, so outside its crate the compiler
    // no longer checks this match: `declared_variants` below counts them from the source).
    match &e {
        KinematicsError::Unreachable { .. }
        | KinematicsError::Singular { .. }
        | KinematicsError::NoConvergence { .. }
        | KinematicsError::Unsupported { .. }
        | KinematicsError::ChainUnreachable { .. }
        | KinematicsError::ChainSingular { .. }
        | KinematicsError::NonFinite { .. }
        | KinematicsError::MassMatrixSingular { .. }
        | KinematicsError::OtherWorkingMode { .. }
        | KinematicsError::InputLength { .. } => e,
        other => panic!("a variant without an example: {other:?}"),
    }
}

/// The variant names declared in `runtime/error.rs`.
fn declared_variants() -> Vec<String> {
    let src = std::fs::read_to_string(repo_path("agebot-model/src/runtime/error.rs")).unwrap();
    let body = &src[src.find("pub enum KinematicsError").expect("the enum")..];
    let body = &body[..body.find("\n}").unwrap()];
    body.lines()
        .filter_map(|l| l.strip_prefix("    "))
        .filter(|l| l.starts_with(|c: char| c.is_ascii_uppercase()))
        .filter_map(|l| l.split([' ', '{', ',']).next())
        .map(str::to_string)
        .collect()
}

#[test]
fn every_kinematics_error_variant_is_catalogued_with_its_exact_message() {
    let doc = catalogue();
    let variants = declared_variants();
    assert_eq!(
        variants.len(),
        10,
        "{variants:?}: update this test and docs/errors.md"
    );
    for v in &variants {
        assert!(
            doc.contains(&format!("### `KinematicsError::{v}`")),
            "no section for `{v}`"
        );
        let message = example(v).to_string();
        assert!(
            doc.contains(&message),
            "the message of `{v}` is not in docs/errors.md:\n{message}"
        );
    }
}

/// The string literal arguments of every call `name(` in `src`, as (first literal of the
/// `arg`-th argument) — enough for `Diagnostic::new(path, "...")` / `format!("...")`.
fn call_literals(src: &str, name: &str, arg: Option<usize>) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = src;
    while let Some(i) = rest.find(name) {
        rest = &rest[i + name.len()..];
        let args = split_call(rest);
        let chosen = match arg {
            Some(k) => args.get(k),
            None => args.last(),
        };
        if let Some(lit) = chosen.and_then(|a| first_literal(a)) {
            out.push(lit);
        }
    }
    out
}

/// The top-level arguments of a call whose text starts after its `(`.
fn split_call(text: &str) -> Vec<String> {
    let (mut depth, mut in_str, mut escaped) = (0i32, false, false);
    let mut args = vec![String::new()];
    for c in text.chars() {
        if in_str {
            args.last_mut().unwrap().push(c);
            match c {
                '\\' if !escaped => escaped = true,
                '"' if !escaped => in_str = false,
                _ => escaped = false,
            }
            continue;
        }
        match c {
            '"' => in_str = true,
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' if depth == 0 => break,
            ')' | ']' | '}' => depth -= 1,
            ',' if depth == 0 => {
                args.push(String::new());
                continue;
            }
            _ => {}
        }
        args.last_mut().unwrap().push(c);
    }
    args
}

fn first_literal(arg: &str) -> Option<String> {
    let start = arg.find('"')? + 1;
    let end = start + arg[start..].find('"')?;
    // A `\` at the end of a source line continues the literal without the next indentation.
    let mut out = String::new();
    let mut lines = arg[start..end].split("\\\n");
    out.push_str(lines.next().unwrap_or(""));
    for l in lines {
        out.push_str(l.trim_start());
    }
    Some(out)
}

/// The fixed parts of a format string (`{...}` removed), trimmed of spaces and backticks.
fn fragments(template: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut current = String::new();
    let mut depth = 0;
    for c in template.chars() {
        match c {
            '{' => {
                depth += 1;
                out.push(std::mem::take(&mut current));
            }
            '}' if depth > 0 => depth -= 1,
            _ if depth == 0 => current.push(c),
            _ => {}
        }
    }
    out.push(current);
    out.into_iter()
        .map(|f| {
            f.trim_matches(|c: char| c == ' ' || c == '`' || c == ',')
                .to_string()
        })
        .filter(|f| f.chars().filter(char::is_ascii_alphabetic).count() >= 3)
        .collect()
}

fn rust_files(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(rust_files(&p));
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
    out.sort();
    out
}

fn assert_catalogued(templates: &[(String, String)], what: &str) {
    let doc = catalogue().replace("\n", " ").replace("\\|", "|");
    let missing: Vec<String> = templates
        .iter()
        .flat_map(|(file, t)| {
            fragments(t)
                .into_iter()
                .filter(|f| !doc.contains(f.as_str()))
                .map(move |f| format!("{file}: `{f}` (from \"{t}\")"))
        })
        .collect();
    assert!(
        missing.is_empty(),
        "{what} missing from docs/errors.md:\n{}",
        missing.join("\n")
    );
}

#[test]
fn every_validation_message_is_catalogued() {
    let mut templates = Vec::new();
    let files = [
        rust_files(&repo_path("agebot-model/src/model")),
        rust_files(&repo_path("agebot-model/src/scenario")),
        // Sweep files, their `optimise:` section included (docs/errors.md, "Sweep files").
        rust_files(&repo_path("agebot-model/src/sweep")),
        // Comparison files (docs/errors.md, "Comparison files").
        rust_files(&repo_path("agebot-model/src/comparison")),
    ];
    for file in files.iter().flatten() {
        let src = std::fs::read_to_string(file).unwrap();
        let name = file.file_name().unwrap().to_string_lossy().to_string();
        for t in call_literals(&src, "Diagnostic::new(", Some(1)) {
            templates.push((name.clone(), t));
        }
        for t in call_literals(&src, "reject(", None) {
            templates.push((name.clone(), t));
        }
    }
    // The URDF importer's messages (`urdf/import/`): its diagnostics and its command-line
    // choices (`request(tree, flag, link, message)`).
    for file in rust_files(&repo_path("agebot-model/src/urdf/import")) {
        let src = std::fs::read_to_string(&file).unwrap();
        let name = file.file_name().unwrap().to_string_lossy().to_string();
        if name == "tests.rs" {
            continue;
        }
        for t in call_literals(&src, "Diagnostic::new(", Some(1)) {
            templates.push((name.clone(), t));
        }
        for t in call_literals(&src, "request(", Some(3)) {
            templates.push((name.clone(), t));
        }
    }
    assert!(
        templates.len() > 40,
        "the extraction broke: {} {templates:?}",
        templates.len()
    );
    assert_catalogued(&templates, "validation messages");
}

#[test]
fn every_command_line_request_error_is_catalogued() {
    let mut templates = Vec::new();
    for file in rust_files(&repo_path("src")) {
        let src = std::fs::read_to_string(&file).unwrap();
        let name = file.file_name().unwrap().to_string_lossy().to_string();
        for t in call_literals(&src, "Failure::Request(format!(", Some(0)) {
            templates.push((name.clone(), t));
        }
    }
    // The request errors `agebot eval` reports through the library's facade (which the
    // Python package reports alike).
    for file in rust_files(&repo_path("agebot-model/src/facade")) {
        let src = std::fs::read_to_string(&file).unwrap();
        let name = file.file_name().unwrap().to_string_lossy().to_string();
        for call in ["request(format!(", "Err(format!("] {
            for t in call_literals(&src, call, Some(0)) {
                templates.push((name.clone(), t));
            }
        }
    }
    assert!(templates.len() > 20, "the extraction broke: {templates:?}");
    assert_catalogued(&templates, "command-line errors");
}

/// The parser's errors: each example input of the catalogue gives exactly the message shown.
#[test]
fn the_parser_and_file_examples_give_the_catalogued_messages() {
    let doc = catalogue();
    let joint =
        "name: r\nserial:\n  - name: arm\n    gravity: [0, 0, -9.81]\n    joints:\n      - ";
    let chain = "name: r\nparallel:\n  - name: w\n    gravity: [0, 0, -9.81]\n    platform: {motion: planar}\n    chains:\n      - ";
    let deep = format!("name: r\nserial: {}{}\n", "[".repeat(300), "]".repeat(300));
    let cases: Vec<(String, &str)> = vec![
        (String::new(), "unexpected end of input"),
        ("name: [r\n".into(), "expected a string"),
        (
            "name: r\nserial:\n\t- name: arm\n".into(),
            "tabs disallowed within this context (block indentation)",
        ),
        (
            format!("{joint}name: q1\n        link: {{mass: 1}}\n          type: revolute\n"),
            "while parsing a block mapping, did not find expected key",
        ),
        ("[1, 2]\n".into(), "expected a mapping"),
        ("name: r\nserial: arm\n".into(), "expected a list"),
        (
            "name: r\nserail: []\n".into(),
            "unknown field `serail`, expected one of name, description, serial, parallel, mounts, task",
        ),
        (
            "name: r\nserial:\n  - name: arm\n    joints: []\n".into(),
            "missing field `gravity`",
        ),
        ("name: r\nname: s\n".into(), "duplicate key `name`"),
        (
            format!("{joint}{{name: q1, type: revolut}}\n"),
            "unknown variant `revolut`, expected one of revolute, prismatic",
        ),
        (
            format!("{joint}{{name: q1, type: revolute, a: 0.44m}}\n"),
            "expected a number or an angle like `90deg`, found `0.44m` (lengths are plain numbers in metres)",
        ),
        (
            format!("{joint}{{name: q1, type: revolute, link: {{mass: heavy}}}}\n"),
            "expected a number",
        ),
        (
            format!(
                "{chain}{{name: c, repeat: {{count: -1, frames: parallel}}, base: [0, 0, 0], attach: [0, 0, 0], actuated: [q], joints: []}}\n"
            ),
            "expected a whole number from 0 to 4294967295",
        ),
        ("name: *nope\n".into(), "alias references unknown anchor"),
        (deep, "recursion limit exceeded"),
        (
            "---\nname: a\n---\nname: b\n".into(),
            "the file holds several YAML documents",
        ),
        ("name: \"r\n".into(), "unclosed quote"),
        ("name: r\u{0}\n".into(), "unexpected character: `\\u{0}'"),
        (
            format!("{joint}{{name: q1, type: revolute, a: .nan}}\n"),
            "`.nan` is not a finite number",
        ),
        (
            format!("{joint}{{name: q1, type: revolute, alpha: -90grad}}\n"),
            "expected a number or an angle like `90deg`, found `-90grad` (an angle: radians as a plain number, or with its unit: `90deg`, `90°`, `1.5708rad`)",
        ),
    ];
    for (input, message) in &cases {
        let e = Robot::from_str("robot.yaml", input)
            .expect_err("rejected")
            .to_string();
        let got = e.lines().next().unwrap();
        assert_eq!(got, format!("error: {message}"), "{input:?}");
        assert!(doc.contains(message), "not in docs/errors.md: {message}");
    }
}
