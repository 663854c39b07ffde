//! The sweep's journal (`journal.jsonl` in the output directory): every design's outcome is
//! appended as it finishes, so an interrupted sweep keeps its work and `--resume` goes on
//! from it. The first line names the sweep by a fingerprint of its files; each further line
//! is one design, its numbers written in Rust's shortest round-trip form (as strings, so
//! that an infinite or NaN figure survives too), so a resumed sweep writes the same files
//! as an uninterrupted one.

use crate::report::Failure;
use agebot_model::sweep::{Outcome, Sweep};
use serde_json::{Value, json};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The journal's file name in the output directory.
pub const FILE: &str = "journal.jsonl";

/// The format of the journal's lines.
const VERSION: u64 = 1;

/// An open journal, appended to by the worker threads.
pub struct Journal {
    path: PathBuf,
    file: Mutex<std::fs::File>,
}

/// The FNV-1a hash of the sweep's inputs: the sweep file, the base robot and the scenarios,
/// in that order. A changed input gives another fingerprint, and `--resume` refuses the
/// journal rather than mix two sweeps.
pub fn fingerprint(sweep_file: &Path, sweep: &Sweep) -> Result<String, Failure> {
    let read = |p: &Path| {
        std::fs::read(p)
            .map_err(|e| Failure::Request(format!("cannot read `{}`: {e}", p.display())))
    };
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut feed = |bytes: &[u8]| {
        for &b in bytes.iter().chain(&[0xff]) {
            hash ^= u64::from(b);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    feed(&read(sweep_file)?);
    feed(&read(&sweep.robot_file)?);
    for (_, text) in &sweep.scenarios {
        feed(text.as_bytes());
    }
    Ok(format!("{hash:016x}"))
}

fn numbers(values: &[f64]) -> Value {
    Value::Array(
        values
            .iter()
            .map(|v| Value::from(format!("{v:?}")))
            .collect(),
    )
}

fn parse_numbers(v: &Value) -> Option<Vec<f64>> {
    v.as_array()?
        .iter()
        .map(|x| x.as_str()?.parse().ok())
        .collect()
}

impl Journal {
    /// A new journal in `dir` (an older one is replaced).
    ///
    /// # Errors
    /// The file cannot be written.
    pub fn start(dir: &Path, fingerprint: &str, designs: usize) -> Result<Self, Failure> {
        let path = dir.join(FILE);
        let file = std::fs::File::create(&path)
            .map_err(|e| Failure::Request(format!("cannot write `{}`: {e}", path.display())))?;
        let journal = Self {
            path,
            file: Mutex::new(file),
        };
        journal.append(&json!({
            "agebot_sweep_journal": VERSION,
            "fingerprint": fingerprint,
            "designs": designs,
        }))?;
        Ok(journal)
    }

    /// The journal in `dir`, reopened for appending, with the outcomes it holds (by design
    /// index). A last line cut short by the interruption is dropped (and said so).
    ///
    /// # Errors
    /// No journal, a journal of another sweep (its fingerprint or design count differs), or a
    /// line that is not a design of this sweep.
    pub fn resume(
        dir: &Path,
        fingerprint: &str,
        sweep: &Sweep,
    ) -> Result<(Self, Vec<Option<Outcome>>), Failure> {
        let path = dir.join(FILE);
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(&path).map_err(|e| {
            Failure::Request(format!(
                "cannot resume: `{shown}` cannot be read ({e}); run without --resume to start the sweep"
            ))
        })?;
        let mut lines: Vec<&str> = text.lines().collect();
        // A line is complete when its newline was written.
        if !text.ends_with('\n') && lines.pop().is_some() {
            eprintln!(
                "note: the journal's last line was cut short by the interruption; that design runs again"
            );
        }
        let header: Option<Value> = lines.first().and_then(|l| serde_json::from_str(l).ok());
        let ok = header.as_ref().is_some_and(|h| {
            h["agebot_sweep_journal"] == VERSION
                && h["fingerprint"] == fingerprint
                && h["designs"] == sweep.designs.len()
        });
        if !ok {
            return Err(Failure::Request(format!(
                "cannot resume: `{shown}` is the journal of another sweep (the sweep file, its robot or a scenario changed since); run without --resume to start again"
            )));
        }
        let mut outcomes = vec![None; sweep.designs.len()];
        for (n, line) in lines.iter().enumerate().skip(1) {
            let bad = |why: &str| {
                Failure::Request(format!(
                    "cannot resume: `{shown}` line {}: {why}; run without --resume to start again",
                    n + 1
                ))
            };
            let v: Value = serde_json::from_str(line).map_err(|e| bad(&e.to_string()))?;
            let i = v["design"]
                .as_u64()
                .and_then(|i| usize::try_from(i).ok())
                .filter(|&i| i < sweep.designs.len())
                .ok_or_else(|| bad("no design of this sweep"))?;
            let values = parse_numbers(&v["values"]).ok_or_else(|| bad("no parameter values"))?;
            if values != sweep.designs[i] {
                return Err(bad(&format!(
                    "design {i}'s parameters differ from the sweep's"
                )));
            }
            let outcome = match v["status"].as_str() {
                Some("evaluated") => Outcome::Evaluated {
                    objectives: parse_numbers(&v["objectives"])
                        .filter(|o| o.len() == sweep.objectives.len())
                        .ok_or_else(|| bad("objectives missing"))?,
                    margins: parse_numbers(&v["margins"])
                        .filter(|m| m.len() == sweep.constraints.len())
                        .ok_or_else(|| bad("margins missing"))?,
                },
                Some("failed") => Outcome::Failed(
                    v["reason"]
                        .as_str()
                        .ok_or_else(|| bad("a failed design without its reason"))?
                        .to_string(),
                ),
                _ => return Err(bad("no status")),
            };
            outcomes[i] = Some(outcome);
        }
        let file = std::fs::OpenOptions::new()
            .append(true)
            .open(&path)
            .map_err(|e| Failure::Request(format!("cannot write `{shown}`: {e}")))?;
        // A cut line is dropped from the file too, so the journal stays whole lines.
        let whole = text.rfind('\n').map_or(0, |n| n + 1);
        file.set_len(whole as u64)
            .map_err(|e| Failure::Request(format!("cannot write `{shown}`: {e}")))?;
        let journal = Self {
            path,
            file: Mutex::new(file),
        };
        Ok((journal, outcomes))
    }

    /// Appends design `i`'s outcome.
    ///
    /// # Errors
    /// The file cannot be written.
    pub fn record(&self, i: usize, values: &[f64], outcome: &Outcome) -> Result<(), Failure> {
        let line = match outcome {
            Outcome::Evaluated {
                objectives,
                margins,
            } => json!({
                "design": i,
                "values": numbers(values),
                "status": "evaluated",
                "objectives": numbers(objectives),
                "margins": numbers(margins),
            }),
            Outcome::Failed(reason) => json!({
                "design": i,
                "values": numbers(values),
                "status": "failed",
                "reason": reason,
            }),
        };
        self.append(&line)
    }

    fn append(&self, v: &Value) -> Result<(), Failure> {
        let mut line = v.to_string();
        line.push('\n');
        self.write_raw(line.as_bytes())
    }

    /// One write per line, so an interruption leaves whole lines and at most one cut one.
    fn write_raw(&self, bytes: &[u8]) -> Result<(), Failure> {
        let mut file = self
            .file
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        file.write_all(bytes)
            .map_err(|e| Failure::Request(format!("cannot write `{}`: {e}", self.path.display())))
    }
}
