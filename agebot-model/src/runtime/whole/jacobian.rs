//! The whole robot's task Jacobian over its actuators.

use super::dynamics::task_jacobian_over_configuration;
use super::{Configuration, WholeError, Workspace};
use crate::model::Robot;
use crate::runtime::SINGULAR_CONDITION;
use crate::runtime::parallel::condition_number;
use nalgebra::DMatrix;

/// `dx/dq` of the whole task ([`super::task_values`], rows) over the actuators (columns, the
/// order of [`Robot::actuated_names`]) at `config`, for kinetostatic figures: condition numbers
/// and the Cartesian stiffness `K_x = J^-T K_q J^-1`.
///
/// Both the task and the actuators move linearly with the configuration's rates `ud` (serial
/// joint rates, platform coordinate rates), so `J = (dx/du) (dq/du)^-1`, each factor exact
/// (no differences): one pass of the motion through the mounts per coordinate
/// ([`super::motion`]), the task rates from the frames' twists (`task_rates.rs`), the
/// actuator rates from the parts' IIGMs. Which needs no DGM. Leaves `ws` placed at `config`.
///
/// # Errors
/// As [`Workspace::place`] at `config`; [`WholeError::Input`] when the task is not square, a
/// task coordinate has no rate (a chart singularity), or `dq/du` is singular (an actuator
/// singularity).
pub fn task_jacobian(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
) -> Result<DMatrix<f64>, WholeError> {
    let (dx, dq) = task_jacobian_over_configuration(robot, ws, config)?;
    if dx.nrows() != dq.nrows() {
        return Err(WholeError::Input {
            reason: format!(
                "the task has {} coordinates for {} actuators: no square task Jacobian",
                dx.nrows(),
                dq.nrows()
            ),
        });
    }
    let condition = condition_number(&dq);
    let singular = || WholeError::Input {
        reason: "the actuators do not determine the configuration here (an actuator singularity)"
            .into(),
    };
    if condition.is_nan() || condition > SINGULAR_CONDITION {
        return Err(singular());
    }
    let inverse = dq.try_inverse().ok_or_else(singular)?;
    Ok(dx * inverse)
}
