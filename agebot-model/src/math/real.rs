//! The scalar type of the reference algorithms.

use nalgebra::{ClosedAddAssign, ClosedMulAssign, ClosedSubAssign, Scalar};
use std::ops::{Div, Neg};

/// A scalar the reference algorithms can run on.
///
/// `f64` is the interpreter's scalar. The trait asks only for what the geometric algorithms of
/// the paper need (ring operations, division, `sin_cos`, `sqrt`, `atan2`), and deliberately no
/// comparison: an algorithm generic over `Real` cannot branch on a value, so tracing it gives
/// straight-line code.
pub trait Real:
    Scalar
    + Copy
    + num_traits::Zero
    + num_traits::One
    + ClosedAddAssign
    + ClosedSubAssign
    + ClosedMulAssign
    + Neg<Output = Self>
    + Div<Output = Self>
{
    /// A constant of the model (DH length, mass, gravity component…).
    fn from_f64(value: f64) -> Self;
    /// `(sin self, cos self)`, computed together.
    fn sin_cos(self) -> (Self, Self);
    /// Square root.
    fn sqrt(self) -> Self;
    /// Four-quadrant arc tangent of `self / x`, in `(-pi, pi]`.
    fn atan2(self, x: Self) -> Self;
    /// [`Real::atan2`] of a point `(x, self)` that the caller knows lies on the unit circle
    /// (to rounding): the same angle, and a promise that `self` and `x` are its sine and
    /// cosine, so generated code uses them instead of normalising `(x, self)` again.
    fn atan2_unit(self, x: Self) -> Self {
        self.atan2(x)
    }
}

impl Real for f64 {
    #[inline]
    fn from_f64(value: f64) -> Self {
        value
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    #[inline]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        f64::atan2(self, x)
    }
}
