//! The `optimise:` section of a sweep file (docs/sweep-format.md, `agebot optimise`): which
//! objectives make up the weighted sum to minimise, with what weights, and the optimiser's
//! budget; checked into [`Optimise`], plus the pieces of the optimisation that are plain
//! arithmetic (the scalar cost, the bounded transform of the parameters) so they are tested
//! here, away from the optimiser.

use super::{Goal, NamedObjective, Parameter, Values};
use crate::description::Spanned;
use crate::diagnostics::{Diagnostic, Diagnostics, at};
use serde::Deserialize;

/// The most iterations per start: a typo must not run for days.
pub const MAX_ITERATIONS: u32 = 100_000;
/// The most starts.
pub const MAX_STARTS: u32 = 1_000;

/// `optimise:` as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimiseDesc {
    /// The terms of the weighted sum: objectives of the sweep, each with a weight.
    pub objectives: Spanned<Vec<TermDesc>>,
    /// Nelder-Mead iterations per start (default 100).
    #[serde(default)]
    pub iterations: Option<Spanned<u32>>,
    /// How many of the sweep's best feasible designs to refine (default 1).
    #[serde(default)]
    pub starts: Option<Spanned<u32>>,
    /// The first simplex's size, as a fraction of each parameter's range (default 0.1).
    #[serde(default)]
    pub step: Option<Spanned<f64>>,
}

/// One term of the weighted sum.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TermDesc {
    /// An objective listed under the sweep's `objectives:`.
    pub name: Spanned<String>,
    /// Its weight, positive (default 1); the objective's goal gives the sign.
    #[serde(default)]
    pub weight: Option<Spanned<f64>>,
}

/// A checked `optimise:` section.
#[derive(Clone, Debug, PartialEq)]
pub struct Optimise {
    /// `(index into the sweep's objectives, weight)`.
    pub terms: Vec<(usize, f64)>,
    /// Nelder-Mead iterations per start.
    pub iterations: u32,
    /// How many starts.
    pub starts: u32,
    /// The first simplex's size, a fraction of each range.
    pub step: f64,
}

impl Optimise {
    /// The scalar to minimise for a design's objectives (in the sweep's order):
    /// `sum_k w_k s_k f_k`, with `s_k = +1` for an objective to minimise and `-1` for one to
    /// maximise (so a larger stiffness lowers the cost).
    #[must_use]
    pub fn cost(&self, objectives: &[NamedObjective], values: &[f64]) -> f64 {
        self.terms
            .iter()
            .map(|&(k, w)| {
                let sign = if objectives[k].goal == Goal::Max {
                    -1.0
                } else {
                    1.0
                };
                w * sign * values[k]
            })
            .sum()
    }
}

/// The interval a parameter may take: its `range`, or the span of its `values`.
#[must_use]
pub fn bounds(p: &Parameter) -> (f64, f64) {
    match &p.values {
        Values::Interval(lo, hi) => (*lo, *hi),
        Values::List(v) => v
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(*x), hi.max(*x))
            }),
    }
}

/// The bounded transform of MINUIT (F. James, M. Roos, Comput. Phys. Commun. 10, 1975; the
/// MINUIT manual's "parameter limits"): an unbounded `u` maps onto `[lo, hi]` as
/// `x = lo + (hi - lo) (sin u + 1) / 2`, so the optimiser searches all of R^n and every point
/// it tries is a design inside the ranges, with no flat region (as clamping would make).
#[must_use]
pub fn to_bounded(u: f64, (lo, hi): (f64, f64)) -> f64 {
    // `min`/`max` keep rounding from stepping a hair outside the range.
    (lo + (hi - lo) * (u.sin() + 1.0) / 2.0).clamp(lo, hi)
}

/// The inverse of [`to_bounded`] on `[-pi/2, pi/2]`: `u = asin(2 (x - lo) / (hi - lo) - 1)`,
/// `x` clamped into the range first.
#[must_use]
pub fn from_bounded(x: f64, (lo, hi): (f64, f64)) -> f64 {
    (2.0 * (x.clamp(lo, hi) - lo) / (hi - lo) - 1.0)
        .clamp(-1.0, 1.0)
        .asin()
}

