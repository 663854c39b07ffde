//! Newton's method on a square system with a backtracking line search and a damped fallback.
//!
//! Near a regular solution the full Newton step is taken and the convergence is quadratic.
//! Far from it, a step that does not decrease the residual is halved; if no fraction of it
//! does, damped least-squares steps (Levenberg–Marquardt, growing damping) are tried, which
//! stay bounded near singular Jacobians. No decrease at all, or less than a halving of the
//! residual over [`SLOW_WINDOW`] steps (a local minimum of `|r|` that is not a solution),
//! stops the iteration: the caller gets the residual reached and turns it into an error,
//! never a silent answer.

use nalgebra::{DMatrix, DVector};

/// An iteration whose residual has not halved over this many steps has stalled (one rule for
/// the interpreter and generated code).
pub(crate) use agebot_rt::SLOW_WINDOW;

/// A system `r(s) = 0` on a state `s` that is updated by a retraction `s ⊕ delta` (so a
/// rotation can be part of the state).
pub(crate) trait Problem {
    /// The state: unknowns in whatever form the problem keeps them.
    type State: Clone;
    /// The residual at `s`.
    fn residual(&mut self, s: &Self::State) -> DVector<f64>;
    /// `d r(s ⊕ delta) / d delta` at `delta = 0` (square).
    fn jacobian(&mut self, s: &Self::State) -> DMatrix<f64>;
    /// The state moved by `delta`.
    fn retract(&self, s: &Self::State, delta: &DVector<f64>) -> Self::State;
}

/// The end of a successful iteration.
#[derive(Clone, Debug)]
pub(crate) struct Converged<S> {
    /// The solution.
    pub state: S,
    /// Newton steps taken.
    pub iterations: usize,
    /// The residual norm before each step and at the end.
    pub residuals: Vec<f64>,
}

/// Why an iteration ended without a solution.
#[derive(Clone, Debug)]
pub(crate) struct Failed {
    /// `true` when no step decreased the residual (a local minimum of `|r|` or out of reach),
    /// `false` when the iteration limit was reached.
    pub stalled: bool,
    /// Steps taken.
    pub iterations: usize,
    /// The smallest residual norm reached.
    pub residual: f64,
}

/// Runs Newton's method from `start` until `|r| < tolerance` (Euclidean norm).
pub(crate) fn solve<P: Problem>(
    problem: &mut P,
    start: P::State,
    tolerance: f64,
    max_iterations: usize,
) -> Result<Converged<P::State>, Failed> {
    let mut state = start;
    let mut r = problem.residual(&state);
    let mut norm = finite_norm(&r);
    let mut residuals = vec![norm];
    for iteration in 0..max_iterations {
        if norm < tolerance {
            return Ok(Converged {
                state,
                iterations: iteration,
                residuals,
            });
        }
        let j = problem.jacobian(&state);
        let Some((next, next_r)) = descend(problem, &state, &j, &r, norm) else {
            return Err(Failed {
                stalled: true,
                iterations: iteration,
                residual: norm,
            });
        };
        state = next;
        r = next_r;
        norm = finite_norm(&r);
        residuals.push(norm);
        let k = residuals.len();
        if norm >= tolerance && k > SLOW_WINDOW && norm > 0.5 * residuals[k - 1 - SLOW_WINDOW] {
            return Err(Failed {
                stalled: true,
                iterations: iteration + 1,
                residual: norm,
            });
        }
    }
    if norm < tolerance {
        return Ok(Converged {
            state,
            iterations: max_iterations,
            residuals,
        });
    }
    Err(Failed {
        stalled: false,
        iterations: max_iterations,
        residual: norm,
    })
}

/// One step that decreases `|r|`: Newton with halving, then damped steps; `None` if none does.
fn descend<P: Problem>(
    problem: &mut P,
    state: &P::State,
    j: &DMatrix<f64>,
    r: &DVector<f64>,
    norm: f64,
) -> Option<(P::State, DVector<f64>)> {
    let scale = j
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    let newton = j
        .clone()
        .lu()
        .solve(&(-r))
        .filter(|d| d.iter().all(|v| v.is_finite()));
    let damped = [1e-8, 1e-6, 1e-4, 1e-2, 1.0, 1e2]
        .into_iter()
        .filter_map(|lambda| {
            let jt = j.transpose();
            let a = &jt * j + DMatrix::identity(j.ncols(), j.ncols()) * (lambda * scale * scale);
            a.cholesky().map(|c| c.solve(&(-(&jt * r))))
        });
    for delta in newton.into_iter().chain(damped) {
        let mut t = 1.0;
        for _ in 0..12 {
            let trial = problem.retract(state, &(&delta * t));
            let tr = problem.residual(&trial);
            if finite_norm(&tr) < norm {
                return Some((trial, tr));
            }
            t *= 0.5;
        }
    }
    None
}

fn finite_norm(r: &DVector<f64>) -> f64 {
    crate::math::residual_norm(r.as_slice())
}
