//! The platform's pose and motion from its generalized coordinates X (paper §II-C).
//!
//! The platform's velocity is written in its *velocity coordinates* u: the angular velocity
//! `omega_e^b` for a spherical platform, `[v_x, v_y]` of the platform point for a planar one,
//! `[v, omega_e^b]` (the velocity of O_e, then the angular velocity) for a spatial one, the
//! velocity of O_e for a translational one, `[v_x, v_y, omega_z]` for a rotating planar one.
//! `(J_e^b)^-1` maps u to the actuator velocities, and loads are projected on the same
//! coordinates (a moment, an in-plane force, or the whole wrench at O_e).

use super::ParallelData;
use crate::math::{Frame, Real, skew};
use crate::model::{ParallelModel, PlatformMotion};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

/// The platform's rotation from its Euler angles: defined with the other rotation helpers in
/// [`crate::math`], which the model's loader uses too.
pub use crate::math::euler_xyz;

/// The Euler kinematic equation for XYZ angles (paper §II-C): `omega_e^b = E(X) Xd` with
/// `E = [[1, 0, s_beta], [0, c_alpha, -s_alpha c_beta], [0, s_alpha, c_alpha c_beta]]`.
#[must_use]
pub fn euler_rate_matrix<T: Real>(x: &[T]) -> Matrix3<T> {
    let (sa, ca) = x[0].sin_cos();
    let (sb, cb) = x[1].sin_cos();
    let (o, z) = (T::one(), T::zero());
    Matrix3::new(o, z, sb, z, ca, -(sa * cb), z, sa, ca * cb)
}

/// The time derivative `dE/dt` along `xd`, so that `omega_dot = Ed Xd + E Xdd`.
///
/// `Ed Xd` is the paper's first vector of the `omega_dot` equation (§II-C); its second row
/// reads `-s_alpha alpha_d beta_d - c_alpha c_beta alpha_d gamma_d + s_alpha s_beta beta_d
/// gamma_d` (the extracted text lost the `alpha` of the first sine).
#[must_use]
pub fn euler_rate_matrix_dot<T: Real>(x: &[T], xd: &[T]) -> Matrix3<T> {
    let (sa, ca) = x[0].sin_cos();
    let (sb, cb) = x[1].sin_cos();
    let (ad, bd) = (xd[0], xd[1]);
    let z = T::zero();
    Matrix3::new(
        z,
        z,
        cb * bd,
        z,
        -(sa * ad),
        -(ca * cb * ad) + sa * sb * bd,
        z,
        ca * ad,
        -(sa * cb * ad) - ca * sb * bd,
    )
}

/// The platform pose `t_b_e` for X: spherical, `R_e^b = Rx Ry Rz(X)` about the fixed centre;
/// planar, the platform point at `(x, y, 0)` without rotation; spatial, O_e at `X[0..3]` and
/// `R_e^b = Rx Ry Rz(X[3..6])`; translational, O_e at X and `R_e^b` the constant `rotation`;
/// rotating planar, O_e at `(x, y, 0)` and `R_e^b = Rz(phi)`.
#[must_use]
pub fn platform_pose<T: Real>(motion: &PlatformMotion, x: &[T]) -> Frame<T> {
    match motion {
        PlatformMotion::Spherical { centre } => Frame {
            rot: euler_xyz(x),
            pos: centre.map(T::from_f64),
        },
        PlatformMotion::Planar => Frame {
            rot: Matrix3::identity(),
            pos: Vector3::new(x[0], x[1], T::zero()),
        },
        PlatformMotion::Spatial => Frame {
            rot: euler_xyz(&x[3..6]),
            pos: Vector3::new(x[0], x[1], x[2]),
        },
        PlatformMotion::Translational { rotation } => Frame {
            rot: rotation.map(T::from_f64),
            pos: Vector3::new(x[0], x[1], x[2]),
        },
        PlatformMotion::PlanarRotating => {
            let (s, c) = x[2].sin_cos();
            let (o, z) = (T::one(), T::zero());
            Frame {
                rot: Matrix3::new(c, -s, z, s, c, z, z, z, o),
                pos: Vector3::new(x[0], x[1], z),
            }
        }
    }
}

