//! The loop-closure equations of the DGM (paper §I-B), generic over [`Real`] so the code
//! generator traces the same residual and Jacobian the interpreter's Newton iterates on.
//!
//! Unknowns: the platform pose `t_b_e` and every chain's passive coordinates (the actuated
//! ones are given). For chain i on the closure rows (`x, y, z`, or `x, y` when planar):
//! `e_i = FK_i(q_i) - R_i^T (O_e + R_e^b D_i^e - B_i)`. Rows are stacked chain by chain;
//! columns are the platform's velocity coordinates (m), then the passive joints chain by chain.

use super::{ParallelData, inverse_small, point_velocity_basis};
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

/// The square of an upper bound of the 2-norm condition number of [`loop_jacobian`] `M` at
/// the configuration in `data`, from blocks the IIGM has already computed: no `N x N` matrix
/// is formed or factored, and no square root taken.
///
/// Eliminating each chain's passive joints gives `M^-1` in closed form. With the closure
/// inverse `J_i^-1 = [G_i; H_i]` (actuated rows, then passive rows; eqs. 24–26), chain i's
/// rows of `M (u; p) = e` read `-P_i u + Jp_i p_i = e_i` (`P_i = R_i^T [omega x r_i]`, the
/// platform block; `Jp_i` the passive columns), so `(J_e^b)^-1 u = -G e` (eq. 26) and
/// `p_i = H_i e_i + H_i P_i u`:
/// `M^-1 = [[-J_e^b G], [H - (H_i P_i)_i J_e^b G]]` with `G`, `H` block diagonal. Then
/// `|M^-1|_2² <= t² + b²`, `t = |J_e^b|_F |G|_F`, `b = |H|_F + |HP|_F t`,
/// `|HP|_F² <= sum_i |H_i|_F² |P_i|_F²`, and `b² <= 2 |H|_F² + 2 |HP|_F² t²` (which costs the
/// bound at most a factor `sqrt 2` and saves its square roots); the bound is `|M|_F²` times
/// that. It exceeds the condition number by a modest factor away from singularities and is
/// infinite (or NaN) when a chain or the platform is singular.
///
/// For P U S chains the reduced DGM computes the same number from the rods
/// ([`super::reduced_condition_bound_squared`], checked against this one).
///
/// Preconditions: chain Jacobians, closure inverses and [`super::compute_jacobian_inverse`]
/// at the configuration ([`super::compute_configuration`]).
#[must_use]
pub fn loop_condition_bound_squared<T: Real>(model: &ParallelModel, data: &ParallelData<T>) -> T {
    let (c, m) = (model.motion.closure_dim(), model.dim());
    let square = |v: T| v * v;
    let zero = T::zero;
    let (mut m2, mut g2, mut h2, mut hp2) = (zero(), zero(), zero(), zero());
    for (i, chain) in model.chains.iter().enumerate() {
        let basis = point_velocity_basis(&model.motion, &data.attach[i]);
        let rt = chain.base.rot.transpose().map(T::from_f64);
        let mut p2 = zero();
        for k in 0..c {
            for u in 0..m {
                let mut s = zero();
                for l in 0..3 {
                    s += rt[(k, l)] * basis[(l, u)];
                }
                p2 += square(s);
            }
        }
        let j = data.chains[i].jacobian();
        let w = &data.closure_inverse[i];
        let (mut jp2, mut gi2, mut hi2) = (zero(), zero(), zero());
        for k in 0..c {
            for p in 0..chain.nq() {
                if p < chain.actuated {
                    gi2 += square(w[(p, k)]);
                } else {
                    jp2 += square(j[(k, p)]);
                    hi2 += square(w[(p, k)]);
                }
            }
        }
        m2 += p2 + jp2;
        g2 += gi2;
        h2 += hi2;
        hp2 += hi2 * p2;
    }
    let je = inverse_small(&data.jacobian_inverse);
    let a2 = je.iter().fold(zero(), |s, v| s + square(*v));
    let t2 = a2 * g2;
    let two = T::from_f64(2.0);
    m2 * (t2 + two * (h2 + hp2 * t2))
}
