//! `agebot compare`: designs side by side along the same scenarios (the paper's §IV question:
//! does the 2SCARA arm beat the standard one on mass, rigidity and gears?).

mod plot;
mod report;
mod results;
mod settings;

use crate::cli::CompareArgs;
use crate::report::Failure;
use agebot_model::comparison::{
    Carrier, PathFigures, Stiffness, Workspace2d, along_scenario, carriers, workspace,
};
use agebot_model::model::{PartId, Robot, TaskAxis, TaskGroup, TaskSource};
use agebot_model::scenario::Scenario;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;

/// Everything measured on one design.
pub struct Design {
    /// The description file, as given.
    pub file: PathBuf,
    pub robot: Robot,
    pub carriers: Vec<Carrier>,
    pub paths: Vec<PathFigures>,
    pub workspace: Workspace2d,
}

/// The files a comparison writes.
pub struct Written {
    pub markdown: PathBuf,
    pub html: PathBuf,
    pub json: PathBuf,
    pub workspace_svg: PathBuf,
    pub workspace_png: PathBuf,
    /// Per scenario, its statics figure (SVG, PNG).
    pub statics: Vec<(PathBuf, PathBuf)>,
}

/// Configurations drawn for each workspace.
const WORKSPACE_DRAWS: usize = 300_000;

