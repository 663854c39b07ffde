//! The DGM of a parallel part: Newton on the loop-closure equations (paper §I-B: no closed
//! form, up to eight assembly modes for the wrist).
//!
//! Unknowns: the platform pose and every chain's passive coordinates; the actuated ones are
//! given. Equations: for every chain, its flange origin (serial forward kinematics) equals its
//! attachment point on the platform, on the closure rows (`x, y, z`, or `x, y` when planar):
//! `e_i = FK_i(q_a,i, p_i) - R_i^T (O_e + R_e^b D_i^e - B_i) = 0`. The system is square (a
//! chain has as many joints as closure rows, and the actuated joints number `m`). Its Jacobian
//! is made of the chains' serial Jacobians (passive columns) and the attachment-point
//! velocity basis of eq. 26 (platform columns). The platform orientation is updated by
//! `R <- exp(S(delta omega)) R`, so Euler-angle gimbal lock does not stall the iteration.

use super::linalg::{SINGULAR_CONDITION, condition_number, wrap_angle};
use super::newton::{self, Problem};
use super::{ParallelData, compute_igm, igm::check_input, platform_pose, point_velocity_basis};
use crate::math::Frame;
use crate::model::{ChainIgm, JointKind, ParallelModel, PlatformMotion};
use crate::runtime::{KinematicsError, compute_jacobian, forward_kinematics};
use nalgebra::{DMatrix, DVector, Rotation3, Vector3};

/// The DGM stops when every loop closes within this distance (Euclidean norm over all
/// closure rows, m).
pub const DGM_TOLERANCE: f64 = 1e-12;
/// Most Newton steps of the DGM.
pub const DGM_MAX_ITERATIONS: usize = 50;

/// A solution of the DGM: one assembly mode.
#[derive(Clone, Debug, PartialEq)]
pub struct DgmSolution {
    /// The platform's generalized coordinates. Spherical: XYZ Euler angles with
    /// `beta` in `[-pi/2, pi/2]`, `alpha`, `gamma` in `(-pi, pi]`; planar: the point, m.
    pub x: Vec<f64>,
    /// Per chain its passive joint coordinates (angles wrapped to `(-pi, pi]`).
    pub passive: Vec<Vec<f64>>,
    /// Newton steps taken.
    pub iterations: usize,
    /// The loop-closure residual (m) before each step and at the end: it falls quadratically
    /// near a regular solution.
    pub residuals: Vec<f64>,
}

/// Solves the DGM for the actuated coordinates `q` (m values) by Newton from the pose `seed`
/// (default the model's home pose). The passive coordinates start from the IGM at the seed.
///
/// # Errors
/// [`KinematicsError::NoConvergence`] when the loops do not close within
/// [`DGM_MAX_ITERATIONS`] steps or the residual stops decreasing (no assembly near the seed,
/// or none at all for these actuator positions); [`KinematicsError::Singular`] when the
/// solution reached is singular (condition number of the loop-closure Jacobian above
/// [`SINGULAR_CONDITION`]); [`KinematicsError::Unsupported`] / [`KinematicsError::NonFinite`]
/// for bad inputs.
pub fn dgm(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    q: &[f64],
    seed: Option<&[f64]>,
) -> Result<DgmSolution, KinematicsError> {
    check_input(model, "q", q)?;
    let seed = seed.unwrap_or(&model.home);
    check_input(model, "seed", seed)?;
    let start = initial_state(model, data, q, seed);
    solve_from(model, data, start)
}

/// The unknowns of the loop closure.
#[derive(Clone, Debug)]
pub(super) struct State {
    /// `t_b_e`.
    platform: Frame<f64>,
    /// Every chain's full joint coordinates (actuated ones fixed).
    chains: Vec<Vec<f64>>,
}

/// The start of the iteration: the pose at `seed`, the actuated coordinates `q`, the passive
/// ones of the IGM at the seed when the chain reaches it (else the chain's numeric seed, or
/// zeros).
pub(super) fn initial_state(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    q: &[f64],
    seed: &[f64],
) -> State {
    let reached = compute_igm(model, data, seed).is_ok();
    let mut row = 0;
    let chains = model
        .chains
        .iter()
        .enumerate()
        .map(|(i, chain)| {
            let mut c = match (&chain.igm, reached) {
                (_, true) => data.q[i].clone(),
                (ChainIgm::Numeric { seed }, false) => seed.clone(),
                _ => vec![0.0; chain.nq()],
            };
            c[..chain.actuated].copy_from_slice(&q[row..row + chain.actuated]);
            row += chain.actuated;
            c
        })
        .collect();
    State {
        platform: platform_pose(&model.motion, seed),
        chains,
    }
}

