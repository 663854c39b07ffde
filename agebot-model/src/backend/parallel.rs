//! The backend trait of parallel parts, the fixed-size results of the generated parallel code,
//! and the interpreter behind the trait.

use crate::model::ParallelModel;
use crate::runtime::KinematicsError;
use crate::runtime::parallel::{
    self as rt, DgmSolution, ParallelData, ParallelEvaluation, prepare_chains, prepare_platform,
    set_configuration,
};
use nalgebra::{DMatrix, DVector};

/// The models of one parallel part. Units, frames and signs as in
/// [`crate::runtime::parallel`]: `x` the platform coordinates (spherical: XYZ Euler angles,
/// rad; planar: the platform point, m), `q` the actuated coordinates, `chain_q` every chain's
/// joint coordinates stacked chain by chain (actuated first in each chain).
///
/// The functions at a configuration take it as `(x, chain_q)`, as the IGM or the DGM gives it,
/// so they also serve a part whose chain IGM is numeric. Every slice's length is checked, by
/// both backends alike: [`KinematicsError::InputLength`] names the first one of the wrong
/// length (`x`, `xd`, `xdd`, `q`, `seed`: m values; `chain_q`: every chain's joints).
pub trait ParallelBackend {
    /// `"interpreted"` or `"generated"`.
    fn backend_name(&self) -> &'static str;
    /// The platform's degrees of freedom m (= actuated joints).
    fn dim(&self) -> usize;
    /// The IGM (paper eqs. 11, 22): every chain's joint coordinates, stacked (angles wrapped
    /// to `(-pi, pi]`).
    ///
    /// # Errors
    /// [`KinematicsError::ChainUnreachable`] naming the chain; generated code:
    /// [`KinematicsError::Unsupported`] for a part with a numeric chain IGM.
    fn igm(&mut self, x: &[f64]) -> Result<Vec<f64>, KinematicsError>;
    /// IIGM velocities `qd` (paper eqs. 23–24) for the platform rates `xd`.
    ///
    /// # Errors
    /// [`KinematicsError::ChainSingular`] when a chain's closure Jacobian is singular.
    fn velocities(
        &mut self,
        x: &[f64],
        chain_q: &[f64],
        xd: &[f64],
    ) -> Result<DVector<f64>, KinematicsError>;
    /// IIGM accelerations `qdd` (paper eqs. 23, 25).
    ///
    /// # Errors
    /// As [`ParallelBackend::velocities`].
    fn accelerations(
        &mut self,
        x: &[f64],
        chain_q: &[f64],
        xd: &[f64],
        xdd: &[f64],
    ) -> Result<DVector<f64>, KinematicsError>;
    /// `(J_e^b)^-1` (m x m, paper eq. 26).
    ///
    /// # Errors
    /// [`KinematicsError::ChainSingular`], or [`KinematicsError::Singular`] when `(J_e^b)^-1`
    /// itself is singular.
    fn jacobian_inverse(
        &mut self,
        x: &[f64],
        chain_q: &[f64],
    ) -> Result<DMatrix<f64>, KinematicsError>;
    /// Gravity compensation of the actuators (paper eqs. 27–34).
    ///
    /// # Errors
    /// As [`ParallelBackend::jacobian_inverse`].
    fn gravity(&mut self, x: &[f64], chain_q: &[f64]) -> Result<DVector<f64>, KinematicsError>;
    /// The actuator forces that move the part along the platform motion `xd`, `xdd` from the
    /// pose `x`, gravity included (the inverse dynamics, [`rt::compute_inverse_dynamics`]):
    /// N or N m, the sign of [`ParallelBackend::gravity`], which it equals when
    /// `xd = xdd = 0`.
    ///
    /// # Errors
    /// As [`ParallelBackend::jacobian_inverse`].
    fn inverse_dynamics(
        &mut self,
        x: &[f64],
        chain_q: &[f64],
        xd: &[f64],
        xdd: &[f64],
    ) -> Result<DVector<f64>, KinematicsError>;
    /// The potential energy of the chains and the platform, J.
    ///
    /// # Errors
    /// [`KinematicsError::InputLength`].
    fn potential_energy(&mut self, x: &[f64], chain_q: &[f64]) -> Result<f64, KinematicsError>;
    /// Everything `agebot eval` prints at a pose: IGM, IIGM, `(J_e^b)^-1`, gravity, inverse
    /// dynamics, energy, with the interpreter's checks ([`rt::evaluate`]).
    ///
    /// # Errors
    /// As [`rt::evaluate`].
    fn evaluate(
        &mut self,
        x: &[f64],
        xd: &[f64],
        xdd: &[f64],
    ) -> Result<ParallelEvaluation, KinematicsError>;
    /// The DGM by Newton from the pose `seed` (default the home pose), as [`rt::dgm`].
    ///
    /// # Errors
    /// As [`rt::dgm`]; the generated Newton has no damped fallback, so from a far seed it can
    /// stop with [`KinematicsError::NoConvergence`] where the interpreter converges.
    fn dgm(&mut self, q: &[f64], seed: Option<&[f64]>) -> Result<DgmSolution, KinematicsError>;
    /// The actuator-space mass matrix `M_a(x)` (m x m) and nonlinear effects `h_a(x, xd)`
    /// (m; N or N m), `tau = M_a qdd + h_a` (the construction of [`rt::actuator_dynamics`]:
    /// `M_a` as computed, symmetric to rounding).
    ///
    /// # Errors
    /// As [`rt::actuator_dynamics`]: a wrong length or non-finite value, an unreachable or
    /// singular pose, and [`KinematicsError::Singular`] where the platform coordinates cannot
    /// carry every acceleration.
    fn actuator_dynamics(
        &mut self,
        x: &[f64],
        xd: &[f64],
    ) -> Result<(DMatrix<f64>, DVector<f64>), KinematicsError>;
}

