//! The IGM of a parallel part, chain by chain (paper eqs. 11 and 22), in `f64`.

use super::linalg::wrap_angle;
use super::newton::{self, Problem};
use super::{ParallelData, compute_platform_pose, igm_closed, igm_revolute};
use crate::model::{Chain, ChainIgm, JointKind, ParallelModel};
use crate::runtime::{KinematicsError, SerialData, compute_jacobian, forward_kinematics};
use nalgebra::{DMatrix, DVector, Vector3};

/// The numeric chain IGM stops when the attachment point is this close to its target (m).
pub const CHAIN_IGM_TOLERANCE: f64 = 1e-12;
/// Most Newton steps of the numeric chain IGM.
pub const CHAIN_IGM_MAX_ITERATIONS: usize = 100;

/// Solves the IGM: the pose for X, then each chain's joint coordinates (actuated and passive)
/// with the chain's method and branch from the model. Returns the actuated coordinates q
/// (m values, stacked chain by chain); the passive ones are in [`ParallelData::chain_q`].
///
/// `x`: the platform's generalized coordinates (spherical: XYZ Euler angles in rad; planar:
/// the platform point in m). Angles of revolute joints are wrapped to `(-pi, pi]`.
///
/// # Errors
/// [`KinematicsError::ChainUnreachable`] naming the first chain that cannot reach its
/// attachment point, with the distance out of reach; [`KinematicsError::NonFinite`] or
/// [`KinematicsError::Unsupported`] for a bad `x`.
pub fn compute_igm<'d>(
    model: &ParallelModel,
    data: &'d mut ParallelData<f64>,
    x: &[f64],
) -> Result<&'d DVector<f64>, KinematicsError> {
    check_input(model, "x", x)?;
    compute_platform_pose(model, data, x);
    let mut row = 0;
    for (i, chain) in model.chains.iter().enumerate() {
        let q = chain_igm(chain, &chain.igm, &mut data.chains[i], &data.targets[i])?;
        data.actuated
            .rows_mut(row, chain.actuated)
            .copy_from_slice(&q[..chain.actuated]);
        row += chain.actuated;
        data.q[i] = q;
    }
    Ok(&data.actuated)
}

/// Checks that an input has `model.dim()` finite values.
pub(crate) fn check_input(
    model: &ParallelModel,
    name: &str,
    v: &[f64],
) -> Result<(), KinematicsError> {
    if v.len() != model.dim() {
        return Err(KinematicsError::Unsupported {
            reason: format!(
                "part `{}` has {} coordinates ({}), `{name}` has {} values",
                model.name,
                model.dim(),
                model.motion.coordinate_names().join(", "),
                v.len()
            ),
        });
    }
    if v.iter().any(|x| !x.is_finite()) {
        return Err(KinematicsError::NonFinite { name: name.into() });
    }
    Ok(())
}

/// One chain's IGM with the solver `igm` (the model's, or another branch of it): the joint
/// coordinates that put the chain's flange origin at `target` (D_i in F_i0).
///
/// # Errors
/// [`KinematicsError::ChainUnreachable`] naming the chain.
pub fn chain_igm(
    chain: &Chain,
    igm: &ChainIgm,
    data: &mut SerialData<f64>,
    target: &Vector3<f64>,
) -> Result<Vec<f64>, KinematicsError> {
    let q = match igm {
        ChainIgm::PrismaticDistance {
            slider_below,
            passive_positive,
        } => prismatic_distance_chain(chain, target, *slider_below, *passive_positive)?,
        ChainIgm::RevoluteDistance {
            knee_positive,
            passive_positive,
        } => revolute_distance_chain(chain, target, *knee_positive, *passive_positive)?,
        ChainIgm::PlanarRr { elbow_positive } => planar_rr_chain(chain, target, *elbow_positive)?,
        ChainIgm::Numeric { seed } => numeric_chain_igm(chain, data, target, seed)?,
    };
    Ok(wrap_revolute(chain, q))
}

