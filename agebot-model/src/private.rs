//! Support for generated code. Not a public API: it may change with the generator.

pub use crate::backend::{SerialBackend, SerialTick};
pub use crate::runtime::KinematicsError;
pub use nalgebra;

// Slice/array/matrix conversions and the traced-bound test: one definition for generated code
// of both kinds (`no_std` code calls `agebot_rt` directly).
pub use agebot_rt::{array, chains, matrix, needs_check, rows};

pub use crate::runtime::SINGULAR_CONDITION;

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
use nalgebra::{DefaultAllocator, DimDiff, DimMin, DimSub, OMatrix, U1};

/// The chain singularity check on a traced closure Jacobian and its traced inverse
/// ([`agebot_rt::check_chain`], the interpreter's decision), with this crate's error.
///
/// # Errors
/// [`KinematicsError::ChainSingular`] naming the chain.
#[inline]
pub fn check_chain<D>(
    chain: &'static str,
    jacobian: &OMatrix<f64, D, D>,
    inverse: &OMatrix<f64, D, D>,
) -> Result<(), KinematicsError>
where
    D: DimMin<D, Output = D> + DimSub<U1>,
    DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<DimDiff<D, U1>>,
{
    agebot_rt::check_chain(chain, jacobian, inverse).map_err(KinematicsError::from)
}

/// The platform singularity check on `(J_e^b)^-1` and its inverse
/// ([`agebot_rt::check_platform`]), with this crate's error.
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
    agebot_rt::check_platform(jacobian_inverse, inverse).map_err(KinematicsError::from)
}

/// `Err(NonFinite { name })` unless every value is finite ([`agebot_rt::check_finite`]).
///
/// # Errors
/// [`KinematicsError::NonFinite`].
#[inline]
pub fn check_finite(name: &'static str, values: &[f64]) -> Result<(), KinematicsError> {
    agebot_rt::check_finite(name, values).map_err(KinematicsError::from)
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
