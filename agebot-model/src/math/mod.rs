//! Scalar and frame arithmetic shared by the reference algorithms.
//!
//! Every algorithm of [`crate::runtime`] is generic over [`Real`], so that the same code runs
//! on `f64` (the interpreter) and, in the code-generation issue, on a symbolic scalar that
//! records the operations instead of performing them. Algorithms therefore never branch on
//! values of type `T`: they branch only on the structure of the model.

mod euler;
mod frame;
mod real;

pub use euler::euler_xyz;
pub use frame::{Frame, dh_transform, skew};
pub use real::Real;

/// The Euclidean norm of a residual without overflow (`f64::MAX` when an entry is not
/// finite): shared with generated code's solvers, `agebot-rt`.
pub use agebot_rt::residual_norm;
