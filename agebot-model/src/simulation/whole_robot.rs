//! The whole robot in the simulator: a scenario of one of its task groups (the other groups at
//! their `home`) mapped to every actuator by the whole IGM and the task motion, its prescribed
//! motion's forces ([`simulate_whole`]: the exact hybrid statics and inverse dynamics, every
//! part riding its mount), and a torque-driven run ([`simulate_tracking_whole`]: the dynamics
//! over every actuator, [`crate::runtime::whole::actuator_dynamics`]).

use super::controller::ReferenceState;
use super::plant::Plant;
use super::tracking::{Tracking, TrackingFailure, TrackingOptions, simulate_tracking};
use super::{Actuator, Progress, Sample, Simulation, SimulationError};
use crate::comparison::whole_task_motion;
use crate::model::{JointKind, Robot};
use crate::runtime::KinematicsError;
use crate::runtime::ldlt::{ldlt_factor, ldlt_solve};
use crate::runtime::whole::{
    Configuration, WholeDynamics, WholeError, Workspace, actuator_dynamics,
    configuration_inverse_dynamics, configuration_rates, dgm, forward_dynamics, gravity,
    task_motion,
};
use crate::scenario::Scenario;
use nalgebra::{DMatrix, DVector};

/// A whole-robot failure as the simulation reports it (its errors are the parts'
/// [`KinematicsError`]): the whole message, which names the part, as the reason.
fn reported(e: WholeError) -> KinematicsError {
    match e {
        WholeError::Part { part, source } => KinematicsError::Unsupported {
            reason: format!("part `{part}`: {source}"),
        },
        other => KinematicsError::Unsupported {
            reason: other.to_string(),
        },
    }
}

/// An actuator state `(q, qd)` and its configuration and configuration rates `ud`.
type MappedState = (Vec<f64>, Vec<f64>, Configuration, Vec<f64>);

/// The whole robot in its actuator coordinates: at every state the configuration is the whole
/// DGM of `q` started from the configuration of the last accepted step (so the simulation
/// stays on its assembly modes), and its rates `ud = A^-1 qd`.
pub struct WholePlant<'r> {
    robot: &'r Robot,
    ws: Workspace,
    seed: Configuration,
    /// The last state mapped, `(q, qd) -> (configuration, ud)`.
    last: Option<MappedState>,
    /// The dynamics of the last state asked for (computed torque asks for `M_a`, `h_a`, then
    /// the forward dynamics at the same state).
    dynamics: Option<(Vec<f64>, Vec<f64>, WholeDynamics)>,
}

impl<'r> WholePlant<'r> {
    /// The plant of `robot` starting from the configuration `seed` (its first DGM's seed).
    #[must_use]
    pub fn new(robot: &'r Robot, seed: Configuration) -> Self {
        Self {
            robot,
            ws: Workspace::new(robot),
            seed,
            last: None,
            dynamics: None,
        }
    }

    fn state(&mut self, q: &[f64], qd: &[f64]) -> Result<(Configuration, Vec<f64>), WholeError> {
        if let Some((lq, lqd, c, ud)) = &self.last
            && lq == q
            && lqd == qd
        {
            return Ok((c.clone(), ud.clone()));
        }
        let config = dgm(self.robot, &mut self.ws, q, Some(&self.seed))?;
        let ud = configuration_rates(self.robot, &mut self.ws, &config, qd)?;
        self.last = Some((q.to_vec(), qd.to_vec(), config.clone(), ud.clone()));
        Ok((config, ud))
    }
}

