//! A parallel part through the facade: from the platform pose (`x`, IGM and IIGM) or from the
//! actuator positions (`q`, the DGM from `seed` and every assembly mode).
//!
//! The backend computes the DGM and the evaluation. The assembly modes are a global search (a
//! grid of seeds with the interpreter's damped Newton, each mode verified by the chains' IGMs
//! on every branch), not a controller's function: generated code has none, so
//! `assembly_modes` is always the interpreter's, for either backend. So are
//! `coriolis_matrix`, `forward_dynamics` and `forward_dynamics_xdd` (the platform accelerations
//! need the interpreter's `A^-1`); the actuator-space `mass_matrix` and `nonlinear_effects` are
//! the backend's ([`crate::backend::ParallelBackend::actuator_dynamics`]).

use super::json::{Object, names, vector, vector_rows};
use super::limits::{LimitViolation, limit_violations};
use super::request::expect_len;
use super::{Error, State};
use crate::backend::{InterpretedParallel, ParallelBackend};
use crate::model::ParallelModel;
use crate::runtime::KinematicsError;
use crate::runtime::parallel::{
    ActuatorDynamics, ParallelData, actuator_dynamics, assembly_modes, chains_off_working_mode,
    coriolis_matrix, dgm, forward_dynamics,
};
use nalgebra::{DMatrix, DVector};

/// A parallel part and its backend (the interpreter unless [`ParallelPart::with_backend`]).
pub struct ParallelPart<'r> {
    pub(super) model: &'r ParallelModel,
    pub(super) file: &'r str,
    backend: Box<dyn ParallelBackend + 'r>,
    /// The interpreter's workspace for [`ParallelPart::tick`] (boxed: it is most of the
    /// handle's size).
    pub(super) workspace: Box<ParallelData<f64>>,
}

impl std::fmt::Debug for ParallelPart<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ParallelPart")
            .field("part", &self.model.name)
            .field("backend", &self.backend.backend_name())
            .finish_non_exhaustive()
    }
}

/// Every quantity of a parallel part at one state; the fields are the keys of the contract
/// (docs/eval-json.md, "Parallel parts"), with the same units, frames and meanings.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct ParallelEvaluation {
    /// The part's name.
    pub part: String,
    /// Platform coordinates (from the DGM for a request by `q`).
    pub x: Vec<f64>,
    /// Their time derivatives.
    pub xd: Vec<f64>,
    /// Their second time derivatives.
    pub xdd: Vec<f64>,
    /// Actuated joint coordinates (IGM).
    pub q: Vec<f64>,
    /// Per chain, its passive joint coordinates.
    pub passive: Vec<Vec<f64>>,
    /// Actuated velocities (IIGM, paper eqs. 23–25).
    pub qd: Vec<f64>,
    /// Actuated accelerations.
    pub qdd: Vec<f64>,
    /// `(J_e^b)^-1` (eq. 26), m x m, as rows.
    pub jacobian_inverse: Vec<Vec<f64>>,
    /// Actuator forces that hold the part still (eqs. 27–34).
    pub gravity: Vec<f64>,
    /// J, chains and platform.
    pub potential_energy: f64,
    /// With `q`: Newton iterations of the DGM.
    pub converged_in: Option<usize>,
    /// With `q`: every assembly mode found, each an `x`.
    pub assembly_modes: Option<Vec<Vec<f64>>>,
    /// Actuator forces that move the part along `x`, `xd`, `xdd`.
    pub inverse_dynamics: Vec<f64>,
    /// `M_a(x)`, m x m; `None` where the platform coordinates cannot carry every acceleration.
    pub mass_matrix: Option<DMatrix<f64>>,
    /// `h_a(x, xd)`; `None` as `mass_matrix`.
    pub nonlinear_effects: Option<DVector<f64>>,
    /// `C_a(x, xd)`, m x m, the Christoffel-symbol Coriolis matrix in the actuators
    /// ([`coriolis_matrix`]); `None` as `mass_matrix`.
    pub coriolis_matrix: Option<DMatrix<f64>>,
    /// With [`State::tau`]: `M_a^-1 (tau - h_a)`.
    pub forward_dynamics: Option<DVector<f64>>,
    /// With [`State::tau`]: the platform accelerations that go with `forward_dynamics`.
    pub forward_dynamics_xdd: Option<DVector<f64>>,
    /// `"interpreted"` or `"generated"`.
    pub backend: &'static str,
    /// The actuated joints as `chain.joint`, in the order of `q`.
    pub actuated_names: Vec<String>,
    /// The platform coordinates' names.
    pub x_names: Vec<&'static str>,
    /// No actuator value (`q`, `qd`, `qdd`, and `inverse_dynamics` against the effort limits)
    /// is outside its joint's `limits:`.
    pub within_limits: bool,
    /// The values outside their limits, actuators named as in `actuated_names`.
    pub limit_violations: Vec<LimitViolation>,
}

