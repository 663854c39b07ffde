//! `agebot optimise`: the best feasible designs of a sweep (or its base) refined by
//! Nelder-Mead on the weighted sum of the sweep file's `optimise:` section; the best feasible
//! design found is written as `optimised.yaml`, with every start and its optimum in
//! `optimised.csv` and `optimised.md`.

use crate::cli::OptimiseArgs;
use crate::report::Failure;
use agebot_model::sweep::{Optimise, Outcome, Sweep, status};
use rayon::prelude::*;
use search::{Refined, Tried};
use std::fmt::Write as _;

mod search;
mod starts;

pub fn run(args: &OptimiseArgs) -> Result<(), Failure> {
    let sweep = Sweep::from_path(&args.file)?;
    let Some(plan) = sweep.optimise.clone() else {
        return Err(Failure::Request(format!(
            "`{}` has no `optimise:` section: say what to minimise there (docs/sweep-format.md, section Optimising)",
            args.file.display()
        )));
    };
    std::fs::create_dir_all(&args.out)
        .map_err(|e| Failure::Request(format!("cannot create `{}`: {e}", args.out.display())))?;
    let (starts, note) = starts::choose(&sweep, &plan, &args.out)?;
    eprintln!("{note}");
    let bar = crate::sweep::progress_bar(
        "iterations",
        starts.len() as u64 * u64::from(plan.iterations),
    );
    let pool = crate::sweep::worker_pool(args.jobs)?;
    let runs: Vec<Refined> = pool
        .install(|| {
            starts
                .par_iter()
                .map(|s| search::refine(&sweep, &plan, &s.values, &bar))
                .collect::<Result<_, String>>()
        })
        .map_err(|e| Failure::Request(format!("the optimiser stopped: {e}")))?;
    bar.finish_and_clear();
    let from: Vec<&str> = starts.iter().map(|s| s.from.as_str()).collect();
    let write = |name: &str, text: String| -> Result<(), Failure> {
        let path = args.out.join(name);
        std::fs::write(&path, text)
            .map_err(|e| Failure::Request(format!("cannot write `{}`: {e}", path.display())))
    };
    write("optimised.csv", table(&sweep, &from, &runs)?)?;
    // The best feasible optimum over the starts (the first of equals: deterministic).
    let best = runs
        .iter()
        .enumerate()
        .filter_map(|(k, r)| r.best.as_ref().map(|b| (k, b)))
        .min_by(|a, b| cost(a.1).total_cmp(&cost(b.1)));
    let report = summary(&sweep, &plan, &note, &from, &runs, best.map(|(k, _)| k));
    write("optimised.md", report.clone())?;
    let Some((_, best)) = best else {
        let _ = std::fs::remove_file(args.out.join("optimised.yaml"));
        eprint!("{report}");
        return Err(Failure::Request(format!(
            "no feasible design found from {} start(s); the least violated designs are in `{}`: loosen the constraints, widen the ranges or raise `iterations`",
            runs.len(),
            args.out.join("optimised.csv").display()
        )));
    };
    let text = sweep.design_text(&best.values).map_err(Failure::Rejected)?;
    write("optimised.yaml", text)?;
    crate::report::stdout(&report)
}

fn cost(t: &Tried) -> f64 {
    t.cost.unwrap_or(f64::INFINITY)
}