impl Plant for WholePlant<'_> {
    fn dim(&self) -> usize {
        self.robot.actuated_names().len()
    }
    fn revolute(&self) -> Vec<bool> {
        self.robot
            .actuated_kinds()
            .iter()
            .map(|k| *k == JointKind::Revolute)
            .collect()
    }
    fn dynamics(
        &mut self,
        q: &[f64],
        qd: &[f64],
    ) -> Result<(DMatrix<f64>, DVector<f64>), KinematicsError> {
        let (config, ud) = self.state(q, qd).map_err(reported)?;
        let d = actuator_dynamics(self.robot, &mut self.ws, &config, &ud).map_err(reported)?;
        let out = (d.mass_matrix.clone(), d.nonlinear_effects.clone());
        self.dynamics = Some((q.to_vec(), qd.to_vec(), d));
        Ok(out)
    }
    fn gravity(&mut self, q: &[f64]) -> Result<DVector<f64>, KinematicsError> {
        let zero = vec![0.0; q.len()];
        let (config, _) = self.state(q, &zero).map_err(reported)?;
        self.ws.place(self.robot, &config).map_err(reported)?;
        Ok(DVector::from_vec(gravity(self.robot, &mut self.ws)))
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
            && tau.iter().all(|v| v.is_finite())
        {
            let n = tau.len();
            let mut factor = DMatrix::zeros(n, n);
            if ldlt_factor(&d.mass_matrix, &mut factor).is_ok() {
                let mut qdd = DVector::from_fn(n, |k, _| tau[k] - d.nonlinear_effects[k]);
                ldlt_solve(&factor, qdd.as_mut_slice());
                return Ok(qdd);
            }
        }
        let (config, ud) = self.state(q, qd).map_err(reported)?;
        Ok(
            forward_dynamics(self.robot, &mut self.ws, &config, &ud, tau)
                .map_err(reported)?
                .qdd,
        )
    }
    fn accept(&mut self, q: &[f64]) -> Result<(), KinematicsError> {
        let zero = vec![0.0; q.len()];
        let (config, _) = self.state(q, &zero).map_err(reported)?;
        self.seed = config;
        Ok(())
    }
}

/// The reference of the whole robot at `t`: the scenario's group on its path (at rest on its
/// last point after the end), every other group at its `home`, through the whole IGM (from the
/// last reference's configuration) and the task motion; the actuators' coordinates, rates
/// `A ud` and accelerations `A udd + c`.
///
/// # Errors
/// As [`task_motion`] and [`actuator_dynamics`] (out of reach, singular).
pub fn whole_reference(
    robot: &Robot,
    ws: &mut Workspace,
    scenario: &Scenario,
    seed: &mut Option<Configuration>,
    t: f64,
) -> Result<ReferenceState, KinematicsError> {
    let mut sample = scenario.path.sample(t);
    if t > scenario.path.duration() {
        sample.xd.fill(0.0);
        sample.xdd.fill(0.0);
    }
    let [x, xd, xdd] = whole_task_motion(robot, scenario, &sample)
        .map_err(|reason| KinematicsError::Unsupported { reason })?;
    let (config, ud, udd) =
        task_motion(robot, ws, [&x, &xd, &xdd], seed.as_ref()).map_err(reported)?;
    let d = actuator_dynamics(robot, ws, &config, &ud).map_err(reported)?;
    let qdd = &d.actuator_jacobian * DVector::from_vec(udd) + &d.actuator_bias;
    ws.place(robot, &config).map_err(reported)?;
    let q = ws.actuators(robot);
    *seed = Some(config);
    Ok(ReferenceState {
        q,
        qd: d.qd.iter().copied().collect(),
        qdd: qdd.iter().copied().collect(),
    })
}

/// The torque-driven simulation of the whole robot along a scenario of one of its task
/// groups: [`WholePlant`] integrates the dynamics over every actuator, [`whole_reference`]
/// maps the scenario.
///
/// # Errors
/// The first failing evaluation, with its time and segment.
pub fn simulate_tracking_whole(
    robot: &Robot,
    scenario: &Scenario,
    options: &TrackingOptions,
    progress: Progress<'_>,
) -> Result<Tracking, Box<SimulationError>> {
    let fail = |source| {
        super::reference::failed(
            scenario,
            TrackingFailure {
                sample: 0,
                t: 0.0,
                source,
            },
        )
    };
    KinematicsError::check_length(
        "initial error",
        &options.initial_error,
        robot.actuated_names().len(),
    )
    .map_err(fail)?;
    let mut ws = Workspace::new(robot);
    let mut seed = None;
    whole_reference(robot, &mut ws, scenario, &mut seed, 0.0).map_err(fail)?;
    let mut plant = WholePlant::new(
        robot,
        seed.clone()
            .unwrap_or_else(|| Configuration::reference(robot)),
    );
    let mut r = |t: f64| whole_reference(robot, &mut ws, scenario, &mut seed, t);
    simulate_tracking(
        &mut plant,
        &mut r,
        &scenario.path,
        scenario.sample_rate,
        options,
        progress,
    )
    .map_err(|f| super::reference::failed(scenario, f))
}