/// Computes the platform pose for X, each attachment point `R_e^b D_i^e` (relative to O_e, in
/// F_b) and each chain's target `D_i` in its base frame F_i0 (paper eq. 11:
/// `B_i D_i = O_e + R_e^b D_i^e - B_i`, rotated into F_i0). Returns the pose.
///
/// # Panics
/// If `x.len() != model.dim()`.
#[track_caller]
pub fn compute_platform_pose<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
    x: &[T],
) -> &'d Frame<T> {
    assert_eq!(
        x.len(),
        model.dim(),
        "X has {} entries, the platform has {}",
        x.len(),
        model.dim()
    );
    compute_platform_frame(model, data, platform_pose(&model.motion, x))
}

/// [`compute_platform_pose`] for a pose given as the frame `t_b_e` itself (the DGM's state):
/// the attachment points and the chains' targets. Returns the pose.
#[track_caller]
pub fn compute_platform_frame<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
    platform: Frame<T>,
) -> &'d Frame<T> {
    debug_assert!(data.fits(model), "the workspace was made for another model");
    data.platform = platform;
    for (i, chain) in model.chains.iter().enumerate() {
        let r = data.platform.rot * chain.attach.map(T::from_f64);
        let from_base = data.platform.pos + r - chain.base.pos.map(T::from_f64);
        data.attach[i] = r;
        data.targets[i] = chain.base.rot.transpose().map(T::from_f64) * from_base;
    }
    &data.platform
}

/// The platform's linear velocity (of O_e) and angular velocity in F_b for X and Xd.
#[must_use]
pub fn platform_twist<T: Real>(
    motion: &PlatformMotion,
    x: &[T],
    xd: &[T],
) -> (Vector3<T>, Vector3<T>) {
    match motion {
        PlatformMotion::Spherical { .. } => {
            let omega = euler_rate_matrix(x) * Vector3::new(xd[0], xd[1], xd[2]);
            (Vector3::zeros(), omega)
        }
        PlatformMotion::Planar => (Vector3::new(xd[0], xd[1], T::zero()), Vector3::zeros()),
        PlatformMotion::Spatial => {
            let omega = euler_rate_matrix(&x[3..6]) * Vector3::new(xd[3], xd[4], xd[5]);
            (Vector3::new(xd[0], xd[1], xd[2]), omega)
        }
        PlatformMotion::Translational { .. } => {
            (Vector3::new(xd[0], xd[1], xd[2]), Vector3::zeros())
        }
        PlatformMotion::PlanarRotating => (
            Vector3::new(xd[0], xd[1], T::zero()),
            Vector3::new(T::zero(), T::zero(), xd[2]),
        ),
    }
}

/// The platform's linear acceleration (of O_e) and angular acceleration in F_b.
#[must_use]
pub fn platform_twist_dot<T: Real>(
    motion: &PlatformMotion,
    x: &[T],
    xd: &[T],
    xdd: &[T],
) -> (Vector3<T>, Vector3<T>) {
    match motion {
        PlatformMotion::Spherical { .. } => {
            let rates = Vector3::new(xd[0], xd[1], xd[2]);
            let accelerations = Vector3::new(xdd[0], xdd[1], xdd[2]);
            let omega_dot =
                euler_rate_matrix_dot(x, xd) * rates + euler_rate_matrix(x) * accelerations;
            (Vector3::zeros(), omega_dot)
        }
        PlatformMotion::Planar => (Vector3::new(xdd[0], xdd[1], T::zero()), Vector3::zeros()),
        PlatformMotion::Spatial => {
            let (angles, rates) = (&x[3..6], &xd[3..6]);
            let omega_dot = euler_rate_matrix_dot(angles, rates)
                * Vector3::new(rates[0], rates[1], rates[2])
                + euler_rate_matrix(angles) * Vector3::new(xdd[3], xdd[4], xdd[5]);
            (Vector3::new(xdd[0], xdd[1], xdd[2]), omega_dot)
        }
        PlatformMotion::Translational { .. } => {
            (Vector3::new(xdd[0], xdd[1], xdd[2]), Vector3::zeros())
        }
        // The axis z_b is fixed, so omega_dot = phi_dd z_b.
        PlatformMotion::PlanarRotating => (
            Vector3::new(xdd[0], xdd[1], T::zero()),
            Vector3::new(T::zero(), T::zero(), xdd[2]),
        ),
    }
}