// The fixed-size results of generated parallel code live in `agebot-rt`, shared with `no_std`
// generated code.
pub use agebot_rt::{AssemblyModes, DgmState, ParallelDgm, ParallelIgm, ParallelTick};

/// The interpreter behind [`ParallelBackend`]: a model and its workspace.
#[derive(Debug)]
pub struct InterpretedParallel<'m> {
    model: &'m ParallelModel,
    data: ParallelData<f64>,
}

impl<'m> InterpretedParallel<'m> {
    /// The interpreter of `model`, with its workspace allocated once.
    #[must_use]
    pub fn new(model: &'m ParallelModel) -> Self {
        Self {
            model,
            data: ParallelData::new(model),
        }
    }

    /// Checks that every `(name, slice)` has one value per platform coordinate.
    fn platform(&self, slices: &[(&str, &[f64])]) -> Result<(), KinematicsError> {
        let m = self.model.dim();
        slices
            .iter()
            .try_for_each(|(name, v)| KinematicsError::check_length(name, v, m))
    }

    /// Checks `x` and `chain_q` (every chain's joints, stacked).
    fn configuration(&self, x: &[f64], chain_q: &[f64]) -> Result<(), KinematicsError> {
        self.platform(&[("x", x)])?;
        let joints = self.model.chains.iter().map(|c| c.nq()).sum();
        KinematicsError::check_length("chain_q", chain_q, joints)
    }

    fn at_chains(&mut self, x: &[f64], chain_q: &[f64]) -> Result<(), KinematicsError> {
        self.configuration(x, chain_q)?;
        set_configuration(self.model, &mut self.data, x, chain_q);
        prepare_chains(self.model, &mut self.data)
    }

    fn at_platform(&mut self, x: &[f64], chain_q: &[f64]) -> Result<(), KinematicsError> {
        self.at_chains(x, chain_q)?;
        prepare_platform(self.model, &mut self.data)
    }
}

