//! One start's refinement: Nelder-Mead (argmin) over the parameters, through the bounded
//! transform, on the weighted sum of the `optimise:` section, infeasible designs rejected.
//!
//! Constraints are handled by rejection (the "extreme barrier" of derivative-free
//! optimisation, Audet & Dennis, SIAM J. Optim. 17, 2006): an infeasible design costs
//! [`BARRIER`] times one plus its relative violation, a failed one (invalid, out of reach,
//! singular) [`FAILED`]. Every feasible design is cheaper than every infeasible one, so the
//! simplex leaves the infeasible region when it can, and an infeasible start is pushed
//! towards the constraints by the violation's size. The optimum reported is the best
//! *feasible* design evaluated, kept apart from the solver's state: an infeasible design is
//! never reported as the optimum.

use agebot_model::sweep::{Optimise, Outcome, Sweep, bounds, from_bounded, to_bounded};
use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{CostFunction, Error, Executor, KV, State};
use argmin::solver::neldermead::NelderMead;
use indicatif::ProgressBar;
use std::sync::{Arc, Mutex};

/// The cost of an infeasible design, times one plus its violation: far above any weighted
/// sum of physical figures (forces of 1e4 N m, stiffnesses of 1e9 N/m).
pub const BARRIER: f64 = 1e100;
/// The cost of a design that could not be evaluated. Finite, so the simplex's spread (which
/// argmin tests for convergence) stays a number.
pub const FAILED: f64 = 1e150;

/// A design tried, with what it gave.
#[derive(Clone, Debug)]
pub struct Tried {
    /// Its parameter values, in the sweep's order.
    pub values: Vec<f64>,
    /// What the sweep's evaluation gave.
    pub outcome: Outcome,
    /// The weighted sum (for evaluated designs, feasible or not).
    pub cost: Option<f64>,
}

/// What one start gave.
#[derive(Clone, Debug)]
pub struct Refined {
    /// The start, evaluated.
    pub start: Tried,
    /// The best feasible design evaluated, if any.
    pub best: Option<Tried>,
    /// The least violated infeasible design, when no feasible one was found.
    pub least_violated: Option<Tried>,
    /// How many designs were evaluated.
    pub evaluations: usize,
    /// Nelder-Mead iterations run.
    pub iterations: u64,
}

#[derive(Default)]
struct Log {
    evaluations: usize,
    start: Option<Tried>,
    best: Option<Tried>,
    least_violated: Option<(f64, Tried)>,
}

/// The problem argmin sees: `u` in R^n (one per free parameter) to a design.
struct Problem<'a> {
    sweep: &'a Sweep,
    plan: &'a Optimise,
    /// The start's values: the fixed parameters keep theirs.
    base: Vec<f64>,
    /// The parameters with a range (lo < hi), in order.
    free: Vec<usize>,
    log: Arc<Mutex<Log>>,
}

impl Problem<'_> {
    fn design(&self, u: &[f64]) -> Vec<f64> {
        let mut x = self.base.clone();
        for (&i, &ui) in self.free.iter().zip(u) {
            x[i] = to_bounded(ui, bounds(&self.sweep.parameters[i]));
        }
        x
    }

    /// The constraints' violation, each relative to its bound (or absolute for a bound of 0).
    fn violation(&self, margins: &[f64]) -> f64 {
        self.sweep
            .constraints
            .iter()
            .zip(margins)
            .map(|(c, m)| {
                let scale = c.max.or(c.min).map_or(1.0, f64::abs);
                (-m).max(0.0) / if scale > 0.0 { scale } else { 1.0 }
            })
            .sum()
    }
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Self::Param) -> Result<f64, Error> {
        Ok(self.record(self.design(u)))
    }
}