/// Eqs. 11 and 22 with the reach check.
fn prismatic_distance_chain(
    chain: &Chain,
    target: &Vector3<f64>,
    slider_below: bool,
    passive_positive: bool,
) -> Result<Vec<f64>, KinematicsError> {
    let rod = chain.serial.joints[2].dh.a.abs();
    let radicand = igm_closed::prismatic_distance_radicand(&chain.serial, target);
    let root = prismatic_distance_root(&chain.name, rod, radicand)?;
    let q = igm_closed::prismatic_distance_with_root(
        &chain.serial,
        target,
        root,
        slider_below,
        passive_positive,
    );
    Ok(q.to_vec())
}

/// The reach check of eq. 11 between the two straight-line stages (the interpreter's and the
/// generated code's): the square root of the radicand `l² - w_x² - w_y²` (m²) of chain
/// `chain` with a rod of length `rod` (m), or how far out of reach the point is.
///
/// # Errors
/// [`KinematicsError::ChainUnreachable`] naming the chain, with the margin in m.
#[inline]
pub fn prismatic_distance_root(
    chain: &str,
    rod: f64,
    radicand: f64,
) -> Result<f64, KinematicsError> {
    boundary_root(radicand, rod * rod)
        .ok_or_else(|| prismatic_distance_unreachable(chain, rod, radicand))
}

#[cold]
fn prismatic_distance_unreachable(chain: &str, rod: f64, radicand: f64) -> KinematicsError {
    let (figures, margin) = agebot_rt::rod_reach(rod, radicand);
    unreachable(chain, figures.to_string(), margin)
}

/// The Delta arm's closed form with the reach check ([`igm_revolute::revolute_distance`]).
fn revolute_distance_chain(
    chain: &Chain,
    target: &Vector3<f64>,
    knee_positive: bool,
    passive_positive: bool,
) -> Result<Vec<f64>, KinematicsError> {
    let radicand = igm_revolute::revolute_distance_radicand(&chain.serial, target);
    let w = igm_revolute::revolute_distance_offset(&chain.serial, target);
    let (a1, rod) = (chain.serial.joints[0].dh.a, chain.serial.joints[2].dh.a);
    let root = revolute_distance_root(&chain.name, a1, rod, radicand, [w.x, w.y, w.z])?;
    let q = igm_revolute::revolute_distance_with_root(
        &chain.serial,
        target,
        root,
        knee_positive,
        passive_positive,
    );
    Ok(q.to_vec())
}

/// The reach check of a Delta arm between the two straight-line stages: the square root of
/// the radicand `rho² - C²` (m²) of chain `chain` with upper arm `a1` and rod `rod` (m), its
/// target `w` (m, F_i0 less `d1`).
///
/// # Errors
/// [`KinematicsError::ChainUnreachable`] naming the chain, with the margin in m;
/// [`KinematicsError::ChainSingular`] (infinite condition number) for a point on the actuator
/// axis, where the arm angle is undetermined.
#[inline]
pub fn revolute_distance_root(
    chain: &str,
    a1: f64,
    rod: f64,
    radicand: f64,
    w: [f64; 3],
) -> Result<f64, KinematicsError> {
    // One rule with generated code; its error names a `'static` chain, so it is rebuilt here.
    agebot_rt::revolute_distance_root("", a1, rod, radicand, w).map_err(|e| match e {
        agebot_rt::KinematicsError::ChainSingular { condition, .. } => {
            KinematicsError::ChainSingular {
                chain: chain.to_owned(),
                condition,
            }
        }
        _ => {
            let (figures, margin) = agebot_rt::elbow_reach(a1, rod, w);
            unreachable(chain, figures.to_string(), margin)
        }
    })
}

