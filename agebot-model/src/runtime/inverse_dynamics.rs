//! Inverse dynamics of a serial chain: the recursive Newton–Euler algorithm.

use super::{SerialData, forward_kinematics};
use crate::math::Real;
use crate::model::{JointKind, SerialModel};
use nalgebra::{DVector, Matrix3, Vector3};

/// Computes the joint forces/torques `tau = M(q) qdd + C(q, qd) qd + g(q)` that produce the
/// accelerations `qdd` at velocities `qd` (recursive Newton–Euler, every vector in F_0).
///
/// Forward pass, link by link: angular velocity and acceleration
/// `w_k = w_{k-1} + z qd_k`, `dw_k = dw_{k-1} + z qdd_k + w_{k-1} x z qd_k` (revolute), and the
/// acceleration of each origin with gravity folded in as a base acceleration `-g`
/// (`a_k = a_{k-1} + dw_k x r + w_k x (w_k x r)`, plus `2 w_k x z qd_k + z qdd_k` for a
/// prismatic joint). Each body (the links and the payload, rigidly on the flange) needs the
/// force `m a_cg` and, about its centre of gravity, the moment `I dw + w x (I w)` with
/// `I = R I_cg R^T`. Backward pass: the force and the moment about the base origin carried by
/// joint k are summed from the flange down, and `tau_k` is their component along the joint
/// axis (as in [`super::compute_gravity`], which equals this with `qd = qdd = 0`).
///
/// Units: N for prismatic joints, N m for revolute ones. Runs [`forward_kinematics`] first.
#[track_caller]
pub fn compute_inverse_dynamics<'d, T: Real>(
    model: &SerialModel,
    data: &'d mut SerialData<T>,
    q: &[T],
    qd: &[T],
    qdd: &[T],
) -> &'d DVector<T> {
    let n = model.nq();
    assert!(
        qd.len() == n && qdd.len() == n,
        "qd and qdd need {n} entries each"
    );
    forward_kinematics(model, data, q);
    let mut w = Vector3::<T>::zeros();
    let mut dw = Vector3::<T>::zeros();
    let mut a = -model.gravity.map(T::from_f64);
    for (k, joint) in model.joints.iter().enumerate() {
        let z = data.frames[k].z_axis();
        let r = data.frames[k + 1].pos - data.frames[k].pos;
        match joint.kind {
            JointKind::Revolute => {
                dw += z * qdd[k] + w.cross(&(z * qd[k]));
                w += z * qd[k];
                a += dw.cross(&r) + w.cross(&w.cross(&r));
            }
            JointKind::Prismatic => {
                a += dw.cross(&r)
                    + w.cross(&w.cross(&r))
                    + w.cross(&(z * qd[k])) * T::from_f64(2.0)
                    + z * qdd[k];
            }
        }
        data.omega[k + 1] = w;
        data.omega_dot[k + 1] = dw;
        data.acceleration[k + 1] = a;
    }
    // Per body (link k is carried by frame k + 1; the payload by the flange frame n): the
    // force it needs and that force's moment plus its own about the base origin.
    let body_wrench =
        |data: &SerialData<T>, frame: usize, body: &crate::model::Body, cg: Vector3<T>| {
            let (w, dw, a) = (
                data.omega[frame],
                data.omega_dot[frame],
                data.acceleration[frame],
            );
            let rel = cg - data.frames[frame].pos;
            let a_cg = a + dw.cross(&rel) + w.cross(&w.cross(&rel));
            let force = a_cg * T::from_f64(body.mass);
            let rot = data.frames[frame].rot;
            let inertia: Matrix3<T> = rot * body.inertia.map(T::from_f64) * rot.transpose();
            let moment = inertia * dw + w.cross(&(inertia * w));
            (force, moment + cg.cross(&force))
        };
    let (mut force, mut moment) = body_wrench(data, n, &model.payload, data.cg[n]);
    for j in (0..n).rev() {
        let (f, m) = body_wrench(data, j + 1, &model.links[j], data.cg[j]);
        force += f;
        moment += m;
        let z = data.frames[j].z_axis();
        data.inverse_dynamics[j] = match model.joints[j].kind {
            JointKind::Prismatic => z.dot(&force),
            JointKind::Revolute => z.dot(&(moment - data.frames[j].pos.cross(&force))),
        };
    }
    &data.inverse_dynamics
}
