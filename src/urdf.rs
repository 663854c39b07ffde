//! `agebot urdf`: a part as URDF on stdout.

use crate::cli::UrdfArgs;
use crate::eval::resolve_part;
use crate::report::Failure;

pub fn run(args: &UrdfArgs) -> Result<(), Failure> {
    let robot = crate::input::robot(&args.file, &args.chain)?.robot;
    let name = resolve_part(&robot, args.part.as_deref())?;
    let text = if let Some(part) = robot.serial_part(name) {
        agebot_model::urdf::serial_part(&robot.name, part)
    } else if let Some(part) = robot.parallel_part(name) {
        agebot_model::urdf::parallel_part(&robot.name, part)
    } else {
        return Err(Failure::Request(format!(
            "part `{name}` cannot be exported"
        )));
    };
    crate::report::stdout(&text)
}
