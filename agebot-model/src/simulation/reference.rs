//! The reference a torque-driven simulation tracks: the scenario's prescribed motion mapped
//! to the actuated coordinates at any time, as the prescribed-motion simulation maps its
//! samples ([`super::simulate_serial`], [`super::simulate_parallel`]).

use super::controller::ReferenceState;
use super::plant::{ParallelPlant, SerialPlant};
use super::tracking::{Tracking, TrackingFailure, TrackingOptions, simulate_tracking};
use super::{Progress, SimulationError};
use crate::backend::{ParallelBackend, SerialBackend};
use crate::model::{ParallelModel, SerialModel};
use crate::runtime::KinematicsError;
use crate::scenario::Scenario;

/// The reference of a serial part at `t`: the IGM of the path's pose (on the scenario's elbow
/// branch, a numeric IGM seeded by the last reference), the IIGM's rates and accelerations
/// (paper eqs. 14–15).
///
/// # Errors
/// As the IGM and IIGM (out of reach, singular).
pub fn serial_reference(
    backend: &mut dyn SerialBackend,
    scenario: &Scenario,
    seed: &mut Option<Vec<f64>>,
    t: f64,
) -> Result<ReferenceState, KinematicsError> {
    let motion = motion_at(scenario, t);
    let q = backend.igm(&motion.x, scenario.elbow_positive, seed.as_deref())?;
    let qd = backend.task_velocities(&q, &motion.xd)?;
    let qdd = backend.task_accelerations(&q, qd.as_slice(), &motion.xdd)?;
    *seed = Some(q.clone());
    Ok(ReferenceState {
        q,
        qd: qd.iter().copied().collect(),
        qdd: qdd.iter().copied().collect(),
    })
}

/// The reference of a parallel part at `t`: the actuated coordinates, rates and accelerations
/// of the IGM and IIGM at the path's platform motion (paper eqs. 11, 22–25).
///
/// # Errors
/// As [`ParallelBackend::evaluate`].
pub fn parallel_reference(
    backend: &mut dyn ParallelBackend,
    scenario: &Scenario,
    t: f64,
) -> Result<ReferenceState, KinematicsError> {
    let motion = motion_at(scenario, t);
    let e = backend.evaluate(&motion.x, &motion.xd, &motion.xdd)?;
    Ok(ReferenceState {
        q: e.q,
        qd: e.qd,
        qdd: e.qdd,
    })
}

/// The path's motion at `t`; after the end, at rest on the last point. (At the end itself the
/// path gives its acceleration's left limit, the deceleration: the last sample of the motion
/// keeps it, the hold after it is a set point.)
fn motion_at(scenario: &Scenario, t: f64) -> crate::trajectory::PathSample {
    let mut motion = scenario.path.sample(t);
    if t > scenario.path.duration() {
        motion.t = t;
        motion.xd.fill(0.0);
        motion.xdd.fill(0.0);
    }
    motion
}

/// [`failed`] before the first step (the options refused).
fn failed_at_start(scenario: &Scenario, source: KinematicsError) -> Box<SimulationError> {
    failed(
        scenario,
        TrackingFailure {
            sample: 0,
            t: 0.0,
            source,
        },
    )
}

pub(super) fn failed(scenario: &Scenario, f: TrackingFailure) -> Box<SimulationError> {
    let segment = scenario.path.sample(f.t).segment;
    let name = |k: usize| scenario.point_names.get(k).cloned().unwrap_or_default();
    Box::new(SimulationError {
        scenario: scenario.name.clone(),
        t: f.t,
        sample: f.sample,
        from: name(segment),
        to: name(segment + 1),
        source: f.source,
    })
}

/// Checks the options against the part's `m` actuators.
fn check(options: &TrackingOptions, m: usize) -> Result<(), KinematicsError> {
    KinematicsError::check_length("initial error", &options.initial_error, m)
}

/// The torque-driven simulation of a serial part: `plant` integrates the dynamics (its
/// [`SerialBackend::forward_dynamics`], `mass_matrix`, `nonlinear_effects`, `gravity`),
/// `reference` maps the scenario's path ([`serial_reference`]). Two backends, so that each
/// keeps its own workspace; they may be of the same kind.
///
/// # Errors
/// The first failing evaluation, with its time and segment.
pub fn simulate_tracking_serial(
    model: &SerialModel,
    plant: &mut dyn SerialBackend,
    reference: &mut dyn SerialBackend,
    scenario: &Scenario,
    options: &TrackingOptions,
    progress: Progress<'_>,
) -> Result<Tracking, Box<SimulationError>> {
    let fail0 = |source| failed_at_start(scenario, source);
    check(options, model.nq()).map_err(fail0)?;
    let kinds: Vec<_> = model.joints.iter().map(|j| j.kind).collect();
    let mut plant = SerialPlant::new(plant, &kinds);
    let mut seed = None;
    let mut r = |t: f64| serial_reference(reference, scenario, &mut seed, t);
    simulate_tracking(
        &mut plant,
        &mut r,
        &scenario.path,
        scenario.sample_rate,
        options,
        progress,
    )
    .map_err(|f| failed(scenario, f))
}

/// The torque-driven simulation of a parallel part: the interpreter integrates the actuator
/// dynamics ([`ParallelPlant`]: the platform from the DGM warm-started at the previous step),
/// `reference` maps the scenario's path ([`parallel_reference`]).
///
/// # Errors
/// The first failing evaluation, with its time and segment.
pub fn simulate_tracking_parallel(
    model: &ParallelModel,
    reference: &mut dyn ParallelBackend,
    scenario: &Scenario,
    options: &TrackingOptions,
    progress: Progress<'_>,
) -> Result<Tracking, Box<SimulationError>> {
    let fail0 = |source| failed_at_start(scenario, source);
    check(options, model.dim()).map_err(fail0)?;
    let start = scenario.path.sample(0.0);
    let mut plant = ParallelPlant::new(model, &start.x);
    let mut r = |t: f64| parallel_reference(reference, scenario, t);
    simulate_tracking(
        &mut plant,
        &mut r,
        &scenario.path,
        scenario.sample_rate,
        options,
        progress,
    )
    .map_err(|f| failed(scenario, f))
}