/// Newton from `start`, then the singularity check and the coordinates of the solution.
pub(super) fn solve_from(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    start: State,
) -> Result<DgmSolution, KinematicsError> {
    let mut problem = LoopClosure { model, data };
    let done = newton::solve(&mut problem, start, DGM_TOLERANCE, DGM_MAX_ITERATIONS).map_err(|failed| {
        KinematicsError::NoConvergence {
            reason: if failed.stalled {
                "the loop-closure residual stopped decreasing (no assembly near the seed, or none for these actuator positions)".into()
            } else {
                "the loops did not close within the iteration limit".into()
            },
            iterations: failed.iterations,
            residual: failed.residual,
        }
    })?;
    let condition = condition_number(&problem.jacobian(&done.state));
    if condition > SINGULAR_CONDITION {
        return Err(KinematicsError::Singular { condition });
    }
    let passive = model
        .chains
        .iter()
        .zip(&done.state.chains)
        .map(|(chain, c)| {
            (chain.actuated..chain.nq())
                .map(|k| {
                    if chain.serial.joints[k].kind == JointKind::Revolute {
                        wrap_angle(c[k])
                    } else {
                        c[k]
                    }
                })
                .collect()
        })
        .collect();
    Ok(DgmSolution {
        x: platform_coordinates(&model.motion, &done.state.platform),
        passive,
        iterations: done.iterations,
        residuals: done.residuals,
    })
}

/// The generalized coordinates of a platform pose: spherical, the XYZ Euler angles of
/// `R = Rx(alpha) Ry(beta) Rz(gamma)` with `beta = asin(R[0][2])` in `[-pi/2, pi/2]`,
/// `alpha = atan2(-R[1][2], R[2][2])`, `gamma = atan2(-R[0][1], R[0][0])`; planar, `(x, y)`.
#[must_use]
pub fn platform_coordinates(motion: &PlatformMotion, platform: &Frame<f64>) -> Vec<f64> {
    match motion {
        PlatformMotion::Spherical { .. } => {
            let r = &platform.rot;
            let beta = r[(0, 2)].clamp(-1.0, 1.0).asin();
            vec![
                (-r[(1, 2)]).atan2(r[(2, 2)]),
                beta,
                (-r[(0, 1)]).atan2(r[(0, 0)]),
            ]
        }
        PlatformMotion::Planar => vec![platform.pos.x, platform.pos.y],
    }
}

struct LoopClosure<'a> {
    model: &'a ParallelModel,
    data: &'a mut ParallelData<f64>,
}

impl LoopClosure<'_> {
    fn size(&self) -> usize {
        self.model.chains.len() * self.model.motion.closure_dim()
    }
}

impl Problem for LoopClosure<'_> {
    type State = State;

    fn residual(&mut self, s: &State) -> DVector<f64> {
        let c = self.model.motion.closure_dim();
        let mut r = DVector::zeros(self.size());
        for (i, chain) in self.model.chains.iter().enumerate() {
            let p = forward_kinematics(&chain.serial, &mut self.data.chains[i], &s.chains[i]).pos;
            let d = s.platform.transform_point(&chain.attach) - chain.base.pos;
            let target = chain.base.rot.transpose() * d;
            for k in 0..c {
                r[i * c + k] = p[k] - target[k];
            }
        }
        r
    }

    fn jacobian(&mut self, s: &State) -> DMatrix<f64> {
        let (c, m) = (self.model.motion.closure_dim(), self.model.dim());
        let mut jac = DMatrix::zeros(self.size(), self.size());
        let mut col = m;
        for (i, chain) in self.model.chains.iter().enumerate() {
            let basis = point_velocity_basis(&self.model.motion, &(s.platform.rot * chain.attach));
            let platform_block = chain.base.rot.transpose() * basis;
            let j = compute_jacobian(&chain.serial, &mut self.data.chains[i], &s.chains[i]);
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

    fn retract(&self, s: &State, delta: &DVector<f64>) -> State {
        let mut next = s.clone();
        match self.model.motion {
            PlatformMotion::Spherical { .. } => {
                let w = Vector3::new(delta[0], delta[1], delta[2]);
                next.platform.rot = Rotation3::new(w).matrix() * s.platform.rot;
            }
            PlatformMotion::Planar => {
                next.platform.pos += Vector3::new(delta[0], delta[1], 0.0);
            }
        }
        let mut k = self.model.dim();
        for (chain, q) in self.model.chains.iter().zip(&mut next.chains) {
            for v in &mut q[chain.actuated..] {
                *v += delta[k];
                k += 1;
            }
        }
        next
    }
}
