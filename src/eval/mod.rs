//! `agebot eval`: the stable JSON contract (docs/eval-json.md) and its readable form.
//!
//! Keys are never renamed or removed; new ones are only added.

mod limits;
mod output;
mod parallel;
mod serial;
mod whole;

use crate::backends::{parallel_backend, serial_backend};
use crate::cli::EvalArgs;
use crate::report::Failure;
use agebot_model::model::Robot;
use agebot_model::suggest::did_you_mean;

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
    let crate::input::LoadedRobot { robot, source } = crate::input::robot(&args.file, &args.chain)?;
    if args.part.as_deref() == Some(whole::ALL) {
        if args.all_solutions {
            return Err(Failure::Request(
                "--all-solutions lists a serial part's IGM solutions; choose the part with --part"
                    .into(),
            ));
        }
        return output::print(&whole::evaluate(&robot, args)?, args.json);
    }
    let name = resolve_part(&robot, args.part.as_deref())?;
    let object = if let Some(part) = robot.serial_part(name) {
        let mut backend = serial_backend(part, args.backend, &source)?;
        serial::evaluate(part, backend.as_mut(), args)?
    } else if let Some(part) = robot.parallel_part(name) {
        if args.all_solutions {
            return Err(Failure::Request(format!(
                "--all-solutions lists a serial part's IGM solutions; `{name}` is a parallel part, whose IGM has one solution per branch set in the robot file"
            )));
        }
        let mut backend = parallel_backend(part, args.backend, &source)?;
        parallel::evaluate(part, backend.as_mut(), args)?
    } else {
        return Err(Failure::Request(format!(
            "part `{name}` cannot be evaluated"
        )));
    };
    output::print(&object, args.json)
}

/// The part named by `--part`, or the only part when the robot has one.
pub(crate) fn resolve_part<'r>(
    robot: &'r Robot,
    requested: Option<&str>,
) -> Result<&'r str, Failure> {
    let names = robot.part_names();
    let list = names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ");
    match requested {
        Some(name) => names.iter().copied().find(|n| *n == name).ok_or_else(|| {
            let hint = did_you_mean(name, names.iter().copied())
                .map_or(String::new(), |s| format!("; did you mean `{s}`?"));
            Failure::Request(format!(
                "robot `{}` has no part `{name}` (its parts: {list}){hint}",
                robot.name
            ))
        }),
        None if names.len() == 1 => Ok(names[0]),
        None => Err(Failure::Request(format!(
            "robot `{}` has several parts ({list}): choose one with --part",
            robot.name
        ))),
    }
}

/// Checks the number of values of an input vector.
fn expect_len(name: &str, values: &[f64], n: usize, what: &str) -> Result<(), Failure> {
    if values.len() == n {
        Ok(())
    } else {
        Err(Failure::Request(format!(
            "--{name} has {} value{}, the part has {n} {what}",
            values.len(),
            if values.len() == 1 { "" } else { "s" }
        )))
    }
}