impl ParallelBackend for InterpretedParallel<'_> {
    fn backend_name(&self) -> &'static str {
        "interpreted"
    }
    fn actuator_dynamics(
        &mut self,
        x: &[f64],
        xd: &[f64],
    ) -> Result<(DMatrix<f64>, DVector<f64>), KinematicsError> {
        let d = rt::actuator_dynamics(self.model, &mut self.data, x, xd)?;
        Ok((d.mass_matrix, d.nonlinear_effects))
    }
    fn dim(&self) -> usize {
        self.model.dim()
    }
    fn igm(&mut self, x: &[f64]) -> Result<Vec<f64>, KinematicsError> {
        self.platform(&[("x", x)])?;
        rt::compute_igm(self.model, &mut self.data, x)?;
        Ok((0..self.model.chains.len())
            .flat_map(|i| self.data.chain_q(i).to_vec())
            .collect())
    }
    fn velocities(
        &mut self,
        x: &[f64],
        chain_q: &[f64],
        xd: &[f64],
    ) -> Result<DVector<f64>, KinematicsError> {
        self.configuration(x, chain_q)?;
        self.platform(&[("xd", xd)])?;
        self.at_chains(x, chain_q)?;
        Ok(rt::compute_velocities(self.model, &mut self.data, x, xd).clone())
    }
    fn accelerations(
        &mut self,
        x: &[f64],
        chain_q: &[f64],
        xd: &[f64],
        xdd: &[f64],
    ) -> Result<DVector<f64>, KinematicsError> {
        self.configuration(x, chain_q)?;
        self.platform(&[("xd", xd), ("xdd", xdd)])?;
        self.at_chains(x, chain_q)?;
        Ok(rt::compute_accelerations(self.model, &mut self.data, x, xd, xdd).clone())
    }
    fn jacobian_inverse(
        &mut self,
        x: &[f64],
        chain_q: &[f64],
    ) -> Result<DMatrix<f64>, KinematicsError> {
        self.at_platform(x, chain_q)?;
        Ok(self.data.jacobian_inverse().clone())
    }
    fn gravity(&mut self, x: &[f64], chain_q: &[f64]) -> Result<DVector<f64>, KinematicsError> {
        self.at_platform(x, chain_q)?;
        Ok(rt::compute_gravity(self.model, &mut self.data).clone())
    }
    fn inverse_dynamics(
        &mut self,
        x: &[f64],
        chain_q: &[f64],
        xd: &[f64],
        xdd: &[f64],
    ) -> Result<DVector<f64>, KinematicsError> {
        self.configuration(x, chain_q)?;
        self.platform(&[("xd", xd), ("xdd", xdd)])?;
        self.at_platform(x, chain_q)?;
        Ok(rt::compute_inverse_dynamics(self.model, &mut self.data, x, xd, xdd).clone())
    }
    fn potential_energy(&mut self, x: &[f64], chain_q: &[f64]) -> Result<f64, KinematicsError> {
        self.configuration(x, chain_q)?;
        set_configuration(self.model, &mut self.data, x, chain_q);
        Ok(rt::potential_energy(self.model, &mut self.data))
    }
    fn evaluate(
        &mut self,
        x: &[f64],
        xd: &[f64],
        xdd: &[f64],
    ) -> Result<ParallelEvaluation, KinematicsError> {
        self.platform(&[("x", x), ("xd", xd), ("xdd", xdd)])?;
        rt::evaluate(self.model, &mut self.data, x, xd, xdd)
    }
    fn dgm(&mut self, q: &[f64], seed: Option<&[f64]>) -> Result<DgmSolution, KinematicsError> {
        self.platform(&[("q", q)])?;
        if let Some(seed) = seed {
            self.platform(&[("seed", seed)])?;
        }
        rt::dgm(self.model, &mut self.data, q, seed)
    }
}