/// The planar two-link solution with the reach check.
fn planar_rr_chain(
    chain: &Chain,
    target: &Vector3<f64>,
    elbow_positive: bool,
) -> Result<Vec<f64>, KinematicsError> {
    let radicand = igm_closed::planar_rr_radicand(&chain.serial, target);
    let (a1, a2) = (chain.serial.joints[0].dh.a, chain.serial.joints[1].dh.a);
    let root = planar_rr_root(&chain.name, a1, a2, radicand, [target.x, target.y])?;
    let q = igm_closed::planar_rr_with_root(&chain.serial, target, root, elbow_positive);
    Ok(q.to_vec())
}

/// The reach check of the planar R R chain between the two straight-line stages: `|sin phi2|`
/// from the radicand `1 - cos² phi2`, or how far out of reach `target` (D_i in F_i0, m) is
/// for links `a1`, `a2` (m).
///
/// # Errors
/// [`KinematicsError::ChainUnreachable`] naming the chain, with the margin in m.
#[inline]
pub fn planar_rr_root(
    chain: &str,
    a1: f64,
    a2: f64,
    radicand: f64,
    target: [f64; 2],
) -> Result<f64, KinematicsError> {
    boundary_root(radicand, 1.0).ok_or_else(|| planar_rr_unreachable(chain, a1, a2, target))
}

#[cold]
fn planar_rr_unreachable(chain: &str, a1: f64, a2: f64, target: [f64; 2]) -> KinematicsError {
    let (figures, margin) = agebot_rt::links_reach(a1, a2, target);
    unreachable(chain, figures.to_string(), margin)
}

// The reach rule at the boundary is shared with generated code (`agebot-rt`).
pub use agebot_rt::boundary_root;

fn unreachable(chain: &str, reason: String, margin: f64) -> KinematicsError {
    KinematicsError::ChainUnreachable {
        chain: chain.to_owned(),
        reason,
        margin,
    }
}

fn wrap_revolute(chain: &Chain, mut q: Vec<f64>) -> Vec<f64> {
    for (v, j) in q.iter_mut().zip(&chain.serial.joints) {
        if j.kind == JointKind::Revolute {
            *v = wrap_angle(*v);
        }
    }
    q
}

/// Newton on the closure components of the chain's flange origin, from `seed`.
fn numeric_chain_igm(
    chain: &Chain,
    data: &mut SerialData<f64>,
    target: &Vector3<f64>,
    seed: &[f64],
) -> Result<Vec<f64>, KinematicsError> {
    let mut problem = ChainClosure {
        chain,
        data,
        target,
    };
    match newton::solve(
        &mut problem,
        seed.to_vec(),
        CHAIN_IGM_TOLERANCE,
        CHAIN_IGM_MAX_ITERATIONS,
    ) {
        Ok(done) => Ok(done.state),
        Err(failed) => Err(unreachable(
            &chain.name,
            format!(
                "the numeric IGM from the chain's seed ended {:.6} m from the point after {} steps",
                failed.residual, failed.iterations
            ),
            failed.residual,
        )),
    }
}

/// The closure of one chain with all joints free: `flange(q) - target` on the closure rows.
struct ChainClosure<'a> {
    chain: &'a Chain,
    data: &'a mut SerialData<f64>,
    target: &'a Vector3<f64>,
}

impl Problem for ChainClosure<'_> {
    type State = Vec<f64>;

    fn residual(&mut self, q: &Vec<f64>) -> DVector<f64> {
        let c = self.chain.serial.task.len();
        let p = forward_kinematics(&self.chain.serial, self.data, q).pos;
        DVector::from_fn(c, |r, _| p[r] - self.target[r])
    }

    fn jacobian(&mut self, q: &Vec<f64>) -> DMatrix<f64> {
        let c = self.chain.serial.task.len();
        let j = compute_jacobian(&self.chain.serial, self.data, q);
        DMatrix::from_fn(c, q.len(), |r, k| j[(r, k)])
    }

    fn retract(&self, q: &Vec<f64>, delta: &DVector<f64>) -> Vec<f64> {
        q.iter().zip(delta.iter()).map(|(a, b)| a + b).collect()
    }
}
