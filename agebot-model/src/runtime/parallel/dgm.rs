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

use super::closure::{loop_jacobian, loop_residual};
use super::linalg::{check_condition_lu, wrap_angle};
use super::newton::{self, Problem};
use super::working_mode::in_working_mode;
use super::{ParallelData, compute_igm, igm::check_input, platform_pose};
use crate::math::Frame;
use crate::model::{ChainIgm, JointKind, ParallelModel, PlatformMotion};
use crate::runtime::KinematicsError;
use nalgebra::{DMatrix, DVector, Matrix3, Rotation3, Vector3};

// The DGM's tolerance, iteration limit and stop reasons are shared with generated code
// (`agebot-rt`), so both stop at the same residual with the same message.
pub(crate) use agebot_rt::{DGM_LIMIT, DGM_STALLED};
pub use agebot_rt::{DGM_MAX_ITERATIONS, DGM_TOLERANCE};

/// A solution of the DGM: one assembly mode.
#[derive(Clone, Debug, PartialEq)]
pub struct DgmSolution {
    /// The platform's generalized coordinates. Spherical: XYZ Euler angles with
    /// `beta` in `[-pi/2, pi/2]`, `alpha`, `gamma` in `(-pi, pi]`; planar: the point, m;
    /// spatial: the origin (m), then the same angles.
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
/// The solution is an assembly of the working mode the robot file states: where Newton closes
/// the loops with a chain on its other branch, the assembly mode of the stated working mode
/// nearest the seed is returned instead ([`super::chains_off_working_mode`]).
///
/// # Errors
/// [`KinematicsError::NoConvergence`] when the loops do not close within
/// [`DGM_MAX_ITERATIONS`] steps or the residual stops decreasing (no assembly near the seed,
/// or none at all for these actuator positions); [`KinematicsError::Singular`] when the
/// solution reached is singular (condition number of the loop-closure Jacobian above
/// [`super::SINGULAR_CONDITION`]); [`KinematicsError::OtherWorkingMode`] when the loops close
/// only with a chain off its stated branch; [`KinematicsError::Unsupported`] /
/// [`KinematicsError::NonFinite`] for bad inputs.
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
    let found = solve_from(model, data, start)?;
    // Newton may close the loops with a chain on its other branch (another working mode).
    in_working_mode(model, data, q, seed, found)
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
    let done = newton::solve(&mut problem, start, DGM_TOLERANCE, DGM_MAX_ITERATIONS).map_err(
        |failed| KinematicsError::NoConvergence {
            reason: if failed.stalled {
                DGM_STALLED
            } else {
                DGM_LIMIT
            }
            .into(),
            iterations: failed.iterations,
            residual: failed.residual,
        },
    )?;
    check_condition_lu(&problem.jacobian(&done.state))
        .map_err(|condition| KinematicsError::Singular { condition })?;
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
/// `alpha = atan2(-R[1][2], R[2][2])`, `gamma = atan2(-R[0][1], R[0][0])`; planar, `(x, y)`;
/// spatial, the origin then the same angles; translational, the origin; rotating planar, `(x,
/// y, phi)` with `phi = atan2(R[1][0], R[0][0])` in `(-pi, pi]`.
#[must_use]
pub fn platform_coordinates(motion: &PlatformMotion, platform: &Frame<f64>) -> Vec<f64> {
    match motion {
        PlatformMotion::Spherical { .. } => euler_coordinates(&platform.rot).to_vec(),
        PlatformMotion::Planar => vec![platform.pos.x, platform.pos.y],
        PlatformMotion::Spatial => spatial_coordinates(&platform.pos, &platform.rot).to_vec(),
        PlatformMotion::Translational { .. } => platform.pos.as_slice().to_vec(),
        PlatformMotion::PlanarRotating => {
            let [x, y, phi] = planar_coordinates(&platform.pos, &platform.rot);
            vec![x, y, phi]
        }
    }
}

/// The coordinates `[x, y, phi]` of a rotating planar platform's pose (shared with the
/// generated DGM: [`agebot_rt::planar_angle`]).
#[must_use]
pub fn planar_coordinates(position: &Vector3<f64>, r: &Matrix3<f64>) -> [f64; 3] {
    [
        position.x,
        position.y,
        agebot_rt::planar_angle(&agebot_rt::rows(r)),
    ]
}

/// The coordinates `[x, y, z, alpha, beta, gamma]` of a spatial platform's pose: its origin,
/// then [`euler_coordinates`] (shared with the generated DGM).
#[must_use]
pub fn spatial_coordinates(position: &Vector3<f64>, r: &Matrix3<f64>) -> [f64; 6] {
    let [a, b, g] = euler_coordinates(r);
    [position.x, position.y, position.z, a, b, g]
}

/// The XYZ Euler angles of a rotation as [`platform_coordinates`] extracts them: one
/// definition with the generated DGM's ([`agebot_rt::euler_coordinates`], `libm`'s `asin` and
/// `atan2`).
#[must_use]
pub fn euler_coordinates(r: &Matrix3<f64>) -> [f64; 3] {
    agebot_rt::euler_coordinates(&agebot_rt::rows(r))
}

/// The DGM's update of the platform orientation, `R <- exp(S(w)) R` (w in F_b, rad): on the
/// rotation itself, so Euler-angle gimbal lock does not stall the iteration (shared with the
/// generated DGM).
#[must_use]
pub fn retract_rotation(r: &Matrix3<f64>, w: &Vector3<f64>) -> Matrix3<f64> {
    Rotation3::new(*w).matrix() * r
}

struct LoopClosure<'a> {
    model: &'a ParallelModel,
    data: &'a mut ParallelData<f64>,
}

impl Problem for LoopClosure<'_> {
    type State = State;

    fn residual(&mut self, s: &State) -> DVector<f64> {
        loop_residual(self.model, self.data, &s.platform, &s.chains)
    }

    fn jacobian(&mut self, s: &State) -> DMatrix<f64> {
        loop_jacobian(self.model, self.data, &s.platform, &s.chains)
    }

    fn retract(&self, s: &State, delta: &DVector<f64>) -> State {
        let mut next = s.clone();
        match self.model.motion {
            PlatformMotion::Spherical { .. } => {
                let w = Vector3::new(delta[0], delta[1], delta[2]);
                next.platform.rot = retract_rotation(&s.platform.rot, &w);
            }
            PlatformMotion::Planar => {
                next.platform.pos += Vector3::new(delta[0], delta[1], 0.0);
            }
            // The columns of u = [v, omega]: the origin moves, the rotation is retracted.
            PlatformMotion::Spatial => {
                next.platform.pos += Vector3::new(delta[0], delta[1], delta[2]);
                let w = Vector3::new(delta[3], delta[4], delta[5]);
                next.platform.rot = retract_rotation(&s.platform.rot, &w);
            }
            PlatformMotion::Translational { .. } => {
                next.platform.pos += Vector3::new(delta[0], delta[1], delta[2]);
            }
            // The columns of u = [v_x, v_y, omega_z]: a turn about z_b on the left.
            PlatformMotion::PlanarRotating => {
                next.platform.pos += Vector3::new(delta[0], delta[1], 0.0);
                let w = Vector3::new(0.0, 0.0, delta[2]);
                next.platform.rot = retract_rotation(&s.platform.rot, &w);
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
