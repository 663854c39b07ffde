//! Small dense linear algebra for the parallel algorithms.
//!
//! The square systems of a parallel part are tiny: a chain's closure Jacobian is 3 x 3 (2 x 2
//! in the planar case) and the platform Jacobian is m x m with m = 2, 3 or 6. Their inverses
//! are straight-line formulas the code generator can trace (the adjugate up to 3 x 3, a
//! Gram–Schmidt QR beyond); whether a matrix is too close to singular is decided beforehand, in
//! `f64`, from its condition number.

use crate::math::Real;
use nalgebra::allocator::Allocator;
use nalgebra::{DMatrix, DefaultAllocator, DimDiff, DimMin, DimSub, OMatrix, U1};

/// Above this condition number a chain or platform Jacobian is treated as singular: the same
/// threshold as the serial IIGM.
pub use crate::runtime::SINGULAR_CONDITION;

/// `(SINGULAR_CONDITION / 2)²`: a matrix with `|A|_F² |A^-1|_F²` at most this is regular for
/// [`check_condition`] without an SVD (shared with generated code, `agebot-rt`).
pub use agebot_rt::REGULAR_BOUND_SQUARED;

/// The inverse of a square matrix: `adj(A) / det(A)` up to 3 x 3, [`inverse_qr`] beyond (the
/// 6 x 6 platform Jacobian of a spatial platform).
///
/// Straight-line (no pivoting, no comparison), so it is generic over [`Real`]. On a singular
/// matrix the entries are not finite: callers check [`condition_number`] first.
///
/// # Panics
/// If `a` is not square.
#[must_use]
#[track_caller]
pub fn inverse_small<T: Real>(a: &DMatrix<T>) -> DMatrix<T> {
    assert!(
        a.is_square(),
        "inverse of a {} x {} matrix",
        a.nrows(),
        a.ncols()
    );
    let m = |r: usize, c: usize| a[(r, c)];
    match (a.nrows(), determinant_small(a)) {
        (1, Some(det)) => DMatrix::from_element(1, 1, T::one() / det),
        (2, Some(det)) => {
            let adj = [[m(1, 1), -m(0, 1)], [-m(1, 0), m(0, 0)]];
            DMatrix::from_fn(2, 2, |r, c| adj[r][c] / det)
        }
        // The inverse is the transposed cofactor matrix over the determinant.
        (3, Some(det)) => DMatrix::from_fn(3, 3, |r, c| cofactor3(a, c, r) / det),
        _ => inverse_qr(a),
    }
}

/// The cofactor of entry `(r, c)` of a 3 x 3 matrix.
fn cofactor3<T: Real>(a: &DMatrix<T>, r: usize, c: usize) -> T {
    let (r1, r2) = ((r + 1) % 3, (r + 2) % 3);
    let (c1, c2) = ((c + 1) % 3, (c + 2) % 3);
    a[(r1, c1)] * a[(r2, c2)] - a[(r1, c2)] * a[(r2, c1)]
}

/// The determinant of a square matrix up to 3 x 3, by the expansion [`inverse_small`] divides
/// by (so a trace of both shares it); `None` beyond.
#[must_use]
pub fn determinant_small<T: Real>(a: &DMatrix<T>) -> Option<T> {
    let m = |r: usize, c: usize| a[(r, c)];
    match (a.nrows(), a.ncols()) {
        (1, 1) => Some(m(0, 0)),
        (2, 2) => Some(m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0)),
        (3, 3) => Some(
            m(0, 0) * cofactor3(a, 0, 0)
                + m(0, 1) * cofactor3(a, 0, 1)
                + m(0, 2) * cofactor3(a, 0, 2),
        ),
        _ => None,
    }
}

/// The inverse of a square matrix by modified Gram–Schmidt on its columns, with the identity
/// carried along as right-hand sides: `A = Q R`, `A^-1 = R^-1 Q^T`.
///
/// Why this and not the adjugate or Gaussian elimination: the adjugate of a 6 x 6 matrix is
/// 720 products per determinant, and elimination without pivoting (a traced algorithm cannot
/// choose a pivot by value) divides by whatever lands on the diagonal, zero included. Here the
/// only divisors are the norms of the orthogonalised columns, which vanish only when `A` loses
/// rank, and applying each projection to the right-hand sides as it is made (Björck) keeps the
/// solve backward stable although the columns of Q drift from orthogonality by `eps cond(A)`.
#[must_use]
pub fn inverse_qr<T: Real>(a: &DMatrix<T>) -> DMatrix<T> {
    let n = a.nrows();
    // [A | I]: the right-hand sides are projected with the columns of A.
    let mut v = DMatrix::<T>::from_fn(n, 2 * n, |i, j| {
        if j < n {
            a[(i, j)]
        } else if i == j - n {
            T::one()
        } else {
            T::zero()
        }
    });
    // Row k of [R | Q^T].
    let mut rz = DMatrix::<T>::zeros(n, 2 * n);
    for k in 0..n {
        let mut norm2 = T::zero();
        for i in 0..n {
            norm2 += v[(i, k)] * v[(i, k)];
        }
        let norm = norm2.sqrt();
        rz[(k, k)] = norm;
        for i in 0..n {
            v[(i, k)] = v[(i, k)] / norm;
        }
        for j in k + 1..2 * n {
            let mut dot = T::zero();
            for i in 0..n {
                dot += v[(i, k)] * v[(i, j)];
            }
            rz[(k, j)] = dot;
            for i in 0..n {
                let w = v[(i, j)] - dot * v[(i, k)];
                v[(i, j)] = w;
            }
        }
    }
    let (r, z) = (rz.columns(0, n), rz.columns(n, n));
    // Back substitution R X = z.
    let mut x = DMatrix::<T>::zeros(n, n);
    for j in 0..n {
        for k in (0..n).rev() {
            let mut s = z[(k, j)];
            for c in k + 1..n {
                s -= r[(k, c)] * x[(c, j)];
            }
            x[(k, j)] = s / r[(k, k)];
        }
    }
    x
}

