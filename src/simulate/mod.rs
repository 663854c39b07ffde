//! `agebot simulate`: static against total actuator forces along scenarios (paper Figs. 4–5).

mod csv_table;
pub(crate) mod plot;
mod summary_report;
mod tracking;
mod tracking_plot;

use crate::backends::{parallel_backend, serial_backend};
use crate::cli::SimulateArgs;
use crate::report::Failure;
use agebot_model::model::Robot;
use agebot_model::scenario::Scenario;
use agebot_model::simulation::{
    Simulation, Tracking, TrackingOptions, simulate_parallel, simulate_serial, simulate_whole,
    summarize,
};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};

/// The files written for one scenario.
pub struct Written {
    pub csv: PathBuf,
    pub svg: PathBuf,
    pub png: PathBuf,
    pub markdown: PathBuf,
    pub json: PathBuf,
    /// With `--controller`: the tracking-error figure, SVG and PNG.
    pub tracking: Option<(PathBuf, PathBuf)>,
}

impl Written {
    fn new(out: &Path, scenario: &str, tracking: bool) -> Self {
        let file = |suffix: &str| out.join(format!("{scenario}{suffix}"));
        Self {
            csv: file(".csv"),
            svg: file(".svg"),
            png: file(".png"),
            markdown: file("-summary.md"),
            json: file("-summary.json"),
            tracking: tracking.then(|| (file("-tracking.svg"), file("-tracking.png"))),
        }
    }
}

pub fn run(args: &SimulateArgs) -> Result<(), Failure> {
    let crate::input::LoadedRobot { robot, source } =
        crate::input::robot(&args.file, &crate::cli::UrdfChain::default())?;
    // Check every scenario before the first one runs: a typo in the last file should not cost
    // the time of the others.
    let scenarios = args
        .scenarios
        .iter()
        .map(|path| crate::input::scenario(&crate::input::scenario_text(path)?, &robot))
        .collect::<Result<Vec<_>, _>>()?;
    // The output files are named after the scenario: two of one name would overwrite.
    for (i, s) in scenarios.iter().enumerate() {
        if let Some(j) = scenarios[..i].iter().position(|t| t.name == s.name) {
            return Err(Failure::Request(format!(
                "`{}` and `{}` are both scenario `{}`; their output files would overwrite each other",
                args.scenarios[j].display(),
                args.scenarios[i].display(),
                s.name
            )));
        }
    }
    // With a controller, every scenario's part and options are checked before the first runs
    // too (the whole robot is refused).
    let options = scenarios
        .iter()
        .map(|s| {
            let actuators = match args.controller {
                Some(_) => tracking::actuators(&robot, s)?,
                None => Vec::new(),
            };
            if args.controller.is_some() {
                tracking::check_size(s, args.hold)?;
            }
            tracking::options(args, &actuators)
        })
        .collect::<Result<Vec<_>, _>>()?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| Failure::Request(format!("cannot create `{}`: {e}", args.out.display())))?;
    let mut reports = Vec::new();
    for (scenario, options) in scenarios.iter().zip(&options) {
        let simulation = simulate(&robot, &source, scenario, args)?;
        let tracked = match options {
            Some(options) => Some(track(&robot, &source, scenario, args, options)?),
            None => None,
        };
        let summary = summarize(&simulation);
        let written = Written::new(&args.out, &scenario.name, tracked.is_some());
        let io = |what: &Path, e: String| {
            Failure::Request(format!("cannot write `{}`: {e}", what.display()))
        };
        csv_table::write(&simulation, tracked.as_ref(), &written.csv)
            .map_err(|e| io(&written.csv, e))?;
        plot::write_svg(&simulation, &written.svg).map_err(|e| io(&written.svg, e))?;
        plot::write_png(&simulation, &written.png).map_err(|e| io(&written.png, e))?;
        if let (Some(t), Some((svg, png))) = (&tracked, &written.tracking) {
            tracking_plot::write_svg(&simulation, t, svg).map_err(|e| io(svg, e))?;
            tracking_plot::write_png(&simulation, t, png).map_err(|e| io(png, e))?;
        }
        let report = summary_report::Report::new(
            scenario,
            &simulation,
            &summary,
            args.threshold,
            &written,
            tracked.as_ref(),
        );
        std::fs::write(&written.markdown, report.markdown())
            .map_err(|e| io(&written.markdown, e.to_string()))?;
        std::fs::write(&written.json, report.json_text())
            .map_err(|e| io(&written.json, e.to_string()))?;
        if !args.json {
            crate::report::stdout(&format!("{}\n", report.markdown()))?;
        }
        reports.push(report.json());
    }
    if args.json {
        let text = serde_json::to_string(&reports)
            .map_err(|e| Failure::Request(format!("cannot print the summary: {e}")))?;
        crate::report::stdout(&format!("{text}\n"))?;
    }
    Ok(())
}

fn simulate(
    robot: &Robot,
    source: &crate::input::Text,
    scenario: &Scenario,
    args: &SimulateArgs,
) -> Result<Simulation, Failure> {
    let bar = ProgressBar::new(scenario.sample_count() as u64);
    bar.set_style(
        ProgressStyle::with_template("{msg:>12} [{bar:40}] {pos}/{len} samples, {eta} left")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_message(scenario.name.clone());
    // indicatif redraws at most 20 times a second, so a position per sample costs little.
    let mut progress = |done: usize, _total: usize| bar.set_position(done as u64);
    let result = if let Some(part) = robot.serial_part(&scenario.part) {
        let mut backend = serial_backend(part, args.backend, source)?;
        simulate_serial(part, backend.as_mut(), scenario, &mut progress)
    } else if let Some(part) = robot.parallel_part(&scenario.part) {
        let mut backend = parallel_backend(part, args.backend, source)?;
        simulate_parallel(part, backend.as_mut(), scenario, &mut progress)
    } else if robot
        .composition
        .task
        .iter()
        .any(|g| g.name == scenario.part)
    {
        // A task group of the whole robot: the interpreter, every part riding its mount.
        if args.backend == crate::cli::Backend::Generated {
            bar.finish_and_clear();
            return Err(Failure::Request(format!(
                "scenario `{}` moves task group `{}` of the whole robot, which the interpreter \
                 evaluates (generated code is per part); use --backend interpreted",
                scenario.name, scenario.part
            )));
        }
        simulate_whole(robot, scenario, &mut progress)
    } else {
        // Scenario::from_path checked the part.
        return Err(Failure::Request(format!(
            "robot has no part `{}`",
            scenario.part
        )));
    };
    bar.finish_and_clear();
    result.map_err(|e| Failure::Rejected(format!("error: {e}")))
}

/// The torque-driven run of one scenario, with its progress bar.
fn track(
    robot: &Robot,
    source: &crate::input::Text,
    scenario: &Scenario,
    args: &SimulateArgs,
    options: &TrackingOptions,
) -> Result<Tracking, Failure> {
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("{msg:>12} [{bar:40}] {pos}/{len} samples, {eta} left")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_message(format!("{} (torque)", scenario.name));
    let mut progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    };
    let result = tracking::run(
        robot,
        source,
        scenario,
        args.backend,
        options,
        &mut progress,
    );
    bar.finish_and_clear();
    result
}
