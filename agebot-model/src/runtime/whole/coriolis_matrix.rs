//! The whole robot's Coriolis matrix over every actuator.

use super::{Configuration, WholeError, Workspace, actuator_dynamics};
use crate::model::Robot;
use crate::runtime::christoffel_coriolis::christoffel_coriolis;
use nalgebra::DMatrix;

/// The whole robot's Coriolis matrix `C_a` (n x n over the actuators, the order of
/// [`Robot::actuated_names`]) at the configuration `config` moving with the configuration
/// rates `ud` (as [`actuator_dynamics`]): `C_a qd = h_a(qd) - h_a(0)` for the actuator
/// velocities `qd = A ud`, and `Mdot_a - 2 C_a` skew-symmetric along the motion.
///
/// It is the Christoffel-symbol matrix of `M_a` over the actuators (Siciliano et al.
/// eq. 7.45) from the nonlinear effects by polarisation (`runtime::christoffel_coriolis`):
/// column j is `(h_a(qd + s e_j) - h_a(qd - s e_j)) / (4 s)`, each `h_a` the exact one of
/// [`actuator_dynamics`] at the configuration rates `A^-1 (qd ± s e_j)`. Units: `M_a`'s per
/// second. Places `ws` at `config`. Cost: `2 n + 1` [`actuator_dynamics`].
///
/// # Errors
/// As [`actuator_dynamics`].
pub fn coriolis_matrix(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
    ud: &[f64],
) -> Result<DMatrix<f64>, WholeError> {
    let dynamics = actuator_dynamics(robot, ws, config, ud)?;
    // actuator_dynamics refused a singular A.
    let lu = dynamics.actuator_jacobian.clone().lu();
    christoffel_coriolis(&dynamics.qd, |v| {
        let rates = lu.solve(v).ok_or_else(|| WholeError::Input {
            reason:
                "the actuators do not determine the configuration here (an actuator singularity)"
                    .into(),
        })?;
        let rates: Vec<f64> = rates.iter().copied().collect();
        Ok(actuator_dynamics(robot, ws, config, &rates)?.nonlinear_effects)
    })
}
