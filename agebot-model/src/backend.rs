//! One interface over the two implementations of a part's models: the interpreter (the
//! reference) and the code generated for one robot. The command line and the tests that
//! compare backends see only these traits: [`SerialBackend`] and [`ParallelBackend`].
//!
//! The traits are object-safe and slice-based, for tools; a controller calls the generated
//! inherent functions on fixed-size arrays instead (their result types, [`SerialTick`],
//! [`ParallelIgm`], [`ParallelTick`], [`DgmState`], [`ParallelDgm`], are defined here). Slice
//! lengths (`q`, `qd`: nq values; `x`, `xd`, `xdd`: one per task or platform coordinate) are
//! checked by both backends alike: a slice of the wrong length is
//! [`KinematicsError::InputLength`], never padded, truncated or a panic.

mod parallel;

pub use parallel::{
    AssemblyModes, DgmState, ParallelBackend, ParallelDgm, ParallelIgm, ParallelTick,
};

use crate::runtime::KinematicsError;
use nalgebra::{DMatrix, DVector, Matrix4, Matrix6xX};

/// The models of one serial part. Units, frames and signs as in [`crate::runtime`].
pub trait SerialBackend {
    /// `"interpreted"` or `"generated"`.
    fn backend_name(&self) -> &'static str;
    /// Number of joints.
    fn nq(&self) -> usize;
    /// The flange pose `t_0_n` (4x4 homogeneous).
    ///
    /// # Errors
    /// [`KinematicsError::InputLength`] for a `q` of other than nq values (every method checks
    /// its slices alike, in both backends).
    fn pose(&mut self, q: &[f64]) -> Result<Matrix4<f64>, KinematicsError>;
    /// The task coordinates of the flange.
    ///
    /// # Errors
    /// As [`SerialBackend::pose`].
    fn task_coordinates(&mut self, q: &[f64]) -> Result<Vec<f64>, KinematicsError>;
    /// The 6 x nq geometric Jacobian (paper eq. 16).
    ///
    /// # Errors
    /// As [`SerialBackend::pose`].
    fn jacobian(&mut self, q: &[f64]) -> Result<Matrix6xX<f64>, KinematicsError>;
    /// Its time derivative (paper eq. 17).
    ///
    /// # Errors
    /// As [`SerialBackend::pose`], for `q` and `qd`.
    fn jacobian_dot(&mut self, q: &[f64], qd: &[f64]) -> Result<Matrix6xX<f64>, KinematicsError>;
    /// Gravity compensation `tau = dV/dq` (paper eqs. 19–21).
    ///
    /// # Errors
    /// As [`SerialBackend::pose`].
    fn gravity(&mut self, q: &[f64]) -> Result<DVector<f64>, KinematicsError>;
    /// Potential energy in J.
    ///
    /// # Errors
    /// As [`SerialBackend::pose`].
    fn potential_energy(&mut self, q: &[f64]) -> Result<f64, KinematicsError>;
    /// Joint forces `J^T F` for a wrench at the flange (paper eq. 18).
    ///
    /// # Errors
    /// As [`SerialBackend::pose`].
    fn joint_forces(
        &mut self,
        q: &[f64],
        wrench: &[f64; 6],
    ) -> Result<DVector<f64>, KinematicsError>;
    /// Inverse dynamics `tau = M qdd + C qd + g` (recursive Newton–Euler).
    ///
    /// # Errors
    /// As [`SerialBackend::pose`], for `q`, `qd` and `qdd`.
    fn inverse_dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<DVector<f64>, KinematicsError>;
    /// The joint-space mass matrix `M(q)`, nq x nq (composite rigid body algorithm,
    /// [`crate::runtime::compute_mass_matrix`]).
    ///
    /// # Errors
    /// As [`SerialBackend::pose`].
    fn mass_matrix(&mut self, q: &[f64]) -> Result<DMatrix<f64>, KinematicsError>;
    /// The nonlinear effects `h = C qd + g` ([`crate::runtime::compute_nonlinear_effects`]).
    ///
    /// # Errors
    /// As [`SerialBackend::pose`], for `q` and `qd`.
    fn nonlinear_effects(&mut self, q: &[f64], qd: &[f64])
    -> Result<DVector<f64>, KinematicsError>;
    /// Forward dynamics `qdd = M^-1 (tau - h)` ([`crate::runtime::forward_dynamics`]).
    ///
    /// # Errors
    /// [`KinematicsError::InputLength`] for `q`, `qd`, `tau` in that order;
    /// [`KinematicsError::NonFinite`]; [`KinematicsError::MassMatrixSingular`].
    fn forward_dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<DVector<f64>, KinematicsError>;
    /// The IGM (paper eqs. 5–8 where the part has a closed form).
    ///
    /// # Errors
    /// Unreachable targets, non-convergence, or [`KinematicsError::Unsupported`];
    /// [`KinematicsError::InputLength`] for an `x` of other than one value per task coordinate
    /// or a `seed` of other than nq.
    fn igm(
        &mut self,
        x: &[f64],
        elbow_positive: Option<bool>,
        seed: Option<&[f64]>,
    ) -> Result<Vec<f64>, KinematicsError>;
    /// Every distinct IGM solution, nearest `seed` (or q = 0) first; each reproduces `x`.
    ///
    /// The default, for a closed form, gives each elbow branch [`SerialBackend::igm`] reaches
    /// (one when they coincide); the interpreter's numeric IGM runs a multi-start
    /// ([`crate::runtime::igm_all_solutions`]).
    ///
    /// # Errors
    /// As [`SerialBackend::igm`], except that an unreachable target gives an empty list.
    fn igm_all_solutions(
        &mut self,
        x: &[f64],
        seed: Option<&[f64]>,
    ) -> Result<Vec<Vec<f64>>, KinematicsError> {
        let mut out: Vec<Vec<f64>> = Vec::new();
        for elbow in [true, false] {
            match self.igm(x, Some(elbow), seed) {
                Ok(q) => {
                    let same = |o: &Vec<f64>| {
                        o.iter()
                            .zip(&q)
                            .all(|(a, b)| crate::runtime::wrap(a - b).abs() < 1e-9)
                    };
                    if !out.iter().any(same) {
                        out.push(q);
                    }
                }
                Err(KinematicsError::Unreachable { .. }) => {}
                Err(e) => return Err(e),
            }
        }
        let from = seed.map_or_else(|| vec![0.0; self.nq()], <[f64]>::to_vec);
        let distance = |q: &Vec<f64>| {
            q.iter()
                .zip(&from)
                .map(|(a, b)| crate::runtime::wrap(a - b).powi(2))
                .sum::<f64>()
        };
        out.sort_by(|a, b| distance(a).total_cmp(&distance(b)));
        Ok(out)
    }
    /// IIGM velocities `qd = J^-1 xd` (paper eq. 14).
    ///
    /// # Errors
    /// A singular task Jacobian, with its condition number;
    /// [`KinematicsError::InputLength`] for slices of the wrong length.
    fn task_velocities(&mut self, q: &[f64], xd: &[f64]) -> Result<DVector<f64>, KinematicsError>;
    /// IIGM accelerations `qdd = J^-1 (xdd - Jd qd)` (paper eq. 15).
    ///
    /// # Errors
    /// As [`SerialBackend::task_velocities`].
    fn task_accelerations(
        &mut self,
        q: &[f64],
        qd: &[f64],
        xdd: &[f64],
    ) -> Result<DVector<f64>, KinematicsError>;
}

