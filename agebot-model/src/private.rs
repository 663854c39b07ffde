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

// Parallel parts.

pub use crate::backend::{DgmState, ParallelBackend, ParallelDgm, ParallelIgm, ParallelTick};
pub use crate::runtime::parallel::{
    DGM_MAX_ITERATIONS, DgmSolution, FixedSolution, ParallelEvaluation, PrismaticDistanceBranch,
    REGULAR_BOUND_SQUARED, ReducedEquations, boundary_root, cayley_retraction, condition_of,
    newton_direction, planar_rr_root, prismatic_distance_root, solve_fixed, solve_reduced,
    wrap_angle as wrap_chain_angle,
};

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, DimDiff, DimMin, DimSub, OMatrix, SMatrix, U1};

/// Rows as a static matrix.
#[must_use]
#[inline]
pub fn matrix<const R: usize, const C: usize>(rows: &[[f64; C]; R]) -> SMatrix<f64, R, C> {
    SMatrix::from_fn(|r, c| rows[r][c])
}

/// A static matrix as rows.
#[must_use]
#[inline]
pub fn rows<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> [[f64; C]; R] {
    std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)]))
}

/// Stacked chain coordinates (chain by chain) as `K` rows of `C` (zeros past the slice's end,
/// like [`array`]; callers check lengths).
#[must_use]
pub fn chains<const K: usize, const C: usize>(s: &[f64]) -> [[f64; C]; K] {
    std::array::from_fn(|i| std::array::from_fn(|k| s.get(i * C + k).copied().unwrap_or(0.0)))
}

/// The interpreter's chain singularity check ([`crate::runtime::parallel::prepare_chains`]) on
/// a traced closure Jacobian and its traced inverse.
///
/// # Errors
/// [`KinematicsError::ChainSingular`] naming the chain.
#[inline]
pub fn check_chain<D>(
    chain: &str,
    jacobian: &OMatrix<f64, D, D>,
    inverse: &OMatrix<f64, D, D>,
) -> Result<(), KinematicsError>
where
    D: DimMin<D, Output = D> + DimSub<U1>,
    DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<DimDiff<D, U1>>,
{
    crate::runtime::parallel::check_condition(jacobian, inverse).map_err(|condition| {
        KinematicsError::ChainSingular {
            chain: chain.to_owned(),
            condition,
        }
    })
}

/// The interpreter's platform singularity check
/// ([`crate::runtime::parallel::prepare_platform`]) on `(J_e^b)^-1` and its inverse.
///
/// # Errors
/// [`KinematicsError::Singular`].
#[inline]
pub fn check_platform<D>(
    jacobian_inverse: &OMatrix<f64, D, D>,
    inverse: &OMatrix<f64, D, D>,
) -> Result<(), KinematicsError>
where
    D: DimMin<D, Output = D> + DimSub<U1>,
    DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<DimDiff<D, U1>>,
{
    crate::runtime::parallel::check_condition(jacobian_inverse, inverse)
        .map_err(|condition| KinematicsError::Singular { condition })
}

/// Whether a traced bound `|A|_F² |A^-1|_F²` leaves the singularity decision to the
/// interpreter's check ([`check_chain`], [`check_platform`]): above
/// [`REGULAR_BOUND_SQUARED`], or NaN (a singular matrix's inverse).
#[must_use]
#[inline]
pub fn needs_check(bound_squared: f64) -> bool {
    bound_squared.is_nan() || bound_squared > REGULAR_BOUND_SQUARED
}

/// `Err(NonFinite { name })` unless every value is finite (the interpreter's input check).
///
/// # Errors
/// [`KinematicsError::NonFinite`].
#[inline]
pub fn check_finite(name: &str, values: &[f64]) -> Result<(), KinematicsError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(KinematicsError::NonFinite { name: name.into() })
    }
}

/// The DGM's orientation update `R <- exp(S(w)) R` on rows
/// ([`crate::runtime::parallel::retract_rotation`]).
#[must_use]
#[inline]
pub fn retract_rotation(rotation: &[[f64; 3]; 3], w: [f64; 3]) -> [[f64; 3]; 3] {
    let r = crate::runtime::parallel::retract_rotation(&matrix(rotation), &w.into());
    rows(&r)
}

/// The XYZ Euler angles of a rotation given by rows
/// ([`crate::runtime::parallel::euler_coordinates`]).
#[must_use]
#[inline]
pub fn euler_coordinates(rotation: &[[f64; 3]; 3]) -> [f64; 3] {
    crate::runtime::parallel::euler_coordinates(&matrix(rotation))
}

/// A spatial platform's coordinates from its origin and rotation (rows)
/// ([`crate::runtime::parallel::spatial_coordinates`]).
#[must_use]
pub fn spatial_coordinates(position: &[f64; 3], rotation: &[[f64; 3]; 3]) -> [f64; 6] {
    crate::runtime::parallel::spatial_coordinates(&(*position).into(), &matrix(rotation))
}

/// The IGM, a tick, the inverse dynamics and the energy as the interpreter's evaluation
/// (`actuated[i]`: chain i's actuated joints), for the backend trait.
#[must_use]
pub fn parallel_evaluation<const M: usize, const K: usize, const C: usize>(
    igm: &ParallelIgm<M, K, C>,
    tick: &ParallelTick<M>,
    inverse_dynamics: &[f64; M],
    actuated: &[usize; K],
    potential_energy: f64,
) -> ParallelEvaluation {
    ParallelEvaluation {
        q: tick.q.to_vec(),
        passive: passive(&igm.chain_q, actuated),
        qd: tick.qd.to_vec(),
        qdd: tick.qdd.to_vec(),
        jacobian_inverse: tick.jacobian_inverse.iter().map(|r| r.to_vec()).collect(),
        gravity: tick.gravity.to_vec(),
        inverse_dynamics: inverse_dynamics.to_vec(),
        potential_energy,
    }
}

/// A generated DGM solution as the interpreter's, with the residual history observed.
#[must_use]
pub fn dgm_solution<const M: usize, const K: usize, const C: usize>(
    solution: &ParallelDgm<M, K, C>,
    actuated: &[usize; K],
    residuals: Vec<f64>,
) -> DgmSolution {
    DgmSolution {
        x: solution.x.to_vec(),
        passive: passive(&solution.chain_q, actuated),
        iterations: solution.iterations,
        residuals,
    }
}

fn passive<const K: usize, const C: usize>(
    chain_q: &[[f64; C]; K],
    actuated: &[usize; K],
) -> Vec<Vec<f64>> {
    chain_q
        .iter()
        .zip(actuated)
        .map(|(q, &a)| q.get(a..).unwrap_or_default().to_vec())
        .collect()
}
