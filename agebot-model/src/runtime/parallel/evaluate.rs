//! The checked `f64` entry points: a configuration with its singularity checks, and the whole
//! kineto-static evaluation of a pose (what `agebot eval` prints for a parallel part).

use super::igm::check_input;
use super::linalg::{check_condition, inverse_small};
use super::{
    ParallelData, closure_jacobian, compute_chain_jacobians, compute_closure_inverses,
    compute_gravity, compute_igm, compute_inverse_dynamics, compute_jacobian_inverse,
    compute_platform_forces, compute_platform_pose, potential_energy,
};
use crate::model::ParallelModel;
use crate::runtime::KinematicsError;

/// Prepares every configuration-dependent quantity at the pose `x`, with checks: the IGM
/// ([`compute_igm`]), the chain Jacobians and their inverses, and `(J_e^b)^-1`. After it
/// succeeds the generic algorithms ([`super::compute_velocities`],
/// [`super::compute_accelerations`], [`compute_gravity`], [`compute_inverse_dynamics`],
/// [`compute_platform_forces`], [`potential_energy`]) give finite results.
///
/// # Errors
/// [`KinematicsError::ChainUnreachable`] (a chain cannot reach its attachment point);
/// [`KinematicsError::ChainSingular`] (a chain's closure Jacobian has a condition number above
/// [`super::SINGULAR_CONDITION`]: a rod aligned with a joint axis, a stretched leg);
/// [`KinematicsError::Singular`] (the platform Jacobian `(J_e^b)^-1` is singular: the actuators
/// do not hold the platform and the statics are undefined); bad input as [`compute_igm`].
pub fn compute_configuration(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
) -> Result<(), KinematicsError> {
    compute_igm(model, data, x)?;
    prepare_chains(model, data)?;
    prepare_platform(model, data)
}

/// Puts a configuration into `data` without solving the IGM: the platform pose for `x` and
/// every chain's joint coordinates from `chain_q` (stacked chain by chain, actuated first), as
/// the DGM or a generated IGM gives them. Follow with [`prepare_chains`] (and
/// [`prepare_platform`]) before the velocity and statics algorithms.
///
/// # Panics
/// If `x` or `chain_q` has the wrong length.
#[track_caller]
pub fn set_configuration(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
    chain_q: &[f64],
) {
    let n: usize = model.chains.iter().map(crate::model::Chain::nq).sum();
    assert_eq!(
        chain_q.len(),
        n,
        "chain_q has {} entries, the chains have {n} joints",
        chain_q.len()
    );
    compute_platform_pose(model, data, x);
    let (mut k, mut row) = (0, 0);
    for (i, chain) in model.chains.iter().enumerate() {
        data.q[i].copy_from_slice(&chain_q[k..k + chain.nq()]);
        data.actuated
            .rows_mut(row, chain.actuated)
            .copy_from_slice(&data.q[i][..chain.actuated]);
        k += chain.nq();
        row += chain.actuated;
    }
}

/// The chain Jacobians at the configuration in `data`, their conditioning, then their inverses.
///
/// # Errors
/// [`KinematicsError::ChainSingular`] for the first chain whose closure Jacobian has a
/// condition number above [`super::SINGULAR_CONDITION`].
pub fn prepare_chains(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
) -> Result<(), KinematicsError> {
    compute_chain_jacobians(model, data);
    compute_closure_inverses(model, data);
    for (i, chain) in model.chains.iter().enumerate() {
        check_condition(&closure_jacobian(model, data, i), &data.closure_inverse[i]).map_err(
            |condition| KinematicsError::ChainSingular {
                chain: chain.name.clone(),
                condition,
            },
        )?;
    }
    Ok(())
}

/// `(J_e^b)^-1` at the configuration in `data` (after [`prepare_chains`]) and its conditioning.
///
/// # Errors
/// [`KinematicsError::Singular`] when its condition number is above [`super::SINGULAR_CONDITION`].
pub fn prepare_platform(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
) -> Result<(), KinematicsError> {
    let jacobian_inverse = compute_jacobian_inverse(model, data);
    check_condition(jacobian_inverse, &inverse_small(jacobian_inverse))
        .map_err(|condition| KinematicsError::Singular { condition })
}

