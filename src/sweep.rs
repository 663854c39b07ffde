//! `agebot sweep`: every design of a sweep file evaluated (in parallel), written as
//! `designs.csv`, `pareto.csv` and `summary.md`, the Pareto designs' descriptions beside them.

use crate::cli::SweepArgs;
use crate::report::Failure;
use agebot_model::sweep::{Outcome, Sweep, front, rows as sweep_rows, status};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::Path;

mod figures;
mod journal;

pub fn run(args: &SweepArgs) -> Result<(), Failure> {
    let sweep = Sweep::from_path(&args.file)?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| Failure::Request(format!("cannot create `{}`: {e}", args.out.display())))?;
    let fingerprint = journal::fingerprint(&args.file, &sweep)?;
    let (journal, mut done) = if args.resume {
        journal::Journal::resume(&args.out, &fingerprint, &sweep)?
    } else {
        let journal = journal::Journal::start(&args.out, &fingerprint, sweep.designs.len())?;
        (journal, vec![None; sweep.designs.len()])
    };
    let todo: Vec<usize> = (0..done.len()).filter(|&i| done[i].is_none()).collect();
    if args.resume {
        eprintln!(
            "resuming: {} of {} designs from `{}`, {} to run",
            done.len() - todo.len(),
            done.len(),
            args.out.join(journal::FILE).display(),
            todo.len()
        );
    }
    let bar = progress_bar("designs", todo.len() as u64);
    let pool = worker_pool(args.jobs)?;
    // Each outcome goes to the journal as it comes, whatever finishes first; the files below
    // are written in the sweep's order.
    let fresh: Vec<(usize, Outcome)> = pool.install(|| {
        todo.par_iter()
            .map(|&i| {
                let o = sweep.evaluate(&sweep.designs[i]);
                journal.record(i, &sweep.designs[i], &o)?;
                bar.inc(1);
                Ok((i, o))
            })
            .collect::<Result<_, Failure>>()
    })?;
    bar.finish_and_clear();
    for (i, o) in fresh {
        done[i] = Some(o);
    }
    let outcomes: Vec<Outcome> = done.into_iter().flatten().collect();
    let feasible: Vec<usize> = (0..outcomes.len())
        .filter(|&i| outcomes[i].feasible())
        .collect();
    let table: Vec<Vec<f64>> = feasible
        .iter()
        .map(|&i| match &outcomes[i] {
            Outcome::Evaluated { objectives, .. } => sweep.minimised(objectives),
            Outcome::Failed(_) => unreachable!("feasible designs were evaluated"),
        })
        .collect();
    let pareto: Vec<usize> = front(&table).into_iter().map(|k| feasible[k]).collect();
    let write = |name: &str, text: String| -> Result<(), Failure> {
        let path = args.out.join(name);
        std::fs::write(&path, text)
            .map_err(|e| Failure::Request(format!("cannot write `{}`: {e}", path.display())))
    };
    let all: Vec<usize> = (0..outcomes.len()).collect();
    write("designs.csv", csv(&sweep, &outcomes, &all)?)?;
    write("pareto.csv", csv(&sweep, &outcomes, &pareto)?)?;
    write(
        "summary.md",
        summary(&sweep, &outcomes, &pareto, &args.file),
    )?;
    figures::write(&sweep, &outcomes, &pareto, &args.out)?;
    write(
        "summary.html",
        figures::html(&summary(&sweep, &outcomes, &pareto, &args.file), &sweep),
    )?;
    let dir = args.out.join("pareto");
    std::fs::create_dir_all(&dir)
        .map_err(|e| Failure::Request(format!("cannot create `{}`: {e}", dir.display())))?;
    for &i in &pareto {
        let text = sweep
            .design_text(&sweep.designs[i])
            .map_err(Failure::Rejected)?;
        write(&format!("pareto/design-{i}.yaml"), text)?;
    }
    crate::report::stdout(&summary(&sweep, &outcomes, &pareto, &args.file))
}

/// A progress bar of `len` steps named `what`, with the time elapsed and left (sweep and
/// optimise).
pub(crate) fn progress_bar(what: &str, len: u64) -> ProgressBar {
    let bar = ProgressBar::new(len);
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{what} [{{bar:30}}] {{pos}}/{{len}}, {{elapsed}} elapsed, about {{eta}} left"
        ))
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar
}

/// The worker threads of `--jobs` (0 or none: one per core).
pub(crate) fn worker_pool(jobs: Option<usize>) -> Result<rayon::ThreadPool, Failure> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(|e| Failure::Request(format!("cannot start the worker threads: {e}")))
}

/// The rows `rows` of the sweep as CSV ([`sweep_rows`]: the Python package's chunks write the
/// same rows).
fn csv(sweep: &Sweep, outcomes: &[Outcome], rows: &[usize]) -> Result<String, Failure> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let error = |e: csv::Error| Failure::Request(format!("cannot write the CSV: {e}"));
    w.write_record(sweep_rows::header(sweep)).map_err(error)?;
    for &i in rows {
        w.write_record(sweep_rows::row(sweep, i, &outcomes[i]))
            .map_err(error)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| Failure::Request(format!("cannot write the CSV: {e}")))?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

fn summary(sweep: &Sweep, outcomes: &[Outcome], pareto: &[usize], file: &Path) -> String {
    let count = |s: &str| outcomes.iter().filter(|o| status(o) == s).count();
    let mut m = format!(
        "# Sweep `{}`\n\nBase robot `{}`, {} scenario(s), {} designs: {} feasible, {} infeasible (a constraint violated), {} failed (invalid, unreachable or singular; the reason is in designs.csv).\n\n",
        file.display(),
        sweep.robot_file.display(),
        sweep.scenarios.len(),
        outcomes.len(),
        count("feasible"),
        count("infeasible"),
        count("failed"),
    );
    let _ = writeln!(
        m,
        "## Pareto front ({} designs, over every objective)\n",
        pareto.len()
    );
    let mut head = vec!["design".to_string()];
    head.extend(sweep.parameters.iter().map(|p| p.name.clone()));
    head.extend(sweep.objectives.iter().map(|o| {
        format!(
            "{} ({})",
            o.name,
            if o.goal == agebot_model::sweep::Goal::Max {
                "max"
            } else {
                "min"
            }
        )
    }));
    let _ = writeln!(m, "| {} |", head.join(" | "));
    let _ = writeln!(m, "|{}", "---|".repeat(head.len()));
    for &i in pareto {
        let mut row = vec![i.to_string()];
        row.extend(sweep.designs[i].iter().map(|v| format!("{v:.6}")));
        if let Outcome::Evaluated { objectives, .. } = &outcomes[i] {
            row.extend(objectives.iter().map(|v| format!("{v:.6e}")));
        }
        let _ = writeln!(m, "| {} |", row.join(" | "));
    }
    m.push_str("\nEach Pareto design's description is in `pareto/design-N.yaml` (`agebot check` reads it).\n");
    m
}
