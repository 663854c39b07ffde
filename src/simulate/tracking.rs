//! `agebot simulate --controller`: the torque-driven simulation of one scenario, from the
//! command line's options.

use crate::backends::{parallel_backend, serial_backend};
use crate::cli::{Backend, ControllerArg, SimulateArgs};
use crate::report::Failure;
use agebot_model::model::Robot;
use agebot_model::scenario::{MAX_SAMPLES, Scenario};
use agebot_model::simulation::{
    Controller, Gains, Progress, Tracking, TrackingOptions, simulate_tracking_parallel,
    simulate_tracking_serial, simulate_tracking_whole,
};

/// The controller's options of `args`, for a part with the actuators `names` (and whether each
/// is an angle); `None` without `--controller`.
///
/// # Errors
/// An `--initial-error` of the wrong length or with an angle unit on a length.
pub fn options(
    args: &SimulateArgs,
    actuators: &[(String, bool)],
) -> Result<Option<TrackingOptions>, Failure> {
    let Some(controller) = args.controller else {
        return Ok(None);
    };
    let m = actuators.len();
    let initial_error = match &args.initial_error {
        None => vec![0.0; m],
        Some(values) => {
            // One value stands for every actuator: an angle unit on it is refused if any of
            // them is a length.
            let single = values.0.len() == 1;
            values
                .check_units("initial-error", |k| {
                    let (name, angle) = if single {
                        actuators.iter().find(|a| !a.1).unwrap_or(&actuators[0])
                    } else {
                        &actuators[k.min(m - 1)]
                    };
                    (name.clone(), *angle)
                })
                .map_err(Failure::Request)?;
            match values.0.len() {
                1 => vec![values.0[0]; m],
                n if n == m => values.0.clone(),
                n => {
                    return Err(Failure::Request(format!(
                        "--initial-error has {n} values; give one for every actuator or one per actuator ({m}: {})",
                        actuators
                            .iter()
                            .map(|a| a.0.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    )));
                }
            }
        }
    };
    check_stability(args)?;
    Ok(Some(TrackingOptions {
        controller: match controller {
            ControllerArg::ComputedTorque => Controller::ComputedTorque,
            ControllerArg::PdGravity => Controller::PdGravity,
        },
        gains: Gains {
            natural_frequency: args.frequency,
            damping_ratio: args.damping,
        },
        max_step: args.step,
        initial_error,
        hold: args.hold,
    }))
}

/// RK4 is stable on `z' = lambda z` for `h |lambda|` up to about 2.78 (on the negative real
/// axis; 2.83 on the imaginary one). The closed loop's rates are `w (-zeta ± sqrt(zeta² - 1))`,
/// the fastest of modulus `w (zeta + sqrt(zeta² - 1))` when overdamped, `w` otherwise; a step
/// past 2.5 / that (a margin for pd-gravity, whose rates are about these) would diverge, so it
/// is refused before anything runs.
///
/// # Errors
/// The step, the rate and the longest step that is stable.
fn check_stability(args: &SimulateArgs) -> Result<(), Failure> {
    let (w, zeta) = (args.frequency, args.damping);
    let rate = if zeta > 1.0 {
        w * (zeta + (zeta * zeta - 1.0).sqrt())
    } else {
        w
    };
    if args.step * rate > 2.5 {
        return Err(Failure::Request(format!(
            "--step {} s is too long for --frequency {w} rad/s and --damping {zeta}: the closed \
             loop's fastest rate is {rate:.4} 1/s, and RK4 is stable only for a step times rate \
             below about 2.78; give --step {:.3e} or less",
            args.step,
            2.5 / rate
        )));
    }
    Ok(())
}

/// The actuators the scenario drives, `(name, revolute)`: its part's, or for a scenario of a
/// task group of the whole robot every actuator (`part.joint`, the order of
/// `actuated_names`).
///
/// # Errors
/// A scenario of neither a part nor a task group.
pub fn actuators(robot: &Robot, scenario: &Scenario) -> Result<Vec<(String, bool)>, Failure> {
    use agebot_model::model::JointKind;
    if let Some(part) = robot.serial_part(&scenario.part) {
        return Ok(part
            .joints
            .iter()
            .map(|j| (j.name.clone(), j.kind == JointKind::Revolute))
            .collect());
    }
    if let Some(part) = robot.parallel_part(&scenario.part) {
        return Ok(part
            .chains
            .iter()
            .flat_map(|c| {
                c.serial.joints[..c.actuated].iter().map(move |j| {
                    (
                        format!("{}.{}", c.name, j.name),
                        j.kind == JointKind::Revolute,
                    )
                })
            })
            .collect());
    }
    if robot
        .composition
        .task
        .iter()
        .any(|g| g.name == scenario.part)
    {
        return Ok(robot
            .actuated_names()
            .into_iter()
            .zip(robot.actuated_kinds())
            .map(|(n, k)| (n, k == JointKind::Revolute))
            .collect());
    }
    Err(Failure::Request(format!(
        "robot has no part or task group `{}` (scenario `{}`)",
        scenario.part, scenario.name
    )))
}

/// Refuses a run whose output samples (the motion's and the hold's) exceed the scenarios'
/// limit of [`MAX_SAMPLES`].
///
/// # Errors
/// The count and the limit.
pub fn check_size(scenario: &Scenario, hold: f64) -> Result<(), Failure> {
    let count = scenario.sample_count() as f64 + hold * scenario.sample_rate;
    if count > MAX_SAMPLES {
        return Err(Failure::Request(format!(
            "scenario `{}` with --hold {hold} s has {count:.0} samples at {} Hz, more than the \
             {MAX_SAMPLES:.0} allowed",
            scenario.name, scenario.sample_rate
        )));
    }
    Ok(())
}

/// Runs the torque-driven simulation of `scenario`.
///
/// # Errors
/// A parallel part with `--backend generated` (its generated code has no mass matrix yet);
/// the first failing evaluation, with its time.
pub fn run(
    robot: &Robot,
    source: &crate::input::Text,
    scenario: &Scenario,
    backend: Backend,
    options: &TrackingOptions,
    progress: Progress<'_>,
) -> Result<Tracking, Failure> {
    let result = if let Some(part) = robot.serial_part(&scenario.part) {
        let mut plant = serial_backend(part, backend, source)?;
        let mut reference = serial_backend(part, backend, source)?;
        simulate_tracking_serial(
            part,
            plant.as_mut(),
            reference.as_mut(),
            scenario,
            options,
            progress,
        )
    } else if let Some(part) = robot.parallel_part(&scenario.part) {
        if backend == Backend::Generated {
            return Err(Failure::Request(format!(
                "--controller with --backend generated: the generated code of parallel part `{}` \
                 has no mass matrix or forward dynamics yet (issue 17 item 4); use --backend \
                 interpreted",
                part.name
            )));
        }
        let mut reference = parallel_backend(part, backend, source)?;
        simulate_tracking_parallel(part, reference.as_mut(), scenario, options, progress)
    } else {
        // A task group of the whole robot (`actuators` refused anything else): every part
        // riding its mount, the interpreter's dynamics over every actuator.
        if backend == Backend::Generated {
            return Err(Failure::Request(format!(
                "--controller with --backend generated: scenario `{}` moves task group `{}` of \
                 the whole robot, whose generated code has no dynamics (issue 17 item 4); use \
                 --backend interpreted",
                scenario.name, scenario.part
            )));
        }
        simulate_tracking_whole(robot, scenario, options, progress)
    };
    result.map_err(|e| Failure::Rejected(format!("error: {e}")))
}
