//! A serial part through the facade: the state of a request (joint coordinates, or task
//! coordinates through the IGM and IIGM, paper eqs. 5–8, 14, 15), then every quantity of the
//! contract.

use super::json::{Object, names, rows, vector, vector_rows};
use super::limits::{LimitViolation, admits, limit_violations, turn_into_limits};
use super::request::expect_len;
use super::{Elbow, Error, State};
use crate::backend::{InterpretedSerial, SerialBackend};
use crate::model::{IgmMethod, SerialModel};
use crate::runtime::{self, KinematicsError, SerialData};
use nalgebra::{DMatrix, DVector, Matrix4, Matrix6xX};
use serde_json::Value;

/// A serial part and its backend (the interpreter unless [`SerialPart::with_backend`]), with
/// the workspace it keeps from one evaluation to the next.
pub struct SerialPart<'r> {
    pub(super) model: &'r SerialModel,
    pub(super) file: &'r str,
    backend: Box<dyn SerialBackend + 'r>,
    /// The interpreter's workspace: for the Coriolis matrix, which generated code has not, and
    /// for [`SerialPart::tick`] (boxed: it is most of the handle's size).
    pub(super) workspace: Box<SerialData<f64>>,
}

impl std::fmt::Debug for SerialPart<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SerialPart")
            .field("part", &self.model.name)
            .field("backend", &self.backend.backend_name())
            .finish_non_exhaustive()
    }
}

/// Every quantity of a serial part at one state; the fields are the keys of the contract
/// (docs/eval-json.md, "Serial parts"), with the same units, frames and meanings.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct SerialEvaluation {
    /// The part's name.
    pub part: String,
    /// Joint coordinates (from the IGM for a request by `x`).
    pub q: Vec<f64>,
    /// Joint velocities.
    pub qd: Vec<f64>,
    /// Joint accelerations.
    pub qdd: Vec<f64>,
    /// The flange (or tool) frame in the base frame, 4 x 4.
    pub pose: Matrix4<f64>,
    /// Task coordinates.
    pub x: Vec<f64>,
    /// Geometric Jacobian, 6 x n (paper eq. 16).
    pub jacobian: Matrix6xX<f64>,
    /// Its time derivative for `qd` (paper eq. 17).
    pub jacobian_dot: Matrix6xX<f64>,
    /// Joint forces that hold the part still (paper eqs. 19–21).
    pub gravity: DVector<f64>,
    /// `V(q)`, J.
    pub potential_energy: f64,
    /// `M qdd + C qd + g`.
    pub inverse_dynamics: Vec<f64>,
    /// No value of the state is outside a limit.
    pub within_limits: bool,
    /// The values outside their limits.
    pub limit_violations: Vec<LimitViolation>,
    /// `"interpreted"` or `"generated"`.
    pub backend: &'static str,
    /// The joints' names.
    pub joint_names: Vec<String>,
    /// The task coordinates' names.
    pub task_names: Vec<String>,
    /// The task-row twist `J qd` (paper eq. 12).
    pub xd: Vec<f64>,
    /// `J qdd + Jd qd` on the task rows (paper eq. 13).
    pub xdd: Vec<f64>,
    /// The task coordinates' own rates; `None` at the chart's singularity.
    pub x_rates: Option<Vec<f64>>,
    /// With [`State::all_solutions`]: every IGM solution.
    pub solutions: Option<Vec<Vec<f64>>>,
    /// With [`State::all_solutions`]: per solution, whether it is within the position limits.
    pub solutions_within_limits: Option<Vec<bool>>,
    /// The task Jacobian's condition number exceeds 1e8 (`None`: the part has no task).
    pub task_singular: Option<bool>,
    /// Its condition number, when finite.
    pub task_condition_number: Option<f64>,
    /// `M(q)`, n x n.
    pub mass_matrix: DMatrix<f64>,
    /// `h(q, qd) = C qd + g`.
    pub nonlinear_effects: DVector<f64>,
    /// `C(q, qd)`, n x n (always the interpreter's).
    pub coriolis_matrix: DMatrix<f64>,
    /// With [`State::tau`]: `M^-1 (tau - h)`.
    pub forward_dynamics: Option<DVector<f64>>,
    /// With [`State::wrench`]: `J^T F` (paper eq. 18).
    pub joint_forces: Option<DVector<f64>>,
}

