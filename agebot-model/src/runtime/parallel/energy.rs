//! Potential energy of a parallel part.

use super::ParallelData;
use crate::math::Real;
use crate::model::ParallelModel;
use crate::runtime::potential_energy as chain_energy;

/// The gravitational potential energy `V = -sum m g . p_cg` in J of every chain link and the
/// platform, positions in F_b (zero with every mass at the origin of F_b). Its gradient with
/// respect to the actuated coordinates is [`super::compute_gravity`].
///
/// Uses the chain coordinates (actuated and passive) and the platform pose in `data`, i.e.
/// call after [`super::compute_igm`]. Chain i's energy comes from the serial algorithm in
/// F_i0 (gravity `R_i^T g`) plus `-m_i g . B_i` for its base point.
#[track_caller]
pub fn potential_energy<T: Real>(model: &ParallelModel, data: &mut ParallelData<T>) -> T {
    debug_assert!(data.fits(model), "the workspace was made for another model");
    let g = model.gravity.map(T::from_f64);
    let mut v = T::zero();
    for (i, chain) in model.chains.iter().enumerate() {
        v += chain_energy(&chain.serial, &mut data.chains[i], &data.q[i]);
        v -= T::from_f64(chain.serial.moving_mass()) * g.dot(&chain.base.pos.map(T::from_f64));
    }
    let cg = data
        .platform
        .transform_point(&model.platform.cg.map(T::from_f64));
    v - T::from_f64(model.platform.mass) * g.dot(&cg)
}
