//! The workspace of the serial algorithms.

use crate::math::{Frame, Real};
use crate::model::SerialModel;
use nalgebra::{DVector, Matrix6xX, Vector3};

/// Results and scratch space of the serial algorithms for one [`SerialModel`].
///
/// Allocated once by [`SerialData::new`]; the `compute_*` functions then allocate nothing.
/// Indices: `frames[0]` is the base frame F_0 and `frames[k]` the frame F_k at the distal end
/// of link `k` (1-based, as in the paper), so `frames[nq]` is the flange.
#[derive(Clone, Debug)]
pub struct SerialData<T: Real> {
    /// `t_0_k` for `k = 0..=nq`.
    pub(crate) frames: Vec<Frame<T>>,
    /// Centres of gravity in F_0: `cg[k]` of the link moved by joint `k + 1`, `cg[nq]` the payload's.
    pub(crate) cg: Vec<Vector3<T>>,
    /// Angular velocity of F_k in F_0 (scratch of the Jacobian derivative).
    pub(crate) omega: Vec<Vector3<T>>,
    /// Velocity of the origin of F_k in F_0 (scratch of the Jacobian derivative).
    pub(crate) origin_velocity: Vec<Vector3<T>>,
    /// The geometric Jacobian, 6 x nq.
    pub(crate) jacobian: Matrix6xX<T>,
    /// Its time derivative, 6 x nq.
    pub(crate) jacobian_dot: Matrix6xX<T>,
    /// Gravity compensation, nq.
    pub(crate) gravity: DVector<T>,
    /// Joint forces for an external wrench, nq.
    pub(crate) joint_forces: DVector<T>,
    /// Angular acceleration of F_k in F_0 (scratch of the inverse dynamics).
    pub(crate) omega_dot: Vec<Vector3<T>>,
    /// Acceleration of the origin of F_k minus gravity (scratch of the inverse dynamics).
    pub(crate) acceleration: Vec<Vector3<T>>,
    /// Inverse dynamics, nq.
    pub(crate) inverse_dynamics: DVector<T>,
}

impl<T: Real> SerialData<T> {
    /// A workspace sized for `model`.
    #[must_use]
    pub fn new(model: &SerialModel) -> Self {
        let n = model.nq();
        Self {
            frames: vec![Frame::identity(); n + 1],
            cg: vec![Vector3::zeros(); n + 1],
            omega: vec![Vector3::zeros(); n + 1],
            origin_velocity: vec![Vector3::zeros(); n + 1],
            jacobian: Matrix6xX::zeros(n),
            jacobian_dot: Matrix6xX::zeros(n),
            gravity: DVector::zeros(n),
            joint_forces: DVector::zeros(n),
            omega_dot: vec![Vector3::zeros(); n + 1],
            acceleration: vec![Vector3::zeros(); n + 1],
            inverse_dynamics: DVector::zeros(n),
        }
    }

    /// True when this workspace was made for a model with `model`'s dimensions.
    #[must_use]
    pub fn fits(&self, model: &SerialModel) -> bool {
        self.frames.len() == model.nq() + 1 && self.jacobian.ncols() == model.nq()
    }

    /// `t_0_k`, the pose of F_k in F_0, from the last [`crate::runtime::forward_kinematics`].
    #[must_use]
    pub fn frame(&self, k: usize) -> &Frame<T> {
        &self.frames[k]
    }

    /// The flange pose `t_0_n` from the last forward kinematics.
    #[must_use]
    pub fn flange(&self) -> &Frame<T> {
        &self.frames[self.frames.len() - 1]
    }

    /// The centre of gravity in F_0 of the link moved by joint `k + 1` (`k = nq`: the payload's),
    /// from the last forward kinematics.
    #[must_use]
    pub fn centre_of_gravity(&self, k: usize) -> &Vector3<T> {
        &self.cg[k]
    }

    /// The Jacobian from the last [`crate::runtime::compute_jacobian`].
    #[must_use]
    pub fn jacobian(&self) -> &Matrix6xX<T> {
        &self.jacobian
    }

    /// The Jacobian derivative from the last [`crate::runtime::compute_jacobian_dot`].
    #[must_use]
    pub fn jacobian_dot(&self) -> &Matrix6xX<T> {
        &self.jacobian_dot
    }

    /// The gravity compensation from the last [`crate::runtime::compute_gravity`].
    #[must_use]
    pub fn gravity(&self) -> &DVector<T> {
        &self.gravity
    }
}
