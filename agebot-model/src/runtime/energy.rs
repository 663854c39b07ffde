//! Potential energy of a serial chain.

use super::{SerialData, forward_kinematics};
use crate::math::Real;
use crate::model::SerialModel;

/// The gravitational potential energy `V = -sum_i m_i g . p_cg,i` in J (links and payload),
/// zero when every centre of gravity is at the base origin. Its gradient is the gravity
/// compensation of [`super::compute_gravity`].
#[track_caller]
pub fn potential_energy<T: Real>(model: &SerialModel, data: &mut SerialData<T>, q: &[T]) -> T {
    forward_kinematics(model, data, q);
    let g = model.gravity.map(T::from_f64);
    let masses = model.links.iter().chain(std::iter::once(&model.payload));
    let mut v = T::zero();
    for (body, cg) in masses.zip(&data.cg) {
        v -= T::from_f64(body.mass) * g.dot(cg);
    }
    v
}
