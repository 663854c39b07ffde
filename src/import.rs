//! `agebot import FILE.urdf [--base LINK] [--tip LINK] [--name PART]`: a URDF's arm as a robot
//! description on stdout (`agebot_model::urdf::import`).

use crate::cli::ImportArgs;
use crate::report::Failure;
use agebot_model::model::Robot;

pub fn run(args: &ImportArgs) -> Result<(), Failure> {
    let source = crate::input::read(&args.file, "URDF file")?;
    let yaml = crate::input::imported(&source, &args.chain, args.name.as_deref())?;
    // What is printed loads: a description the loader refuses (an importer's mistake, or a
    // combination the format cannot hold) is an error here, not a file that fails later.
    Robot::from_str(&format!("{} (imported)", source.shown), &yaml)?;
    crate::report::stdout(&yaml)
}