/// Rules: at least one term, each an objective of the sweep listed once, with a positive
/// finite weight; `iterations` 1 to [`MAX_ITERATIONS`]; `starts` 1 to [`MAX_STARTS`]; `step`
/// in (0, 1]; at least one parameter free to move (a range, or two values or more).
/// ```yaml
/// optimise:
///   objectives: [{name: peak_static.arm.theta1, weight: 1}, {name: moving_mass, weight: 10}]
///   iterations: 200
/// ```
pub(super) fn check(
    cx: &mut Diagnostics,
    d: &OptimiseDesc,
    objectives: &[NamedObjective],
    parameters: &[Parameter],
) -> Option<Optimise> {
    let before = cx.len();
    if d.objectives.value.is_empty() {
        cx.push(
            Diagnostic::new(
                "optimise.objectives",
                "`optimise` needs at least one objective",
            )
            .at(at(&d.objectives))
            .help("e.g. `objectives: [{name: moving_mass, weight: 1}]`"),
        );
    }
    let mut terms: Vec<(usize, f64)> = Vec::new();
    for (i, t) in d.objectives.value.iter().enumerate() {
        let path = format!("optimise.objectives[{i}]");
        let weight = t.weight.as_ref().map_or(1.0, |w| w.value);
        if !(weight.is_finite() && weight > 0.0) {
            cx.push(
                Diagnostic::new(
                    format!("{path}.weight"),
                    format!("the weight {weight} is not a positive number"),
                )
                .at(t.weight.as_ref().and_then(at))
                .help("the objective's goal (min or max) gives the sign; the weight is its size"),
            );
        }
        let Some(k) = objectives.iter().position(|o| o.name == t.name.value) else {
            let names: Vec<&str> = objectives.iter().map(|o| o.name.as_str()).collect();
            cx.push(
                Diagnostic::new(
                    format!("{path}.name"),
                    format!(
                        "`{}` is not an objective of the sweep; its objectives: {}",
                        t.name.value,
                        names.join(", ")
                    ),
                )
                .at(at(&t.name))
                .help(
                    "list it under `objectives:` too (its goal, min or max, is taken from there)",
                ),
            );
            continue;
        };
        if terms.iter().any(|&(j, _)| j == k) {
            cx.push(
                Diagnostic::new(
                    format!("{path}.name"),
                    format!("`{}` is in `optimise.objectives` twice", t.name.value),
                )
                .at(at(&t.name)),
            );
        }
        terms.push((k, weight));
    }
    let iterations = d.iterations.as_ref().map_or(100, |n| n.value);
    if !(1..=MAX_ITERATIONS).contains(&iterations) {
        cx.push(
            Diagnostic::new(
                "optimise.iterations",
                format!("`iterations` is the budget per start, 1 to {MAX_ITERATIONS}"),
            )
            .at(d.iterations.as_ref().and_then(at)),
        );
    }
    let starts = d.starts.as_ref().map_or(1, |n| n.value);
    if !(1..=MAX_STARTS).contains(&starts) {
        cx.push(
            Diagnostic::new(
                "optimise.starts",
                format!("`starts` is how many designs to refine, 1 to {MAX_STARTS}"),
            )
            .at(d.starts.as_ref().and_then(at)),
        );
    }
    let step = d.step.as_ref().map_or(0.1, |s| s.value);
    if !(step.is_finite() && step > 0.0 && step <= 1.0) {
        cx.push(
            Diagnostic::new(
                "optimise.step",
                format!("`step` {step} is not a fraction of the ranges in (0, 1]"),
            )
            .at(d.step.as_ref().and_then(at)),
        );
    }
    if !parameters.is_empty()
        && parameters.iter().all(|p| {
            let (lo, hi) = bounds(p);
            lo >= hi
        })
    {
        cx.push(
            Diagnostic::new(
                "optimise",
                "every parameter has a single value: `optimise` has nothing to move",
            )
            .at(at(&d.objectives))
            .help("give a parameter `range: [from, to]` or several `values`"),
        );
    }
    (cx.len() == before).then_some(Optimise {
        terms,
        iterations,
        starts,
        step,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bounded_transform_stays_in_range_and_inverts() {
        let b = (0.6, 0.74);
        let mut checked = 0;
        for k in 0..=100 {
            let x = 0.6 + 0.14 * f64::from(k) / 100.0;
            let back = to_bounded(from_bounded(x, b), b);
            assert!((back - x).abs() < 1e-12, "{x} -> {back}");
            checked += 1;
        }
        for k in -1000..=1000 {
            let x = to_bounded(f64::from(k) * 0.01, b);
            assert!((0.6..=0.74).contains(&x), "{x}");
            checked += 1;
        }
        assert_eq!(checked, 2102);
        // The ends: sin = -1 and +1.
        assert_eq!(to_bounded(-std::f64::consts::FRAC_PI_2, b), 0.6);
        assert!((to_bounded(std::f64::consts::FRAC_PI_2, b) - 0.74).abs() < 1e-15);
        // Outside the range, the start is clamped in.
        assert_eq!(from_bounded(5.0, b), std::f64::consts::FRAC_PI_2);
    }
}
