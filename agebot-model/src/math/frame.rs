//! Rigid frames and the Denavit–Hartenberg transform.
//!
//! Naming rule, used everywhere in the crate: `t_a_b` is the pose of frame `b` expressed in
//! frame `a`, so `t_0_i = t_0_prev * t_prev_i` reads like the paper's
//! `T_i^0 = T_{i-1}^0 T_i^{i-1}` (eq. 3). Rust indices are 0-based; the paper's joints, the YAML
//! variable names (`theta1`) and the printed names are 1-based: joint `j` of the paper is
//! `joints[j - 1]` here, and frame `F_j` (distal end of link `j`) is `frames[j]`, with
//! `frames[0]` the part's base frame.

use crate::math::Real;
use nalgebra::{Matrix3, Matrix4, Vector3};

/// A rigid transform: rotation `rot` and origin `pos` of a frame in its reference frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame<T: Real> {
    /// Rotation matrix; its columns are the frame's x, y, z axes in the reference frame.
    pub rot: Matrix3<T>,
    /// Origin of the frame in the reference frame.
    pub pos: Vector3<T>,
}

impl<T: Real> Frame<T> {
    /// The identity transform.
    #[must_use]
    pub fn identity() -> Self {
        Self {
            rot: Matrix3::identity(),
            pos: Vector3::zeros(),
        }
    }

    /// The composition `self * other` (`t_a_b * t_b_c = t_a_c`).
    #[must_use]
    pub fn compose(&self, other: &Self) -> Self {
        Self {
            rot: self.rot * other.rot,
            pos: self.rot * other.pos + self.pos,
        }
    }

    /// A point given in this frame, expressed in the reference frame.
    #[must_use]
    pub fn transform_point(&self, p: &Vector3<T>) -> Vector3<T> {
        self.rot * p + self.pos
    }

    /// The z axis of the frame (the axis of the next DH joint).
    #[must_use]
    pub fn z_axis(&self) -> Vector3<T> {
        self.rot.column(2).into_owned()
    }

    /// The 4x4 homogeneous matrix `[[R, p], [0, 1]]`.
    #[must_use]
    pub fn to_homogeneous(&self) -> Matrix4<T> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rot);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.pos);
        m
    }
}

/// The standard (distal) DH transform `T(i-1 -> i) = Rz(theta) Tz(d) Tx(a) Rx(alpha)`
/// (paper eq. 3, AGEBOT.md "Conventions").
///
/// `theta` enters as its sine and cosine so that a fixed angle costs nothing; `alpha` is always
/// fixed in a DH chain, so its sine and cosine are model constants (exactly 0 or 1 for the
/// usual right angles, see [`crate::model::Dh`]).
#[must_use]
pub fn dh_transform<T: Real>(st: T, ct: T, d: T, a: T, sa: T, ca: T) -> Frame<T> {
    let zero = T::zero();
    Frame {
        rot: Matrix3::new(
            ct,
            -(st * ca),
            st * sa,
            st,
            ct * ca,
            -(ct * sa),
            zero,
            sa,
            ca,
        ),
        pos: Vector3::new(a * ct, a * st, d),
    }
}

/// The skew-symmetric matrix `S(v)` with `S(v) w = v x w` (paper §II-C).
#[must_use]
pub fn skew<T: Real>(v: &Vector3<T>) -> Matrix3<T> {
    let zero = T::zero();
    Matrix3::new(zero, -v.z, v.y, v.z, zero, -v.x, -v.y, v.x, zero)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dh_transform_matches_the_product_of_elementary_transforms() {
        let (theta, d, a, alpha) = (0.3_f64, 0.2, 0.5, -0.7);
        let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), theta);
        let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), alpha);
        let expected_rot = rz * rx;
        let expected_pos = rz * Vector3::new(a, 0.0, 0.0) + Vector3::new(0.0, 0.0, d);
        let (st, ct) = theta.sin_cos();
        let (sa, ca) = alpha.sin_cos();
        let f = dh_transform(st, ct, d, a, sa, ca);
        assert!((f.rot - expected_rot.matrix()).norm() < 1e-15);
        assert!((f.pos - expected_pos).norm() < 1e-15);
    }

    #[test]
    fn skew_is_the_cross_product() {
        let v = Vector3::new(0.1, -2.0, 3.0);
        let w = Vector3::new(-1.0, 0.5, 0.25);
        assert!((skew(&v) * w - v.cross(&w)).norm() < 1e-15);
    }
}
