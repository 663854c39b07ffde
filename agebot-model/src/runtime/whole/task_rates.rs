//! The whole task's first and second time derivatives from the motion of the frames it
//! measures, exactly (no differences): the rows of the analytic task Jacobian over the
//! configuration, and the bias of the task accelerations.

use super::motion::{FrameMotion, WholeMotion, serial_relative_motions};
use super::{WholeError, Workspace};
use crate::math::Frame;
use crate::model::{PartId, Robot, TaskAxis, TaskCoordinate, TaskGroup, TaskSource};
use crate::runtime::{rotation_to_rpy, rpy_rates, tool_frame};
use nalgebra::{Matrix3, Vector3};

/// The rates and accelerations of the coordinates `task` of a frame at pose `frame` moving
/// with `m` (both in the same reference frame), written into `rates`, `accelerations`.
///
/// - `x`, `y`, `z`: the origin's velocity and acceleration;
/// - `rx`, `ry`, `rz`, `theta = atan2(a, b)` of two entries of a column `r` of R
///   ([`crate::runtime::frame_coordinates`]): with `r' = w x r`, `r'' = w_dot x r + w x (w x r)`
///   and `N = a² + b²`, `theta' = (b a' - a b') / N` and
///   `theta'' = (b a'' - a b'') / N - theta' 2 (a a' + b b') / N`;
/// - `roll`, `pitch`, `yaw` (R = Rz Ry Rx): `w = E rpy'` with `E = [[c_y c_p, -s_y, 0],
///   [s_y c_p, c_y, 0], [-s_p, 0, 1]]`, so `rpy' = E^-1 w` ([`rpy_rates`]) and
///   `rpy'' = E^-1 (w_dot - E' rpy')` ([`rpy_derivatives`]).
///
/// # Errors
/// [`WholeError::Input`] where a coordinate has no rate: an `atan2` of a vanishing column, or
/// the roll-pitch-yaw chart at pitch = ±pi/2.
pub(super) fn coordinate_rates(
    task: &[TaskCoordinate],
    frame: &Frame<f64>,
    m: &FrameMotion,
    rates: &mut [f64],
    accelerations: &mut [f64],
) -> Result<(), WholeError> {
    let r = &frame.rot;
    let undefined = |what: &str| WholeError::Input {
        reason: format!("the task coordinate {what} has no rate here (a chart singularity)"),
    };
    // The chart's rates, once, only for a task that has them.
    let rpy_motion = if task.iter().any(|t| t.axis.is_orientation()) {
        Some(
            rpy_derivatives(rotation_to_rpy(r), &m.w, &m.w_dot)
                .ok_or_else(|| undefined("roll-pitch-yaw"))?,
        )
    } else {
        None
    };
    for (k, t) in task.iter().enumerate() {
        let (rate, acceleration) = match t.axis {
            TaskAxis::X => (m.v.x, m.a.x),
            TaskAxis::Y => (m.v.y, m.a.y),
            TaskAxis::Z => (m.v.z, m.a.z),
            TaskAxis::Rx | TaskAxis::Ry | TaskAxis::Rz => {
                // (column of R, row of a, row of b), as in `frame_coordinates`.
                let (c, ia, ib) = match t.axis {
                    TaskAxis::Rx => (1, 2, 1),
                    TaskAxis::Ry => (2, 0, 2),
                    _ => (0, 1, 0),
                };
                let col: Vector3<f64> = r.column(c).into();
                let d1 = m.w.cross(&col);
                let d2 = m.w_dot.cross(&col) + m.w.cross(&d1);
                let (a, b) = (col[ia], col[ib]);
                let n = a * a + b * b;
                if n < 1e-12 {
                    return Err(undefined(t.axis.as_str()));
                }
                let rate = (b * d1[ia] - a * d1[ib]) / n;
                let acceleration =
                    (b * d2[ia] - a * d2[ib]) / n - rate * 2.0 * (a * d1[ia] + b * d1[ib]) / n;
                (rate, acceleration)
            }
            TaskAxis::Roll | TaskAxis::Pitch | TaskAxis::Yaw => {
                let slot = t.axis.jacobian_row() - 3;
                let (d1, d2) = rpy_motion.ok_or_else(|| undefined("roll-pitch-yaw"))?;
                (d1[slot], d2[slot])
            }
        };
        rates[k] = rate;
        accelerations[k] = acceleration;
    }
    Ok(())
}

