//! IIGM of a parallel part through the chain Jacobians (paper eqs. 23–25).
//!
//! Chain i is the serial chain B_i … D_i whose "task" is its attachment point: its closure
//! Jacobian `J_i` (the rows of the flange-origin velocity that the closure fixes, in F_i0) is
//! square, and `Θd_i = J_i^-1 Ẋ_i`, `Θdd_i = J_i^-1 (Ẍ_i - Jd_i Θd_i)` with `Ẋ_i`, `Ẍ_i` the
//! velocity and acceleration of D_i from the platform motion (eq. 23). The actuated rows of
//! every chain, stacked, are the part's `qd`, `qdd`.
//!
//! Generic over [`Real`] and straight-line; the `f64` entry point
//! [`super::compute_configuration`] checks the conditioning first.

use super::linalg::inverse_small;
use super::{ParallelData, platform_twist, platform_twist_dot};
use crate::math::Real;
use crate::model::ParallelModel;
use crate::runtime::{compute_jacobian, compute_jacobian_dot};
use nalgebra::{DMatrix, DVector, Vector3};

/// Computes every chain's geometric Jacobian (paper eq. 16, serial algorithm, in F_i0) at the
/// chain coordinates in `data` (from the IGM).
#[track_caller]
pub fn compute_chain_jacobians<T: Real>(model: &ParallelModel, data: &mut ParallelData<T>) {
    debug_assert!(data.fits(model), "the workspace was made for another model");
    for (i, chain) in model.chains.iter().enumerate() {
        compute_jacobian(&chain.serial, &mut data.chains[i], &data.q[i]);
    }
}

/// The closure Jacobian of chain `i` (c x c: the first c rows of its linear Jacobian, in F_i0)
/// from the last [`compute_chain_jacobians`].
#[must_use]
pub fn closure_jacobian<T: Real>(
    model: &ParallelModel,
    data: &ParallelData<T>,
    i: usize,
) -> DMatrix<T> {
    let c = model.motion.closure_dim();
    let j = data.chains[i].jacobian();
    DMatrix::from_fn(c, j.ncols(), |r, k| j[(r, k)])
}

/// Inverts every chain's closure Jacobian (`(J_i3^i0)^-1` of eqs. 24–26, 30), after
/// [`compute_chain_jacobians`]. Not finite at a chain singularity: check first.
pub fn compute_closure_inverses<T: Real>(model: &ParallelModel, data: &mut ParallelData<T>) {
    for i in 0..model.chains.len() {
        data.closure_inverse[i] = inverse_small(&closure_jacobian(model, data, i));
    }
}

/// `J_i^-1 v` for the first `c` components of `v` (in F_i0), written into `out`.
fn solve_closure<T: Real>(inverse: &DMatrix<T>, v: &Vector3<T>, out: &mut [T]) {
    for (r, o) in out.iter_mut().enumerate() {
        let mut s = T::zero();
        for k in 0..inverse.ncols() {
            s += inverse[(r, k)] * v[k];
        }
        *o = s;
    }
}

/// IIGM for velocities (paper eqs. 23–24): each chain's joint velocities and the actuated
/// velocities `qd` (m; m/s or rad/s) for the platform rates `xd` (spherical: Euler angle rates,
/// rad/s, `omega = E(X) Xd`; planar: m/s).
///
/// Preconditions: the IGM at `x` ([`super::compute_igm`]) and the closure inverses
/// ([`compute_closure_inverses`]) are in `data` ([`super::compute_configuration`] does both).
#[track_caller]
pub fn compute_velocities<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
    x: &[T],
    xd: &[T],
) -> &'d DVector<T> {
    assert_eq!(
        xd.len(),
        model.dim(),
        "xd has {} entries, the platform has {}",
        xd.len(),
        model.dim()
    );
    let (v, omega) = platform_twist(&model.motion, x, xd);
    let mut row = 0;
    for (i, chain) in model.chains.iter().enumerate() {
        // eq. 23: the velocity of D_i, rotated into F_i0.
        let vd = v + omega.cross(&data.attach[i]);
        let local = chain.base.rot.transpose().map(T::from_f64) * vd;
        solve_closure(&data.closure_inverse[i], &local, &mut data.qd[i]);
        for k in 0..chain.actuated {
            data.actuated_velocity[row + k] = data.qd[i][k];
        }
        row += chain.actuated;
    }
    &data.actuated_velocity
}

/// IIGM for accelerations (paper eqs. 23, 25): runs [`compute_velocities`], then each
/// chain's `Θdd_i = J_i^-1 (Ẍ_i - Jd_i Θd_i)` with `Ẍ_i = a_e + omega_dot x r_i + omega x
/// (omega x r_i)` and `Jd_i` from the serial eq. 17. Returns the actuated accelerations `qdd`.
///
/// Preconditions as [`compute_velocities`].
#[track_caller]
pub fn compute_accelerations<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
    x: &[T],
    xd: &[T],
    xdd: &[T],
) -> &'d DVector<T> {
    assert_eq!(
        xdd.len(),
        model.dim(),
        "xdd has {} entries, the platform has {}",
        xdd.len(),
        model.dim()
    );
    compute_velocities(model, data, x, xd);
    let (_, omega) = platform_twist(&model.motion, x, xd);
    let (a, omega_dot) = platform_twist_dot(&model.motion, x, xd, xdd);
    let mut row = 0;
    for (i, chain) in model.chains.iter().enumerate() {
        let r = data.attach[i];
        let ad = a + omega_dot.cross(&r) + omega.cross(&omega.cross(&r));
        let mut local = chain.base.rot.transpose().map(T::from_f64) * ad;
        let jd = compute_jacobian_dot(&chain.serial, &mut data.chains[i], &data.q[i], &data.qd[i]);
        for r in 0..model.motion.closure_dim() {
            for k in 0..chain.nq() {
                local[r] -= jd[(r, k)] * data.qd[i][k];
            }
        }
        solve_closure(&data.closure_inverse[i], &local, &mut data.qdd[i]);
        for k in 0..chain.actuated {
            data.actuated_acceleration[row + k] = data.qdd[i][k];
        }
        row += chain.actuated;
    }
    &data.actuated_acceleration
}