impl Problem<'_> {
    /// Evaluates design `values`, keeps it in the log (the first one is the start), and gives
    /// its cost for the simplex.
    fn record(&self, values: Vec<f64>) -> f64 {
        let outcome = self.sweep.evaluate(&values);
        let weighted = match &outcome {
            Outcome::Evaluated { objectives, .. } => {
                Some(self.plan.cost(&self.sweep.objectives, objectives)).filter(|c| c.is_finite())
            }
            Outcome::Failed(_) => None,
        };
        let feasible = outcome.feasible() && weighted.is_some();
        let cost = match (&outcome, weighted) {
            _ if feasible => weighted.unwrap_or(FAILED),
            (Outcome::Evaluated { margins, .. }, Some(_)) => {
                BARRIER * (1.0 + self.violation(margins))
            }
            _ => FAILED,
        };
        let tried = Tried {
            values,
            outcome,
            cost: weighted,
        };
        let mut log = self
            .log
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        log.evaluations += 1;
        if log.start.is_none() {
            log.start = Some(tried.clone());
        }
        if feasible {
            if log
                .best
                .as_ref()
                .is_none_or(|b| cost < b.cost.unwrap_or(f64::INFINITY))
            {
                log.best = Some(tried);
            }
        } else if cost < FAILED && log.least_violated.as_ref().is_none_or(|(c, _)| cost < *c) {
            log.least_violated = Some((cost, tried));
        }
        cost
    }
}

/// Moves the progress bar on each iteration.
struct Progress(ProgressBar);

impl<I: State> Observe<I> for Progress {
    fn observe_iter(&mut self, _state: &I, _kv: &KV) -> Result<(), Error> {
        self.0.inc(1);
        Ok(())
    }
}

/// Refines the design `start` (the sweep's parameter values): the simplex is the start and,
/// per free parameter, the start moved by `step` of its range towards the range's inside.
///
/// # Errors
/// The optimiser's own errors (argmin's), as text.
pub fn refine(
    sweep: &Sweep,
    plan: &Optimise,
    start: &[f64],
    bar: &ProgressBar,
) -> Result<Refined, String> {
    let free: Vec<usize> = (0..sweep.parameters.len())
        .filter(|&i| {
            let (lo, hi) = bounds(&sweep.parameters[i]);
            lo < hi
        })
        .collect();
    let base: Vec<f64> = start
        .iter()
        .zip(&sweep.parameters)
        .map(|(x, p)| {
            let (lo, hi) = bounds(p);
            x.clamp(lo, hi)
        })
        .collect();
    let u0: Vec<f64> = free
        .iter()
        .map(|&i| from_bounded(base[i], bounds(&sweep.parameters[i])))
        .collect();
    let mut simplex = vec![u0.clone()];
    for (k, &i) in free.iter().enumerate() {
        let (lo, hi) = bounds(&sweep.parameters[i]);
        let d = plan.step * (hi - lo);
        let x = if base[i] + d <= hi {
            base[i] + d
        } else {
            base[i] - d
        };
        let mut u = u0.clone();
        u[k] = from_bounded(x, (lo, hi));
        simplex.push(u);
    }
    let log = Arc::new(Mutex::new(Log::default()));
    let problem = Problem {
        sweep,
        plan,
        base,
        free,
        log: Arc::clone(&log),
    };
    // The start itself, at its exact values (the simplex's first vertex is the same design
    // through the transform and back, which may differ in the last bit): the optimum reported
    // is never worse than it.
    problem.record(problem.base.clone());
    let solver = NelderMead::new(simplex);
    let result = Executor::new(problem, solver)
        .configure(|state| state.max_iters(u64::from(plan.iterations)))
        .add_observer(Progress(bar.clone()), ObserverMode::Always)
        .run()
        .map_err(|e| e.to_string())?;
    let iterations = result.state().get_iter();
    // Iterations the solver did not need (it converged) still count as done for the bar.
    bar.inc(u64::from(plan.iterations).saturating_sub(iterations));
    let log = std::mem::take(
        &mut *log
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner),
    );
    Ok(Refined {
        start: log.start.ok_or("the optimiser evaluated nothing")?,
        least_violated: if log.best.is_none() {
            log.least_violated.map(|(_, t)| t)
        } else {
            None
        },
        best: log.best,
        evaluations: log.evaluations,
        iterations,
    })
}