/// `rpy'` and `rpy''` of a frame at the roll-pitch-yaw angles `rpy` turning with `w`, `w_dot`
/// (`R = Rz Ry Rx`, `w = E rpy'`): `rpy' = E^-1 w`, `rpy'' = E^-1 (w_dot - E' rpy')`; `None`
/// at the chart's singularity (pitch = ±pi/2).
#[must_use]
pub fn rpy_derivatives(
    rpy: [f64; 3],
    w: &Vector3<f64>,
    w_dot: &Vector3<f64>,
) -> Option<(Vector3<f64>, Vector3<f64>)> {
    let d1 = rpy_rates(rpy, *w)?;
    let [_, p, y] = rpy;
    let (sp, cp) = p.sin_cos();
    let (sy, cy) = y.sin_cos();
    let (pd, yd) = (d1[1], d1[2]);
    // E' = dE/dt: columns (roll, pitch, yaw).
    let e_dot = Matrix3::new(
        -sy * yd * cp - cy * sp * pd,
        -cy * yd,
        0.0,
        cy * yd * cp - sy * sp * pd,
        -sy * yd,
        0.0,
        -cp * pd,
        0.0,
        0.0,
    );
    let d2 = rpy_rates(rpy, w_dot - e_dot * d1)?;
    Some((d1, d2))
}

/// The whole task's rates and accelerations (groups in the order of
/// [`crate::model::Composition::task`]) for the motion `motion` of the robot placed in `ws`,
/// whose configuration moves with `ud`, `udd` (the same rates `motion` was computed from).
///
/// A `part` group of a parallel part is its platform coordinates, so its rates are the part's
/// `ud`, `udd`; of a serial part, its own task coordinates, from the part's motion relative to
/// its base; a `frame` group, the coordinates of its site in the world.
///
/// # Errors
/// As [`coordinate_rates`].
pub(super) fn task_rates(
    robot: &Robot,
    ws: &Workspace,
    motion: &WholeMotion,
    ud: &super::Configuration,
    udd: &super::Configuration,
) -> Result<(Vec<f64>, Vec<f64>), WholeError> {
    let mut rates = Vec::new();
    let mut accelerations = Vec::new();
    for g in &robot.composition.task {
        let (mut r, mut a) = (vec![0.0; g.dim()], vec![0.0; g.dim()]);
        group_rates(g, ws, motion, ud, udd, &mut r, &mut a)?;
        rates.extend(r);
        accelerations.extend(a);
    }
    Ok((rates, accelerations))
}

fn group_rates(
    g: &TaskGroup,
    ws: &Workspace,
    motion: &WholeMotion,
    ud: &super::Configuration,
    udd: &super::Configuration,
    rates: &mut [f64],
    accelerations: &mut [f64],
) -> Result<(), WholeError> {
    match &g.source {
        TaskSource::Part(PartId::Parallel(i)) => {
            rates.copy_from_slice(&ud.parallel[*i]);
            accelerations.copy_from_slice(&udd.parallel[*i]);
            Ok(())
        }
        TaskSource::Part(PartId::Serial(i)) => {
            let slot = &ws.serial[*i];
            let n = slot.model.nq();
            let relative = serial_relative_motions(ws, *i, &ud.serial[*i], &udd.serial[*i]);
            let flange = slot.data.frame(n);
            let tool = tool_frame(&slot.model, flange);
            let m = relative[n].shifted(&(tool.pos - flange.pos));
            coordinate_rates(&slot.model.task, &tool, &m, rates, accelerations)
        }
        TaskSource::Frame {
            part,
            site,
            coordinates,
        } => {
            let frame = ws.site_frame(*part, *site);
            let m = motion.site(*part, *site);
            coordinate_rates(coordinates, &frame, &m, rates, accelerations)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runtime::rpy_to_rotation;

    /// Along `rpy(t) = rpy0 + t r1 + t²/2 r2`, the rotation's angular velocity and acceleration
    /// (central differences of `R(t) R(0)^T`, no chart code) give back `r1` and `r2`.
    #[test]
    fn rpy_derivatives_invert_the_chart_rates() {
        let (rpy0, r1, r2) = ([0.3, -0.7, 1.1], [0.4, 0.9, -0.5], [-0.8, 0.3, 0.6]);
        let at = |t: f64| {
            rpy_to_rotation(std::array::from_fn(|k| {
                rpy0[k] + t * r1[k] + 0.5 * t * t * r2[k]
            }))
        };
        let vee = |m: Matrix3<f64>| {
            let s = (m - m.transpose()) * 0.5;
            Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
        };
        // w(t) = vee(R'(t) R(t)^T), by central differences, and w' from w(±h).
        let h = 1e-4;
        let w_at = |t: f64| {
            let e = 1e-5;
            vee((at(t + e) - at(t - e)) / (2.0 * e) * at(t).transpose())
        };
        let (w, w_dot) = (w_at(0.0), (w_at(h) - w_at(-h)) / (2.0 * h));
        let (d1, d2) = rpy_derivatives(rpy0, &w, &w_dot).unwrap();
        assert!((d1 - Vector3::from(r1)).norm() < 1e-8, "{d1} vs {r1:?}");
        assert!((d2 - Vector3::from(r2)).norm() < 1e-6, "{d2} vs {r2:?}");
    }
}
