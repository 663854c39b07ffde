//! The Coriolis matrix of a parallel part in its actuator coordinates.

use super::{ParallelData, actuator_dynamics, compute_accelerations, compute_inverse_dynamics};
use crate::model::ParallelModel;
use crate::runtime::KinematicsError;
use crate::runtime::christoffel_coriolis::christoffel_coriolis;
use nalgebra::{DMatrix, DVector};

/// Computes the Coriolis matrix `C_a(x, xd)` (m x m, rows and columns in the order of q) of a
/// parallel part in its actuated coordinates, at the platform pose `x` moving with the rates
/// `xd` (coordinates as [`actuator_dynamics`]): `C_a qd = h_a(x, xd) - h_a(x, 0)` (the velocity
/// part of the nonlinear effects, `qd` the actuator velocities of `xd`) and `Mdot_a - 2 C_a`
/// skew-symmetric along the motion.
///
/// It is the Christoffel-symbol matrix of `M_a` over q (Siciliano et al. eq. 7.45), from the
/// nonlinear effects by polarisation (`runtime::christoffel_coriolis`): column j is
/// `(h_a(qd + s e_j) - h_a(qd - s e_j)) / (4 s)`, each `h_a` at the platform rates
/// `A^-1 (qd ± s e_j)` that move the actuators so, with the platform acceleration that keeps
/// the actuators from accelerating. This is not the serial parts' body-Jacobian factorisation
/// ([`crate::runtime::compute_coriolis_matrix`]): `C qd` does not fix `C`, and both satisfy the
/// two properties.
///
/// Units: `M_a`'s per second (kg/s for two prismatic actuators, kg m²/s for two revolute
/// ones). Cost: [`actuator_dynamics`] once, then 2m IIGMs and inverse dynamics.
///
/// # Errors
/// As [`actuator_dynamics`].
pub fn coriolis_matrix(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
    xd: &[f64],
) -> Result<DMatrix<f64>, KinematicsError> {
    // Checks the input, places the chains at x and refuses a singular A.
    let dynamics = actuator_dynamics(model, data, x, xd)?;
    let a_inv = dynamics.platform_acceleration;
    let m = model.dim();
    let qd = match a_inv.clone().try_inverse() {
        Some(a) => a * DVector::from_column_slice(xd),
        None => {
            return Err(KinematicsError::Singular {
                condition: f64::INFINITY,
            });
        }
    };
    let zero = vec![0.0; m];
    let nonlinear_effects = |data: &mut ParallelData<f64>, v: &DVector<f64>| -> DVector<f64> {
        let rates: Vec<f64> = (&a_inv * v).iter().copied().collect();
        // The platform acceleration at which the actuators do not accelerate (as
        // actuator_dynamics' h_a): xdd_0 = -A^-1 qdd_0.
        let qdd_0 = compute_accelerations(model, data, x, &rates, &zero).clone();
        let offset: Vec<f64> = (-(&a_inv * qdd_0)).iter().copied().collect();
        compute_inverse_dynamics(model, data, x, &rates, &offset).clone()
    };
    christoffel_coriolis(&qd, |v| {
        Ok::<_, KinematicsError>(nonlinear_effects(data, v))
    })
}