/// `optimised.csv`: per start a `start` row and an `optimum` row (the best feasible design
/// from it, or the least violated one when none was feasible): parameters, status,
/// objectives, margins, the weighted sum, the evaluations, the reason a design failed.
fn table(sweep: &Sweep, from: &[&str], runs: &[Refined]) -> Result<String, Failure> {
    let error = |e: csv::Error| Failure::Request(format!("cannot write the CSV: {e}"));
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["run".to_string(), "row".into(), "from".into()];
    header.extend(sweep.parameters.iter().map(|p| p.name.clone()));
    header.push("status".into());
    header.extend(sweep.objectives.iter().map(|o| o.name.clone()));
    header.extend(
        sweep
            .constraints
            .iter()
            .map(|c| format!("margin:{}", c.name)),
    );
    header.extend(["weighted_sum".into(), "evaluations".into(), "reason".into()]);
    w.write_record(&header).map_err(error)?;
    for (k, r) in runs.iter().enumerate() {
        let optimum = r.best.as_ref().or(r.least_violated.as_ref());
        for (row, t) in [("start", Some(&r.start)), ("optimum", optimum)] {
            let Some(t) = t else { continue };
            let mut record = vec![k.to_string(), row.to_string(), from[k].to_string()];
            record.extend(t.values.iter().map(|v| format!("{v:?}")));
            record.push(status(&t.outcome).into());
            let blank = sweep.objectives.len() + sweep.constraints.len();
            match &t.outcome {
                Outcome::Evaluated {
                    objectives,
                    margins,
                } => {
                    record.extend(objectives.iter().chain(margins).map(|v| format!("{v:?}")));
                }
                Outcome::Failed(_) => record.extend(std::iter::repeat_n(String::new(), blank)),
            }
            record.push(t.cost.map_or_else(String::new, |c| format!("{c:?}")));
            record.push(if row == "optimum" {
                r.evaluations.to_string()
            } else {
                String::new()
            });
            record.push(match &t.outcome {
                Outcome::Failed(reason) => reason.clone(),
                Outcome::Evaluated { .. } => String::new(),
            });
            w.write_record(&record).map_err(error)?;
        }
    }
    let bytes = w
        .into_inner()
        .map_err(|e| Failure::Request(format!("cannot write the CSV: {e}")))?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

fn summary(
    sweep: &Sweep,
    plan: &Optimise,
    note: &str,
    from: &[&str],
    runs: &[Refined],
    best: Option<usize>,
) -> String {
    let terms: Vec<String> = plan
        .terms
        .iter()
        .map(|&(k, w)| {
            let o = &sweep.objectives[k];
            let sign = if o.goal == agebot_model::sweep::Goal::Max {
                "-"
            } else {
                "+"
            };
            format!("{sign} {w} * {}", o.name)
        })
        .collect();
    let mut m = format!(
        "# Optimised design\n\nMinimised: {} (Nelder-Mead, at most {} iterations per start; infeasible designs rejected).\n{note}.\n\n",
        terms.join(" "),
        plan.iterations
    );
    let mut head = vec!["run".to_string(), "from".into(), "row".into()];
    head.extend(sweep.parameters.iter().map(|p| p.name.clone()));
    head.push("status".into());
    head.push("weighted sum".into());
    let _ = writeln!(m, "| {} |", head.join(" | "));
    let _ = writeln!(m, "|{}", "---|".repeat(head.len()));
    for (k, r) in runs.iter().enumerate() {
        let optimum = r.best.as_ref().or(r.least_violated.as_ref());
        for (row, t) in [("start", Some(&r.start)), ("optimum", optimum)] {
            let Some(t) = t else { continue };
            let mut cells = vec![k.to_string(), from[k].to_string(), row.to_string()];
            cells.extend(t.values.iter().map(|v| format!("{v:.6}")));
            cells.push(status(&t.outcome).into());
            cells.push(t.cost.map_or_else(|| "-".into(), |c| format!("{c:.6e}")));
            let _ = writeln!(m, "| {} |", cells.join(" | "));
        }
        let _ = writeln!(
            m,
            "|  |  | ({} iterations, {} designs evaluated) |",
            r.iterations, r.evaluations
        );
    }
    match best {
        Some(k) => {
            let b = runs[k]
                .best
                .as_ref()
                .expect("the best run has a feasible design");
            let _ = writeln!(m, "\nThe optimum (run {k}), written to `optimised.yaml`:\n");
            if let Outcome::Evaluated {
                objectives,
                margins,
            } = &b.outcome
            {
                for (o, v) in sweep.objectives.iter().zip(objectives) {
                    let _ = writeln!(m, "- {} = {v:.9e}", o.name);
                }
                for (c, v) in sweep.constraints.iter().zip(margins) {
                    let _ = writeln!(m, "- margin of {} = {v:.9e}", c.name);
                }
            }
        }
        None => {
            m.push_str("\nNo feasible design was found: nothing is written to `optimised.yaml`.\n")
        }
    }
    m
}
