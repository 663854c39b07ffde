//! Where `agebot optimise` starts: the best feasible designs of the sweep that ran in `--out`
//! (its `designs.csv`), or the base description when none ran there (or none was feasible).

use crate::report::Failure;
use agebot_model::sweep::{Optimise, Sweep, bounds};
use std::path::Path;

/// A start: where it comes from (`design 4`, `base`) and its parameter values.
#[derive(Clone, Debug)]
pub struct Start {
    /// For the output: `design N` (a row of designs.csv) or `base`.
    pub from: String,
    /// The parameter values, in the sweep's order.
    pub values: Vec<f64>,
}

/// The starts, and a sentence saying where they come from.
///
/// # Errors
/// A `designs.csv` that cannot be read or is not this sweep's (a column missing).
pub fn choose(sweep: &Sweep, plan: &Optimise, out: &Path) -> Result<(Vec<Start>, String), Failure> {
    let file = out.join("designs.csv");
    if !file.exists() {
        return Ok((
            vec![base(sweep)],
            format!(
                "no sweep in `{}` (no designs.csv): starting from the base description",
                out.display()
            ),
        ));
    }
    let bad = |what: String| {
        Failure::Request(format!(
            "cannot take the starts from `{}`: {what}; run `agebot sweep` with this sweep file and --out there first, or choose another --out",
            file.display()
        ))
    };
    let mut reader = csv::Reader::from_path(&file).map_err(|e| bad(e.to_string()))?;
    let head: Vec<String> = reader
        .headers()
        .map_err(|e| bad(e.to_string()))?
        .iter()
        .map(str::to_string)
        .collect();
    let column = |name: &str| {
        head.iter().position(|h| h == name).ok_or_else(|| {
            bad(format!(
                "it has no column `{name}`, so it is another sweep's"
            ))
        })
    };
    let params = sweep
        .parameters
        .iter()
        .map(|p| column(&p.name))
        .collect::<Result<Vec<_>, _>>()?;
    let objectives = sweep
        .objectives
        .iter()
        .map(|o| column(&o.name))
        .collect::<Result<Vec<_>, _>>()?;
    let (design, status) = (column("design")?, column("status")?);
    let mut ranked: Vec<(f64, Start)> = Vec::new();
    for (line, record) in reader.records().enumerate() {
        let record = record.map_err(|e| bad(e.to_string()))?;
        if record.get(status) != Some("feasible") {
            continue;
        }
        let number = |k: usize| -> Result<f64, Failure> {
            record
                .get(k)
                .and_then(|v| v.parse::<f64>().ok())
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(format!("row {} column {} is not a number", line + 2, k + 1)))
        };
        let values = params
            .iter()
            .map(|&k| number(k))
            .collect::<Result<Vec<_>, _>>()?;
        let figures = objectives
            .iter()
            .map(|&k| number(k))
            .collect::<Result<Vec<_>, _>>()?;
        ranked.push((
            plan.cost(&sweep.objectives, &figures),
            Start {
                from: format!("design {}", record.get(design).unwrap_or("?")),
                values,
            },
        ));
    }
    if ranked.is_empty() {
        return Ok((
            vec![base(sweep)],
            format!(
                "`{}` has no feasible design: starting from the base description",
                file.display()
            ),
        ));
    }
    // A stable sort: equal costs keep the sweep's order.
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    let n = ranked.len().min(plan.starts as usize);
    let note = format!(
        "starting from the {n} best feasible design(s) of `{}` (by the weighted sum)",
        file.display()
    );
    Ok((ranked.into_iter().take(n).map(|(_, s)| s).collect(), note))
}

/// The base description's values of the parameters, clamped into their ranges; a parameter
/// whose path names no number of the base (a field left out) starts at its range's middle.
fn base(sweep: &Sweep) -> Start {
    let values = sweep
        .parameters
        .iter()
        .map(|p| {
            let (lo, hi) = bounds(p);
            p.path
                .get(&sweep.tree)
                .map_or(0.5 * (lo + hi), |v| v.clamp(lo, hi))
        })
        .collect();
    Start {
        from: "base".into(),
        values,
    }
}
