//! The robot a torque-driven simulation moves: its dynamics in the actuated coordinates, for
//! a serial part through its backend, for a parallel part through the interpreter with the
//! platform pose from the DGM.

use crate::backend::SerialBackend;
use crate::model::{JointKind, ParallelModel};
use crate::runtime::KinematicsError;
use crate::runtime::parallel::{self as prt, ParallelData};
use nalgebra::{DMatrix, DVector};

/// The dynamics of a part in its actuated coordinates `q` (m or rad), `qd`, forces `tau`
/// (N or N m), as [`crate::runtime::forward_dynamics`]: `tau = M(q) qdd + h(q, qd)`.
pub trait Plant {
    /// The number of actuators.
    fn dim(&self) -> usize;
    /// Per actuator whether it is revolute (its error is wrapped to `(-pi, pi]`).
    fn revolute(&self) -> Vec<bool>;
    /// `M(q)` and `h(q, qd)`.
    ///
    /// # Errors
    /// The model's (a singular or unassembled configuration, bad numbers).
    fn dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
    ) -> Result<(DMatrix<f64>, DVector<f64>), KinematicsError>;
    /// The gravity compensation `g(q)`.
    ///
    /// # Errors
    /// As [`Plant::dynamics`].
    fn gravity(&mut self, q: &[f64]) -> Result<DVector<f64>, KinematicsError>;
    /// `qdd = M(q)^-1 (tau - h(q, qd))`.
    ///
    /// # Errors
    /// As [`Plant::dynamics`]; a mass matrix that is not positive definite.
    fn forward_dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<DVector<f64>, KinematicsError>;
    /// Called with the state at the end of every step: a parallel part starts its next DGMs
    /// from this pose.
    ///
    /// # Errors
    /// As [`Plant::dynamics`].
    fn accept(&mut self, q: &[f64]) -> Result<(), KinematicsError>;
}

/// A serial part through its backend (interpreted or generated).
pub struct SerialPlant<'b> {
    backend: &'b mut dyn SerialBackend,
    revolute: Vec<bool>,
}

impl<'b> SerialPlant<'b> {
    /// The plant of a serial part whose joints are of `kinds`.
    pub fn new(backend: &'b mut dyn SerialBackend, kinds: &[JointKind]) -> Self {
        Self {
            backend,
            revolute: kinds.iter().map(|k| *k == JointKind::Revolute).collect(),
        }
    }
}

impl Plant for SerialPlant<'_> {
    fn dim(&self) -> usize {
        self.revolute.len()
    }
    fn revolute(&self) -> Vec<bool> {
        self.revolute.clone()
    }
    fn dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
    ) -> Result<(DMatrix<f64>, DVector<f64>), KinematicsError> {
        Ok((
            self.backend.mass_matrix(q)?,
            self.backend.nonlinear_effects(q, qd)?,
        ))
    }
    fn gravity(&mut self, q: &[f64]) -> Result<DVector<f64>, KinematicsError> {
        self.backend.gravity(q)
    }
    fn forward_dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<DVector<f64>, KinematicsError> {
        self.backend.forward_dynamics(q, qd, tau)
    }
    fn accept(&mut self, _q: &[f64]) -> Result<(), KinematicsError> {
        Ok(())
    }
}

/// A parallel part through the interpreter ([`prt::actuator_dynamics`],
/// [`prt::forward_dynamics`]): at every state the platform pose `x` is the DGM of `q`
/// ([`prt::dgm`]) started from the pose of the last accepted step, so the simulation stays on
/// its assembly mode, and the platform rates are `xd = A^-1 qd` with `A = d qd / d xd` the
/// IIGM's velocity map ([`prt::compute_velocities`]).
pub struct ParallelPlant<'m> {
    model: &'m ParallelModel,
    data: ParallelData<f64>,
    /// The pose of the last accepted step: every DGM starts there.
    seed: Vec<f64>,
    /// The last state mapped to the platform, `(q, qd) -> (x, xd)`: one RHS evaluation asks
    /// for the dynamics and the forward dynamics at the same state.
    last: Option<MappedState>,
    /// The actuator dynamics of the last state asked for: computed torque asks for `M_a`, `h_a`
    /// and then the forward dynamics at the same state, which then costs only the solve.
    dynamics: Option<(Vec<f64>, Vec<f64>, prt::ActuatorDynamics)>,
}

/// A state `(q, qd)` and its platform pose and rates `(x, xd)`.
#[derive(Clone, Debug)]
struct MappedState {
    q: Vec<f64>,
    qd: Vec<f64>,
    x: Vec<f64>,
    xd: Vec<f64>,
}

impl<'m> ParallelPlant<'m> {
    /// The plant of `model` starting from the platform pose `x0` (its DGM seed).
    #[must_use]
    pub fn new(model: &'m ParallelModel, x0: &[f64]) -> Self {
        Self {
            model,
            data: ParallelData::new(model),
            seed: x0.to_vec(),
            last: None,
            dynamics: None,
        }
    }

