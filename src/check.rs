//! `agebot check FILE`.

use crate::cli::CheckArgs;
use crate::report::Failure;
use agebot_model::model::JointKind;
use std::fmt::Write as _;

pub fn run(args: &CheckArgs) -> Result<(), Failure> {
    let loaded = crate::input::robot(&args.file, &args.chain)?;
    let robot = &loaded.robot;
    let mut out = String::new();
    // Valid but implausible values (a unit slip): warnings only, on stderr; the summary and
    // the exit status are those of a valid file.
    for w in agebot_model::model::unit_warnings(robot) {
        eprintln!("warning: {}: {w}", loaded.source.shown);
    }
    let _ = writeln!(
        out,
        "{}: valid robot description `{}`",
        loaded.source.shown, robot.name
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
        let _ = writeln!(
            out,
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
    for part in &robot.parallel {
        let chains: Vec<String> = part
            .chains
            .iter()
            .map(|c| {
                let kinds: String = c
                    .serial
                    .joints
                    .iter()
                    .enumerate()
                    .map(|(k, j)| {
                        let letter = if j.kind == JointKind::Revolute {
                            'R'
                        } else {
                            'P'
                        };
                        if k < c.actuated {
                            letter.to_string()
                        } else {
                            letter.to_ascii_lowercase().to_string()
                        }
                    })
                    .collect();
                format!("{} ({kinds})", c.name)
            })
            .collect();
        let _ = writeln!(
            out,
            "  parallel part `{}`: {} platform, {} DoF [{}], {} chains [{}] (actuated joints in capitals), moving mass {:.3} kg",
            part.name,
            part.motion.as_str(),
            part.dim(),
            part.motion.coordinate_names().join(", "),
            part.chains.len(),
            chains.join(", "),
            part.moving_mass()
        );
        total += part.moving_mass();
    }
    for m in &robot.composition.mounts {
        let site = agebot_model::comparison::site_name(robot, m.parent, m.site);
        let replaces = if m.replaces_payload {
            ", replacing its payload"
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "  part `{}` is mounted on `{site}`{replaces}",
            robot.part_name(m.part)
        );
    }
    if robot.composition.mounts.is_empty() {
        let _ = writeln!(
            out,
            "  total moving mass {total:.3} kg (links, payloads and platforms of all parts)"
        );
    } else {
        let _ = writeln!(
            out,
            "  whole robot: moving mass {:.3} kg (the parts as mounted; each part's own figure above is for its analysis alone), {} actuators [{}]",
            robot.moving_mass(),
            robot.actuated_names().len(),
            robot.actuated_names().join(", ")
        );
    }
    let groups: Vec<String> = robot
        .composition
        .task
        .iter()
        .map(|g| format!("{} [{}]", g.name, g.names.join(", ")))
        .collect();
    let _ = writeln!(
        out,
        "  whole-robot task (agebot eval --part all --x): {}",
        groups.join("; ")
    );
    crate::report::stdout(&out)
}
