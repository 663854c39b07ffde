//! The whole robot through the facade (`agebot eval --part all`): every part mounted on its
//! parent (docs/robot-format.md "Composition"), from its whole task (`x`, every task group's
//! coordinates in turn) or its actuators (`q`, every part's in the order of
//! [`crate::model::Robot::actuated_names`]), with `xd` the whole IIGM and the velocity terms.
//! Always the interpreter's: generated code is per part.

use super::json::{Object, names, rows, vector};
use super::limits::{LimitViolation, limit_violations};
use super::request::expect_len;
use super::{Error, State};
use crate::model::{PartId, Robot};
use crate::runtime::whole::{
    Configuration, WholeError, Workspace, actuator_dynamics, coriolis_matrix, dgm,
    forward_dynamics, gravity, igm, potential_energy, task_jacobian, task_motion, task_values,
};
use nalgebra::{DMatrix, DVector, Matrix4, Vector3};
use serde_json::Value;

/// The name of the whole robot among the parts (`agebot eval --part all`).
pub const ALL: &str = "all";

/// The whole robot, ready to evaluate; it keeps the interpreter's workspace (every part's
/// frames) from one evaluation to the next.
pub struct WholePart<'r> {
    robot: &'r Robot,
    file: &'r str,
    ws: Workspace,
}

impl std::fmt::Debug for WholePart<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WholePart")
            .field("robot", &self.robot.name)
            .finish_non_exhaustive()
    }
}

/// Where one part sits in an evaluated whole robot (`parts.<name>` in the JSON).
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct PartPlacement {
    /// The part's name.
    pub name: String,
    /// Serial (`coordinates` are its `q`) or parallel (its platform's `x`).
    pub kind: super::PartKind,
    /// The part's own coordinates in the whole configuration.
    pub coordinates: Vec<f64>,
    /// A parallel part's passive joint coordinates, per chain (empty for a serial part).
    pub passive: Vec<Vec<f64>>,
    /// The part's base frame in the world, a homogeneous transform (m).
    pub base_pose: Matrix4<f64>,
    /// Gravity in the part's base frame, m/s².
    pub gravity_in_base: Vector3<f64>,
}

/// Every quantity of the whole robot at one state; the fields are the keys of the contract
/// (docs/eval-json.md, "The whole robot"), with the same units, frames and meanings.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct WholeEvaluation {
    /// Every actuator as `part.joint`, in the order of `q`.
    pub actuated_names: Vec<String>,
    /// Actuator coordinates (from the whole IGM for a request by `x`).
    pub q: Vec<f64>,
    /// The task coordinates' names, `group.name`.
    pub task_names: Vec<String>,
    /// Task coordinates (from the whole DGM for a request by `q`).
    pub x: Vec<f64>,
    /// Actuator forces that hold the robot still.
    pub gravity: Vec<f64>,
    /// With `xd`: the task velocities as given.
    pub xd: Option<Vec<f64>>,
    /// With `xd`: the actuator velocities of the whole IIGM, `J^-1 xd`.
    pub qd: Option<Vec<f64>>,
    /// With `xd`: the task Jacobian over every actuator.
    pub task_jacobian: Option<DMatrix<f64>>,
    /// With `tau`: the actuator accelerations.
    pub forward_dynamics: Option<DVector<f64>>,
    /// The mass matrix over every actuator; `None` where undefined (an actuator or
    /// Euler-angle singularity).
    pub mass_matrix: Option<DMatrix<f64>>,
    /// The velocity and gravity terms over every actuator (at rest without `xd`); `None` as
    /// `mass_matrix`.
    pub nonlinear_effects: Option<DVector<f64>>,
    /// The Christoffel-symbol Coriolis matrix over every actuator ([`coriolis_matrix`]);
    /// `None` as `mass_matrix`.
    pub coriolis_matrix: Option<DMatrix<f64>>,
    /// No actuator value (`q`, `qd`, and `gravity` against the effort limits) is outside its
    /// joint's `limits:`.
    pub within_limits: bool,
    /// The values outside their limits, named as in `actuated_names`.
    pub limit_violations: Vec<LimitViolation>,
    /// J, every part's bodies.
    pub potential_energy: f64,
    /// kg, every body that moves.
    pub moving_mass: f64,
    /// Every part, in the composition's order.
    pub parts: Vec<PartPlacement>,
}

