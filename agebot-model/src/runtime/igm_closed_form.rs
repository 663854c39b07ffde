//! The closed-form IGM of the AGEBOT arm's structure (paper eqs. 5–8).

use super::KinematicsError;
use crate::math::Real;
use crate::model::{IgmMethod, SerialModel, TaskAxis};
use std::f64::consts::{PI, TAU};

/// Wraps an angle to `(-pi, pi]` (non-finite angles pass through).
pub fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(TAU);
    if a > PI { a - TAU } else { a }
}

/// The closed-form IGM of a P R R R chain with parallel axes (paper eqs. 5–8), generalised
/// to any fixed `theta` and offsets of joint 1 and any offsets of joints 2–4.
///
/// In the frame F_1 of the carriage the target is a planar 3R problem: the wrist point
/// `w = p - L4 (cos psi, sin psi)` (eq. 5), `cos theta2` from the law of cosines and
/// `sin theta2 = ±sqrt(1 - cos²)` (eq. 6, the elbow branch), `theta1` (eq. 7) and
/// `theta3 = psi - theta1 - theta2` (eq. 8). With AGEBOT's `theta = pi/2` for joint 1 this is
/// exactly the paper's `w_x = y - L1 - L4 c_phi`, `w_y = -x - L4 s_phi`.
///
/// The two straight-line stages, [`planar_prrr_wrist`] and [`planar_prrr_joints`], are generic
/// so that the code generator traces the same mathematics; only the reach check and the
/// branch sit between them.
///
/// # Errors
/// [`KinematicsError::Unreachable`] when the wrist point is farther than `L2 + L3` or nearer
/// than `|L2 - L3|` from joint 2, with the margin in metres;
/// [`KinematicsError::Unsupported`] when the model's IGM is not `planar_prrr` or its chain does
/// not fit it ([`crate::model::planar_prrr_misfit`]: loading guarantees it, a model edited
/// afterwards may not), [`KinematicsError::InputLength`] unless `x` has 4 values.
pub fn igm_planar_prrr(
    model: &SerialModel,
    x: &[f64],
    elbow_positive: bool,
) -> Result<[f64; 4], KinematicsError> {
    let misfit = if matches!(model.igm, IgmMethod::PlanarPrrr { .. }) {
        crate::model::planar_prrr_misfit(&model.joints, &model.task)
    } else {
        Some("its IGM method is not `planar_prrr`")
    };
    if let Some(why) = misfit {
        return Err(KinematicsError::Unsupported {
            reason: format!(
                "the closed-form IGM `planar_prrr` does not apply to part `{}`: {why}",
                model.name
            ),
        });
    }
    KinematicsError::check_length("x", x, 4)?;
    let wrist = planar_prrr_wrist(model, x);
    let c2 = planar_prrr_check_reach(model, &wrist)?;
    let s2 = (1.0 - c2 * c2).sqrt() * if elbow_positive { 1.0 } else { -1.0 };
    let q = planar_prrr_joints(model, x, &wrist, c2, s2);
    Ok([q[0], wrap(q[1]), wrap(q[2]), wrap(q[3])])
}

/// The wrist point of the closed-form IGM (paper eq. 5) and `cos theta2` (eq. 6).
#[derive(Clone, Copy, Debug)]
pub struct PrrrWrist<T> {
    /// The wrist point (joint 4's axis) in the carriage frame F_1, x (m).
    pub wx: T,
    /// ... and y (m).
    pub wy: T,
    /// The flange angle in F_1, `theta1 + theta2 + theta3` plus the joints' offsets (rad).
    pub psi: T,
    /// `cos(theta2 + offset)` by the law of cosines; outside [-1, 1] when out of reach.
    pub c2: T,
}

/// Stage 1 of the closed-form IGM: the wrist point and `cos theta2` (paper eqs. 5–6).
pub fn planar_prrr_wrist<T: Real>(model: &SerialModel, x: &[T]) -> PrrrWrist<T> {
    let [j1, j2, j3, j4] = [
        &model.joints[0],
        &model.joints[1],
        &model.joints[2],
        &model.joints[3],
    ];
    let c = T::from_f64;
    let task = |axis: TaskAxis| {
        model
            .task
            .iter()
            .position(|t| t.axis == axis)
            .map_or((T::zero(), 0.0), |k| (x[k], model.task[k].zero))
    };
    let ((px, _), (py, _), (rz, zero)) = (task(TaskAxis::X), task(TaskAxis::Y), task(TaskAxis::Rz));
    let (s0, c0) = j1.sin_cos_theta;
    // Into the carriage frame F_1 (rotated by joint 1's fixed theta, shifted by L1 = a1).
    let u = c(c0) * px + c(s0) * py - c(j1.dh.a);
    let v = c(c0) * py - c(s0) * px;
    let psi = rz + c(zero - j1.dh.theta);
    let (sp, cp) = psi.sin_cos();
    let (l2, l3, l4) = (j2.dh.a, j3.dh.a, j4.dh.a);
    let wx = u - c(l4) * cp;
    let wy = v - c(l4) * sp;
    let c2 = (wx * wx + wy * wy - c(l2 * l2 + l3 * l3)) * c(1.0 / (2.0 * l2 * l3));
    PrrrWrist { wx, wy, psi, c2 }
}

/// The reach check between the stages: `cos theta2` in [-1, 1] (snapped onto the boundary
/// within 1e-12: a stretched or folded arm is on it), or how far out of reach the target is.
///
/// # Errors
/// [`KinematicsError::Unreachable`] with the margin in metres.
pub fn planar_prrr_check_reach(
    model: &SerialModel,
    wrist: &PrrrWrist<f64>,
) -> Result<f64, KinematicsError> {
    let (l2, l3) = (model.joints[1].dh.a, model.joints[2].dh.a);
    // One definition with generated code (`agebot-rt`); its error converts into this crate's.
    agebot_rt::planar_prrr_check_reach(l2, l3, wrist.wx, wrist.wy, wrist.c2)
        .map_err(KinematicsError::from)
}

/// Stage 2 of the closed-form IGM: the joint coordinates from the wrist point and the
/// branch's `sin theta2` (paper eqs. 6–8); angles not wrapped.
pub fn planar_prrr_joints<T: Real>(
    model: &SerialModel,
    x: &[T],
    wrist: &PrrrWrist<T>,
    c2: T,
    s2: T,
) -> [T; 4] {
    let [j1, j2, j3, j4] = [
        &model.joints[0],
        &model.joints[1],
        &model.joints[2],
        &model.joints[3],
    ];
    let c = T::from_f64;
    let z = model
        .task
        .iter()
        .position(|t| t.axis == TaskAxis::Z)
        .map_or(T::zero(), |k| x[k]);
    let (l2, l3) = (j2.dh.a, j3.dh.a);
    let phi2 = s2.atan2(c2);
    let phi1 = wrist.wy.atan2(wrist.wx) - (c(l3) * s2).atan2(c(l2) + c(l3) * c2);
    let phi3 = wrist.psi - phi1 - phi2;
    let d1 = z - c(j1.dh.d + j2.dh.d + j3.dh.d + j4.dh.d);
    [
        d1,
        phi1 - c(j2.dh.theta),
        phi2 - c(j3.dh.theta),
        phi3 - c(j4.dh.theta),
    ]
}