impl SerialEvaluation {
    /// The object `agebot eval --json` prints for this evaluation, keys in its order.
    #[must_use]
    pub fn to_json(&self) -> Object {
        let mut out = Object::new();
        out.insert("part".into(), self.part.clone().into());
        out.insert("kind".into(), "serial".into());
        out.insert("q".into(), vector(&self.q));
        out.insert("qd".into(), vector(&self.qd));
        out.insert("qdd".into(), vector(&self.qdd));
        out.insert("pose".into(), rows(&self.pose));
        out.insert("x".into(), vector(&self.x));
        out.insert("jacobian".into(), rows(&self.jacobian));
        out.insert("jacobian_dot".into(), rows(&self.jacobian_dot));
        out.insert("gravity".into(), vector(self.gravity.iter()));
        out.insert("potential_energy".into(), self.potential_energy.into());
        out.insert("inverse_dynamics".into(), vector(&self.inverse_dynamics));
        out.insert("within_limits".into(), self.within_limits.into());
        out.insert(
            "limit_violations".into(),
            Value::Array(
                self.limit_violations
                    .iter()
                    .map(LimitViolation::to_json)
                    .collect(),
            ),
        );
        // Additions to the contract (never renamed): backend, names, DIGM on the task rows,
        // conditioning, the equations of motion, joint forces of a wrench.
        out.insert("backend".into(), self.backend.into());
        out.insert("joint_names".into(), names(&self.joint_names));
        out.insert("task_names".into(), names(&self.task_names));
        out.insert("xd".into(), vector(&self.xd));
        out.insert("xdd".into(), vector(&self.xdd));
        if let Some(rates) = &self.x_rates {
            out.insert("x_rates".into(), vector(rates));
        }
        if let Some(solutions) = &self.solutions {
            out.insert("solutions".into(), vector_rows(solutions));
        }
        if let Some(within) = &self.solutions_within_limits {
            out.insert(
                "solutions_within_limits".into(),
                Value::Array(within.iter().map(|&b| b.into()).collect()),
            );
        }
        if let Some(singular) = self.task_singular {
            out.insert("task_singular".into(), singular.into());
        }
        if let Some(condition) = self.task_condition_number {
            out.insert("task_condition_number".into(), condition.into());
        }
        out.insert("mass_matrix".into(), rows(&self.mass_matrix));
        out.insert(
            "nonlinear_effects".into(),
            vector(self.nonlinear_effects.iter()),
        );
        out.insert("coriolis_matrix".into(), rows(&self.coriolis_matrix));
        if let Some(qdd) = &self.forward_dynamics {
            out.insert("forward_dynamics".into(), vector(qdd.iter()));
        }
        if let Some(tau) = &self.joint_forces {
            out.insert("joint_forces".into(), vector(tau.iter()));
        }
        out
    }
}

impl<'r> SerialPart<'r> {
    /// `model` with the interpreter; `file` names the robot file in messages.
    pub(super) fn new(model: &'r SerialModel, file: &'r str) -> Self {
        Self {
            model,
            file,
            backend: Box::new(InterpretedSerial::new(model)),
            workspace: Box::new(SerialData::new(model)),
        }
    }

    /// The same part evaluated by `backend` (generated code for this part, as `agebot eval
    /// --backend generated` does); `coriolis_matrix` stays the interpreter's.
    #[must_use]
    pub fn with_backend(self, backend: Box<dyn SerialBackend + 'r>) -> Self {
        Self { backend, ..self }
    }

