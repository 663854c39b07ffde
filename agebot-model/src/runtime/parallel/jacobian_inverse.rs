//! The inverse platform Jacobian `(J_e^b)^-1` (paper eq. 26).

use super::{ParallelData, point_velocity_basis};
use crate::math::Real;
use crate::model::ParallelModel;
use nalgebra::DMatrix;

/// Computes `(J_e^b)^-1` (m x m): the actuated joint velocities per unit of the platform's
/// velocity coordinates, `qd = (J_e^b)^-1 u`.
///
/// Spherical platform: u is the angular velocity `omega_e^b` (rad/s, in F_b) and the rows of
/// chain i are the actuated rows of `-(J_i)^-1 S(R_e^b D_i^e)` (eq. 26; the chain's base
/// rotation `R_i` enters as `J_i^-1 R_i^T`, identity for the AGEBOT wrist). Planar platform:
/// u is the platform point's velocity `[v_x, v_y]` (m/s, in F_b). Row k belongs to actuated
/// joint k in the order of q; entries in m/rad (prismatic) or 1 (revolute joints, planar: 1/m).
///
/// Preconditions: pose and closure inverses in `data` ([`super::compute_configuration`]).
#[track_caller]
pub fn compute_jacobian_inverse<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
) -> &'d DMatrix<T> {
    debug_assert!(data.fits(model), "the workspace was made for another model");
    let c = model.motion.closure_dim();
    let m = model.dim();
    let mut row = 0;
    for (i, chain) in model.chains.iter().enumerate() {
        // The velocity of D_i in F_i0 per unit of u: R_i^T [basis] (3 x m), closure rows.
        let basis = point_velocity_basis(&model.motion, &data.attach[i]);
        let rt = chain.base.rot.transpose().map(T::from_f64);
        let inv = &data.closure_inverse[i];
        for a in 0..chain.actuated {
            for col in 0..m {
                let mut s = T::zero();
                for k in 0..c {
                    let mut local = T::zero();
                    for l in 0..3 {
                        local += rt[(k, l)] * basis[(l, col)];
                    }
                    s += inv[(a, k)] * local;
                }
                data.jacobian_inverse[(row + a, col)] = s;
            }
        }
        row += chain.actuated;
    }
    &data.jacobian_inverse
}
