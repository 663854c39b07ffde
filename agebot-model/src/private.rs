//! Support for generated code. Not a public API: it may change with the generator.

pub use crate::backend::{SerialBackend, SerialTick};
pub use crate::runtime::KinematicsError;
pub use nalgebra;

pub use crate::runtime::SINGULAR_CONDITION;

/// The first `N` values of `s` (zeros past its end): slice-to-array for the backend trait,
/// whose callers check lengths first; never panics.
#[must_use]
pub fn array<const N: usize>(s: &[f64]) -> [f64; N] {
    let mut a = [0.0; N];
    for (d, v) in a.iter_mut().zip(s) {
        *d = *v;
    }
    a
}

/// Rows of a 6 x N array as a nalgebra matrix.
#[must_use]
pub fn matrix6<const N: usize>(rows: &[[f64; N]; 6]) -> nalgebra::Matrix6xX<f64> {
    nalgebra::Matrix6xX::from_fn(N, |r, c| rows[r][c])
}

/// A 4x4 array as a nalgebra matrix.
#[must_use]
pub fn matrix4(rows: &[[f64; 4]; 4]) -> nalgebra::Matrix4<f64> {
    nalgebra::Matrix4::from_fn(|r, c| rows[r][c])
}

pub use crate::runtime::wrap as wrap_angle;

pub use crate::runtime::igm_closed_form::check_reach as planar_prrr_check_reach;
