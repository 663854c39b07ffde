//! Platform orientations from the direction of the platform's z axis (the paper's wrist motion).

use super::TrajectoryError;
use nalgebra::{Rotation3, Vector3};

/// XYZ Euler angles `[alpha, beta, gamma]` (rad) whose platform z axis points along
/// `direction` (any length), at the given `gamma`: with `R = Rx(alpha) Ry(beta) Rz(gamma)` the
/// z axis is `R e_z = (sin beta, -sin alpha cos beta, cos alpha cos beta)` (gamma does not move
/// it), so `beta = asin(d_x)` and `alpha = atan2(-d_y, d_z)` for the unit direction d. This is
/// the paper's wrist motion (§III-B): gamma constant, alpha and beta aligning z_e step by step.
///
/// # Errors
/// [`TrajectoryError::NoDirection`] for a zero or non-finite vector.
pub fn euler_for_direction(direction: [f64; 3], gamma: f64) -> Result<[f64; 3], TrajectoryError> {
    let d = Vector3::from(direction);
    let norm = d.norm();
    if !(norm.is_finite() && norm > 0.0 && gamma.is_finite()) {
        return Err(TrajectoryError::NoDirection);
    }
    let d = d / norm;
    let beta = d.x.clamp(-1.0, 1.0).asin();
    let alpha = (-d.y).atan2(d.z);
    Ok([alpha, beta, gamma])
}

/// The platform's z axis in the base frame for XYZ Euler angles `x = [alpha, beta, gamma]`.
#[must_use]
pub fn platform_z_axis(x: [f64; 3]) -> [f64; 3] {
    let r = Rotation3::from_axis_angle(&Vector3::x_axis(), x[0])
        * Rotation3::from_axis_angle(&Vector3::y_axis(), x[1])
        * Rotation3::from_axis_angle(&Vector3::z_axis(), x[2]);
    let z = r * Vector3::z();
    [z.x, z.y, z.z]
}
