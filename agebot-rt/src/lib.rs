//! The support of agebot's generated code that needs neither `std` nor a heap: the result
//! types of the generated functions, the error they return, the fixed-size solvers of the
//! parallel DGM and the serial numeric IGM, and `libm` maths for `f64` ([`math::Float`]).
//!
//! `#[derive(agebot_derive::Robot)]` with `#[robot(..., no_std)]` (and
//! `agebot codegen FILE --no-std`) emits code that calls this crate instead of
//! `agebot_model::__private`, so a `#![no_std]` controller depends on `agebot-rt` and
//! `agebot-derive` only (the derive runs on the host). `agebot-model` re-exports the same
//! types and solvers, so generated code of both kinds computes with one implementation.
//!
//! Everything here is `Copy` data or a function on fixed-size arrays: no allocation, no
//! panic (errors are [`KinematicsError`] values).
//!
//! ```
//! use agebot_rt::math::Float as _;
//! let (s, c) = 0.5_f64.sin_cos();
//! assert!((s * s + c * c - 1.0).abs() < 1e-15);
//! ```

#![no_std]
#![warn(missing_docs)]

pub mod checks;
pub mod dgm;
mod error;
pub mod igm;
pub mod igm_numeric;
mod ldlt;
pub mod math;
pub mod so3;
pub mod spheres;
mod types;

pub use checks::{
    MASS_MATRIX_PIVOT, REGULAR_BOUND_SQUARED, SINGULAR_CONDITION, array, chains, check_chain,
    check_finite, check_platform, condition_of, matrix, needs_check, rows, wrap_angle,
};
pub use dgm::{
    DGM_LIMIT, DGM_MAX_ITERATIONS, DGM_STALLED, DGM_TOLERANCE, FixedSolution, ReducedEquations,
    SLOW_WINDOW, SmallLu, cayley_retraction, check_condition_fixed, euler_coordinates,
    newton_direction, planar_angle, residual_norm, retract_rotation, solve_fixed, solve_reduced,
};
pub use error::{KinematicsError, Reach};
pub use igm::{
    PrismaticDistanceBranch, boundary_root, elbow_reach, links_reach, planar_prrr_check_reach,
    planar_rr_root, prismatic_distance_root, revolute_distance_root, rod_reach,
};
pub use igm_numeric::{
    IGM_LIMIT, IGM_SEARCH_FAILED, IGM_STALLED, IgmSolution, IgmStarts, NUMERIC_IGM_MAX_ITERATIONS,
    NUMERIC_IGM_STARTS, NUMERIC_IGM_TOLERANCE, search_igm, solve_igm,
};
pub use ldlt::{check_mass_pivots, solve_mass_matrix};
pub use math::atan2;
pub use nalgebra;
pub use so3::{rotation_error, rpy_rotation, so3_log};
pub use spheres::{SphereRoots, three_sphere_roots};
pub use types::{
    AssemblyModes, DgmState, ParallelDgm, ParallelIgm, ParallelTick, ReducedStart, SerialTick,
};

/// The interpreter's name for [`wrap_angle`] in parallel chains (generated code of both kinds
/// calls it by this name).
pub use checks::wrap_angle as wrap_chain_angle;
