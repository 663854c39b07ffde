//! Simulating a scenario: the static and the total actuator forces along a motion (the
//! comparison of the paper's Figs. 4–5).
//!
//! Each sample of the scenario's path is mapped to the joints through the IGM and the IIGM, and
//! gives two force vectors, one value per actuator (N for prismatic, N m for revolute joints,
//! what the actuators apply, as the gravity compensation):
//! - static: the gravity compensation at the sample's configuration (paper eqs. 19–21 for a
//!   serial part, eqs. 27–34 for a parallel one);
//! - total: the inverse dynamics at its configuration, velocity and acceleration (recursive
//!   Newton–Euler for a serial part, chains and platform closed by virtual work for a parallel
//!   one), which is the static part plus the dynamic part.
//!
//! The computation goes through the backend traits, so the interpreter and the generated code
//! give the same simulation.
//!
//! The torque-driven simulation ([`simulate_tracking`], `agebot simulate --controller`) runs
//! the other way: a controller ([`Controller`]) computes actuator forces from the tracking
//! error against the same prescribed motion, and the forward dynamics, integrated by RK4
//! ([`rk4_step`]), gives the motion that results.

mod controller;
mod plant;
mod reference;
mod rk4;
mod summary;
mod tracking;
mod tracking_summary;
#[cfg(feature = "numeric")]
mod whole_robot;

pub use controller::{Controller, Gains, ModelTerms, ReferenceState, control_law};
pub use plant::{ParallelPlant, Plant, SerialPlant};
pub use reference::{
    parallel_reference, serial_reference, simulate_tracking_parallel, simulate_tracking_serial,
};
pub use rk4::{Rhs, rk4_step};
pub use summary::{ActuatorSummary, LimitMargin, summarize};
pub use tracking::{
    ReferenceFn, Tracking, TrackingFailure, TrackingOptions, TrackingSample, output_times,
    simulate_tracking,
};
pub use tracking_summary::{TrackingSummary, summarize_tracking};
#[cfg(feature = "numeric")]
pub use whole_robot::{WholePlant, simulate_tracking_whole, simulate_whole, whole_reference};

use crate::backend::{ParallelBackend, SerialBackend};
use crate::model::{JointKind, JointLimits, ParallelModel, SerialModel};
use crate::runtime::KinematicsError;
use crate::scenario::Scenario;
use crate::trajectory::PathSample;

/// One actuator: its name, the unit of its force, and its joint's limits.
#[derive(Clone, Debug, PartialEq)]
pub struct Actuator {
    /// `theta1` for a serial joint, `leg1.l` for a chain's joint.
    pub name: String,
    /// `N` (prismatic) or `N m` (revolute).
    pub force_unit: &'static str,
    /// `m` (prismatic) or `rad` (revolute).
    pub position_unit: &'static str,
    /// The joint's limits (none for a parallel chain's joints, which do not take them yet).
    pub limits: JointLimits,
}

impl Actuator {
    fn new(name: String, kind: JointKind, limits: JointLimits) -> Self {
        let (force_unit, position_unit) = match kind {
            JointKind::Prismatic => ("N", "m"),
            JointKind::Revolute => ("N m", "rad"),
        };
        Self {
            name,
            force_unit,
            position_unit,
            limits,
        }
    }
}

/// One sample of a simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// The motion at this instant (time, segment, task coordinates and their derivatives).
    pub motion: PathSample,
    /// Actuated joint coordinates (m or rad).
    pub q: Vec<f64>,
    /// Their rates.
    pub qd: Vec<f64>,
    /// Their accelerations.
    pub qdd: Vec<f64>,
    /// Gravity compensation, one value per actuator.
    pub static_forces: Vec<f64>,
    /// Inverse dynamics (static and dynamic), one value per actuator.
    pub total_forces: Vec<f64>,
}

/// The result of simulating a scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Simulation {
    /// The scenario's name.
    pub scenario: String,
    /// The part that moved.
    pub part: String,
    /// The backend that computed the numbers (`interpreted` or `generated`).
    pub backend: &'static str,
    /// The names of the task (or platform) coordinates, in the order of `motion.x`.
    pub coordinates: Vec<String>,
    /// Their units (`m` or `rad`).
    pub coordinate_units: Vec<&'static str>,
    /// The actuators, in the order of the force vectors.
    pub actuators: Vec<Actuator>,
    /// The samples, in time order.
    pub samples: Vec<Sample>,
}

/// Why a simulation stopped: the sample, where on the path it was, and the model's reason.
#[derive(Debug, thiserror::Error)]
#[error(
    "scenario `{scenario}`: at t = {t:.4} s (sample {sample}, on the way from `{from}` to `{to}`): {source}"
)]
pub struct SimulationError {
    /// The scenario's name.
    pub scenario: String,
    /// The time of the failing sample, s.
    pub t: f64,
    /// Its index.
    pub sample: usize,
    /// The point the segment starts from.
    pub from: String,
    /// The point it goes to.
    pub to: String,
    /// What the model said.
    #[source]
    pub source: KinematicsError,
}