impl WholeEvaluation {
    /// The object `agebot eval --part all --json` prints, keys in its order.
    #[must_use]
    pub fn to_json(&self) -> Object {
        let mut out = Object::new();
        out.insert("part".into(), ALL.into());
        out.insert("kind".into(), "robot".into());
        out.insert("backend".into(), "interpreted".into());
        out.insert("actuated_names".into(), names(&self.actuated_names));
        out.insert("q".into(), vector(&self.q));
        out.insert("task_names".into(), names(&self.task_names));
        out.insert("x".into(), vector(&self.x));
        out.insert("gravity".into(), vector(&self.gravity));
        if let (Some(xd), Some(qd), Some(j)) = (&self.xd, &self.qd, &self.task_jacobian) {
            out.insert("xd".into(), vector(xd));
            out.insert("qd".into(), vector(qd));
            out.insert("task_jacobian".into(), rows(j));
        }
        if let Some(qdd) = &self.forward_dynamics {
            out.insert("forward_dynamics".into(), vector(qdd.iter()));
        }
        if let (Some(m), Some(h)) = (&self.mass_matrix, &self.nonlinear_effects) {
            out.insert("mass_matrix".into(), rows(m));
            out.insert("nonlinear_effects".into(), vector(h.iter()));
        }
        if let Some(c) = &self.coriolis_matrix {
            out.insert("coriolis_matrix".into(), rows(c));
        }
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
        out.insert("potential_energy".into(), self.potential_energy.into());
        out.insert("moving_mass".into(), self.moving_mass.into());
        let mut parts = Object::new();
        for p in &self.parts {
            let mut o = Object::new();
            let key = match p.kind {
                super::PartKind::Serial => "q",
                _ => "x",
            };
            o.insert("kind".into(), p.kind.name().into());
            o.insert(key.into(), vector(&p.coordinates));
            if p.kind == super::PartKind::Parallel {
                o.insert(
                    "passive".into(),
                    Value::Array(p.passive.iter().map(vector).collect()),
                );
            }
            o.insert("base_pose".into(), rows(&p.base_pose));
            o.insert("gravity_in_base".into(), vector(p.gravity_in_base.iter()));
            parts.insert(p.name.clone(), Value::Object(o));
        }
        out.insert("parts".into(), Value::Object(parts));
        out
    }
}

impl<'r> WholePart<'r> {
    /// The whole of `robot`; `file` names the robot file in messages.
    pub(super) fn new(robot: &'r Robot, file: &'r str) -> Self {
        Self {
            robot,
            file,
            ws: Workspace::new(robot),
        }
    }