impl ParallelEvaluation {
    /// The object `agebot eval --json` prints for this evaluation, keys in its order.
    #[must_use]
    pub fn to_json(&self) -> Object {
        let mut out = Object::new();
        out.insert("part".into(), self.part.clone().into());
        out.insert("kind".into(), "parallel".into());
        out.insert("x".into(), vector(&self.x));
        out.insert("xd".into(), vector(&self.xd));
        out.insert("xdd".into(), vector(&self.xdd));
        out.insert("q".into(), vector(&self.q));
        out.insert("passive".into(), vector_rows(&self.passive));
        out.insert("qd".into(), vector(&self.qd));
        out.insert("qdd".into(), vector(&self.qdd));
        out.insert(
            "jacobian_inverse".into(),
            vector_rows(&self.jacobian_inverse),
        );
        out.insert("gravity".into(), vector(&self.gravity));
        out.insert("potential_energy".into(), self.potential_energy.into());
        if let Some(iterations) = self.converged_in {
            out.insert("converged_in".into(), iterations.into());
        }
        if let Some(modes) = &self.assembly_modes {
            out.insert("assembly_modes".into(), vector_rows(modes));
        }
        out.insert("inverse_dynamics".into(), vector(&self.inverse_dynamics));
        if let Some(m) = &self.mass_matrix {
            let rows: Vec<Vec<f64>> = m.row_iter().map(|r| r.iter().copied().collect()).collect();
            out.insert("mass_matrix".into(), vector_rows(&rows));
        }
        if let Some(h) = &self.nonlinear_effects {
            out.insert("nonlinear_effects".into(), vector(h.iter()));
        }
        if let Some(c) = &self.coriolis_matrix {
            let rows: Vec<Vec<f64>> = c.row_iter().map(|r| r.iter().copied().collect()).collect();
            out.insert("coriolis_matrix".into(), vector_rows(&rows));
        }
        if let Some(qdd) = &self.forward_dynamics {
            out.insert("forward_dynamics".into(), vector(qdd.iter()));
        }
        if let Some(xdd) = &self.forward_dynamics_xdd {
            out.insert("forward_dynamics_xdd".into(), vector(xdd.iter()));
        }
        // Added keys: names, in the order of the vectors above.
        out.insert("backend".into(), self.backend.into());
        out.insert("actuated_names".into(), names(&self.actuated_names));
        out.insert("x_names".into(), names(&self.x_names));
        out.insert("within_limits".into(), self.within_limits.into());
        out.insert(
            "limit_violations".into(),
            serde_json::Value::Array(
                self.limit_violations
                    .iter()
                    .map(LimitViolation::to_json)
                    .collect(),
            ),
        );
        out
    }
}

impl<'r> ParallelPart<'r> {
    /// `model` with the interpreter; `file` names the robot file in messages.
    pub(super) fn new(model: &'r ParallelModel, file: &'r str) -> Self {
        Self {
            model,
            file,
            backend: Box::new(InterpretedParallel::new(model)),
            workspace: Box::new(ParallelData::new(model)),
        }
    }