/// The scenario's task group: its coordinates' names and units.
fn group_coordinates(robot: &Robot, scenario: &Scenario) -> (Vec<String>, Vec<&'static str>) {
    let Some(g) = robot
        .composition
        .task
        .iter()
        .find(|g| g.name == scenario.part)
    else {
        return (Vec::new(), Vec::new());
    };
    let angles = robot.task_angles(g);
    let units = angles
        .iter()
        .map(|&a| if a { "rad" } else { "m" })
        .collect();
    (g.names.clone(), units)
}

/// Simulates a scenario of a task group of the whole robot: per sample the whole IGM (from the
/// previous sample's configuration), the task motion over every actuator, the exact hybrid
/// statics and the exact inverse dynamics (every part riding its mount).
///
/// # Errors
/// The first sample whose evaluation fails (out of reach, singular), with its time.
pub fn simulate_whole(
    robot: &Robot,
    scenario: &Scenario,
    progress: Progress<'_>,
) -> Result<Simulation, Box<SimulationError>> {
    let total = scenario.sample_count();
    let mut samples = Vec::with_capacity(total);
    let mut ws = Workspace::new(robot);
    let mut seed: Option<Configuration> = None;
    for (index, motion) in scenario.path.samples(scenario.sample_rate).enumerate() {
        let mut step = || -> Result<Sample, KinematicsError> {
            let reference = whole_reference(robot, &mut ws, scenario, &mut seed, motion.t)?;
            let Some(config) = seed.clone() else {
                return Err(KinematicsError::Unsupported {
                    reason: "no configuration".into(),
                });
            };
            let (_, ud, udd) = whole_rates(robot, &mut ws, scenario, &motion, &config)?;
            let total_forces = configuration_inverse_dynamics(robot, &mut ws, &config, &ud, &udd)
                .map_err(reported)?;
            ws.place(robot, &config).map_err(reported)?;
            Ok(Sample {
                motion: motion.clone(),
                q: reference.q,
                qd: reference.qd,
                qdd: reference.qdd,
                static_forces: gravity(robot, &mut ws),
                total_forces,
            })
        };
        let sample = step().map_err(|e| super::fail(scenario, index, &motion, e))?;
        samples.push(sample);
        progress(index + 1, total);
    }
    let (coordinates, coordinate_units) = group_coordinates(robot, scenario);
    Ok(Simulation {
        scenario: scenario.name.clone(),
        part: scenario.part.clone(),
        backend: "interpreted",
        coordinates,
        coordinate_units,
        actuators: robot
            .actuated_names()
            .into_iter()
            .zip(robot.actuated_joints())
            .map(|(name, j)| Actuator::new(name, j.kind, j.limits))
            .collect(),
        samples,
    })
}

/// The configuration rates of a sample (its configuration already solved: `config`).
fn whole_rates(
    robot: &Robot,
    ws: &mut Workspace,
    scenario: &Scenario,
    sample: &crate::trajectory::PathSample,
    config: &Configuration,
) -> Result<(Configuration, Vec<f64>, Vec<f64>), KinematicsError> {
    let [x, xd, xdd] = whole_task_motion(robot, scenario, sample)
        .map_err(|reason| KinematicsError::Unsupported { reason })?;
    task_motion(robot, ws, [&x, &xd, &xdd], Some(config)).map_err(reported)
}
