//! Task coordinates of the flange.

use crate::math::{Frame, Real};
use crate::model::{SerialModel, TaskAxis};

/// Writes the task coordinates of `flange` (a pose `t_0_n`) into `out` (one per task
/// coordinate): positions in m, rotations in rad as defined on [`crate::model::TaskCoordinate`].
///
/// # Panics
/// If `out.len()` differs from the number of task coordinates.
#[track_caller]
pub fn task_coordinates<T: Real>(model: &SerialModel, flange: &Frame<T>, out: &mut [T]) {
    assert_eq!(
        out.len(),
        model.task.len(),
        "one output per task coordinate"
    );
    let r = &flange.rot;
    for (o, t) in out.iter_mut().zip(&model.task) {
        *o = match t.axis {
            TaskAxis::X => flange.pos.x,
            TaskAxis::Y => flange.pos.y,
            TaskAxis::Z => flange.pos.z,
            TaskAxis::Rx => r[(2, 1)].atan2(r[(1, 1)]) - T::from_f64(t.zero),
            TaskAxis::Ry => r[(0, 2)].atan2(r[(2, 2)]) - T::from_f64(t.zero),
            TaskAxis::Rz => r[(1, 0)].atan2(r[(0, 0)]) - T::from_f64(t.zero),
        };
    }
}
