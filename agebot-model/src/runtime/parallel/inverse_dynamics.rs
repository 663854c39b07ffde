//! Inverse dynamics of a parallel part: every chain's recursive Newton–Euler and the
//! platform's Newton–Euler equations, closed through the Jacobians of the statics (paper
//! eqs. 30–34) by virtual work.
//!
//! Why the statics' five steps carry over. Cut the loops at the attachment points D_i: chain i
//! is then a serial chain whose joints (passive ones included) would need the forces
//! `tau_i = M_i Θdd_i + C_i Θd_i + g_i` (the serial RNEA, in F_i0 with the chain's gravity)
//! to move as the closed mechanism makes it move, and the free platform would need the
//! wrench `(f_e, m_e)` at O_e. By d'Alembert's principle the actuators' virtual work equals
//! the sum of those over every virtual motion that keeps the loops closed (the passive joints
//! carry no torque, the joint reactions do no work). With `δΘ_i = J_i^-1 R_i^T δD_i` (eq. 24),
//! `δD_i = δO_e + δφ x r_i`, and `δq = (J_e^b)^-1 δu` (eq. 26):
//!
//! ```text
//! tau . δq = sum_i tau_i . δΘ_i + f_e . δO_e + m_e . δφ
//!          = (sum_i F_Di + f_e) . δO_e + (sum_i r_i x F_Di + m_e) . δφ,   F_Di = R_i J_i^-T tau_i
//! ```
//!
//! for every `δu`, so `tau = (J_e^b)^T L` with `L` the load on the platform's velocity
//! coordinates: the moment about O_e for a spherical platform, the in-plane force for a planar
//! one ([`super::project_wrench`]). These are eqs. 30, 31, 33 and 34 with the chains' gravity
//! compensation replaced by their inverse dynamics and the platform's weight by its
//! Newton–Euler load. The actual motion is one of the virtual ones, hence the power balance
//! `tau . qd = d(T + V)/dt`, which the tests check.

use super::igm::check_input;
use super::statics::{actuate_platform, attachment_force};
use super::{
    ParallelData, compute_accelerations, compute_configuration, platform_twist, platform_twist_dot,
};
use crate::math::{Frame, Real};
use crate::model::ParallelModel;
use crate::runtime::KinematicsError;
use crate::runtime::compute_inverse_dynamics as chain_inverse_dynamics;
use nalgebra::{DVector, Vector3};

/// Computes the actuator forces/torques (m values: N for prismatic, N m for revolute
/// actuators) that move the part along the platform motion `x`, `xd`, `xdd` (spherical: XYZ
/// Euler angles, rad, and their first and second derivatives; planar: the platform point, m),
/// gravity included: the parallel counterpart of the serial
/// [`crate::runtime::compute_inverse_dynamics`].
///
/// Same sign convention as [`super::compute_gravity`] (what the actuators apply), which it
/// equals when `xd = xdd = 0`. The steps (see the module documentation for why):
/// 1. the IIGM (eqs. 23–25, [`compute_accelerations`]) gives every chain joint's velocity and
///    acceleration, passive ones included;
/// 2. each chain's RNEA in F_i0 gives the forces `tau_i` of all its joints;
/// 3. `F_Di = R_i J_i^-T tau_i` (as eq. 30) and their moments about O_e (as eq. 31);
/// 4. the platform's Newton–Euler load about O_e, in F_b: the force `f = m (a_cg - g)` at the
///    rotated centre of gravity `c = R_e^b cg_e`, `a_cg = a_e + omega_dot x c + omega x (omega
///    x c)`, and the moment `c x f + I omega_dot + omega x I omega` with `I = R_e^b I_e
///    R_e^bT` (as eqs. 32–33);
/// 5. `tau = (J_e^b)^T L` (eq. 34) with `L` the load on the platform's velocity coordinates.
///
/// Preconditions: the configuration at `x` ([`compute_configuration`]: IGM, closure inverses,
/// `(J_e^b)^-1`). Leaves the chain velocities and accelerations of the IIGM in `data`.
///
/// # Panics
/// If `xd` or `xdd` has the wrong length.
#[track_caller]
pub fn compute_inverse_dynamics<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
    x: &[T],
    xd: &[T],
    xdd: &[T],
) -> &'d DVector<T> {
    debug_assert!(data.fits(model), "the workspace was made for another model");
    compute_accelerations(model, data, x, xd, xdd);
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for (i, chain) in model.chains.iter().enumerate() {
        let tau = chain_inverse_dynamics(
            &chain.serial,
            &mut data.chains[i],
            &data.q[i],
            &data.qd[i],
            &data.qdd[i],
        );
        let f = attachment_force(chain, &data.closure_inverse[i], tau);
        force += f;
        moment += data.attach[i].cross(&f);
    }
    let (f, m) = platform_load(model, &data.platform, x, xd, xdd);
    force += f;
    moment += m;
    actuate_platform(
        model,
        &data.jacobian_inverse,
        &force,
        &moment,
        &mut data.inverse_dynamics,
    );
    &data.inverse_dynamics
}

/// The force (at O_e) and the moment (about O_e) in F_b that the platform needs to move with
/// `x`, `xd`, `xdd` against gravity: its Newton–Euler equations with the inertia about its
/// centre of gravity rotated into F_b. A planar platform does not turn and has its centre of
/// gravity at its point, so only `m (a - g)` remains.
fn platform_load<T: Real>(
    model: &ParallelModel,
    pose: &Frame<T>,
    x: &[T],
    xd: &[T],
    xdd: &[T],
) -> (Vector3<T>, Vector3<T>) {
    let body = &model.platform;
    let (_, omega) = platform_twist(&model.motion, x, xd);
    let (a, omega_dot) = platform_twist_dot(&model.motion, x, xd, xdd);
    let cg = pose.rot * body.cg.map(T::from_f64);
    let a_cg = a + omega_dot.cross(&cg) + omega.cross(&omega.cross(&cg));
    let force = (a_cg - model.gravity.map(T::from_f64)) * T::from_f64(body.mass);
    let inertia = pose.rot * body.inertia.map(T::from_f64) * pose.rot.transpose();
    let moment = cg.cross(&force) + inertia * omega_dot + omega.cross(&(inertia * omega));
    (force, moment)
}

/// The actuator forces for the platform motion `x`, `xd`, `xdd` ([`compute_inverse_dynamics`]),
/// with the configuration's checks.
///
/// # Errors
/// As [`compute_configuration`]; [`KinematicsError::Unsupported`] or
/// [`KinematicsError::NonFinite`] for an `xd` or `xdd` of the wrong length or with NaN/inf.
pub fn inverse_dynamics(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
    xd: &[f64],
    xdd: &[f64],
) -> Result<Vec<f64>, KinematicsError> {
    check_input(model, "xd", xd)?;
    check_input(model, "xdd", xdd)?;
    compute_configuration(model, data, x)?;
    Ok(compute_inverse_dynamics(model, data, x, xd, xdd)
        .iter()
        .copied()
        .collect())
}
