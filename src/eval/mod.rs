//! `agebot eval`: the stable JSON contract (docs/eval-json.md) and its readable form.
//!
//! Keys are never renamed or removed; new ones are only added.

mod output;
mod parallel;
mod serial;

use crate::cli::{Backend, EvalArgs};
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
    let robot = Robot::from_path(&args.file)?;
    let name = resolve_part(&robot, args.part.as_deref())?;
    let object = if let Some(part) = robot.serial_part(name) {
        let mut backend = serial_backend(part, args)?;
        serial::evaluate(part, backend.as_mut(), args)?
    } else if let Some(part) = robot.parallel_part(name) {
        let mut backend = parallel_backend(part, args)?;
        parallel::evaluate(part, backend.as_mut(), args)?
    } else {
        return Err(Failure::Request(format!(
            "part `{name}` cannot be evaluated"
        )));
    };
    output::print(&object, args.json)
}

/// The backend `--backend` asks for. Generated code is used only for a file whose text is
/// exactly what was compiled in: anything else would be a stale answer.
fn serial_backend<'m>(
    part: &'m agebot_model::model::SerialModel,
    args: &EvalArgs,
) -> Result<Box<dyn agebot_model::backend::SerialBackend + 'm>, Failure> {
    match args.backend {
        Backend::Interpreted => Ok(Box::new(agebot_model::backend::InterpretedSerial::new(
            part,
        ))),
        Backend::Generated => {
            let hash = source_hash(args)?;
            agebot::generated::serial_backend(hash, &part.name)
                .ok_or_else(|| not_compiled(&part.name, args))
        }
    }
}

/// [`serial_backend`] for a parallel part.
fn parallel_backend<'m>(
    part: &'m agebot_model::model::ParallelModel,
    args: &EvalArgs,
) -> Result<Box<dyn agebot_model::backend::ParallelBackend + 'm>, Failure> {
    match args.backend {
        Backend::Interpreted => Ok(Box::new(agebot_model::backend::InterpretedParallel::new(
            part,
        ))),
        Backend::Generated => {
            let hash = source_hash(args)?;
            agebot::generated::parallel_backend(hash, &part.name)
                .ok_or_else(|| not_compiled(&part.name, args))
        }
    }
}

fn source_hash(args: &EvalArgs) -> Result<u64, Failure> {
    let text = std::fs::read_to_string(&args.file).map_err(|e| Failure::Request(e.to_string()))?;
    Ok(agebot_model::codegen::source_hash(&text))
}

fn not_compiled(part: &str, args: &EvalArgs) -> Failure {
    Failure::Request(format!(
        "no generated code for part `{part}` of `{}` as it is now: the compiled-in descriptions are {}; \
         a file edited since the build needs a rebuild (`cargo build --release`), any other file --backend interpreted",
        args.file.display(),
        agebot::generated::compiled_list()
    ))
}

/// The part named by `--part`, or the only part when the robot has one.
fn resolve_part<'r>(robot: &'r Robot, requested: Option<&str>) -> Result<&'r str, Failure> {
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
