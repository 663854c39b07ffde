//! Inverse geometric model (IGM) of a serial part: closed form (paper eqs. 5–8) or numeric.

use super::{KinematicsError, SerialData, compute_jacobian, task_coordinates};
use crate::model::{IgmMethod, SerialModel, TaskAxis};
use faer::Mat;
use faer::linalg::solvers::Solve;
use std::f64::consts::{PI, TAU};

/// Wraps an angle to `(-pi, pi]`.
fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(TAU);
    if a > PI { a - TAU } else { a }
}

/// Solves the IGM with the part's method.
///
/// `x`: the task coordinates (in the part's order). `elbow_positive` overrides the model's
/// default branch of the closed form; `seed` is the start of the numeric solver (default
/// q = 0). Returns nq joint coordinates; angles wrapped to `(-pi, pi]`.
///
/// # Errors
/// [`KinematicsError::Unreachable`] with the distance out of reach (closed form),
/// [`KinematicsError::NoConvergence`] (numeric), [`KinematicsError::NonFinite`].
pub fn igm(
    model: &SerialModel,
    data: &mut SerialData<f64>,
    x: &[f64],
    elbow_positive: Option<bool>,
    seed: Option<&[f64]>,
) -> Result<Vec<f64>, KinematicsError> {
    if x.len() != model.task.len() || model.task.is_empty() {
        return Err(KinematicsError::Unsupported {
            reason: format!(
                "part `{}` has {} task coordinates, {} values were given",
                model.name,
                model.task.len(),
                x.len()
            ),
        });
    }
    if x.iter().any(|v| !v.is_finite()) {
        return Err(KinematicsError::NonFinite { name: "x".into() });
    }
    match model.igm {
        IgmMethod::PlanarPrrr {
            elbow_positive: default,
        } => igm_planar_prrr(model, x, elbow_positive.unwrap_or(default)).map(|q| q.to_vec()),
        IgmMethod::Numeric => igm_numeric(model, data, x, seed),
    }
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
/// # Errors
/// [`KinematicsError::Unreachable`] when the wrist point is farther than `L2 + L3` or nearer
/// than `|L2 - L3|` from joint 2, with the margin in metres.
///
/// # Panics
/// If the model's IGM method is not `PlanarPrrr` (validation guarantees the structure).
pub fn igm_planar_prrr(
    model: &SerialModel,
    x: &[f64],
    elbow_positive: bool,
) -> Result<[f64; 4], KinematicsError> {
    assert!(
        matches!(model.igm, IgmMethod::PlanarPrrr { .. }),
        "the part's IGM is not planar_prrr"
    );
    let [j1, j2, j3, j4] = [
        &model.joints[0],
        &model.joints[1],
        &model.joints[2],
        &model.joints[3],
    ];
    let task = |axis: TaskAxis| {
        model
            .task
            .iter()
            .position(|t| t.axis == axis)
            .map_or((0.0, 0.0), |k| (x[k], model.task[k].zero))
    };
    let ((px, _), (py, _), (pz, _), (rz, zero)) = (
        task(TaskAxis::X),
        task(TaskAxis::Y),
        task(TaskAxis::Z),
        task(TaskAxis::Rz),
    );
    let (s0, c0) = j1.sin_cos_theta;
    // Into the carriage frame F_1 (rotated by joint 1's fixed theta, shifted by L1 = a1).
    let (u, v) = (c0 * px + s0 * py - j1.dh.a, -s0 * px + c0 * py);
    let psi = rz + zero - j1.dh.theta;
    let (l2, l3, l4) = (j2.dh.a, j3.dh.a, j4.dh.a);
    let (wx, wy) = (u - l4 * psi.cos(), v - l4 * psi.sin());
    let reach = wx.hypot(wy);
    let c2 = (reach * reach - l2 * l2 - l3 * l3) / (2.0 * l2 * l3);
    if !(-1.0 - 1e-12..=1.0 + 1e-12).contains(&c2) {
        let (near, far) = ((l2 - l3).abs(), l2 + l3);
        let margin = if reach > far {
            reach - far
        } else {
            near - reach
        };
        return Err(KinematicsError::Unreachable {
            reason: format!(
                "the wrist point (joint 4 axis) is {reach:.6} m from joint 2, joints 2-3 reach {near:.6} to {far:.6} m"
            ),
            margin,
        });
    }
    // Within 1e-12 of the boundary the target is on it (the arm stretched or folded): the
    // rounding of |w| would otherwise turn theta2 = 0 into sqrt(eps) = 1e-8 rad and hide the
    // singularity from the IIGM.
    let c2 = if c2.abs() > 1.0 - 1e-12 {
        c2.signum()
    } else {
        c2
    };
    let s2 = (1.0 - c2 * c2).sqrt() * if elbow_positive { 1.0 } else { -1.0 };
    let phi2 = s2.atan2(c2);
    let phi1 = wy.atan2(wx) - (l3 * s2).atan2(l2 + l3 * c2);
    let phi3 = psi - phi1 - phi2;
    let d1 = pz - j1.dh.d - j2.dh.d - j3.dh.d - j4.dh.d;
    Ok([
        d1,
        wrap(phi1 - j2.dh.theta),
        wrap(phi2 - j3.dh.theta),
        wrap(phi3 - j4.dh.theta),
    ])
}

/// Most iterations of the numeric IGM.
pub const NUMERIC_IGM_MAX_ITERATIONS: usize = 200;
/// The numeric IGM stops when the task residual is below this (m and rad mixed, as the task).
pub const NUMERIC_IGM_TOLERANCE: f64 = 1e-12;

/// The numeric IGM: damped least squares (Levenberg–Marquardt) on the task residual with a
/// backtracking line search, from `seed` (default q = 0).
///
/// Each step solves `(J J^T + lambda² I) y = r`, `dq = J^T y` on the task rows, halves the
/// step until the residual decreases, and adapts `lambda`: small near a solution (quadratic
/// convergence of Gauss–Newton), large near singularities (bounded steps).
///
/// # Errors
/// [`KinematicsError::NoConvergence`] when the residual does not fall below
/// [`NUMERIC_IGM_TOLERANCE`] within [`NUMERIC_IGM_MAX_ITERATIONS`]: the target is
/// unreachable, or the seed is too far from a solution.
pub fn igm_numeric(
    model: &SerialModel,
    data: &mut SerialData<f64>,
    x: &[f64],
    seed: Option<&[f64]>,
) -> Result<Vec<f64>, KinematicsError> {
    let n = model.nq();
    let m = model.task.len();
    let mut q = seed.map_or_else(|| vec![0.0; n], <[f64]>::to_vec);
    if q.len() != n || q.iter().any(|v| !v.is_finite()) {
        return Err(KinematicsError::NonFinite {
            name: "seed".into(),
        });
    }
    let mut current = vec![0.0; m];
    let residual =
        |model: &SerialModel, data: &mut SerialData<f64>, q: &[f64], out: &mut Vec<f64>| {
            let flange = *super::forward_kinematics(model, data, q);
            task_coordinates(model, &flange, out);
            for (k, (o, target)) in out.iter_mut().zip(x).enumerate() {
                *o = target - *o;
                if model.task[k].axis.is_rotation() {
                    *o = wrap(*o);
                }
            }
            out.iter().map(|r| r * r).sum::<f64>().sqrt()
        };
    let mut norm = residual(model, data, &q, &mut current);
    let mut lambda = 1e-3;
    let mut trial = vec![0.0; n];
    let mut trial_residual = vec![0.0; m];
    for iteration in 0..NUMERIC_IGM_MAX_ITERATIONS {
        if norm < NUMERIC_IGM_TOLERANCE {
            return Ok(q
                .iter()
                .zip(&model.joints)
                .map(|(v, j)| {
                    if j.kind == crate::model::JointKind::Revolute {
                        wrap(*v)
                    } else {
                        *v
                    }
                })
                .collect());
        }
        let jac = compute_jacobian(model, data, &q);
        let jt = super::task_jacobian(model, jac);
        let a = &jt * jt.transpose() + Mat::<f64>::identity(m, m) * (lambda * lambda);
        let r = Mat::from_fn(m, 1, |i, _| current[i]);
        let y = a.partial_piv_lu().solve(&r);
        let dq = jt.transpose() * &y;
        let mut step = 1.0;
        let mut improved = false;
        while step > 1e-6 {
            for i in 0..n {
                trial[i] = q[i] + step * dq[(i, 0)];
            }
            let t = residual(model, data, &trial, &mut trial_residual);
            if t.is_finite() && t < norm {
                q.copy_from_slice(&trial);
                current.copy_from_slice(&trial_residual);
                norm = t;
                improved = true;
                break;
            }
            step *= 0.5;
        }
        lambda = if improved && step == 1.0 {
            (lambda * 0.1).max(1e-12)
        } else {
            (lambda * 10.0).min(1e3)
        };
        if !improved && lambda >= 1e3 {
            return Err(KinematicsError::NoConvergence {
                reason: "the residual stopped decreasing (target unreachable, or a local minimum from this seed)".into(),
                iterations: iteration + 1,
                residual: norm,
            });
        }
    }
    Err(KinematicsError::NoConvergence {
        reason: "the iteration limit was reached".into(),
        iterations: NUMERIC_IGM_MAX_ITERATIONS,
        residual: norm,
    })
}
