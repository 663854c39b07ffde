//! `f64` maths without `std`: the methods generated code calls, through `libm`.
//!
//! `core` has no `sin`, `sqrt` or `atan2` on `f64` (they need a maths library); generated
//! `no_std` code imports [`Float`] so that `x.sin_cos()` resolves to `libm`. In a crate with
//! `std`, the inherent methods win over the trait's, so the same text also compiles there.

/// The transcendental methods of `f64` that generated code and this crate use.
pub trait Float: Copy {
    /// Sine (rad).
    #[must_use]
    fn sin(self) -> Self;
    /// Cosine (rad).
    #[must_use]
    fn cos(self) -> Self;
    /// Sine and cosine of one angle.
    #[must_use]
    fn sin_cos(self) -> (Self, Self);
    /// Square root (NaN below zero).
    #[must_use]
    fn sqrt(self) -> Self;
    /// Four-quadrant arctangent of `self / x`.
    #[must_use]
    fn atan2(self, x: Self) -> Self;
    /// Arcsine.
    #[must_use]
    fn asin(self) -> Self;
    /// `sqrt(self² + y²)` without overflow.
    #[must_use]
    fn hypot(self, y: Self) -> Self;
}

impl Float for f64 {
    #[inline]
    fn sin(self) -> Self {
        libm::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        libm::cos(self)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        libm::sincos(self)
    }
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrt(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        libm::atan2(self, x)
    }
    #[inline]
    fn asin(self) -> Self {
        libm::asin(self)
    }
    #[inline]
    fn hypot(self, y: Self) -> Self {
        libm::hypot(self, y)
    }
}

/// The four-quadrant arctangent of `y / x` (rad, in `[-pi, pi]`) that generated code calls, in
/// std and `no_std` builds alike: `libm`'s (musl's algorithm, below 1 ulp). One implementation
/// on every target, so both builds give the same angles; and in the DGM from the previous
/// tick it is faster than glibc's, the inherent `f64::atan2` of a std build on Linux
/// (docs/benchmarks.md).
#[must_use]
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}
