//! `agebot eval`: the stable JSON contract (docs/eval-json.md) and its readable form.
//!
//! Keys are never renamed or removed; new ones are only added.

mod output;
mod parallel;
mod serial;
mod whole;

use crate::backends::{parallel_backend, serial_backend};
use crate::cli::{Elbow, EvalArgs};
use crate::report::Failure;
use crate::vector_arg::Values;
use agebot_model::model::Robot;
use agebot_model::{Part, State};

/// Runs `agebot eval`. A request error names the file it is about, like a description error.
pub fn run(args: &EvalArgs) -> Result<(), Failure> {
    run_unnamed(args).map_err(|f| match f {
        Failure::Request(m) if !m.contains(&args.file.display().to_string()) => {
            Failure::Request(format!("{}: {m}", args.file.display()))
        }
        other => other,
    })
}

fn run_unnamed(args: &EvalArgs) -> Result<(), Failure> {
    // Rates, accelerations and wrenches are plain numbers; positions may carry angle units
    // where their coordinate is an angle (checked with the part).
    for (flag, values) in [
        ("qd", &args.qd),
        ("qdd", &args.qdd),
        ("xd", &args.xd),
        ("xdd", &args.xdd),
        ("wrench", &args.wrench),
        ("tau", &args.tau),
    ] {
        if let Some(v) = values {
            v.check_plain(flag).map_err(Failure::Request)?;
        }
    }
    let library = crate::input::library_robot(&args.file, &args.chain)?;
    if args.part.as_deref() == Some(agebot_model::facade::ALL)
        && let Part::Whole(whole) = library.part(agebot_model::facade::ALL)?
    {
        return output::print(&whole::evaluate(whole, args)?, args.json);
    }
    let name = resolve_part(library.model(), args.part.as_deref())?;
    let source = crate::input::Text {
        shown: library.source_name(),
        text: library.source_text().to_string(),
    };
    let object = match library.part(name)? {
        Part::Serial(part) => {
            let backend = serial_backend(part.model(), args.backend, &source)?;
            serial::evaluate(part.with_backend(backend), args)?
        }
        Part::Parallel(part) => {
            let backend = parallel_backend(part.model(), args.backend, &source)?;
            parallel::evaluate(part.with_backend(backend), args)?
        }
        _ => {
            return Err(Failure::Request(format!(
                "part `{name}` cannot be evaluated"
            )));
        }
    };
    output::print(&object, args.json)
}

/// The part named by `--part`, or the only part when the robot has one.
pub(crate) fn resolve_part<'r>(
    robot: &'r Robot,
    requested: Option<&str>,
) -> Result<&'r str, Failure> {
    let names = robot.part_names();
    match requested {
        Some(name) => names
            .iter()
            .copied()
            .find(|n| *n == name)
            .ok_or_else(|| Failure::Request(agebot_model::facade::unknown_part(robot, name))),
        None if names.len() == 1 => Ok(names[0]),
        None => Err(Failure::Request(format!(
            "robot `{}` has several parts ({}): choose one with --part",
            robot.name,
            agebot_model::facade::part_list(&names)
        ))),
    }
}

/// The request's flags as the library's state (SI values; angle units were checked against
/// their coordinates by the part's module).
fn state(args: &EvalArgs) -> State<'_> {
    fn values(v: &Option<Values>) -> Option<&[f64]> {
        v.as_ref().map(|v| v.0.as_slice())
    }
    let mut state = State::default();
    state.q = values(&args.q);
    state.qd = values(&args.qd);
    state.qdd = values(&args.qdd);
    state.x = values(&args.x);
    state.xd = values(&args.xd);
    state.xdd = values(&args.xdd);
    state.seed = values(&args.seed);
    state.tau = values(&args.tau);
    state.wrench = values(&args.wrench);
    state.elbow = args.elbow.map(|e| match e {
        Elbow::Positive => agebot_model::Elbow::Positive,
        Elbow::Negative => agebot_model::Elbow::Negative,
    });
    state.all_solutions = args.all_solutions;
    state
}