/// Everything `agebot eval` reports for a parallel part at one pose and motion.
#[derive(Clone, Debug, PartialEq)]
pub struct ParallelEvaluation {
    /// The actuated joint coordinates from the IGM (m values; the wrist `[l11, l21, l31]`, m).
    pub q: Vec<f64>,
    /// Per chain its passive joint coordinates (the wrist `[[th11, th12], ...]`, rad).
    pub passive: Vec<Vec<f64>>,
    /// Actuated joint velocities (IIGM, eq. 24).
    pub qd: Vec<f64>,
    /// Actuated joint accelerations (IIGM, eq. 25).
    pub qdd: Vec<f64>,
    /// `(J_e^b)^-1`, m rows of m: platform velocity coordinates (spherical: angular velocity
    /// in F_b, rad/s; planar: point velocity, m/s) -> actuated velocities (eq. 26).
    pub jacobian_inverse: Vec<Vec<f64>>,
    /// Actuator forces holding the part still, `tau = dV/dq` (N or N m; eqs. 27–34).
    pub gravity: Vec<f64>,
    /// Actuator forces moving the part along the platform motion, gravity included (N or
    /// N m; [`super::compute_inverse_dynamics`]): equals `gravity` when `xd = xdd = 0`.
    pub inverse_dynamics: Vec<f64>,
    /// The potential energy of the chains and the platform in F_b, J.
    pub potential_energy: f64,
}

/// Evaluates a parallel part at the pose `x` moving with rates `xd` and accelerations `xdd`
/// (each `model.dim()` values: spherical, XYZ Euler angles in rad and their derivatives;
/// planar, the platform point in m).
///
/// # Errors
/// As [`compute_configuration`]; [`KinematicsError::Unsupported`] or
/// [`KinematicsError::NonFinite`] for inputs of the wrong length or with NaN/inf.
pub fn evaluate(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
    xd: &[f64],
    xdd: &[f64],
) -> Result<ParallelEvaluation, KinematicsError> {
    check_input(model, "xd", xd)?;
    check_input(model, "xdd", xdd)?;
    compute_configuration(model, data, x)?;
    // Runs the IIGM (eqs. 23–25) for `qd`, `qdd` on the way.
    compute_inverse_dynamics(model, data, x, xd, xdd);
    compute_gravity(model, data);
    let potential_energy = potential_energy(model, data);
    let m = model.dim();
    // A platform whose geometry is degenerate in absolute terms (attachment points 1e-209 m
    // from its centre, found by the fuzzer) has a well-conditioned but vanishing `(J_e^b)^-1`:
    // the relative checks pass and the statics overflow. The actuators do not hold it.
    let outputs = data
        .q()
        .iter()
        .chain(data.qd().iter())
        .chain(data.qdd().iter());
    let outputs = outputs
        .chain(data.jacobian_inverse().iter())
        .chain(data.gravity().iter());
    if !potential_energy.is_finite() || outputs.into_iter().any(|v| !v.is_finite()) {
        return Err(KinematicsError::Singular {
            condition: f64::INFINITY,
        });
    }
    Ok(ParallelEvaluation {
        q: data.q().iter().copied().collect(),
        passive: model
            .chains
            .iter()
            .enumerate()
            .map(|(i, c)| data.chain_q(i)[c.actuated..].to_vec())
            .collect(),
        qd: data.qd().iter().copied().collect(),
        qdd: data.qdd().iter().copied().collect(),
        jacobian_inverse: (0..m)
            .map(|r| (0..m).map(|c| data.jacobian_inverse()[(r, c)]).collect())
            .collect(),
        gravity: data.gravity().iter().copied().collect(),
        inverse_dynamics: data.inverse_dynamics().iter().copied().collect(),
        potential_energy,
    })
}

/// The actuator forces that balance an external wrench `[f; m]` exerted by the platform at
/// O_e, in F_b (see [`compute_platform_forces`]), at the pose `x`.
///
/// # Errors
/// As [`compute_configuration`]; [`KinematicsError::NonFinite`] for a NaN/inf wrench.
pub fn platform_forces(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
    wrench: &[f64; 6],
) -> Result<Vec<f64>, KinematicsError> {
    if wrench.iter().any(|v| !v.is_finite()) {
        return Err(KinematicsError::NonFinite {
            name: "wrench".into(),
        });
    }
    compute_configuration(model, data, x)?;
    Ok(compute_platform_forces(model, data, wrench)
        .iter()
        .copied()
        .collect())
}