/// Called after each sample with `(samples done, samples in all)`, for a progress bar.
pub type Progress<'a> = &'a mut dyn FnMut(usize, usize);

fn fail(
    scenario: &Scenario,
    index: usize,
    s: &PathSample,
    source: KinematicsError,
) -> Box<SimulationError> {
    let name = |k: usize| scenario.point_names.get(k).cloned().unwrap_or_default();
    Box::new(SimulationError {
        scenario: scenario.name.clone(),
        t: s.t,
        sample: index,
        from: name(s.segment),
        to: name(s.segment + 1),
        source,
    })
}

/// Simulates a scenario of a serial part: per sample the IGM (closed form on the scenario's
/// elbow branch, or numeric from the previous sample's joints), the IIGM (paper eqs. 14–15),
/// the gravity compensation and the inverse dynamics.
///
/// # Errors
/// The first sample whose IGM or IIGM fails (unreachable, singular), with its time.
pub fn simulate_serial(
    model: &SerialModel,
    backend: &mut dyn SerialBackend,
    scenario: &Scenario,
    progress: Progress<'_>,
) -> Result<Simulation, Box<SimulationError>> {
    let total = scenario.sample_count();
    let mut samples = Vec::with_capacity(total);
    let mut previous: Option<Vec<f64>> = None;
    for (index, motion) in scenario.path.samples(scenario.sample_rate).enumerate() {
        let step = |backend: &mut dyn SerialBackend| -> Result<Sample, KinematicsError> {
            let q = backend.igm(&motion.x, scenario.elbow_positive, previous.as_deref())?;
            let qd = backend.task_velocities(&q, &motion.xd)?;
            let qdd = backend.task_accelerations(&q, qd.as_slice(), &motion.xdd)?;
            let static_forces = backend.gravity(&q)?.iter().copied().collect();
            let total_forces = backend
                .inverse_dynamics(&q, qd.as_slice(), qdd.as_slice())?
                .iter()
                .copied()
                .collect();
            Ok(Sample {
                motion: motion.clone(),
                q,
                qd: qd.iter().copied().collect(),
                qdd: qdd.iter().copied().collect(),
                static_forces,
                total_forces,
            })
        };
        let sample = step(backend).map_err(|e| fail(scenario, index, &motion, e))?;
        previous = Some(sample.q.clone());
        samples.push(sample);
        progress(index + 1, total);
    }
    Ok(Simulation {
        scenario: scenario.name.clone(),
        part: model.name.clone(),
        backend: backend.backend_name(),
        coordinates: model.task.iter().map(|t| t.name.clone()).collect(),
        coordinate_units: model
            .task
            .iter()
            .map(|t| if t.axis.is_rotation() { "rad" } else { "m" })
            .collect(),
        actuators: model
            .joints
            .iter()
            .map(|j| Actuator::new(j.name.clone(), j.kind, j.limits))
            .collect(),
        samples,
    })
}

/// Simulates a scenario of a parallel part: per sample the IGM (paper eqs. 11, 22), the IIGM
/// (eqs. 23–25), the statics (eqs. 27–34) and the inverse dynamics.
///
/// # Errors
/// The first sample whose evaluation fails (a chain out of reach, a singular chain or platform
/// Jacobian), with its time.
pub fn simulate_parallel(
    model: &ParallelModel,
    backend: &mut dyn ParallelBackend,
    scenario: &Scenario,
    progress: Progress<'_>,
) -> Result<Simulation, Box<SimulationError>> {
    let total = scenario.sample_count();
    let mut samples = Vec::with_capacity(total);
    for (index, motion) in scenario.path.samples(scenario.sample_rate).enumerate() {
        let e = backend
            .evaluate(&motion.x, &motion.xd, &motion.xdd)
            .map_err(|e| fail(scenario, index, &motion, e))?;
        samples.push(Sample {
            motion,
            q: e.q,
            qd: e.qd,
            qdd: e.qdd,
            static_forces: e.gravity,
            total_forces: e.inverse_dynamics,
        });
        progress(index + 1, total);
    }
    Ok(Simulation {
        scenario: scenario.name.clone(),
        part: model.name.clone(),
        backend: backend.backend_name(),
        coordinates: model
            .motion
            .coordinate_names()
            .iter()
            .map(|n| (*n).to_string())
            .collect(),
        coordinate_units: (0..model.dim())
            .map(|k| if model.motion.is_angle(k) { "rad" } else { "m" })
            .collect(),
        actuators: model
            .chains
            .iter()
            .flat_map(|c| {
                c.serial.joints[..c.actuated]
                    .iter()
                    .map(move |j| Actuator::new(format!("{}.{}", c.name, j.name), j.kind, j.limits))
            })
            .collect(),
        samples,
    })
}
