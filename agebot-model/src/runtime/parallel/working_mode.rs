//! The working mode a parallel part is assembled in: each chain on the branch of its
//! closed-form IGM that the robot file states (`igm: {branch: ...}`), or, for a numeric chain
//! IGM, the posture its seed leads to.
//!
//! The loop-closure Newton of the DGM ([`super::dgm`]) fixes the actuated coordinates and
//! iterates on the passive ones, so it may close the loops with a chain in its other branch:
//! a real assembly of the mechanism, but not of the robot the file describes, and one whose
//! platform pose, evaluated through the chains' IGMs, gives other actuator positions than the
//! ones asked for (the five-bar's `q = (-0.3, 0.2)` came back as `(-0.3, -1.638)`). A DGM
//! solution is therefore accepted only when the chains' own IGMs at its pose give back the
//! actuator positions.

use super::dgm::DgmSolution;
use super::linalg::wrap_angle;
use super::{ParallelData, assembly_modes, compute_igm};
use crate::model::{JointKind, ParallelModel};
use crate::runtime::KinematicsError;

/// An actuator position counts as given back when within this of the one asked for (m, rad):
/// the DGM closes its loops to 1e-12 m, so a solution of the stated working mode is far
/// inside it, and a chain on its other branch far outside.
pub const WORKING_MODE_TOLERANCE: f64 = 1e-7;

/// The chains whose IGM at the platform pose `x` does not give back their actuated
/// coordinates in `q` (empty when `x` is an assembly of the stated working mode). A chain that
/// cannot reach its attachment point at `x` is among them.
#[must_use]
pub fn chains_off_working_mode(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    q: &[f64],
    x: &[f64],
) -> Vec<String> {
    if compute_igm(model, data, x).is_err() {
        return model.chains.iter().map(|c| c.name.clone()).collect();
    }
    let mut row = 0;
    let mut off = Vec::new();
    for (i, chain) in model.chains.iter().enumerate() {
        let given = &q[row..row + chain.actuated];
        let same = chain.serial.joints[..chain.actuated]
            .iter()
            .zip(given.iter().zip(&data.q[i]))
            .all(|(joint, (&want, &got))| {
                let d = if joint.kind == JointKind::Revolute {
                    wrap_angle(got - want)
                } else {
                    got - want
                };
                d.abs() <= WORKING_MODE_TOLERANCE
            });
        if !same {
            off.push(chain.name.clone());
        }
        row += chain.actuated;
    }
    off
}

/// `found` if it is an assembly of the stated working mode; else the assembly mode of that
/// working mode nearest `seed` (platform coordinates), found by [`assembly_modes`].
///
/// # Errors
/// [`KinematicsError::OtherWorkingMode`] naming the chains off their branch at `found` when no
/// assembly mode of the stated working mode is found.
pub(super) fn in_working_mode(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    q: &[f64],
    seed: &[f64],
    found: DgmSolution,
) -> Result<DgmSolution, KinematicsError> {
    let off = chains_off_working_mode(model, data, q, &found.x);
    if off.is_empty() {
        return Ok(found);
    }
    let distance = |x: &[f64]| -> f64 { x.iter().zip(seed).map(|(a, b)| (a - b) * (a - b)).sum() };
    let nearest = assembly_modes(model, q)?
        .into_iter()
        .filter(|mode| chains_off_working_mode(model, data, q, &mode.x).is_empty())
        .min_by(|a, b| distance(&a.x).total_cmp(&distance(&b.x)));
    match nearest {
        Some(mode) => {
            // Leave the workspace at the solution returned, as the DGM does.
            let _ = compute_igm(model, data, &mode.x);
            Ok(mode)
        }
        None => Err(KinematicsError::OtherWorkingMode {
            chains: off
                .iter()
                .map(|c| format!("`{c}`"))
                .collect::<Vec<_>>()
                .join(", "),
        }),
    }
}
