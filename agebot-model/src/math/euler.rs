//! XYZ Euler angles (AGEBOT.md's convention for the platform's orientation), shared by the
//! model's loader (a chain's `rpy` base) and the runtime's platform pose.

use super::Real;
use nalgebra::Matrix3;

/// `R = Rx(alpha) Ry(beta) Rz(gamma)` for XYZ Euler angles `x = [alpha, beta, gamma]` (rad).
#[must_use]
pub fn euler_xyz<T: Real>(x: &[T]) -> Matrix3<T> {
    let (sa, ca) = x[0].sin_cos();
    let (sb, cb) = x[1].sin_cos();
    let (sg, cg) = x[2].sin_cos();
    let (o, z) = (T::one(), T::zero());
    let rx = Matrix3::new(o, z, z, z, ca, -sa, z, sa, ca);
    let ry = Matrix3::new(cb, z, sb, z, o, z, -sb, z, cb);
    let rz = Matrix3::new(cg, -sg, z, sg, cg, z, z, z, o);
    rx * ry * rz
}
