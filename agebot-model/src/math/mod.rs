//! Scalar and frame arithmetic shared by the reference algorithms.
//!
//! Every algorithm of [`crate::runtime`] is generic over [`Real`], so that the same code runs
//! on `f64` (the interpreter) and, in the code-generation issue, on a symbolic scalar that
//! records the operations instead of performing them. Algorithms therefore never branch on
//! values of type `T`: they branch only on the structure of the model.

mod frame;
mod real;

pub use frame::{Frame, dh_transform, skew};
pub use real::Real;

/// The Euclidean norm of a residual without overflow: a target 1e200 m away has a residual of
/// 1e200, not infinity, so an error can report it. `f64::MAX` when an entry is not finite, so
/// that such a state never counts as a decrease in a solver and an error still shows a number.
#[must_use]
#[inline]
pub fn residual_norm(r: &[f64]) -> f64 {
    let squares: f64 = r.iter().map(|v| v * v).sum();
    if squares.is_finite() && squares >= f64::MIN_POSITIVE {
        return squares.sqrt(); // the usual case, at the usual cost
    }
    if r.iter().any(|v| !v.is_finite()) {
        return f64::MAX;
    }
    let scale = r.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if scale == 0.0 {
        return 0.0;
    }
    scale * r.iter().map(|v| (v / scale).powi(2)).sum::<f64>().sqrt()
}