    /// The platform pose of the last accepted step.
    #[must_use]
    pub fn pose(&self) -> &[f64] {
        &self.seed
    }

    /// The interpreter's workspace, as the last call left it (the chains and the platform at
    /// the last state asked for).
    #[must_use]
    pub fn data(&self) -> &ParallelData<f64> {
        &self.data
    }

    /// The platform pose and rates of the actuator state `(q, qd)`.
    ///
    /// # Errors
    /// The DGM's ([`prt::dgm`]); [`KinematicsError::Singular`] when `A` is singular.
    pub fn platform_state(
        &mut self,
        q: &[f64],
        qd: &[f64],
    ) -> Result<(Vec<f64>, Vec<f64>), KinematicsError> {
        if let Some(last) = &self.last
            && last.q == q
            && last.qd == qd
        {
            return Ok((last.x.clone(), last.xd.clone()));
        }
        let x = prt::dgm(self.model, &mut self.data, q, Some(&self.seed))?.x;
        prt::compute_configuration(self.model, &mut self.data, &x)?;
        let m = self.model.dim();
        let unit = |j: usize| -> Vec<f64> { (0..m).map(|k| f64::from(u8::from(k == j))).collect() };
        let columns: Vec<DVector<f64>> = (0..m)
            .map(|j| prt::compute_velocities(self.model, &mut self.data, &x, &unit(j)).clone())
            .collect();
        let a = DMatrix::from_columns(&columns);
        let condition = prt::condition_number(&a);
        if condition.is_nan() || condition > crate::runtime::SINGULAR_CONDITION {
            return Err(KinematicsError::Singular { condition });
        }
        let xd = a
            .lu()
            .solve(&DVector::from_column_slice(qd))
            .ok_or(KinematicsError::Singular { condition })?;
        let xd: Vec<f64> = xd.iter().copied().collect();
        self.last = Some(MappedState {
            q: q.to_vec(),
            qd: qd.to_vec(),
            x: x.clone(),
            xd: xd.clone(),
        });
        Ok((x, xd))
    }
}

impl Plant for ParallelPlant<'_> {
    fn dim(&self) -> usize {
        self.model.dim()
    }
    fn revolute(&self) -> Vec<bool> {
        self.model
            .chains
            .iter()
            .flat_map(|c| c.serial.joints[..c.actuated].iter())
            .map(|j| j.kind == JointKind::Revolute)
            .collect()
    }
    fn dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
    ) -> Result<(DMatrix<f64>, DVector<f64>), KinematicsError> {
        let (x, xd) = self.platform_state(q, qd)?;
        let d = prt::actuator_dynamics(self.model, &mut self.data, &x, &xd)?;
        let out = (d.mass_matrix.clone(), d.nonlinear_effects.clone());
        self.dynamics = Some((q.to_vec(), qd.to_vec(), d));
        Ok(out)
    }
    fn gravity(&mut self, q: &[f64]) -> Result<DVector<f64>, KinematicsError> {
        let zero = vec![0.0; self.model.dim()];
        let (x, _) = self.platform_state(q, &zero)?;
        let g = prt::inverse_dynamics(self.model, &mut self.data, &x, &zero, &zero)?;
        Ok(DVector::from_vec(g))
    }
    fn forward_dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<DVector<f64>, KinematicsError> {
        if let Some((lq, lqd, d)) = &self.dynamics
            && lq == q
            && lqd == qd
            && let Some(qdd) = solve(d, tau)
        {
            return Ok(qdd);
        }
        let (x, xd) = self.platform_state(q, qd)?;
        Ok(prt::forward_dynamics(self.model, &mut self.data, &x, &xd, tau)?.qdd)
    }
    fn accept(&mut self, q: &[f64]) -> Result<(), KinematicsError> {
        let zero = vec![0.0; self.model.dim()];
        let (x, _) = self.platform_state(q, &zero)?;
        self.seed = x;
        Ok(())
    }
}

/// `qdd = M_a^-1 (tau - h_a)` from dynamics already computed: the solve of
/// [`prt::forward_dynamics`], on the symmetric part of `M_a` (by Cholesky here). `None` when
/// `tau` is not finite or `M_a` not positive definite: [`prt::forward_dynamics`] then says why.
fn solve(d: &prt::ActuatorDynamics, tau: &[f64]) -> Option<DVector<f64>> {
    if !tau.iter().all(|v| v.is_finite()) {
        return None;
    }
    let symmetric = (&d.mass_matrix + d.mass_matrix.transpose()) * 0.5;
    let rhs = DVector::from_fn(tau.len(), |k, _| tau[k] - d.nonlinear_effects[k]);
    Some(symmetric.cholesky()?.solve(&rhs))
}
