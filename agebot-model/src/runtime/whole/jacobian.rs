//! The whole robot's task Jacobian over its actuators.

use super::igm::wrap_angle_small;
use super::{Configuration, WholeError, Workspace, task_values};
use crate::model::{PartId, Robot};
use nalgebra::DMatrix;

/// `dx/dq` of the whole task ([`task_values`], rows) over the actuators (columns, the order of
/// [`Robot::actuated_names`]) at `config`, for kinetostatic figures: condition numbers and the
/// Cartesian stiffness `K_x = J^-T K_q J^-1`.
///
/// Both the task and the actuators are explicit functions of the configuration's coordinates
/// `u` (serial joints, platform coordinates), so `J = (dx/du) (dq/du)^-1`, each factor by
/// central differences (step `1e-6 (1 + |u|)`, relative error about 1e-10), which needs no
/// DGM. Leaves `ws` placed at `config`.
///
/// # Errors
/// As [`Workspace::place`] at `config` or a probe next to it; [`WholeError::Input`] when the
/// task is not square or `dq/du` is singular (an actuator singularity).
pub fn task_jacobian(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
) -> Result<DMatrix<f64>, WholeError> {
    let probe =
        |ws: &mut Workspace, c: &Configuration| -> Result<(Vec<f64>, Vec<f64>), WholeError> {
            ws.place(robot, c)?;
            Ok((task_values(robot, ws), ws.actuators(robot)))
        };
    let (x0, q0) = probe(ws, config)?;
    let n = q0.len();
    let coords: Vec<(PartId, usize)> = robot
        .composition
        .order
        .iter()
        .flat_map(|&p| (0..config.part(p).len()).map(move |k| (p, k)))
        .collect();
    if x0.len() != n || coords.len() != n {
        return Err(WholeError::Input {
            reason: format!(
                "the task has {} coordinates for {n} actuators and {} configuration coordinates: no square task Jacobian",
                x0.len(),
                coords.len()
            ),
        });
    }
    let mut dx = DMatrix::zeros(n, n);
    let mut dq = DMatrix::zeros(n, n);
    for (col, &(part, k)) in coords.iter().enumerate() {
        let h = 1e-6 * (1.0 + config.part(part)[k].abs());
        let shifted = |delta: f64| {
            let mut c = config.clone();
            c.part_mut(part)[k] += delta;
            c
        };
        let (xp, qp) = probe(ws, &shifted(h))?;
        let (xm, qm) = probe(ws, &shifted(-h))?;
        for r in 0..n {
            dx[(r, col)] = wrap_angle_small(xp[r] - xm[r]) / (2.0 * h);
            dq[(r, col)] = wrap_angle_small(qp[r] - qm[r]) / (2.0 * h);
        }
    }
    ws.place(robot, config)?;
    let Some(inverse) = dq.try_inverse() else {
        return Err(WholeError::Input {
            reason:
                "the actuators do not determine the configuration here (an actuator singularity)"
                    .into(),
        });
    };
    Ok(dx * inverse)
}
