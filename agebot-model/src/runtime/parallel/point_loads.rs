//! Actuator forces of a parallel part that hold point loads on its platform or chain links:
//! how a part mounted on it weighs on its actuators (the whole robot's hybrid statics).

use super::ParallelData;
use super::statics::{actuate_platform, attachment_force};
use crate::math::Real;
use crate::model::ParallelModel;
use crate::runtime::add_point_load;
use nalgebra::{DVector, Vector3};

/// Where a point load acts on a parallel part.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum LoadBody {
    /// The platform.
    Platform,
    /// The link of frame `F_frame` (`1..=nq`) of chain `chain`.
    ChainLink {
        /// The chain's index.
        chain: usize,
        /// The link's frame, 1-based.
        frame: usize,
    },
}

/// A force that the actuators must balance, acting at a point of a body of the part.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointLoad<T: Real = f64> {
    /// The body it acts on.
    pub body: LoadBody,
    /// The point, in F_b, m.
    pub point: Vector3<T>,
    /// The force the part must apply at that point (the load's opposite), in F_b, N.
    pub force: Vector3<T>,
}

/// The actuator forces (m values, as [`super::compute_gravity`]) that hold `loads`, by the same
/// virtual-work closure as the statics: a platform load adds its force at O_e and its moment
/// about O_e (eq. 33); a chain-link load gives that chain's joint forces (eq. 18), carried to
/// the attachment point by `F_Di = R_i J_i^-T tau_i` (eq. 30, passive joints included); then
/// `tau = (J_e^b)^T L` (eq. 34).
///
/// Preconditions: the configuration ([`super::compute_configuration`]).
///
/// # Panics
/// If a load names a chain or frame that does not exist.
#[track_caller]
pub fn point_load_forces<T: Real>(
    model: &ParallelModel,
    data: &ParallelData<T>,
    loads: &[PointLoad<T>],
) -> Vec<T> {
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for load in loads {
        match load.body {
            LoadBody::Platform => {
                force += load.force;
                moment += (load.point - data.platform.pos).cross(&load.force);
            }
            LoadBody::ChainLink { chain, frame } => {
                let c = &model.chains[chain];
                // The chain's algorithms work in F_i0.
                let to_chain = c.base.rot.transpose().map(T::from_f64);
                let point = to_chain * (load.point - c.base.pos.map(T::from_f64));
                let local_force = to_chain * load.force;
                let mut tau = DVector::zeros(c.nq());
                let data_i = &data.chains[chain];
                add_point_load(
                    &c.serial,
                    data_i,
                    frame,
                    &point,
                    &local_force,
                    tau.as_mut_slice(),
                );
                let f = attachment_force(c, &data.closure_inverse[chain], &tau);
                force += f;
                moment += data.attach[chain].cross(&f);
            }
        }
    }
    let mut out = DVector::zeros(model.dim());
    actuate_platform(model, &data.jacobian_inverse, &force, &moment, &mut out);
    out.iter().copied().collect()
}