    /// The robot's model.
    #[must_use]
    pub fn model(&self) -> &'r Robot {
        self.robot
    }

    /// Every actuator as `part.joint`, in the order of `q`.
    #[must_use]
    pub fn actuated_names(&self) -> Vec<String> {
        self.robot.actuated_names()
    }

    /// Every task coordinate as `group.name`, in the order of `x`.
    #[must_use]
    pub fn task_names(&self) -> Vec<String> {
        self.robot
            .composition
            .task
            .iter()
            .flat_map(|g| g.names.iter().map(move |n| format!("{}.{n}", g.name)))
            .collect()
    }

    /// For every task coordinate, whether it is an angle (radians).
    #[must_use]
    pub fn task_angles(&self) -> Vec<bool> {
        self.robot
            .composition
            .task
            .iter()
            .flat_map(|g| self.robot.task_angles(g))
            .collect()
    }

    fn request(&self, message: impl Into<String>) -> Error {
        Error::request(self.file, message)
    }

    /// Evaluates the whole robot at `state`: from `x` (the whole IGM; with `xd` the IIGM and
    /// the velocity terms) or from `q` (the whole DGM, at rest); `tau` adds the forward
    /// dynamics over every actuator.
    ///
    /// # Errors
    /// [`Error::Request`] for a field that does not apply to the whole robot (`qd`, `qdd`,
    /// `xdd`, `elbow`, `seed`, `wrench`, `all_solutions`), a value of the wrong length, an
    /// unreachable task, a singular configuration, with the command line's message.
    pub fn evaluate(&mut self, state: &State<'_>) -> Result<WholeEvaluation, Error> {
        state.check_finite().map_err(|m| self.request(m))?;
        self.refuse_part_fields(state)?;
        let robot = self.robot;
        let actuated = robot.actuated_names();
        let task_names = self.task_names();
        if let Some(tau) = state.tau {
            self.expect("tau", tau, actuated.len(), "actuator forces (every part's)")?;
        }
        if state.xd.is_some() && state.x.is_none() {
            return Err(self.request(
                "--xd needs --x for --part all: the whole robot's IIGM starts from its task",
            ));
        }
        let file = self.file;
        let rejected = |e: WholeError| Error::request(file, e.to_string());
        let config = match (state.x, state.q) {
            (Some(x), _) => {
                let what = "task coordinates (every task group's)";
                self.expect("x", x, task_names.len(), what)?;
                igm(robot, &mut self.ws, x, None).map_err(rejected)?
            }
            (None, Some(q)) => {
                self.expect("q", q, actuated.len(), "actuators (every part's)")?;
                dgm(robot, &mut self.ws, q, None).map_err(rejected)?
            }
            (None, None) => {
                return Err(self.request(format!(
                    "give the whole robot's task with --x ({} values: {}) or its actuators with --q ({} values: {})",
                    task_names.len(),
                    task_names.join(", "),
                    actuated.len(),
                    actuated.join(", ")
                )));
            }
        };
        let ws = &mut self.ws;
        let q = ws.actuators(robot);
        let x = task_values(robot, ws);
        let tau = gravity(robot, ws);
        let (mut xd, mut qd, mut jacobian) = (None, None, None);
        if let Some(v) = state.xd {
            // The whole IIGM: qd = J^-1 xd with the task Jacobian over the actuators.
            expect_len(
                "xd",
                v,
                task_names.len(),
                "task coordinates (every task group's)",
            )
            .map_err(|m| Error::request(file, m))?;
            let j = task_jacobian(robot, ws, &config).map_err(rejected)?;
            let rates = j.clone().lu().solve(&DVector::from_column_slice(v)).ok_or_else(|| {
                Error::request(
                    file,
                    "the whole robot's task Jacobian is singular here: no actuator velocities give --xd",
                )
            })?;
            xd = Some(v.to_vec());
            qd = Some(rates.iter().copied().collect::<Vec<_>>());
            jacobian = Some(j);
        }
        let (forward, dynamics) = Self::dynamics(robot, ws, &config, state, file)?;
        let limit_violations = limit_violations(
            &robot.actuated_joints(),
            &actuated,
            [Some(&q), qd.as_deref(), None, Some(&tau)],
        );
        let potential_energy = potential_energy(robot, ws);
        let parts = robot
            .composition
            .order
            .iter()
            .map(|&id| PartPlacement {
                name: robot.part_name(id).to_string(),
                kind: match id {
                    PartId::Serial(_) => super::PartKind::Serial,
                    PartId::Parallel(_) => super::PartKind::Parallel,
                },
                coordinates: config.part(id).to_vec(),
                passive: match id {
                    PartId::Parallel(i) => ws.passive(i),
                    PartId::Serial(_) => Vec::new(),
                },
                base_pose: ws.base_frame(id).to_homogeneous(),
                gravity_in_base: ws.part_gravity(id),
            })
            .collect();
        let (mass_matrix, nonlinear_effects, coriolis_matrix) = match dynamics {
            Some((m, h, c)) => (Some(m), Some(h), c),
            None => (None, None, None),
        };
        Ok(WholeEvaluation {
            actuated_names: actuated,
            q,
            task_names,
            x,
            gravity: tau,
            xd,
            qd,
            task_jacobian: jacobian,
            forward_dynamics: forward,
            mass_matrix,
            nonlinear_effects,
            coriolis_matrix,
            within_limits: limit_violations.is_empty(),
            limit_violations,
            potential_energy,
            moving_mass: robot.moving_mass(),
            parts,
        })
    }

    /// The whole robot's dynamics over every actuator at `config` (moving with `xd` when
    /// given, else at rest): the forward dynamics with `tau`, and `(M, h, C)` where they are
    /// defined (not at an actuator or Euler-angle singularity; `tau` is refused there).
    /// Leaves the workspace placed at `config`.
    #[allow(clippy::type_complexity)]
    fn dynamics(
        robot: &Robot,
        ws: &mut Workspace,
        config: &Configuration,
        state: &State<'_>,
        file: &str,
    ) -> Result<
        (
            Option<DVector<f64>>,
            Option<(DMatrix<f64>, DVector<f64>, Option<DMatrix<f64>>)>,
        ),
        Error,
    > {
        let n = robot.actuated_names().len();
        let ud = match (state.x, state.xd) {
            // The configuration's rates for the task's: xdd does not enter them.
            (Some(x), Some(xd)) => {
                let zero = vec![0.0; xd.len()];
                task_motion(robot, ws, [x, xd, &zero], Some(config)).map(|(_, ud, _)| ud)
            }
            _ => Ok(vec![0.0; n]),
        };
        let dynamics = ud.and_then(|ud| actuator_dynamics(robot, ws, config, &ud).map(|d| (ud, d)));
        let placed = |ws: &mut Workspace| {
            ws.place(robot, config)
                .map_err(|e| Error::request(file, e.to_string()))
        };
        placed(ws)?;
        let mut forward = None;
        if let Some(tau) = state.tau {
            let refused =
                |e: &WholeError| Error::request(file, format!("no forward dynamics here: {e}"));
            let (ud, _) = dynamics.as_ref().map_err(refused)?;
            let f = forward_dynamics(robot, ws, config, ud, tau).map_err(|e| refused(&e))?;
            placed(ws)?;
            forward = Some(f.qdd);
        }
        // C_a places the workspace at config again.
        let matrices = dynamics.ok().map(|(ud, d)| {
            let c = coriolis_matrix(robot, ws, config, &ud).ok();
            (d.mass_matrix, d.nonlinear_effects, c)
        });
        Ok((forward, matrices))
    }

    fn expect(&self, name: &str, values: &[f64], n: usize, what: &str) -> Result<(), Error> {
        expect_len(name, values, n, what).map_err(|m| self.request(m))
    }

    /// The fields of a part's state that the whole robot has no meaning for.
    fn refuse_part_fields(&self, state: &State<'_>) -> Result<(), Error> {
        if state.all_solutions {
            return Err(self.request(
                "--all-solutions lists a serial part's IGM solutions; choose the part with --part",
            ));
        }
        for (flag, given) in [
            ("qd", state.qd.is_some()),
            ("qdd", state.qdd.is_some()),
            ("xdd", state.xdd.is_some()),
            ("elbow", state.elbow.is_some()),
            ("seed", state.seed.is_some()),
            ("wrench", state.wrench.is_some()),
        ] {
            if given {
                return Err(self.request(format!(
                    "--{flag} does not apply to --part all: the whole robot is evaluated from --x (its task, with --xd for the IIGM and the velocity terms) or --q (its actuators, at rest), with --tau for the forward dynamics"
                )));
            }
        }
        Ok(())
    }
}