    /// The part's model.
    #[must_use]
    pub fn model(&self) -> &'r SerialModel {
        self.model
    }

    /// The joints' names, in the order of `q`.
    #[must_use]
    pub fn joint_names(&self) -> Vec<String> {
        self.model.joints.iter().map(|j| j.name.clone()).collect()
    }

    fn request(&self, message: impl Into<String>) -> Error {
        Error::request(self.file, message)
    }

    fn rejected(&self, e: &KinematicsError) -> Error {
        self.request(format!("part `{}`: {e}", self.model.name))
    }

    fn expect(&self, name: &str, values: &[f64], n: usize, what: &str) -> Result<(), Error> {
        expect_len(name, values, n, what).map_err(|m| self.request(m))
    }

    /// The joint coordinates, velocities and accelerations of the request: given as `q`, `qd`,
    /// `qdd`, or from `x`, `xd`, `xdd` through the IGM and IIGM (paper eqs. 5–8, 14, 15).
    fn joint_state(&mut self, s: &State<'_>) -> Result<[Vec<f64>; 3], Error> {
        let part = self.model;
        let (n, m) = (part.nq(), part.task.len());
        if let Some(x) = s.x {
            self.expect("x", x, m, "task coordinates")?;
            let zeros = vec![0.0; m];
            let xd = s.xd.unwrap_or(&zeros);
            let xdd = s.xdd.unwrap_or(&zeros);
            self.expect("xd", xd, m, "task coordinates")?;
            self.expect("xdd", xdd, m, "task coordinates")?;
            if let Some(seed) = s.seed {
                self.expect("seed", seed, n, "joints")?;
            }
            // A numeric IGM has no branches to pick: it converges to the solution nearest its
            // seed, and would ignore the elbow without a word.
            if s.elbow.is_some() && part.igm == IgmMethod::Numeric {
                return Err(self.request(format!(
                    "--elbow selects a branch of a closed-form IGM; part `{}` has a numeric IGM, which converges near its start: give --seed (joint coordinates) near the branch you want",
                    part.name
                )));
            }
            let elbow = s.elbow.map(|e| e == Elbow::Positive);
            let mut q = self
                .backend
                .igm(x, elbow, s.seed)
                .map_err(|e| self.rejected(&e))?;
            turn_into_limits(&part.joints, &mut q);
            // Without a branch or a seed asked for, a solution within the position limits is
            // preferred to the default branch when the default is outside them.
            if elbow.is_none() && s.seed.is_none() && !admits(&part.joints, &q) {
                let within = self
                    .backend
                    .igm_all_solutions(x, None)
                    .ok()
                    .and_then(|all| {
                        all.into_iter().find_map(|mut s| {
                            turn_into_limits(&part.joints, &mut s);
                            admits(&part.joints, &s).then_some(s)
                        })
                    });
                q = within.unwrap_or(q);
            }
            let qd: Vec<f64> = self
                .backend
                .task_velocities(&q, xd)
                .map_err(|e| self.rejected(&e))?
                .iter()
                .copied()
                .collect();
            let qdd: Vec<f64> = self
                .backend
                .task_accelerations(&q, &qd, xdd)
                .map_err(|e| self.rejected(&e))?
                .iter()
                .copied()
                .collect();
            return Ok([q, qd, qdd]);
        }
        for (flag, given) in [
            ("xd", s.xd.is_some()),
            ("xdd", s.xdd.is_some()),
            ("seed", s.seed.is_some()),
        ] {
            if given {
                return Err(self.request(format!(
                    "--{flag} needs --x for serial part `{}`",
                    part.name
                )));
            }
        }
        let q = s.q.ok_or_else(|| {
            self.request(format!(
                "give the joint coordinates of part `{}` with --q ({n} values) or its task coordinates with --x",
                part.name
            ))
        })?;
        self.expect("q", q, n, "joints")?;
        let zeros = vec![0.0; n];
        let qd = s.qd.unwrap_or(&zeros);
        let qdd = s.qdd.unwrap_or(&zeros);
        self.expect("qd", qd, n, "joints")?;
        self.expect("qdd", qdd, n, "joints")?;
        Ok([q.to_vec(), qd.to_vec(), qdd.to_vec()])
    }

    /// Evaluates the part at `state`: every key of the contract's serial table.
    ///
    /// # Errors
    /// [`Error::Request`] for a value of the wrong length, a field that does not apply (`xd`
    /// without `x`), an unreachable task pose or a singular configuration, with the command
    /// line's message.
    pub fn evaluate(&mut self, state: &State<'_>) -> Result<SerialEvaluation, Error> {
        let part = self.model;
        let n = part.nq();
        state.check_finite().map_err(|m| self.request(m))?;
        let [q, qd, qdd] = self.joint_state(state)?;
        // The lengths were checked above: an error here is the backend's own.
        let b = &mut self.backend;
        let file = self.file;
        let rejected =
            |e: KinematicsError| Error::request(file, format!("part `{}`: {e}", part.name));
        let pose = b.pose(&q).map_err(rejected)?;
        let x = b.task_coordinates(&q).map_err(rejected)?;
        let jacobian = b.jacobian(&q).map_err(rejected)?;
        let jacobian_dot = b.jacobian_dot(&q, &qd).map_err(rejected)?;
        let gravity = b.gravity(&q).map_err(rejected)?;
        let potential_energy = b.potential_energy(&q).map_err(rejected)?;
        let inverse_dynamics: Vec<f64> = b
            .inverse_dynamics(&q, &qd, &qdd)
            .map_err(rejected)?
            .iter()
            .copied()
            .collect();
        let joint_names = self.joint_names();
        let violations = limit_violations(
            &part.joints.iter().collect::<Vec<_>>(),
            &joint_names,
            [Some(&q), Some(&qd), Some(&qdd), Some(&inverse_dynamics)],
        );
        let b = &mut self.backend;
        let task_rows = part.task_rows();
        let row_dot =
            |m: &Matrix6xX<f64>, r: usize, v: &[f64]| (0..n).map(|c| m[(r, c)] * v[c]).sum::<f64>();
        let xd: Vec<f64> = task_rows
            .iter()
            .map(|&r| row_dot(&jacobian, r, &qd))
            .collect();
        let xdd: Vec<f64> = task_rows
            .iter()
            .map(|&r| row_dot(&jacobian, r, &qdd) + row_dot(&jacobian_dot, r, &qd))
            .collect();
        let x_rates = chart_rates(part, &x, &xd);
        let (solutions, solutions_within_limits) = if state.all_solutions {
            let mut solutions = b
                .igm_all_solutions(state.x.unwrap_or_default(), state.seed)
                .map_err(rejected)?;
            for q in &mut solutions {
                turn_into_limits(&part.joints, q);
            }
            let within = solutions.iter().map(|q| admits(&part.joints, q)).collect();
            (Some(solutions), Some(within))
        } else {
            (None, None)
        };
        let (task_singular, task_condition_number) = if task_rows.is_empty() {
            (None, None)
        } else {
            let condition = runtime::condition_number(&runtime::task_jacobian(part, &jacobian));
            // JSON has no infinity: a rank-deficient task Jacobian is reported as singular and
            // with no condition number.
            (
                Some(condition.is_nan() || condition > runtime::SINGULAR_CONDITION),
                condition.is_finite().then_some(condition),
            )
        };
        // Issue 17: the equations of motion M qdd + h = tau, for computed-torque control and
        // drive sizing.
        let mass_matrix = b.mass_matrix(&q).map_err(rejected)?;
        let nonlinear_effects = b.nonlinear_effects(&q, &qd).map_err(rejected)?;
        // The interpreter's for either backend, as `assembly_modes` of a parallel part:
        // generated code has no Coriolis matrix (its size grows with the cube of the joints).
        let coriolis_matrix =
            runtime::compute_coriolis_matrix(part, &mut self.workspace, &q, &qd).clone();
        let b = &mut self.backend;
        let forward_dynamics = match state.tau {
            None => None,
            Some(tau) => {
                expect_len("tau", tau, n, "joints").map_err(|m| Error::request(file, m))?;
                Some(b.forward_dynamics(&q, &qd, tau).map_err(rejected)?)
            }
        };
        let joint_forces = match state.wrench {
            None => None,
            Some(w) => {
                expect_len(
                    "wrench",
                    w,
                    6,
                    "wrench components (f_x, f_y, f_z, m_x, m_y, m_z)",
                )
                .map_err(|m| Error::request(file, m))?;
                let wrench = [w[0], w[1], w[2], w[3], w[4], w[5]];
                Some(b.joint_forces(&q, &wrench).map_err(rejected)?)
            }
        };
        Ok(SerialEvaluation {
            part: part.name.clone(),
            q,
            qd,
            qdd,
            pose,
            x,
            jacobian,
            jacobian_dot,
            gravity,
            potential_energy,
            inverse_dynamics,
            within_limits: violations.is_empty(),
            limit_violations: violations,
            backend: self.backend.backend_name(),
            joint_names,
            task_names: part.task.iter().map(|t| t.name.clone()).collect(),
            xd,
            xdd,
            x_rates,
            solutions,
            solutions_within_limits,
            task_singular,
            task_condition_number,
            mass_matrix,
            nonlinear_effects,
            coriolis_matrix,
            forward_dynamics,
            joint_forces,
        })
    }
}

/// The chart rates of the task velocities `xd` at coordinates `x`: positions and planar angles
/// are their own rates; the orientation's angular velocity becomes `E(rpy)^-1 w`. `None` at the
/// chart's singularity (pitch = ±90°), where the rates are undefined.
fn chart_rates(part: &SerialModel, x: &[f64], xd: &[f64]) -> Option<Vec<f64>> {
    let mut out = xd.to_vec();
    let chart: Vec<usize> = (0..part.task.len())
        .filter(|&k| part.task[k].axis.is_orientation())
        .collect();
    if let [r, p, y] = chart[..] {
        let w = nalgebra::Vector3::new(xd[r], xd[p], xd[y]);
        let rates = runtime::rpy_rates([x[r], x[p], x[y]], w)?;
        out[r] = rates.x;
        out[p] = rates.y;
        out[y] = rates.z;
    }
    Some(out)
}
