//! Task coordinates of the flange.

use crate::math::{Frame, Real};
use crate::model::{SerialModel, TaskAxis, TaskCoordinate};

/// Writes the task coordinates of `flange` (a pose `t_0_n`) into `out` (one per task
/// coordinate): positions in m, rotations in rad as defined on [`crate::model::TaskCoordinate`].
///
/// # Panics
/// If `out.len()` differs from the number of task coordinates.
#[track_caller]
pub fn task_coordinates<T: Real>(model: &SerialModel, flange: &Frame<T>, out: &mut [T]) {
    frame_coordinates(&model.task, flange, out);
}

/// Writes the coordinates `task` of the pose `frame` into `out`, as [`task_coordinates`] does
/// for a flange: the whole robot's `frame` task groups use it on poses in the world frame.
///
/// # Panics
/// If `out.len()` differs from `task.len()`.
#[track_caller]
pub fn frame_coordinates<T: Real>(task: &[TaskCoordinate], frame: &Frame<T>, out: &mut [T]) {
    assert_eq!(out.len(), task.len(), "one output per task coordinate");
    let r = &frame.rot;
    for (o, t) in out.iter_mut().zip(task) {
        *o = match t.axis {
            TaskAxis::X => frame.pos.x,
            TaskAxis::Y => frame.pos.y,
            TaskAxis::Z => frame.pos.z,
            TaskAxis::Rx => r[(2, 1)].atan2(r[(1, 1)]) - T::from_f64(t.zero),
            TaskAxis::Ry => r[(0, 2)].atan2(r[(2, 2)]) - T::from_f64(t.zero),
            TaskAxis::Rz => r[(1, 0)].atan2(r[(0, 0)]) - T::from_f64(t.zero),
        };
    }
}
