//! The loop-closure equations of the DGM (paper §I-B), generic over [`Real`] so the code
//! generator traces the same residual and Jacobian the interpreter's Newton iterates on.
//!
//! Unknowns: the platform pose `t_b_e` and every chain's passive coordinates (the actuated
//! ones are given). For chain i on the closure rows (`x, y, z`, or `x, y` when planar):
//! `e_i = FK_i(q_i) - R_i^T (O_e + R_e^b D_i^e - B_i)`. Rows are stacked chain by chain;
//! columns are the platform's velocity coordinates (m), then the passive joints chain by chain.

use super::{ParallelData, point_velocity_basis};
use crate::math::{Frame, Real};
use crate::model::ParallelModel;
use crate::runtime::{compute_jacobian, forward_kinematics};
use nalgebra::{DMatrix, DVector};

/// The number of loop-closure equations (and unknowns): chains times closure rows.
#[must_use]
pub fn loop_size(model: &ParallelModel) -> usize {
    model.chains.len() * model.motion.closure_dim()
}

/// The loop-closure residual (m) at the platform pose `platform` with every chain's joint
/// coordinates `chains` (actuated first).
#[must_use]
pub fn loop_residual<T: Real>(
    model: &ParallelModel,
    data: &mut ParallelData<T>,
    platform: &Frame<T>,
    chains: &[Vec<T>],
) -> DVector<T> {
    let c = model.motion.closure_dim();
    let mut r = DVector::zeros(loop_size(model));
    for (i, chain) in model.chains.iter().enumerate() {
        let p = forward_kinematics(&chain.serial, &mut data.chains[i], &chains[i]).pos;
        let d = platform.transform_point(&chain.attach.map(T::from_f64))
            - chain.base.pos.map(T::from_f64);
        let target = chain.base.rot.transpose().map(T::from_f64) * d;
        for k in 0..c {
            r[i * c + k] = p[k] - target[k];
        }
    }
    r
}

/// `d r(s ⊕ delta) / d delta` at `delta = 0` (square, [`loop_size`]): per chain, minus the
/// attachment point's velocity basis in F_i0 (platform columns, eq. 26) and the chain's serial
/// Jacobian (passive columns, eq. 16). The platform's orientation is retracted on the left,
/// `R <- exp(S(delta omega)) R`.
#[must_use]
pub fn loop_jacobian<T: Real>(
    model: &ParallelModel,
    data: &mut ParallelData<T>,
    platform: &Frame<T>,
    chains: &[Vec<T>],
) -> DMatrix<T> {
    let (c, m, n) = (model.motion.closure_dim(), model.dim(), loop_size(model));
    let mut jac = DMatrix::zeros(n, n);
    let mut col = m;
    for (i, chain) in model.chains.iter().enumerate() {
        let r = platform.rot * chain.attach.map(T::from_f64);
        let basis = point_velocity_basis(&model.motion, &r);
        let platform_block = chain.base.rot.transpose().map(T::from_f64) * basis;
        let j = compute_jacobian(&chain.serial, &mut data.chains[i], &chains[i]);
        for k in 0..c {
            for u in 0..m {
                jac[(i * c + k, u)] = -platform_block[(k, u)];
            }
            for p in chain.actuated..chain.nq() {
                jac[(i * c + k, col + p - chain.actuated)] = j[(k, p)];
            }
        }
        col += chain.passive();
    }
    jac
}
