//! Gravity compensation of a serial chain (paper eqs. 19–21).

use super::{SerialData, forward_kinematics};
use crate::math::Real;
use crate::model::{JointKind, SerialModel};
use nalgebra::{DVector, Vector3};

/// Computes the joint forces/torques that hold the chain still against gravity,
/// `tau = sum_i J_cg,i^T (-m_i g) = dV/dq` (paper eqs. 19–21: the Jacobians of the centres of
/// gravity, transposed, applied to the gravity forces "taken negatively because of
/// compensation purposes"). N for prismatic joints, N m for revolute ones; includes the payload.
///
/// `J_cg,i^T f_i` summed over the bodies beyond joint `j` is accumulated from the flange
/// towards the base as a force `F` and a moment `M` about the base origin, so that
/// `tau_j = z_{j-1} . F` (prismatic) or `z_{j-1} . (M - O_{j-1} x F)` (revolute): the same
/// sum as eq. 20, in O(n) instead of O(n²).
#[track_caller]
pub fn compute_gravity<'d, T: Real>(
    model: &SerialModel,
    data: &'d mut SerialData<T>,
    q: &[T],
) -> &'d DVector<T> {
    compute_gravity_in(model, data, q, model.gravity.map(T::from_f64))
}

/// [`compute_gravity`] with the gravity `g` (m/s², base frame) given instead of the model's:
/// a part mounted on a moving frame feels gravity turned by its parent's configuration
/// ([`crate::runtime::whole`]).
#[track_caller]
pub fn compute_gravity_in<'d, T: Real>(
    model: &SerialModel,
    data: &'d mut SerialData<T>,
    q: &[T],
    g: Vector3<T>,
) -> &'d DVector<T> {
    forward_kinematics(model, data, q);
    let n = model.nq();
    let weight = |mass: f64| -> Vector3<T> { g * T::from_f64(-mass) };
    let mut force = weight(model.payload.mass);
    let mut moment = data.cg[n].cross(&force);
    for j in (0..n).rev() {
        let f = weight(model.links[j].mass);
        force += f;
        moment += data.cg[j].cross(&f);
        let z = data.frames[j].z_axis();
        data.gravity[j] = match model.joints[j].kind {
            JointKind::Prismatic => z.dot(&force),
            JointKind::Revolute => z.dot(&(moment - data.frames[j].pos.cross(&force))),
        };
    }
    &data.gravity
}