/// The velocity in F_b of a platform point at `r` from O_e per unit of each velocity
/// coordinate (3 x m): spherical `omega x r = -S(r) omega` (paper eq. 26), planar `[e_x e_y]`,
/// spatial `v + omega x r = [I, -S(r)] u`, translational `v = I u` (every point moves with O_e),
/// rotating planar `v + omega_z z_b x r = [e_x, e_y, (-r_y, r_x, 0)] u`.
#[must_use]
pub fn point_velocity_basis<T: Real>(motion: &PlatformMotion, r: &Vector3<T>) -> DMatrix<T> {
    match motion {
        PlatformMotion::Spherical { .. } => {
            let s = -skew(r);
            DMatrix::from_fn(3, 3, |i, j| s[(i, j)])
        }
        PlatformMotion::Planar => {
            DMatrix::from_fn(3, 2, |i, j| if i == j { T::one() } else { T::zero() })
        }
        PlatformMotion::Translational { .. } => {
            DMatrix::from_fn(3, 3, |i, j| if i == j { T::one() } else { T::zero() })
        }
        PlatformMotion::PlanarRotating => DMatrix::from_fn(3, 3, |i, j| match (i, j) {
            (0, 0) | (1, 1) => T::one(),
            (0, 2) => -r.y,
            (1, 2) => r.x,
            _ => T::zero(),
        }),
        PlatformMotion::Spatial => {
            let s = -skew(r);
            DMatrix::from_fn(3, 6, |i, j| match j {
                0..3 if i == j => T::one(),
                0..3 => T::zero(),
                _ => s[(i, j - 3)],
            })
        }
    }
}

/// The components of a wrench (force `f` at O_e and moment `m` about O_e, in F_b) that the
/// actuators carry, in the platform's velocity coordinates: the moment for a spherical platform
/// (the spherical joint carries the force), `[f_x, f_y]` for a planar one (the plane carries
/// `f_z`, the revolute joint at the platform point carries no moment: validation puts every
/// load of a planar platform at that point), the whole `[f, m]` for a spatial one (its power
/// with u = `[v, omega]` is `f . v + m . omega`), the force `f` for a translational one (the
/// platform does not turn, so a moment does no work: the parallelograms carry it, not the
/// actuators; for a Delta a moment only changes the axial forces of each parallelogram's two
/// rods, which meet its elbow in a line along the actuator axis and so exert no torque about
/// it); `[f_x, f_y, m_z]` for a rotating planar one (its power with u = `[v_x, v_y, omega_z]`;
/// the plane carries `f_z`, `m_x` and `m_y`).
#[must_use]
pub fn project_wrench<T: Real>(
    motion: &PlatformMotion,
    f: &Vector3<T>,
    m: &Vector3<T>,
) -> DVector<T> {
    match motion {
        PlatformMotion::Spherical { .. } => DVector::from_column_slice(m.as_slice()),
        PlatformMotion::Planar => DVector::from_column_slice(&[f.x, f.y]),
        PlatformMotion::Spatial => DVector::from_column_slice(&[f.x, f.y, f.z, m.x, m.y, m.z]),
        PlatformMotion::Translational { .. } => DVector::from_column_slice(f.as_slice()),
        PlatformMotion::PlanarRotating => DVector::from_column_slice(&[f.x, f.y, m.z]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_rate_matrix_gives_the_angular_velocity_of_the_rotation() {
        let x = [0.3, -0.7, 1.1];
        let xd = [0.4, 0.9, -0.5];
        let h = 1e-6;
        let at = |t: f64| euler_xyz(&[x[0] + t * xd[0], x[1] + t * xd[1], x[2] + t * xd[2]]);
        let rd = (at(h) - at(-h)) / (2.0 * h);
        let s = rd * at(0.0).transpose();
        let omega = Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]);
        let expected = euler_rate_matrix(&x) * Vector3::from(xd);
        assert!((omega - expected).norm() < 1e-8, "{omega} vs {expected}");
    }

    #[test]
    fn euler_rate_matrix_dot_is_the_derivative_of_e() {
        let x = [0.3, -0.7, 1.1];
        let xd = [0.4, 0.9, -0.5];
        let h = 1e-6;
        let at =
            |t: f64| euler_rate_matrix(&[x[0] + t * xd[0], x[1] + t * xd[1], x[2] + t * xd[2]]);
        let fd = (at(h) - at(-h)) / (2.0 * h);
        assert!((fd - euler_rate_matrix_dot(&x, &xd)).norm() < 1e-8);
    }
}
