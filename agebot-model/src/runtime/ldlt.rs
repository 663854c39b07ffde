//! The square-root-free Cholesky factorisation `M = L D L^T` of a mass matrix, and its solve.

use super::{KinematicsError, MASS_MATRIX_PIVOT};
use nalgebra::DMatrix;

/// Factors the symmetric `m` (n x n) as `L D L^T` into `factor`: `L` unit lower triangular
/// below the diagonal, `D` on the diagonal (Golub & Van Loan, *Matrix Computations*, 4th ed.,
/// Algorithm 4.1.2). Only the lower triangle of `m` is read.
///
/// Square-root free, so generated `no_std` code needs no `sqrt`, and the pivots `d_j` are the
/// test of positive definiteness: `M` is positive definite if and only if every `d_j > 0`.
/// A pivot with `d_j <= MASS_MATRIX_PIVOT * M_jj` (or NaN) is refused. No pivoting: a positive
/// definite matrix needs none, and the order (base to flange) names the joint that fails.
///
/// # Errors
/// [`KinematicsError::MassMatrixSingular`] naming the first failing joint (1-based).
pub fn ldlt_factor(m: &DMatrix<f64>, factor: &mut DMatrix<f64>) -> Result<(), KinematicsError> {
    let n = m.nrows();
    for j in 0..n {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= factor[(j, k)] * factor[(j, k)] * factor[(k, k)];
        }
        // Both comparisons are false for NaN: refused too.
        let regular = m[(j, j)] > 0.0 && d > MASS_MATRIX_PIVOT * m[(j, j)];
        if !regular {
            let ratio = if m[(j, j)] > 0.0 { d / m[(j, j)] } else { 0.0 };
            return Err(KinematicsError::MassMatrixSingular {
                joint: j + 1,
                ratio,
            });
        }
        factor[(j, j)] = d;
        for i in j + 1..n {
            let mut w = m[(i, j)];
            for k in 0..j {
                w -= factor[(i, k)] * factor[(j, k)] * factor[(k, k)];
            }
            factor[(i, j)] = w / d;
        }
    }
    Ok(())
}

/// Solves `L D L^T x = b` in place (`b`, n values, becomes `x`) with the factors of
/// [`ldlt_factor`]: forward substitution with `L`, division by `D`, back substitution with
/// `L^T`. A slice, so that a column of a column-major matrix can be solved in place.
pub fn ldlt_solve(factor: &DMatrix<f64>, b: &mut [f64]) {
    let n = factor.nrows();
    for i in 0..n {
        for k in 0..i {
            b[i] -= factor[(i, k)] * b[k];
        }
    }
    for i in 0..n {
        b[i] /= factor[(i, i)];
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            b[i] -= factor[(k, i)] * b[k];
        }
    }
}

/// The factors of [`ldlt_factor_solve`], for straight-line code: `x` the solution, `pivots`
/// the `d_j` and `diagonal` the `M_jj` that generated code judges (`agebot_rt::check_mass_pivots`,
/// the rule of `ldlt_factor`).
pub struct UncheckedSolve<T> {
    /// The solution of `M x = b`; meaningless unless every pivot passes.
    pub x: Vec<T>,
    /// The pivots `d_j` of `M = L D L^T`.
    pub pivots: Vec<T>,
    /// The diagonal `M_jj`.
    pub diagonal: Vec<T>,
}

/// Factors the symmetric `m` as `L D L^T` and solves `M x = b`, without testing the pivots: the
/// same algorithm as the interpreter's `ldlt_factor` and `ldlt_solve` (Golub & Van Loan Algorithm
/// 4.1.2), generic over [`crate::math::Real`] so that the code generator traces it into
/// straight-line code, which cannot branch; the generated function judges the returned pivots with
/// `agebot_rt::check_mass_pivots` before it returns `x` (a failed pivot leaves `x` infinite or
/// NaN).
///
/// Two savings over the textbook loops, which change the rounding by a few ulps: the unscaled
/// column `w_ij = L_ij d_j` is kept, so `d_j = M_jj - sum_k L_jk w_jk` needs one product per term
/// rather than two, and each pivot is inverted once and multiplied.
///
/// # Panics If `b` has other than `m.nrows()` entries.
#[must_use]
pub fn ldlt_factor_solve<T: crate::math::Real>(m: &DMatrix<T>, b: &[T]) -> UncheckedSolve<T> {
    let n = m.nrows();
    assert_eq!(b.len(), n, "b needs {n} entries");
    // `l[(i, k)]` below the diagonal, `w[(i, k)] = l[(i, k)] d_k`.
    let mut l = DMatrix::from_element(n, n, T::zero());
    let mut w = DMatrix::from_element(n, n, T::zero());
    let mut pivots = Vec::with_capacity(n);
    let mut inverse = Vec::with_capacity(n);
    for j in 0..n {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * w[(j, k)];
        }
        let inv = T::one() / d;
        for i in j + 1..n {
            let mut s = m[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * w[(j, k)];
            }
            w[(i, j)] = s;
            l[(i, j)] = s * inv;
        }
        pivots.push(d);
        inverse.push(inv);
    }
    let mut x = b.to_vec();
    for i in 0..n {
        for k in 0..i {
            let t = l[(i, k)] * x[k];
            x[i] -= t;
        }
    }
    for i in 0..n {
        x[i] *= inverse[i];
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            let t = l[(k, i)] * x[k];
            x[i] -= t;
        }
    }
    UncheckedSolve {
        x,
        pivots,
        diagonal: (0..n).map(|j| m[(j, j)]).collect(),
    }
}
