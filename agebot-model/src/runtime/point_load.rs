//! Joint forces that hold a point force on a link of a serial chain.

use super::SerialData;
use crate::math::Real;
use crate::model::{JointKind, SerialModel};
use nalgebra::Vector3;

/// Adds to `tau` the joint forces that hold the force `force` (N) acting at `point` (m) on the
/// link of frame `F_frame` (`1..=nq`), both in the chain's base frame F_0:
/// `tau_j += z_j . force` for a prismatic joint `j <= frame`, `z_j . ((point - o_j) x force)`
/// for a revolute one, the transposed Jacobian of the point (paper eq. 18 for a pure force).
/// `force` is what the joints must apply: the load's opposite. Needs the frames of the last
/// [`super::forward_kinematics`].
///
/// # Panics
/// If `frame > nq` or `tau` is shorter than `frame`.
#[track_caller]
pub fn add_point_load<T: Real>(
    model: &SerialModel,
    data: &SerialData<T>,
    frame: usize,
    point: &Vector3<T>,
    force: &Vector3<T>,
    tau: &mut [T],
) {
    for (j, t) in tau.iter_mut().enumerate().take(frame) {
        let axis = data.frame(j);
        let z = axis.z_axis();
        let add = match model.joints[j].kind {
            JointKind::Prismatic => z.dot(force),
            JointKind::Revolute => z.dot(&(point - axis.pos).cross(force)),
        };
        *t += add;
    }
}
