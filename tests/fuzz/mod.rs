//! A structure-aware fuzzer of the YAML loader and the validator, on stable Rust.
//!
//! Inputs come from four sources, interleaved: the corpus of hostile inputs kept in
//! `tests/hostile/` (replayed first), tree mutations of the bundled descriptions
//! (`robots/*.yaml`, `tests/fixtures/*.yaml`: keys deleted, renamed, duplicated; values replaced
//! by extreme numbers, wrong types, deep or huge structures), line and byte mutations of their
//! text, and generated serial robots, themselves mutated. Big hostile inputs (alias bombs,
//! 100k-deep nesting, 16 MiB documents) are generated at run time. Every input goes through
//! [`check::check`]; a run counts executions and distinct outcome signatures (the coverage
//! figure) and collects findings (panics, unlocated errors, non-finite numbers, slow inputs).
//!
//! Deterministic for a seed: proptest's ChaCha generator drives every choice.

#![allow(dead_code, reason = "the bounded and the long run use different parts")]

pub mod check;
pub mod mutate;
pub mod tree;

use check::Finding;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};
use tree::Node;

/// A file of the repository.
pub fn repo(relative: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(relative)
}

/// An input slower than this is a finding (a hang guard, far above the need: inputs take
/// milliseconds, the biggest generated ones well under a second in release).
pub const SLOW: Duration = Duration::from_secs(20);

/// How long and from which seed to run.
#[derive(Clone, Debug)]
pub struct Budget {
    /// Stop after this long...
    pub time: Duration,
    /// ... or this many generated inputs, whichever comes first.
    pub executions: usize,
    /// The seed of every random choice.
    pub seed: u64,
    /// Where to write inputs that reach a new signature (the long run's corpus candidates).
    pub save: Option<PathBuf>,
}

/// What a run did.
#[derive(Debug, Default)]
pub struct Report {
    /// Inputs checked (corpus, generated big inputs, and mutations).
    pub executions: usize,
    /// Inputs that loaded as valid robots.
    pub valid: usize,
    /// Distinct outcome signatures, with how many inputs reached each.
    pub signatures: BTreeMap<String, usize>,
    /// The slowest input and its time.
    pub slowest: (Duration, String),
    /// What broke.
    pub findings: Vec<Finding>,
    /// Wall time.
    pub elapsed: Duration,
}

impl Report {
    fn record(&mut self, text: &str, save: Option<&Path>) {
        self.executions += 1;
        let start = Instant::now();
        *CURRENT
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner) =
            Some((start, text.chars().take(2000).collect()));
        if std::env::var_os("AGEBOT_FUZZ_VERBOSE").is_some() {
            let head: String = text.chars().take(60).collect();
            eprintln!(
                "fuzz: input {} ({} bytes): {head:?}",
                self.executions,
                text.len()
            );
        }
        let result = check::check(text);
        let took = start.elapsed();
        if std::env::var_os("AGEBOT_FUZZ_VERBOSE").is_some() {
            eprintln!("fuzz:   {took:?}");
        }
        if took > self.slowest.0 {
            self.slowest = (took, text.chars().take(200).collect());
        }
        if took > SLOW {
            self.findings.push(Finding {
                what: format!("slow: {took:?}"),
                input: text.chars().take(4000).collect(),
            });
        }
        match result {
            Ok(signatures) => {
                if signatures.contains("valid") {
                    self.valid += 1;
                }
                for s in signatures {
                    let count = self.signatures.entry(s.clone()).or_default();
                    *count += 1;
                    if *count == 1
                        && let Some(dir) = save
                        && text.len() < 8192
                    {
                        let name = format!("{:016x}.yaml", agebot_model::codegen::source_hash(&s));
                        let _ = std::fs::write(dir.join(name), text);
                    }
                }
            }
            Err(f) => self.findings.push(f),
        }
    }

    /// The figures, for the test log.
    pub fn summary(&self) -> String {
        let messages: BTreeSet<&str> = self
            .signatures
            .keys()
            .filter_map(|s| s.strip_prefix("invalid: "))
            .filter_map(|s| s.split(" @ ").next())
            .collect();
        let paths: BTreeSet<&str> = self
            .signatures
            .keys()
            .filter_map(|s| s.split(" @ ").nth(1))
            .collect();
        format!(
            "{} executions in {:.1?} ({:.0}/s), {} valid; {} distinct signatures: {} diagnostic kinds, {} field paths, {} numeric/codegen outcomes; slowest input {:.1?}; peak memory {}; {} findings",
            self.executions,
            self.elapsed,
            self.executions as f64 / self.elapsed.as_secs_f64().max(1e-9),
            self.valid,
            self.signatures.len(),
            messages.len(),
            paths.len(),
            self.signatures
                .keys()
                .filter(|s| s.starts_with("numeric") || s.starts_with("codegen"))
                .count(),
            self.slowest.0,
            peak_memory(),
            self.findings.len()
        )
    }
}

/// The input being checked, for the watchdog.
static CURRENT: Mutex<Option<(Instant, String)>> = Mutex::new(None);

/// Aborts the process, showing the input, if one input runs for more than `limit`: a hang
/// must fail loudly, not stall CI.
fn start_watchdog(limit: Duration) {
    std::thread::spawn(move || {
        loop {
            std::thread::sleep(Duration::from_millis(500));
            let current = CURRENT.lock().map(|c| c.clone()).unwrap_or(None);
            if let Some((start, input)) = current
                && start.elapsed() > limit
            {
                eprintln!("fuzz: an input ran for more than {limit:?} (a hang):\n{input}");
                std::process::abort();
            }
        }
    });
}

