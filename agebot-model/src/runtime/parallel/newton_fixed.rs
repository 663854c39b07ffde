//! The DGM's Newton iteration for generated code: on static nalgebra matrices (generic over
//! the dimension `D`, `Const<N>` in generated code), so no heap.
//!
//! It is [`super::newton`]'s iteration without the damped fallback: the full Newton step,
//! halved while it does not decrease the residual, the same stall rule over
//! [`SLOW_WINDOW`] steps, the same tolerance, and the same singularity check of the solution.
//! From a seed near the solution (a controller's previous tick) both take the same steps;
//! far from it the interpreter's damped steps can still find a solution where this stops with
//! [`KinematicsError::NoConvergence`].

use super::dgm::{DGM_LIMIT, DGM_STALLED, DGM_TOLERANCE};
use super::linalg::check_condition_lu;
use super::newton::SLOW_WINDOW;
use crate::runtime::KinematicsError;
use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, DimDiff, DimMin, DimSub, OMatrix, OVector, U1};

/// The end of a successful [`solve_fixed`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedSolution<S> {
    /// The solution.
    pub state: S,
    /// Newton steps taken.
    pub iterations: usize,
    /// The residual norm at the solution (m).
    pub residual: f64,
}

/// The Newton direction `delta` with `J delta = -r` (LU with partial pivoting, as the
/// interpreter); `None` when `J` is singular or the direction is not finite.
#[must_use]
pub fn newton_direction<D>(r: &OVector<f64, D>, j: &OMatrix<f64, D, D>) -> Option<OVector<f64, D>>
where
    D: DimMin<D, Output = D>,
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    j.clone()
        .lu()
        .solve(&(-r))
        .filter(|d| d.iter().all(|v| v.is_finite()))
}

/// Newton on `r(s) = 0` from `start`: `closure(s)` gives the residual and its Jacobian,
/// `retract(s, delta)` the state moved by `delta`. Stops when `|r| <` [`DGM_TOLERANCE`] or
/// after `max_iterations` steps; `observe` sees the residual norm before each step and at the
/// end (the interpreter's `DgmSolution::residuals`).
///
/// # Errors
/// [`KinematicsError::NoConvergence`] with the interpreter's reasons (no step decreases the
/// residual, it stalls, or the limit is reached); [`KinematicsError::Singular`] when the
/// Jacobian at the solution has a condition number above the singularity threshold.
pub fn solve_fixed<S, D>(
    start: S,
    closure: impl Fn(&S) -> (OVector<f64, D>, OMatrix<f64, D, D>),
    retract: impl Fn(&S, &OVector<f64, D>) -> S,
    max_iterations: usize,
    mut observe: impl FnMut(f64),
) -> Result<FixedSolution<S>, KinematicsError>
where
    D: DimMin<D, Output = D> + DimSub<U1>,
    DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<DimDiff<D, U1>>,
{
    let mut state = start;
    let (mut r, mut j) = closure(&state);
    let mut norm = finite_norm(&r);
    observe(norm);
    // The last SLOW_WINDOW + 1 norms, for the stall rule; norm k of the run at k % len.
    let mut history = [norm; SLOW_WINDOW + 1];
    let mut count = 1;
    let failed = |stalled: bool, iterations: usize, residual: f64| {
        Err(KinematicsError::NoConvergence {
            reason: if stalled { DGM_STALLED } else { DGM_LIMIT }.into(),
            iterations,
            residual,
        })
    };
    let mut iterations = max_iterations;
    for iteration in 0..max_iterations {
        if norm < DGM_TOLERANCE {
            iterations = iteration;
            break;
        }
        let Some((next, next_r, next_j)) = descend(&state, &r, &j, norm, &closure, &retract) else {
            return failed(true, iteration, norm);
        };
        (state, r, j) = (next, next_r, next_j);
        norm = finite_norm(&r);
        observe(norm);
        history[count % (SLOW_WINDOW + 1)] = norm;
        count += 1;
        if norm >= DGM_TOLERANCE
            && count > SLOW_WINDOW
            && norm > 0.5 * history[(count - 1 - SLOW_WINDOW) % (SLOW_WINDOW + 1)]
        {
            return failed(true, iteration + 1, norm);
        }
    }
    if norm >= DGM_TOLERANCE {
        return failed(false, max_iterations, norm);
    }
    check_condition_lu(&j).map_err(|condition| KinematicsError::Singular { condition })?;
    Ok(FixedSolution {
        state,
        iterations,
        residual: norm,
    })
}

/// One step that decreases `|r|`: the Newton step, halved up to 12 times.
#[allow(
    clippy::type_complexity,
    reason = "the state with its residual and Jacobian"
)]
fn descend<S, D>(
    state: &S,
    r: &OVector<f64, D>,
    j: &OMatrix<f64, D, D>,
    norm: f64,
    closure: &impl Fn(&S) -> (OVector<f64, D>, OMatrix<f64, D, D>),
    retract: &impl Fn(&S, &OVector<f64, D>) -> S,
) -> Option<(S, OVector<f64, D>, OMatrix<f64, D, D>)>
where
    D: DimMin<D, Output = D>,
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    let delta = newton_direction(r, j)?;
    let mut t = 1.0;
    for _ in 0..12 {
        let trial = retract(state, &(&delta * t));
        let (tr, tj) = closure(&trial);
        if finite_norm(&tr) < norm {
            return Some((trial, tr, tj));
        }
        t *= 0.5;
    }
    None
}

fn finite_norm<D>(r: &OVector<f64, D>) -> f64
where
    D: nalgebra::Dim,
    DefaultAllocator: Allocator<D>,
{
    let n = r.norm();
    if n.is_finite() { n } else { f64::INFINITY }
}
