//! The checked model: what every algorithm reads.
//!
//! A [`Robot`] is built only through validation ([`Robot::from_str`], [`Robot::from_path`]),
//! so its invariants hold by construction: every number is finite and in SI units (angles in
//! radians), masses are non-negative, inertias are symmetric positive definite, names are
//! unique, gravity is non-zero, and every part has at least one joint. The model is immutable
//! and holds no caches (`Send + Sync`, shared between threads); per-call scratch space lives in
//! the runtime's `Data` types.

mod body;
mod build;
mod build_composition;
mod build_convention;
mod build_parallel;
mod composition;
mod joint;
mod limits;
mod lowering;
mod parallel;
mod plausibility;
mod robot;
mod serial;
mod task;

pub use body::{Body, negative_principal_moment};
pub use composition::{Composition, Mount, PartId, Site, TaskGroup, TaskSource};
pub use joint::{Dh, Joint, JointKind, exact_sin_cos};
pub use limits::{JointLimits, LimitKind, LimitViolation};
pub use parallel::{Chain, ChainIgm, ParallelModel, PlatformMotion};
pub use plausibility::{GRAVITY_BAND, LENGTH_WARNING_M, MASS_WARNING_KG, unit_warnings};
pub use robot::{MAX_FILE_BYTES, Robot};
pub use serial::{IgmMethod, SerialModel, planar_prrr_misfit};
pub use task::{TaskAxis, TaskCoordinate};