fn peak_memory() -> String {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .map(|l| l.trim_start_matches("VmHWM:").trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into())
}

/// Every file under `dir`, recursively, in name order.
pub fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The seed descriptions: the bundled robots and the test fixtures.
fn seed_texts() -> Vec<String> {
    ["robots", "tests/fixtures"]
        .iter()
        .flat_map(|d| files_under(&repo(d)))
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .filter_map(|p| std::fs::read_to_string(p).ok())
        .collect()
}

/// Big hostile inputs, made at run time rather than committed.
pub fn big_inputs() -> Vec<(&'static str, String)> {
    let mut bomb = String::from("a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n");
    for i in 1..10 {
        let prev = format!("*a{}", i - 1);
        bomb += &format!("a{i}: &a{i} [{}]\n", [prev.as_str(); 10].join(", "));
    }
    let robot = std::fs::read_to_string(repo("robots/agebot.yaml")).unwrap_or_default();
    let mut many_joints =
        String::from("name: r\nserial:\n  - name: arm\n    gravity: [0, 0, -9.81]\n    joints:\n");
    for i in 0..20_000 {
        many_joints += &format!("      - {{name: q{i}, type: revolute, a: 0.1}}\n");
    }
    vec![
        ("alias bomb (10^10 nodes)", bomb.clone() + "name: r\n"),
        ("alias bomb in a field", format!("{bomb}name: *a9\n")),
        (
            "deep flow nesting",
            format!("name: {}x{}\n", "[".repeat(100_000), "]".repeat(100_000)),
        ),
        (
            "deep block nesting",
            (0..2000)
                .map(|i| format!("{}- \n", " ".repeat(2 * i)))
                .collect(),
        ),
        (
            "16 MiB sequence",
            format!("name: r\nserial: [{}]\n", "0, ".repeat(5_600_000)),
        ),
        ("16 MiB scalar", format!("name: {}\n", "x".repeat(16 << 20))),
        (
            "200k keys",
            (0..200_000).map(|i| format!("k{i}: {i}\n")).collect(),
        ),
        ("20k joints", many_joints),
        ("robot repeated 10k times", robot.repeat(10_000)),
        ("10k documents", "---\nname: r\n".repeat(10_000)),
        (
            "10k aliases of one anchor",
            format!("x: &a 1\ny: [{}]\n", "*a, ".repeat(10_000)),
        ),
    ]
}

/// Runs the fuzzer: the corpus, the big inputs, then mutations until the budget is spent.
pub fn run(budget: &Budget) -> Report {
    let start = Instant::now();
    start_watchdog(Duration::from_secs(120));
    let previous_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {})); // panics are caught and reported as findings
    let mut report = Report::default();
    let save = budget.save.as_deref();
    if let Some(dir) = save {
        let _ = std::fs::create_dir_all(dir);
    }
    for path in files_under(&repo("tests/hostile")) {
        let bytes = std::fs::read(&path).unwrap_or_default();
        report.record(&String::from_utf8_lossy(&bytes), save);
    }
    for (_, text) in big_inputs() {
        report.record(&text, save);
    }
    let texts = seed_texts();
    let trees: Vec<Node> = texts
        .iter()
        .filter_map(|t| serde_saphyr::from_str::<serde_json::Value>(t).ok())
        .map(|v| Node::from_json(&v))
        .collect();
    let mut rng_seed = [0u8; 32];
    rng_seed[..8].copy_from_slice(&budget.seed.to_le_bytes());
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &rng_seed),
    );
    let strategy = (
        0..4usize,
        proptest::prelude::any::<usize>(),
        proptest::collection::vec(mutate::tree_mutation(), 1..4),
        proptest::collection::vec(mutate::text_mutation(), 1..4),
        proptest::prelude::any::<bool>(),
        mutate::serial_robot(),
    );
    let mut generated = 0;
    while generated < budget.executions && start.elapsed() < budget.time {
        let Ok(value) = strategy.new_tree(&mut runner) else {
            break;
        };
        let (source, pick, tree_ms, text_ms, flow, robot) = value.current();
        let render = |t: &Node| if flow { t.flow() } else { t.block() };
        let text = match source {
            0 => {
                let mut t = trees[pick % trees.len()].clone();
                tree_ms.iter().for_each(|m| mutate::apply(&mut t, m));
                render(&t)
            }
            1 => {
                let mut bytes = texts[pick % texts.len()].clone().into_bytes();
                text_ms
                    .iter()
                    .for_each(|m| mutate::apply_text(&mut bytes, m));
                String::from_utf8_lossy(&bytes).into_owned()
            }
            2 => {
                let mut t = robot;
                tree_ms[..pick % tree_ms.len()]
                    .iter()
                    .for_each(|m| mutate::apply(&mut t, m));
                render(&t)
            }
            _ => {
                let mut t = trees[pick % trees.len()].clone();
                mutate::apply(&mut t, &tree_ms[0]);
                let mut bytes = render(&t).into_bytes();
                text_ms
                    .iter()
                    .for_each(|m| mutate::apply_text(&mut bytes, m));
                String::from_utf8_lossy(&bytes).into_owned()
            }
        };
        report.record(&text, save);
        generated += 1;
    }
    *CURRENT
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner) = None;
    std::panic::set_hook(previous_hook);
    report.elapsed = start.elapsed();
    report
}