/// The results of one controller tick of a serial part (defined in `agebot-rt`, which `no_std`
/// generated code uses too).
pub use agebot_rt::SerialTick;

#[cfg(feature = "numeric")]
mod interpreted {
    use super::SerialBackend;
    use crate::model::SerialModel;
    use crate::runtime::{self, KinematicsError, SerialData};
    use nalgebra::{DMatrix, DVector, Matrix4, Matrix6xX};

    /// The interpreter behind [`SerialBackend`]: a model and its workspace.
    #[derive(Debug)]
    pub struct InterpretedSerial<'m> {
        model: &'m SerialModel,
        data: SerialData<f64>,
    }

    impl<'m> InterpretedSerial<'m> {
        /// The interpreter of `model`, with its workspace allocated once.
        #[must_use]
        pub fn new(model: &'m SerialModel) -> Self {
            Self {
                model,
                data: SerialData::new(model),
            }
        }
    }

    impl InterpretedSerial<'_> {
        /// Checks that every `(name, slice)` has nq values.
        fn joints(&self, slices: &[(&str, &[f64])]) -> Result<(), KinematicsError> {
            let n = self.model.nq();
            slices
                .iter()
                .try_for_each(|(name, v)| KinematicsError::check_length(name, v, n))
        }
        /// Checks that `v` has one value per task coordinate.
        fn task(&self, name: &str, v: &[f64]) -> Result<(), KinematicsError> {
            KinematicsError::check_length(name, v, self.model.task.len())
        }
    }

    impl SerialBackend for InterpretedSerial<'_> {
        fn backend_name(&self) -> &'static str {
            "interpreted"
        }
        fn nq(&self) -> usize {
            self.model.nq()
        }
        fn pose(&mut self, q: &[f64]) -> Result<Matrix4<f64>, KinematicsError> {
            self.joints(&[("q", q)])?;
            let flange = *runtime::forward_kinematics(self.model, &mut self.data, q);
            Ok(runtime::tool_frame(self.model, &flange).to_homogeneous())
        }
        fn task_coordinates(&mut self, q: &[f64]) -> Result<Vec<f64>, KinematicsError> {
            self.joints(&[("q", q)])?;
            let flange = *runtime::forward_kinematics(self.model, &mut self.data, q);
            let mut x = vec![0.0; self.model.task.len()];
            runtime::task_coordinates(self.model, &flange, &mut x);
            Ok(x)
        }
        fn jacobian(&mut self, q: &[f64]) -> Result<Matrix6xX<f64>, KinematicsError> {
            self.joints(&[("q", q)])?;
            Ok(runtime::compute_jacobian(self.model, &mut self.data, q).clone())
        }
        fn jacobian_dot(
            &mut self,
            q: &[f64],
            qd: &[f64],
        ) -> Result<Matrix6xX<f64>, KinematicsError> {
            self.joints(&[("q", q), ("qd", qd)])?;
            Ok(runtime::compute_jacobian_dot(self.model, &mut self.data, q, qd).clone())
        }
        fn gravity(&mut self, q: &[f64]) -> Result<DVector<f64>, KinematicsError> {
            self.joints(&[("q", q)])?;
            Ok(runtime::compute_gravity(self.model, &mut self.data, q).clone())
        }
        fn potential_energy(&mut self, q: &[f64]) -> Result<f64, KinematicsError> {
            self.joints(&[("q", q)])?;
            Ok(runtime::potential_energy(self.model, &mut self.data, q))
        }
        fn joint_forces(
            &mut self,
            q: &[f64],
            wrench: &[f64; 6],
        ) -> Result<DVector<f64>, KinematicsError> {
            self.joints(&[("q", q)])?;
            Ok(runtime::compute_joint_forces(self.model, &mut self.data, q, wrench).clone())
        }
        fn inverse_dynamics(
            &mut self,
            q: &[f64],
            qd: &[f64],
            qdd: &[f64],
        ) -> Result<DVector<f64>, KinematicsError> {
            self.joints(&[("q", q), ("qd", qd), ("qdd", qdd)])?;
            Ok(runtime::compute_inverse_dynamics(self.model, &mut self.data, q, qd, qdd).clone())
        }
        fn mass_matrix(&mut self, q: &[f64]) -> Result<DMatrix<f64>, KinematicsError> {
            self.joints(&[("q", q)])?;
            Ok(runtime::compute_mass_matrix(self.model, &mut self.data, q).clone())
        }
        fn nonlinear_effects(
            &mut self,
            q: &[f64],
            qd: &[f64],
        ) -> Result<DVector<f64>, KinematicsError> {
            self.joints(&[("q", q), ("qd", qd)])?;
            Ok(runtime::compute_nonlinear_effects(self.model, &mut self.data, q, qd).clone())
        }
        fn forward_dynamics(
            &mut self,
            q: &[f64],
            qd: &[f64],
            tau: &[f64],
        ) -> Result<DVector<f64>, KinematicsError> {
            self.joints(&[("q", q), ("qd", qd), ("tau", tau)])?;
            runtime::forward_dynamics(self.model, &mut self.data, q, qd, tau).cloned()
        }
        fn igm(
            &mut self,
            x: &[f64],
            elbow_positive: Option<bool>,
            seed: Option<&[f64]>,
        ) -> Result<Vec<f64>, KinematicsError> {
            self.task("x", x)?;
            if let Some(seed) = seed {
                self.joints(&[("seed", seed)])?;
            }
            runtime::igm(self.model, &mut self.data, x, elbow_positive, seed)
        }
        fn igm_all_solutions(
            &mut self,
            x: &[f64],
            seed: Option<&[f64]>,
        ) -> Result<Vec<Vec<f64>>, KinematicsError> {
            runtime::igm_all_solutions(self.model, &mut self.data, x, seed)
        }
        fn task_velocities(
            &mut self,
            q: &[f64],
            xd: &[f64],
        ) -> Result<DVector<f64>, KinematicsError> {
            self.joints(&[("q", q)])?;
            self.task("xd", xd)?;
            runtime::task_velocities(self.model, &mut self.data, q, xd)
        }
        fn task_accelerations(
            &mut self,
            q: &[f64],
            qd: &[f64],
            xdd: &[f64],
        ) -> Result<DVector<f64>, KinematicsError> {
            self.joints(&[("q", q), ("qd", qd)])?;
            self.task("xdd", xdd)?;
            runtime::task_accelerations(self.model, &mut self.data, q, qd, xdd)
        }
    }
}

#[cfg(feature = "numeric")]
pub use interpreted::InterpretedSerial;
pub use parallel::InterpretedParallel;
