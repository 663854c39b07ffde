//! Support for generated code. Not a public API: it may change with the generator.

pub use crate::backend::{SerialBackend, SerialTick};
pub use nalgebra;

/// The error of generated functions: `agebot_rt`'s, `Copy`, with static text and figures as
/// numbers, so that a refused request allocates nothing (a controller's loop may not allocate)
/// and the result of a hot function stays small. It converts into [`RuntimeError`], with the
/// interpreter's message, by `?` or `From`.
pub use agebot_rt::KinematicsError;

/// The interpreter's error, with owned text: what the backend adapters return.
pub use crate::runtime::KinematicsError as RuntimeError;

// Slice/array/matrix conversions and the traced-bound test: one definition for generated code
// of both kinds (`no_std` code calls `agebot_rt` directly).
pub use agebot_rt::{array, atan2, chains, matrix, needs_check, rows};

pub use crate::runtime::SINGULAR_CONDITION;

/// A slice of a backend adapter's input as the array the generated function takes, or the
/// interpreter's [`RuntimeError::InputLength`] when its length is not `N` (never padded).
///
/// # Errors
/// [`RuntimeError::InputLength`] naming the input.
#[inline]
pub fn input<const N: usize>(name: &str, s: &[f64]) -> Result<[f64; N], RuntimeError> {
    RuntimeError::check_length(name, s, N)?;
    Ok(array(s))
}

/// Stacked chain coordinates as `K` rows of `C`, checked like [`input`].
///
/// # Errors
/// [`RuntimeError::InputLength`] for `chain_q`.
#[inline]
pub fn input_chains<const K: usize, const C: usize>(
    s: &[f64],
) -> Result<[[f64; C]; K], RuntimeError> {
    RuntimeError::check_length("chain_q", s, K * C)?;
    Ok(chains(s))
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

pub use agebot_rt::{check_chain, check_finite, check_platform, planar_prrr_check_reach};

// The serial numeric IGM: the interpreter's damped least squares on fixed sizes, and the
// orientation error it iterates on (one definition for generated code of both kinds).
pub use agebot_rt::{IgmSolution, rotation_error, rpy_rotation, search_igm, solve_igm};
/// The forward dynamics' `L D L^T` solve, shared with `no_std` generated code.
pub use agebot_rt::{check_mass_pivots, solve_mass_matrix};

// Parallel parts.

pub use crate::backend::{
    AssemblyModes, DgmState, ParallelBackend, ParallelDgm, ParallelIgm, ParallelTick,
};
pub use crate::runtime::parallel::{
    DGM_MAX_ITERATIONS, DgmSolution, FixedSolution, ParallelEvaluation, PrismaticDistanceBranch,
    REGULAR_BOUND_SQUARED, ReducedEquations, ReducedStart, boundary_root, cayley_retraction,
    condition_of, newton_direction, solve_reduced, wrap_angle as wrap_chain_angle,
};
/// The Delta's closed-form DGM: the intersection of three spheres (one implementation).
pub use agebot_rt::{SphereRoots, three_sphere_roots};
// The fallible solvers and reach checks with the generated functions' error.
pub use agebot_rt::{planar_rr_root, prismatic_distance_root, revolute_distance_root, solve_fixed};

/// The DGM's orientation update `R <- exp(S(w)) R` on rows
/// ([`crate::runtime::parallel::retract_rotation`]).
#[must_use]
#[inline]
pub fn retract_rotation(rotation: &[[f64; 3]; 3], w: [f64; 3]) -> [[f64; 3]; 3] {
    let r = crate::runtime::parallel::retract_rotation(&matrix(rotation), &w.into());
    rows(&r)
}

// The XYZ Euler angles of a rotation given by rows: the interpreter's definition
// (`crate::runtime::parallel::euler_coordinates` calls it).
pub use agebot_rt::euler_coordinates;

/// A rotating planar platform's coordinates `[x, y, phi]` from its origin and rotation (rows)
/// ([`crate::runtime::parallel::planar_coordinates`]).
#[must_use]
pub fn planar_coordinates(position: &[f64; 3], rotation: &[[f64; 3]; 3]) -> [f64; 3] {
    crate::runtime::parallel::planar_coordinates(&(*position).into(), &matrix(rotation))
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
