//! The whole robot: the parts of a [`crate::model::Composition`] evaluated together.
//!
//! Frames and signs. Every whole-robot quantity is in the world frame (the base frame of the
//! root parts) unless named otherwise; a part's own quantities stay in its base frame. Actuator
//! vectors list the parts in [`crate::model::Composition::order`] (parents first), each part's
//! actuators in its own order ([`crate::model::Robot::actuated_names`]). Forces are what the
//! actuators apply, `tau = dV/dq` for the whole robot's potential energy V.
//!
//! The algorithms:
//! - [`Workspace::place`]: the configuration (serial joint coordinates, parallel platform
//!   coordinates) placed in the world: every part's base frame from its parent's frame and the
//!   mount, its gravity turned into that frame, its IGM where it is parallel;
//! - [`gravity`]: the exact hybrid statics: each part holds its own weight, felt in its base
//!   frame, and the weight of everything mounted on it (downstream of a mount, at its current
//!   configuration) as a force at the subtree's centre of gravity on the mount's body. The
//!   algorithm is [`hybrid_gravity`], generic over the scalar, which the code generator traces
//!   (`#[robot(part = "all")]`), as it traces the dynamics' [`actuator_map`],
//!   [`configuration_mass_matrix`] and [`configuration_forces`];
//! - [`inverse_dynamics`]: the actuator forces along a motion, by virtual power over every
//!   rigid body (a part on a moving mount included), exact: the bodies' motion propagated
//!   through the mounts ([`motion`]); with it [`actuator_dynamics`] (`M_a`, `h_a` over every
//!   actuator), [`coriolis_matrix`] and [`forward_dynamics`];
//! - [`potential_energy`], the whole robot's V, whose gradient the statics are;
//! - [`igm`] and [`dgm`]: task groups or actuators to a configuration;
//! - [`task_jacobian`]: `dx/dq` of the whole task over all actuators.
//!
//! The paper's lumped analysis is the parts alone ([`crate::runtime::compute_gravity`] with the
//! arm's `payload` standing for the wrist); the whole robot drops a payload that a mounted part
//! replaces (`replaces_payload`).

#[cfg(feature = "numeric")]
mod coriolis_matrix;
#[cfg(feature = "numeric")]
mod dgm;
#[cfg(feature = "numeric")]
mod dynamics;
#[cfg(feature = "numeric")]
mod energy;
#[cfg(feature = "numeric")]
mod igm;
#[cfg(feature = "numeric")]
mod jacobian;
#[cfg(feature = "numeric")]
pub mod motion;
mod statics;
#[cfg(feature = "numeric")]
mod task_rates;
mod traced_dynamics;
#[cfg(feature = "numeric")]
mod workspace;

#[cfg(feature = "numeric")]
pub use coriolis_matrix::coriolis_matrix;
#[cfg(feature = "numeric")]
pub use dgm::dgm;
#[cfg(feature = "numeric")]
pub use dynamics::{
    WholeDynamics, WholeForwardDynamics, actuator_dynamics, configuration_inverse_dynamics,
    configuration_rates, forward_dynamics, inverse_dynamics, kinetic_energy, task_motion,
};
#[cfg(feature = "numeric")]
pub use energy::potential_energy;
#[cfg(feature = "numeric")]
pub use igm::{IGM_MAX_ITERATIONS, IGM_TOLERANCE, igm, task_values};
#[cfg(feature = "numeric")]
pub use jacobian::task_jacobian;
#[cfg(feature = "numeric")]
pub use statics::gravity;
pub use statics::{Coordinates, PartModels, hybrid_gravity};
#[cfg(feature = "numeric")]
pub use task_rates::rpy_derivatives;
pub use traced_dynamics::{actuator_map, configuration_forces, configuration_mass_matrix};
#[cfg(feature = "numeric")]
pub use workspace::{Configuration, Workspace};

#[cfg(feature = "numeric")]
use super::KinematicsError;

#[cfg(feature = "numeric")]
/// Why a whole-robot request has no answer.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum WholeError {
    /// A part's own algorithm failed.
    #[error("part `{part}`: {source}")]
    Part {
        /// The part.
        part: String,
        /// Its error.
        source: KinematicsError,
    },
    /// Values of the wrong number or non-finite.
    #[error("{reason}")]
    Input {
        /// What is wrong.
        reason: String,
    },
    /// The Newton iteration over the parts measured by `frame` task groups did not converge.
    #[error(
        "no whole-robot configuration found for task group(s) {groups}: {reason} after {iterations} iterations (residual {residual:.3e})"
    )]
    NoConvergence {
        /// The groups solved together.
        groups: String,
        /// Why it stopped.
        reason: String,
        /// Newton steps taken.
        iterations: usize,
        /// The residual's norm at the end (mixed units: m and rad).
        residual: f64,
    },
}
