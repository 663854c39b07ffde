//! The workspace of the parallel algorithms.

use crate::math::{Frame, Real};
use crate::model::ParallelModel;
use crate::runtime::SerialData;
use nalgebra::{DMatrix, DVector, Vector3};

/// Results and scratch space of the parallel algorithms for one [`ParallelModel`].
///
/// Allocated once by [`ParallelData::new`]: one [`SerialData`] per chain (the serial
/// algorithms run on it unchanged) plus the closure quantities. Index `i` is the chain's
/// position in `model.chains` (0-based; the paper's chain `i + 1`).
#[derive(Clone, Debug)]
pub struct ParallelData<T: Real> {
    /// The serial workspace of each chain.
    pub(crate) chains: Vec<SerialData<T>>,
    /// Each chain's joint coordinates, actuated first (from the IGM).
    pub(crate) q: Vec<Vec<T>>,
    /// Each chain's joint velocities (eq. 24).
    pub(crate) qd: Vec<Vec<T>>,
    /// Each chain's joint accelerations (eq. 25).
    pub(crate) qdd: Vec<Vec<T>>,
    /// `(J_i)^-1`: the inverse of each chain's closure Jacobian (c x c, in F_i0).
    pub(crate) closure_inverse: Vec<DMatrix<T>>,
    /// `t_b_e`: the platform pose in F_b.
    pub(crate) platform: Frame<T>,
    /// `R_e^b D_i^e`: each attachment point relative to O_e, in F_b.
    pub(crate) attach: Vec<Vector3<T>>,
    /// Each attachment point D_i in its chain's base frame F_i0 (the chain's IGM target).
    pub(crate) targets: Vec<Vector3<T>>,
    /// The actuated joint coordinates q (m), stacked chain by chain.
    pub(crate) actuated: DVector<T>,
    /// Their velocities (m).
    pub(crate) actuated_velocity: DVector<T>,
    /// Their accelerations (m).
    pub(crate) actuated_acceleration: DVector<T>,
    /// `(J_e^b)^-1` (m x m): platform velocity coordinates -> actuated joint velocities.
    pub(crate) jacobian_inverse: DMatrix<T>,
    /// `F_Di` of eq. 30 in F_b: the force each chain's weight puts on its attachment point.
    pub(crate) chain_forces: Vec<Vector3<T>>,
    /// The platform load to compensate, in the platform's velocity coordinates (eq. 33).
    pub(crate) platform_load: DVector<T>,
    /// Gravity compensation of the actuators (m), eq. 34.
    pub(crate) gravity: DVector<T>,
    /// Actuator forces for an external platform wrench (m).
    pub(crate) forces: DVector<T>,
    /// Actuator forces for a platform motion (m), the inverse dynamics.
    pub(crate) inverse_dynamics: DVector<T>,
}

impl<T: Real> ParallelData<T> {
    /// A workspace sized for `model`.
    #[must_use]
    pub fn new(model: &ParallelModel) -> Self {
        let m = model.dim();
        let c = model.motion.closure_dim();
        let n = model.chains.len();
        let per_chain = |chain: &crate::model::Chain| vec![T::zero(); chain.nq()];
        Self {
            chains: model
                .chains
                .iter()
                .map(|c| SerialData::new(&c.serial))
                .collect(),
            q: model.chains.iter().map(per_chain).collect(),
            qd: model.chains.iter().map(per_chain).collect(),
            qdd: model.chains.iter().map(per_chain).collect(),
            closure_inverse: vec![DMatrix::zeros(c, c); n],
            platform: Frame::identity(),
            attach: vec![Vector3::zeros(); n],
            targets: vec![Vector3::zeros(); n],
            actuated: DVector::zeros(m),
            actuated_velocity: DVector::zeros(m),
            actuated_acceleration: DVector::zeros(m),
            jacobian_inverse: DMatrix::zeros(m, m),
            chain_forces: vec![Vector3::zeros(); n],
            platform_load: DVector::zeros(m),
            gravity: DVector::zeros(m),
            forces: DVector::zeros(m),
            inverse_dynamics: DVector::zeros(m),
        }
    }

    /// True when this workspace was made for a model with `model`'s dimensions.
    #[must_use]
    pub fn fits(&self, model: &ParallelModel) -> bool {
        self.chains.len() == model.chains.len()
            && self.actuated.len() == model.dim()
            && self
                .chains
                .iter()
                .zip(&model.chains)
                .all(|(d, c)| d.fits(&c.serial))
    }

    /// The actuated joint coordinates q (m; m for prismatic, rad for revolute joints).
    #[must_use]
    pub fn q(&self) -> &DVector<T> {
        &self.actuated
    }

    /// Chain `i`'s joint coordinates, actuated first.
    #[must_use]
    pub fn chain_q(&self, i: usize) -> &[T] {
        &self.q[i]
    }

    /// Chain `i`'s joint velocities, actuated first.
    #[must_use]
    pub fn chain_qd(&self, i: usize) -> &[T] {
        &self.qd[i]
    }

    /// Chain `i`'s joint accelerations, actuated first.
    #[must_use]
    pub fn chain_qdd(&self, i: usize) -> &[T] {
        &self.qdd[i]
    }

    /// The actuated joint velocities.
    #[must_use]
    pub fn qd(&self) -> &DVector<T> {
        &self.actuated_velocity
    }

    /// The actuated joint accelerations.
    #[must_use]
    pub fn qdd(&self) -> &DVector<T> {
        &self.actuated_acceleration
    }

    /// The platform pose `t_b_e` from the last pose computation.
    #[must_use]
    pub fn platform(&self) -> &Frame<T> {
        &self.platform
    }

    /// Chain `i`'s serial workspace (frames, Jacobian, gravity of the chain alone).
    #[must_use]
    pub fn chain(&self, i: usize) -> &SerialData<T> {
        &self.chains[i]
    }

    /// `(J_e^b)^-1` from the last [`super::compute_jacobian_inverse`].
    #[must_use]
    pub fn jacobian_inverse(&self) -> &DMatrix<T> {
        &self.jacobian_inverse
    }

    /// The forces `F_Di` (F_b) of the last [`super::compute_gravity`].
    #[must_use]
    pub fn chain_forces(&self) -> &[Vector3<T>] {
        &self.chain_forces
    }

    /// The platform load `M_e^b` (spherical) or `[F_x, F_y]` (planar) of the last
    /// [`super::compute_gravity`].
    #[must_use]
    pub fn platform_load(&self) -> &DVector<T> {
        &self.platform_load
    }

    /// The gravity compensation of the last [`super::compute_gravity`].
    #[must_use]
    pub fn gravity(&self) -> &DVector<T> {
        &self.gravity
    }

    /// The actuator forces of the last [`super::compute_inverse_dynamics`].
    #[must_use]
    pub fn inverse_dynamics(&self) -> &DVector<T> {
        &self.inverse_dynamics
    }
}
