//! `agebot check FILE`.

use crate::cli::CheckArgs;
use crate::report::Failure;
use agebot_model::model::{JointKind, Robot};

pub fn run(args: &CheckArgs) -> Result<(), Failure> {
    let robot = Robot::from_path(&args.file)?;
    println!(
        "{}: valid robot description `{}`",
        args.file.display(),
        robot.name
    );
    let mut total = 0.0;
    for part in &robot.serial {
        let joints: Vec<String> = part
            .joints
            .iter()
            .map(|j| {
                let kind = match j.kind {
                    JointKind::Revolute => 'R',
                    JointKind::Prismatic => 'P',
                };
                format!("{} ({kind})", j.name)
            })
            .collect();
        let task: Vec<&str> = part.task.iter().map(|t| t.name.as_str()).collect();
        println!(
            "  serial part `{}`: {} joints [{}], {} DoF, task [{}], moving mass {:.3} kg",
            part.name,
            part.nq(),
            joints.join(", "),
            part.nq(),
            task.join(", "),
            part.moving_mass()
        );
        total += part.moving_mass();
    }
    println!("  total moving mass {total:.3} kg (links and payloads of all parts)");
    Ok(())
}
