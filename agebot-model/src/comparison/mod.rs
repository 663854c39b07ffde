//! Design comparison: the figures an engineer decides on, for one robot along scenarios
//! (`agebot compare` puts two or more side by side).
//!
//! Every figure is the whole robot's ([`crate::runtime::whole`]): the exact hybrid statics with
//! each mounted part's real weight, in SI units (N for prismatic, N m for revolute actuators),
//! with the signs of [`crate::runtime::whole::gravity`]. What is measured, and how:
//! - masses: [`crate::model::Robot::moving_mass`], and a stated payload;
//! - per actuator, the peak and RMS static and total force along each scenario (every sample),
//!   the total from the whole robot's inverse dynamics, and the dynamic share;
//! - which body carries each actuator's drive, and whether that body is the ground, only
//!   translates, or rotates along the scenarios ([`carriers`]);
//! - kinetostatic quality: the condition number of the scenario group's block of the task
//!   Jacobian, and for a group with position coordinates the flange's smallest translational
//!   stiffness `K_x = (J K_q^-1 J^T)^-1` (its position block) from stated joint stiffnesses, both
//!   every [`QUALITY_STRIDE`]-th sample; every parallel part's singular values of `(J_e^b)^-1`;
//! - the reachable workspace of a group's frame in its x–y plane ([`workspace`]).
//!
//! What a comparison runs on (its designs, scenarios, payload and workspace group) is stated
//! in a comparison file ([`ComparisonFile`], docs/comparison-format.md), not assumed.

mod carriers;
mod file;
mod path;
mod workspace;

pub use carriers::{Carrier, CarrierMotion, carriers, site_name};
pub use file::{ComparisonDesc, ComparisonFile, MAX_DESIGNS, MAX_SCENARIOS, PayloadDesc};
pub use path::{PathFigures, QUALITY_STRIDE, SeriesPoint, along_scenario, whole_task_motion};
pub use workspace::{Workspace2d, workspace};

/// Stated joint stiffnesses for the rigidity figure (links are rigid in every design).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stiffness {
    /// Every revolute actuator's gear, N m/rad.
    pub revolute: f64,
    /// Every prismatic actuator's drive, N/m.
    pub prismatic: f64,
}

impl Default for Stiffness {
    /// A mid-size harmonic or cycloidal gear (1e5 N m/rad) and a ball-screw or rack axis
    /// (1e8 N/m): the same for both designs, so the comparison shows what the kinematics do.
    fn default() -> Self {
        Self {
            revolute: 1e5,
            prismatic: 1e8,
        }
    }
}
