//! A sweep's rows as `designs.csv` writes them: the design's index, its parameters, its status,
//! its objectives and constraint margins, the reason it failed. One definition for the command
//! line's files and for the Python package's chunks (docs/distributed-sweeps.md), so that a
//! sweep split into chunks gives the same rows, character for character.

use super::{Outcome, Sweep};

/// The status of a design: `feasible`, `infeasible` (a constraint violated) or `failed`.
#[must_use]
pub fn status(outcome: &Outcome) -> &'static str {
    match outcome {
        _ if outcome.feasible() => "feasible",
        Outcome::Evaluated { .. } => "infeasible",
        Outcome::Failed(_) => "failed",
    }
}

/// The header of `designs.csv`: `design`, the parameters' names, `status`, the objectives'
/// names, `margin:NAME` per constraint, `reason`.
#[must_use]
pub fn header(sweep: &Sweep) -> Vec<String> {
    let mut header = vec!["design".to_string()];
    header.extend(sweep.parameters.iter().map(|p| p.name.clone()));
    header.push("status".into());
    header.extend(sweep.objectives.iter().map(|o| o.name.clone()));
    header.extend(
        sweep
            .constraints
            .iter()
            .map(|c| format!("margin:{}", c.name)),
    );
    header.push("reason".into());
    header
}

/// Design `index`'s row (its `outcome`), the fields of [`header`]: numbers in Rust's shortest
/// round-trip form (`{:?}`, full precision); a failed design's objectives and margins empty
/// and its reason last.
///
/// # Panics
/// Never for an `index` below `sweep.designs.len()`; an index past it is a caller's bug.
#[must_use]
pub fn row(sweep: &Sweep, index: usize, outcome: &Outcome) -> Vec<String> {
    let mut record = vec![index.to_string()];
    record.extend(sweep.designs[index].iter().map(|v| format!("{v:?}")));
    record.push(status(outcome).into());
    match outcome {
        Outcome::Evaluated {
            objectives,
            margins,
        } => {
            record.extend(objectives.iter().chain(margins).map(|v| format!("{v:?}")));
            record.push(String::new());
        }
        Outcome::Failed(reason) => {
            record.extend(std::iter::repeat_n(
                String::new(),
                sweep.objectives.len() + sweep.constraints.len(),
            ));
            record.push(reason.clone());
        }
    }
    record
}