/// The 2-norm condition number `sigma_max / sigma_min` of `a`; infinite when `a` loses rank
/// or has non-finite entries (never NaN).
#[must_use]
pub fn condition_number(a: &DMatrix<f64>) -> f64 {
    condition_of(a)
}

// The condition number of a square matrix of any storage (the same SVD on a static matrix in
// generated code as on a dynamic one in the interpreter), and the singularity decision from a
// matrix and its inverse (cheap bound first, the SVD only near the threshold): both in
// `agebot-rt`, which `no_std` generated code calls too.
pub use agebot_rt::checks::{check_condition, condition_of};

/// [`check_condition`] with the inverse computed by LU, for matrices without a traced inverse
/// (the DGM's loop-closure Jacobian).
///
/// # Errors
/// As [`check_condition`].
pub fn check_condition_lu<D>(a: &OMatrix<f64, D, D>) -> Result<(), f64>
where
    D: DimMin<D, Output = D> + DimSub<U1>,
    DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<DimDiff<D, U1>>,
{
    if let Some(inverse) = a.clone().lu().try_inverse() {
        return check_condition(a, &inverse);
    }
    let condition = condition_of(a);
    if condition > SINGULAR_CONDITION {
        Err(condition)
    } else {
        Ok(())
    }
}

/// Wraps an angle to `(-pi, pi]` (shared with generated code, `agebot-rt`).
pub use agebot_rt::wrap_angle;

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn adjugate_inverse_is_the_inverse() {
        let a = DMatrix::from_row_slice(3, 3, &[2.0, -1.0, 0.5, 0.3, 1.5, -0.2, 0.1, 0.4, 3.0]);
        let inv = inverse_small(&a);
        assert!((&a * &inv - DMatrix::identity(3, 3)).norm() < 1e-14);
        let b = DMatrix::from_row_slice(2, 2, &[0.0, 2.0, -3.0, 1.0]);
        assert!((&b * inverse_small(&b) - DMatrix::identity(2, 2)).norm() < 1e-15);
    }

    #[test]
    fn qr_inverse_is_the_inverse_even_with_zeros_on_the_diagonal() {
        // A permutation-like 6 x 6 matrix: elimination without pivoting would divide by zero.
        let a = DMatrix::from_fn(6, 6, |r, c| {
            if (r + 1) % 6 == c {
                2.0 + r as f64
            } else if r == c {
                0.0
            } else {
                0.1 * ((r * 7 + c * 3) % 5) as f64 - 0.2
            }
        });
        assert_eq!(a[(0, 0)], 0.0);
        let inv = inverse_small(&a);
        let err = (&a * &inv - DMatrix::identity(6, 6)).amax();
        assert!(err < 1e-13, "{err:e}");
        let exact = a.clone().lu().try_inverse().unwrap();
        assert!((inv - exact).amax() < 1e-13);
    }

    #[test]
    fn condition_of_a_singular_matrix_is_infinite() {
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        assert!(condition_number(&a) > 1e15);
        let nan = DMatrix::from_element(2, 2, f64::NAN);
        assert_eq!(condition_number(&nan), f64::INFINITY);
    }

    #[test]
    fn check_condition_decides_like_the_condition_number() {
        // From well conditioned to singular (row 3 -> row 1 + row 2): the cheap bound never
        // changes a decision.
        let mut decisions = [0, 0];
        for k in 0..40 {
            let eps = 10f64.powi(-k / 2);
            let a =
                DMatrix::from_row_slice(3, 3, &[1.0, 0.2, 0.1, 0.3, 1.0, 0.4, 1.3 + eps, 1.2, 0.5]);
            let singular = condition_number(&a) > SINGULAR_CONDITION;
            let checked = check_condition(&a, &inverse_small(&a));
            assert_eq!(checked.is_err(), singular, "eps {eps:e}");
            assert_eq!(
                check_condition_lu(&a).is_err(),
                singular,
                "eps {eps:e} (LU)"
            );
            if let Err(c) = checked {
                assert_eq!(c, condition_number(&a));
            }
            decisions[usize::from(singular)] += 1;
        }
        assert!(decisions[0] > 5 && decisions[1] > 5, "{decisions:?}");
    }

    #[test]
    fn wrap_angle_stays_in_the_half_open_interval() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.25) - 0.25).abs() < 1e-15);
    }
}