    /// The same part evaluated by `backend` (generated code, as `agebot eval --backend
    /// generated`); the assembly modes and the actuator-space dynamics stay the interpreter's.
    #[must_use]
    pub fn with_backend(self, backend: Box<dyn ParallelBackend + 'r>) -> Self {
        Self { backend, ..self }
    }

    /// The part's model.
    #[must_use]
    pub fn model(&self) -> &'r ParallelModel {
        self.model
    }

    /// The actuated joints as `chain.joint`, in the order of `q`.
    #[must_use]
    pub fn actuated_names(&self) -> Vec<String> {
        self.model.actuated_names()
    }

    fn request(&self, message: impl Into<String>) -> Error {
        Error::request(self.file, message)
    }

    fn expect(&self, name: &str, values: &[f64], n: usize, what: &str) -> Result<(), Error> {
        expect_len(name, values, n, what).map_err(|m| self.request(m))
    }

    /// Evaluates the part at `state`: every key of the contract's parallel table.
    ///
    /// # Errors
    /// [`Error::Request`] for a value of the wrong length or a field that does not apply to a
    /// parallel part (`qd`, `qdd`, `elbow`, `wrench`, `all_solutions`), an unreachable pose, a
    /// DGM that does not converge, with the command line's message.
    pub fn evaluate(&mut self, state: &State<'_>) -> Result<ParallelEvaluation, Error> {
        let part = self.model;
        let m = part.dim();
        let file = self.file;
        let rejected =
            |e: KinematicsError| Error::request(file, format!("part `{}`: {e}", part.name));
        state.check_finite().map_err(|m| self.request(m))?;
        if state.all_solutions {
            return Err(self.request(format!(
                "--all-solutions lists a serial part's IGM solutions; `{}` is a parallel part, whose IGM has one solution per branch set in the robot file",
                part.name
            )));
        }
        for (flag, given) in [
            ("qd", state.qd.is_some()),
            ("qdd", state.qdd.is_some()),
            ("elbow", state.elbow.is_some()),
            ("wrench", state.wrench.is_some()),
        ] {
            if given {
                return Err(self.request(format!(
                    "--{flag} does not apply to parallel part `{}`: give the platform motion with --x/--xd/--xdd, or actuator positions with --q",
                    part.name
                )));
            }
        }
        let zeros = vec![0.0; m];
        let (x, dgm) = if let Some(q) = state.q {
            // DGM: Newton from the seed (default the home pose), then every assembly mode.
            self.expect("q", q, m, "actuated joints")?;
            if let Some(seed) = state.seed {
                self.expect("seed", seed, m, "platform coordinates")?;
            }
            let mut solution = self.backend.dgm(q, state.seed).map_err(rejected)?;
            // The interpreter's DGM returns only assemblies of the stated working mode;
            // generated code's Newton (a controller's, warm-started, without the search of the
            // assembly modes) may close the loops with a chain on its other branch: then the
            // interpreter's DGM gives the assembly of the stated working mode, or says there
            // is none.
            let mut data = ParallelData::new(part);
            if self.backend.backend_name() != "interpreted"
                && !chains_off_working_mode(part, &mut data, q, &solution.x).is_empty()
            {
                solution = dgm(part, &mut data, q, state.seed).map_err(rejected)?;
            }
            let modes = assembly_modes(part, q).map_err(rejected)?;
            (
                solution.x,
                Some((
                    solution.iterations,
                    modes.into_iter().map(|s| s.x).collect(),
                )),
            )
        } else if let Some(x) = state.x {
            self.expect("x", x, m, "platform coordinates")?;
            (x.to_vec(), None)
        } else {
            return Err(self.request(format!(
                "give the platform coordinates of part `{}` with --x ({m} values: {}) or its actuator positions with --q",
                part.name,
                part.motion.coordinate_names().join(", ")
            )));
        };
        let xd = state.xd.unwrap_or(&zeros);
        let xdd = state.xdd.unwrap_or(&zeros);
        self.expect("xd", xd, m, "platform coordinates")?;
        self.expect("xdd", xdd, m, "platform coordinates")?;
        let e = self.backend.evaluate(&x, xd, xdd).map_err(rejected)?;
        // Issue 17: the equations of motion in the actuators, tau = M_a qdd + h_a. Absent where
        // the Euler angles cannot carry every angular acceleration (beta = ±pi/2), so that a
        // pose that evaluated before still does. A fresh workspace per evaluation: the chains'
        // numeric IGMs start from what it holds, and an evaluation must not depend on the one
        // before it.
        let mut data = ParallelData::new(part);
        let (dynamics, forward) = if let Some(tau) = state.tau {
            self.expect("tau", tau, m, "actuated joints")?;
            let f = forward_dynamics(part, &mut data, &x, xd, tau).map_err(rejected)?;
            (Some(f.dynamics), Some((f.qdd, f.xdd)))
        } else {
            (actuator_dynamics(part, &mut data, &x, xd).ok(), None)
        };
        let (mass_matrix, nonlinear_effects) = match dynamics {
            Some(ActuatorDynamics {
                mass_matrix,
                nonlinear_effects,
                ..
            }) => (Some(mass_matrix), Some(nonlinear_effects)),
            None => (None, None),
        };
        // Generated code has its own M_a and h_a (the same construction): the selected
        // backend's, absent where it refuses the pose. The forward dynamics and C_a stay the
        // interpreter's.
        let (mass_matrix, nonlinear_effects) = if self.backend.backend_name() == "interpreted" {
            (mass_matrix, nonlinear_effects)
        } else {
            match self.backend.actuator_dynamics(&x, xd) {
                Ok((m, h)) => (Some(m), Some(h)),
                Err(_) => (None, None),
            }
        };
        // Issue 17: where M_a is defined, so is C_a (the same checks).
        let coriolis_matrix = mass_matrix
            .as_ref()
            .and_then(|_| coriolis_matrix(part, &mut data, &x, xd).ok());
        let (forward_dynamics, forward_dynamics_xdd) = match forward {
            Some((qdd, xdd)) => (Some(qdd), Some(xdd)),
            None => (None, None),
        };
        let (converged_in, assembly_modes) = match dgm {
            Some((iterations, modes)) => (Some(iterations), Some(modes)),
            None => (None, None),
        };
        let actuated_names = part.actuated_names();
        let actuators: Vec<&crate::model::Joint> = part
            .chains
            .iter()
            .flat_map(|c| &c.serial.joints[..c.actuated])
            .collect();
        // A revolute actuator's wrapped angle is checked a turn up or down where that turn
        // gets it within its limits: the same configuration.
        let q_in_limits: Vec<f64> = actuators
            .iter()
            .zip(&e.q)
            .map(|(j, &q)| j.limits.turned_into_limits(q, j.kind))
            .collect();
        let limit_violations = limit_violations(
            &actuators,
            &actuated_names,
            [
                Some(&q_in_limits),
                Some(&e.qd),
                Some(&e.qdd),
                Some(&e.inverse_dynamics),
            ],
        );
        Ok(ParallelEvaluation {
            within_limits: limit_violations.is_empty(),
            limit_violations,
            part: part.name.clone(),
            xd: xd.to_vec(),
            xdd: xdd.to_vec(),
            x,
            q: e.q,
            passive: e.passive,
            qd: e.qd,
            qdd: e.qdd,
            jacobian_inverse: e.jacobian_inverse,
            gravity: e.gravity,
            potential_energy: e.potential_energy,
            converged_in,
            assembly_modes,
            inverse_dynamics: e.inverse_dynamics,
            mass_matrix,
            nonlinear_effects,
            coriolis_matrix,
            forward_dynamics,
            forward_dynamics_xdd,
            backend: self.backend.backend_name(),
            actuated_names,
            x_names: part.motion.coordinate_names().to_vec(),
        })
    }
}
