//! Direct geometric model (DGM) of a serial chain.

use super::SerialData;
use crate::math::{Frame, Real, dh_transform};
use crate::model::{JointKind, SerialModel};
use nalgebra::Vector3;

/// Computes the frames `t_0_k` of every link and the link centres of gravity, and returns the
/// flange pose `t_0_n` (paper eq. 3: `T_n^0 = prod T_k^{k-1}(q_k)`).
///
/// `q` has `nq` entries: rad for revolute joints, m for prismatic ones. Also fills the
/// centres of gravity in F_0 (paper eq. 19), which gravity and the energy use.
///
/// # Panics
/// If `q.len() != model.nq()` or `data` was made for another model (programming errors).
#[track_caller]
pub fn forward_kinematics<'d, T: Real>(
    model: &SerialModel,
    data: &'d mut SerialData<T>,
    q: &[T],
) -> &'d Frame<T> {
    assert_eq!(
        q.len(),
        model.nq(),
        "q has {} entries, the part has {} joints",
        q.len(),
        model.nq()
    );
    debug_assert!(data.fits(model), "the workspace was made for another model");
    // Without a base frame F_0 stays the identity, and traced code for such a part is unchanged.
    if let Some(base) = &model.base {
        data.frames[0] = Frame {
            rot: base.rot.map(T::from_f64),
            pos: base.pos.map(T::from_f64),
        };
    }
    for (k, joint) in model.joints.iter().enumerate() {
        let c = T::from_f64;
        let (sa, ca) = joint.sin_cos_alpha;
        let link = match joint.kind {
            JointKind::Revolute => {
                let (st, ct) = (c(joint.dh.theta) + q[k]).sin_cos();
                dh_transform(st, ct, c(joint.dh.d), c(joint.dh.a), c(sa), c(ca))
            }
            JointKind::Prismatic => {
                let (st, ct) = joint.sin_cos_theta;
                dh_transform(
                    c(st),
                    c(ct),
                    c(joint.dh.d) + q[k],
                    c(joint.dh.a),
                    c(sa),
                    c(ca),
                )
            }
        };
        data.frames[k + 1] = data.frames[k].compose(&link);
        let cg = model.links[k].cg.map(T::from_f64);
        data.cg[k] = data.frames[k + 1].transform_point(&cg);
    }
    let n = model.nq();
    data.cg[n] = data.frames[n].transform_point(&model.payload.cg.map(T::from_f64));
    &data.frames[n]
}

/// The angular velocity `w_k` of every frame F_k and the velocity of its origin, in F_0, for
/// joint velocities `qd` at the frames of the last [`forward_kinematics`] (into
/// `data.omega`, `data.origin_velocity`): the outward recursion of the velocity kinematics
/// (Siciliano et al. eqs. 3.20–3.21, joint by joint).
pub(super) fn frame_velocities<T: Real>(model: &SerialModel, data: &mut SerialData<T>, qd: &[T]) {
    data.omega[0] = Vector3::zeros();
    data.origin_velocity[0] = Vector3::zeros();
    for (k, joint) in model.joints.iter().enumerate() {
        let z = data.frames[k].z_axis();
        let mut w = data.omega[k];
        let mut v = data.origin_velocity[k];
        match joint.kind {
            JointKind::Revolute => w += z * qd[k],
            JointKind::Prismatic => v += z * qd[k],
        }
        v += w.cross(&(data.frames[k + 1].pos - data.frames[k].pos));
        data.omega[k + 1] = w;
        data.origin_velocity[k + 1] = v;
    }
}