pub fn run(args: &CompareArgs) -> Result<(), Failure> {
    let settings = settings::resolve(args)?;
    let robots = settings
        .designs
        .iter()
        .map(|path| crate::input::robot(path, &crate::cli::UrdfChain::default()).map(|l| l.robot))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(file) = &settings.file {
        file.check_group(&robots)?;
    }
    let scenario_files = settings.scenarios.clone().map_err(Failure::Request)?;
    // Each scenario is read once and checked against every design before anything runs.
    let texts = scenario_files
        .iter()
        .map(|path| crate::input::scenario_text(path))
        .collect::<Result<Vec<_>, _>>()?;
    let mut scenarios = Vec::new();
    for robot in &robots {
        let loaded = texts
            .iter()
            .map(|text| crate::input::scenario(text, robot))
            .collect::<Result<Vec<_>, _>>()?;
        scenarios.push(loaded);
    }
    // A scenario's name keys its figures (`statics-NAME.svg`) and its columns: two of one
    // name would overwrite each other's.
    for (k, s) in scenarios[0].iter().enumerate() {
        if let Some(j) = scenarios[0][..k].iter().position(|t| t.name == s.name) {
            return Err(Failure::Request(format!(
                "`{}` and `{}` are both scenario `{}`; their figures and columns would overwrite each other",
                texts[j].shown, texts[k].shown, s.name
            )));
        }
    }
    let payload = settings.payload.clone().map_err(Failure::Request)?;
    let group = settings
        .workspace_group
        .clone()
        .unwrap_or_else(|| default_workspace_group(&robots));
    for robot in &robots {
        let Some(g) = robot.composition.task.iter().find(|g| g.name == group) else {
            return Err(Failure::Request(format!(
                "robot `{}` has no task group `{group}` to measure the workspace of (see --workspace-group)",
                robot.name
            )));
        };
        if !measures_world_xy(robot, g) {
            return Err(Failure::Request(format!(
                "task group `{group}` of robot `{}` has the coordinates [{}]; the workspace figure draws the scenarios' path in the world's x-y plane, so --workspace-group needs a group whose first two coordinates are its frame's x and y in the world (`arm` for the bundled designs)",
                robot.name,
                g.names.join(", ")
            )));
        }
    }
    let stiffness = Stiffness {
        revolute: args.gear_stiffness,
        prismatic: args.axis_stiffness,
    };
    let bar = ProgressBar::new((robots.len() * (scenarios[0].len() + 1)) as u64);
    bar.set_style(
        ProgressStyle::with_template("{msg:>28} [{bar:30}] {pos}/{len} steps, {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    let mut designs = Vec::new();
    for ((robot, file), scenarios) in robots.into_iter().zip(&settings.designs).zip(&scenarios) {
        let mut paths = Vec::new();
        for s in scenarios {
            bar.set_message(format!("{} / {}", robot.name, s.name));
            paths.push(along_scenario(&robot, s, stiffness).map_err(Failure::Rejected)?);
            bar.inc(1);
        }
        bar.set_message(format!("{} / workspace", robot.name));
        let ws = workspace(&robot, &group, WORKSPACE_DRAWS).map_err(Failure::Rejected)?;
        bar.inc(1);
        let names = paths
            .first()
            .map(|p| p.carrier_names.clone())
            .unwrap_or_default();
        let frames: Vec<_> = paths
            .iter()
            .flat_map(|p| p.carrier_frames.clone())
            .collect();
        designs.push(Design {
            file: file.clone(),
            carriers: carriers(&names, &frames),
            robot,
            paths,
            workspace: ws,
        });
    }
    bar.finish_and_clear();
    std::fs::create_dir_all(&args.out)
        .map_err(|e| Failure::Request(format!("cannot create `{}`: {e}", args.out.display())))?;
    let file = |name: &str| args.out.join(name);
    let written = Written {
        markdown: file("comparison.md"),
        html: file("comparison.html"),
        json: file("comparison.json"),
        workspace_svg: file("workspace.svg"),
        workspace_png: file("workspace.png"),
        statics: scenarios[0]
            .iter()
            .map(|s| {
                (
                    file(&format!("statics-{}.svg", s.name)),
                    file(&format!("statics-{}.png", s.name)),
                )
            })
            .collect(),
    };
    let io = |what: &std::path::Path, e: String| {
        Failure::Request(format!("cannot write `{}`: {e}", what.display()))
    };
    let arm_path = arm_path(&scenarios[0], &group);
    plot::workspace(&designs, &arm_path, &written.workspace_svg, false)
        .map_err(|e| io(&written.workspace_svg, e))?;
    plot::workspace(&designs, &arm_path, &written.workspace_png, true)
        .map_err(|e| io(&written.workspace_png, e))?;
    for (k, (svg, png)) in written.statics.iter().enumerate() {
        plot::statics(&designs, k, svg, false).map_err(|e| io(svg, e))?;
        plot::statics(&designs, k, png, true).map_err(|e| io(png, e))?;
    }
    let report = report::Report::new(results::Results::new(
        &designs,
        stiffness,
        &payload,
        args.verdict_threshold,
        &written,
    ));
    std::fs::write(&written.json, report.json_text())
        .map_err(|e| io(&written.json, e.to_string()))?;
    std::fs::write(&written.markdown, report.markdown())
        .map_err(|e| io(&written.markdown, e.to_string()))?;
    std::fs::write(&written.html, report.html()).map_err(|e| io(&written.html, e.to_string()))?;
    let text = if args.json {
        report.json_text()
    } else {
        report.markdown()
    };
    crate::report::stdout(&format!("{text}\n"))
}

/// Whether the group's first two coordinates are its frame's x and y in the world frame: what
/// the workspace figure's path is drawn from. A part's own coordinates are in its base frame,
/// the world's only for a root part (mounted on nothing).
fn measures_world_xy(robot: &Robot, g: &TaskGroup) -> bool {
    let xy = |task: &[agebot_model::model::TaskCoordinate]| {
        matches!(
            task,
            [a, b, ..] if a.axis == TaskAxis::X && b.axis == TaskAxis::Y
        )
    };
    match &g.source {
        TaskSource::Frame { coordinates, .. } => xy(coordinates),
        TaskSource::Part(id) if robot.composition.mount_of(*id).is_some() => false,
        TaskSource::Part(PartId::Serial(i)) => xy(&robot.serial[*i].task),
        TaskSource::Part(PartId::Parallel(i)) => {
            matches!(robot.parallel[*i].motion.coordinate_names(), ["x", "y", ..])
        }
        // A kind of task group a later model adds is not drawn until it is known to be x, y.
        _ => false,
    }
}

/// Without `--workspace-group` (or a comparison file's): the first task group of the first
/// design that every design has (the check that it measures x and y follows).
fn default_workspace_group(robots: &[Robot]) -> String {
    let everywhere = |name: &str| {
        robots
            .iter()
            .all(|r| r.composition.task.iter().any(|g| g.name == name))
    };
    robots
        .first()
        .and_then(|r| {
            r.composition
                .task
                .iter()
                .map(|g| g.name.clone())
                .find(|n| everywhere(n))
        })
        .unwrap_or_default()
}

/// The x–y points of the scenario that moves the workspace's group, for the workspace figure
/// (its first two coordinates: [`measures_world_xy`] checked them).
fn arm_path(scenarios: &[Scenario], group: &str) -> Vec<(f64, f64)> {
    scenarios
        .iter()
        .filter(|s| s.part == group)
        .flat_map(|s| {
            s.path
                .samples(s.sample_rate)
                .step_by(20)
                .map(|p| (p.x[0], p.x[1]))
                .collect::<Vec<_>>()
        })
        .collect()
}
