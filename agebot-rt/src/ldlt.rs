//! The fixed-size `L D L^T` solve of a mass matrix: the forward dynamics of generated code.

use crate::{KinematicsError, MASS_MATRIX_PIVOT};

/// Solves `M x = rhs` for the symmetric `M` (rows, only its lower triangle read) by the
/// square-root-free Cholesky factorisation `M = L D L^T` (Golub & Van Loan, *Matrix
/// Computations*, 4th ed., Algorithm 4.1.2) and two triangular solves: generated
/// `forward_dynamics` calls it with `M(q)` and `tau - h(q, qd)`.
///
/// The interpreter's factorisation step for step (`agebot_model::runtime::forward_dynamics`),
/// so that both backends refuse the same matrices: a pivot `d_j <= MASS_MATRIX_PIVOT * M_jj`,
/// a non-positive diagonal entry, or NaN is [`KinematicsError::MassMatrixSingular`] naming
/// joint `j + 1`. No `sqrt`, no allocation, no panic.
///
/// # Errors
/// [`KinematicsError::MassMatrixSingular`] when `M` is not (numerically) positive definite.
#[allow(
    clippy::needless_range_loop,
    reason = "the factorisation and substitutions read rows of the factors by one index, as GVL writes them"
)]
pub fn solve_mass_matrix<const N: usize>(
    m: &[[f64; N]; N],
    rhs: &[f64; N],
) -> Result<[f64; N], KinematicsError> {
    // L below the diagonal, D on it.
    let mut f = [[0.0; N]; N];
    for j in 0..N {
        let mut d = m[j][j];
        for k in 0..j {
            d -= f[j][k] * f[j][k] * f[k][k];
        }
        // Both comparisons are false for NaN: refused too.
        let regular = m[j][j] > 0.0 && d > MASS_MATRIX_PIVOT * m[j][j];
        if !regular {
            let ratio = if m[j][j] > 0.0 { d / m[j][j] } else { 0.0 };
            return Err(KinematicsError::MassMatrixSingular {
                joint: j + 1,
                ratio,
            });
        }
        f[j][j] = d;
        for i in j + 1..N {
            let mut w = m[i][j];
            for k in 0..j {
                w -= f[i][k] * f[j][k] * f[k][k];
            }
            f[i][j] = w / d;
        }
    }
    let mut x = *rhs;
    for i in 0..N {
        for k in 0..i {
            x[i] -= f[i][k] * x[k];
        }
    }
    for i in 0..N {
        x[i] /= f[i][i];
    }
    for i in (0..N).rev() {
        for k in i + 1..N {
            x[i] -= f[k][i] * x[k];
        }
    }
    Ok(x)
}

/// Judges the pivots of a mass matrix's `L D L^T` computed elsewhere (generated
/// `forward_dynamics` factors `M` in straight-line code and calls this before it returns):
/// the rule of [`solve_mass_matrix`], `M_jj > 0` and `d_j > MASS_MATRIX_PIVOT * M_jj` for
/// every joint in order, so both refuse the same matrices and name the same joint.
///
/// # Errors
/// [`KinematicsError::MassMatrixSingular`] naming the first failing joint (1-based), with the
/// ratio `d_j / M_jj` (0 when `M_jj <= 0`).
pub fn check_mass_pivots<const N: usize>(
    diagonal: &[f64; N],
    pivots: &[f64; N],
) -> Result<(), KinematicsError> {
    for j in 0..N {
        let (m_jj, d) = (diagonal[j], pivots[j]);
        // Both comparisons are false for NaN: refused too.
        let regular = m_jj > 0.0 && d > MASS_MATRIX_PIVOT * m_jj;
        if !regular {
            let ratio = if m_jj > 0.0 { d / m_jj } else { 0.0 };
            return Err(KinematicsError::MassMatrixSingular {
                joint: j + 1,
                ratio,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::solve_mass_matrix;
    use crate::KinematicsError;

    /// A known system: M = [[4, 2, 0], [2, 5, 1], [0, 1, 3]], x = [1, -2, 3] gives
    /// rhs = M x = [0, -5, 7] (by hand).
    #[test]
    fn solves_a_system_known_by_hand() {
        let m = [[4.0, 2.0, 0.0], [2.0, 5.0, 1.0], [0.0, 1.0, 3.0]];
        let x = solve_mass_matrix(&m, &[0.0, -5.0, 7.0]).unwrap();
        for (a, b) in x.iter().zip([1.0, -2.0, 3.0]) {
            assert!((a - b).abs() < 1e-14, "{x:?}");
        }
    }

    #[test]
    fn refuses_singular_and_nan_matrices_naming_the_joint() {
        let rank_one = [[1.0, 2.0], [2.0, 4.0]];
        assert!(matches!(
            solve_mass_matrix(&rank_one, &[1.0, 1.0]),
            Err(KinematicsError::MassMatrixSingular { joint: 2, .. })
        ));
        assert_eq!(
            solve_mass_matrix(&[[0.0]], &[1.0]),
            Err(KinematicsError::MassMatrixSingular {
                joint: 1,
                ratio: 0.0
            })
        );
        assert!(matches!(
            solve_mass_matrix(&[[f64::NAN]], &[1.0]),
            Err(KinematicsError::MassMatrixSingular { joint: 1, .. })
        ));
    }
}
