//! Command-line arguments.

use crate::vector_arg::Values;
use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

/// Kineto-static models of serio-parallel robot manipulators, from YAML descriptions.
///
/// Units: SI throughout (m, rad, kg, N, N m); angles in radians. Frames: every vector and
/// matrix is expressed in the part's base frame. See docs/robot-format.md and docs/eval-json.md.
#[derive(Debug, Parser)]
#[command(name = "agebot", version, about, long_about = None, arg_required_else_help = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a robot description and summarise it (parts, joints, DoF, moving mass).
    ///
    /// Exit status 0 when valid, 1 with every error found on stderr when not.
    Check(CheckArgs),
    /// Evaluate the models of one part at one configuration.
    ///
    /// Serial part: give the joint coordinates with --q (or task coordinates with --x to run
    /// the IGM first). Parallel part: give the platform coordinates with --x (IGM, IIGM,
    /// statics), or the actuator positions with --q (DGM from --seed, and every assembly
    /// mode). With --json, stdout holds exactly one JSON object (docs/eval-json.md).
    Eval(Box<EvalArgs>),
    /// Print the generated Rust code of a description's parts, formatted, to vendor into a
    /// controller crate (the same code `#[derive(Robot)]` generates).
    Codegen(CodegenArgs),
    /// Simulate scenarios: static against total (static + dynamic) actuator forces along a
    /// motion, as the paper's Figs. 4–5.
    ///
    /// For each scenario (docs/scenario-format.md) writes into --out: SCENARIO.csv (one row
    /// per sample: time, task coordinates, actuator positions, static and total forces),
    /// SCENARIO.svg and SCENARIO.png (one panel per actuator, total solid, static dashed),
    /// SCENARIO-summary.md and SCENARIO-summary.json (per actuator the peak static, peak total
    /// and peak dynamic force, and the dynamic share). The summary table is printed too.
    ///
    /// With --controller the part is driven by actuator forces instead: the controller tracks
    /// the motion, the forward dynamics (RK4) gives the motion that results, and the CSV adds
    /// the tracking error and the applied forces, a figure SCENARIO-tracking.svg/.png the
    /// error, the summary its peak, RMS and final value.
    Simulate(SimulateArgs),
    /// Print a part as URDF, to look at it in the tools that read URDF (RViz, Pinocchio, ...).
    ///
    /// A serial part is its DH chain with every link's mass properties; a parallel part is
    /// the spanning tree of its loops (chains from the base, the platform on virtual joints
    /// realising its coordinates), the loop closures listed in a comment.
    Urdf(UrdfArgs),
    /// Compare designs along the same scenarios: the paper's §IV question (does the 2SCARA
    /// arm beat the standard one on mass, rigidity and gears?).
    ///
    /// For each design, the whole robot (every part mounted on its parent, docs/robot-format.md
    /// "Composition") runs every scenario with the exact hybrid statics: per actuator the peak
    /// and RMS static force, which body carries its drive, the task Jacobian's condition
    /// number, the flange's smallest translational stiffness from stated gear stiffnesses, and
    /// the reachable workspace in the x-y plane. Writes into --out: comparison.md,
    /// comparison.html, comparison.json, workspace.svg/.png, statics-SCENARIO.svg/.png, and
    /// prints the Markdown (or, with --json, the JSON).
    Compare(CompareArgs),
    /// Print a URDF's arm as a robot description (YAML): one serial part with URDF-style joints
    /// (`convention: urdf`), from the base link to the tip link.
    ///
    /// Fixed joints fold into the next joint's origin (after the last moving joint: into the
    /// `tool` frame, the tip link's frame); links fixed to a moving link or hanging off the
    /// chain (fingers, sensors, a gripper beyond the tip) fold into its mass properties, their
    /// joints locked at zero; meshes are ignored; gravity is [0, 0, -9.81] in the root link's
    /// frame (ROS: z up). The commands that read a description also take a `.urdf` file
    /// directly (with --base/--tip). See docs/robot-format.md "URDF import".
    Import(ImportArgs),
    /// Sweep a design's parameters: every design of a sweep file (docs/sweep-format.md) runs
    /// its scenarios on the whole robot, with the figures of `compare` as objectives.
    ///
    /// Writes into --out: designs.csv (one row per design: parameters, status, objectives,
    /// constraint margins, the reason a design failed), pareto.csv (the feasible designs no
    /// other feasible design dominates), summary.md and .html, front.svg/.png (the first two
    /// objectives), scatter.svg/.png (objectives against parameters), pareto/design-N.yaml
    /// (each Pareto design's description) and journal.jsonl (for --resume). Designs run in
    /// parallel, with a progress bar.
    Sweep(SweepArgs),
    /// Refine a sweep's best designs: Nelder-Mead on the weighted sum of the sweep file's
    /// `optimise:` section (docs/sweep-format.md, "Optimising"), infeasible designs rejected,
    /// parameters kept in their ranges.
    ///
    /// Starts from the best feasible designs of the sweep that ran in --out (its designs.csv),
    /// or from the base description. Writes into --out: optimised.yaml (the best feasible
    /// design; `check`, `eval`, `compare` read it), optimised.csv (each start and its optimum:
    /// parameters, objectives, margins, weighted sum) and optimised.md.
    Optimise(OptimiseArgs),
}

/// Which chain of a URDF file to import (the commands that read a description take a `.urdf`
/// file too; these flags are refused for a YAML file).
#[derive(Debug, Args, Default, Clone)]
pub struct UrdfChain {
    /// For a URDF file: the link the imported chain starts at (default: the root link); its
    /// pose in the root link at zero of the joints above it becomes the part's `base:` frame.
    #[arg(long, value_name = "LINK")]
    pub base: Option<String>,
    /// For a URDF file: the link the imported chain ends at, the tool frame (default: the end
    /// of the only chain of moving joints; with several, the error lists them).
    #[arg(long, value_name = "LINK")]
    pub tip: Option<String>,
    /// For a URDF file: gravity in the root link's frame, m/s² (default 0,0,-9.81: URDF
    /// states none, and ROS has z up).
    #[arg(long, allow_hyphen_values = true, value_name = "GX,GY,GZ")]
    pub gravity: Option<Values>,
}

impl UrdfChain {
    /// The first flag given (`--base` or `--tip`), for the message that refuses it on YAML.
    pub fn flag(&self) -> Option<&'static str> {
        if self.base.is_some() {
            Some("--base")
        } else if self.tip.is_some() {
            Some("--tip")
        } else if self.gravity.is_some() {
            Some("--gravity")
        } else {
            None
        }
    }
}

#[derive(Debug, Args)]
pub struct ImportArgs {
    /// The URDF file (`-` reads standard input).
    pub file: PathBuf,
    #[command(flatten)]
    pub chain: UrdfChain,
    /// The name of the serial part (default `arm`).
    #[arg(long, value_name = "PART")]
    pub name: Option<String>,
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The sweep file (YAML, docs/sweep-format.md).
    pub file: PathBuf,
    /// The directory the results are written to (created if missing).
    #[arg(long, default_value = "agebot-out/sweep")]
    pub out: PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Go on with an interrupted sweep: the designs in --out's journal.jsonl are not run
    /// again (refused if the sweep file, its robot or a scenario changed since).
    #[arg(long)]
    pub resume: bool,
}

#[derive(Debug, Args)]
pub struct OptimiseArgs {
    /// The sweep file, with an `optimise:` section (YAML, docs/sweep-format.md).
    pub file: PathBuf,
    /// The directory to start from (its designs.csv, if a sweep ran there) and write to.
    #[arg(long, default_value = "agebot-out/sweep")]
    pub out: PathBuf,
    /// Worker threads, one start each (default: one per core).
    #[arg(long)]
    pub jobs: Option<usize>,
}

#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Two or more robot descriptions (YAML); the claims compare the second with the first.
    /// Without them, --comparison's designs.
    #[arg(required_unless_present = "comparison", num_args = 2..)]
    pub designs: Vec<PathBuf>,
    /// A comparison file (docs/comparison-format.md) stating the designs, the scenarios, the
    /// payload and the workspace's task group; flags given as well override it. Without it
    /// (and without --scenario), the file of `comparisons/*.yaml` that names the given designs
    /// (`comparisons/agebot-2scara.yaml` for the bundled AGEBOT pair, `comparisons/deltas.yaml`
    /// for the bundled Deltas).
    #[arg(long, value_name = "FILE")]
    pub comparison: Option<PathBuf>,
    /// The scenarios to run on every design (each names a task group of every design).
    /// Default: the comparison file's.
    #[arg(long, num_args = 1..)]
    pub scenario: Vec<PathBuf>,
    /// The directory the report is written to (created if missing).
    #[arg(long, default_value = "agebot-out/compare")]
    pub out: PathBuf,
    /// The payload for the payload-to-moving-mass ratio, kg. Default: the comparison file's.
    #[arg(long, value_parser = parse_positive)]
    pub payload: Option<f64>,
    /// The torsional stiffness of every rotary gear, N m/rad.
    #[arg(long, default_value_t = 1e5, value_parser = parse_positive)]
    pub gear_stiffness: f64,
    /// The stiffness of every linear axis, N/m.
    #[arg(long, default_value_t = 1e8, value_parser = parse_positive)]
    pub axis_stiffness: f64,
    /// The task group whose frame's workspace is measured; its first two coordinates must be
    /// its frame's x and y in the world (the figure draws the scenarios' path in that plane).
    /// Default: the comparison file's, else the first task group of the first design that
    /// every design has.
    #[arg(long)]
    pub workspace_group: Option<String>,
    /// The smallest relative difference that decides a claim, as a fraction of the larger of
    /// the two values: closer than this, the verdict is "no difference". The default, 1 %,
    /// is far above numerical error (1e-10 between designs of the same kinematics) and below
    /// the differences that matter in a design choice.
    #[arg(long, default_value_t = 0.01, value_parser = parse_share)]
    pub verdict_threshold: f64,
    /// Print the report as JSON on stdout instead of Markdown.
    #[arg(long)]
    pub json: bool,
}

fn parse_positive(text: &str) -> Result<f64, String> {
    let v: f64 = text.parse().map_err(|e| format!("{e}"))?;
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err("a positive, finite number".into())
    }
}

#[derive(Debug, Args)]
pub struct UrdfArgs {
    /// The robot description (YAML or URDF; `-` reads standard input).
    pub file: PathBuf,
    #[command(flatten)]
    pub chain: UrdfChain,
    /// The part to export (default: the only part, when there is one).
    #[arg(long)]
    pub part: Option<String>,
}

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// The robot description (YAML; `-` reads standard input).
    pub file: PathBuf,
    /// One or more scenario files (YAML), e.g. scenarios/agebot-arm.yaml.
    #[arg(required = true)]
    pub scenarios: Vec<PathBuf>,
    /// The directory the results are written to (created if missing).
    #[arg(long, default_value = "agebot-out")]
    pub out: PathBuf,
    /// The implementation that computes the numbers.
    #[arg(long, value_enum, default_value_t = Backend::Interpreted)]
    pub backend: Backend,
    /// The largest dynamic share (|total - static| / peak |static|) that counts as negligible,
    /// as a fraction.
    #[arg(long, default_value_t = 0.1, value_parser = parse_share)]
    pub threshold: f64,
    /// Print the summaries as one JSON array on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Drive the part by actuator forces instead of prescribing its motion: the controller
    /// tracks the scenario's motion and the forward dynamics, integrated by fixed-step RK4,
    /// gives the motion that results. computed-torque: tau = M(q) (qdd_ref + Kd e_d + Kp e) +
    /// h(q, qd), Kp = w², Kd = 2 zeta w; pd-gravity: tau = Kp e + Kd e_d + g(q) with Kp, Kd
    /// those times each actuator's M_ii at the start. Adds the tracking error and the applied
    /// forces to the CSV, a tracking-error figure (SCENARIO-tracking.svg/.png) and the peak,
    /// RMS and final error to the summary. Serial and parallel parts (parallel: interpreted
    /// backend); not the whole robot.
    #[arg(long, value_enum)]
    pub controller: Option<ControllerArg>,
    /// The controller's natural frequency w, rad/s, the same for every actuator.
    #[arg(long, default_value_t = 10.0, value_parser = parse_positive, requires = "controller")]
    pub frequency: f64,
    /// The controller's damping ratio zeta (1: critically damped), the same for every actuator.
    #[arg(long, default_value_t = 1.0, value_parser = parse_positive, requires = "controller")]
    pub damping: f64,
    /// The largest RK4 step, s. The default, 1 ms, keeps RK4's error per step, about
    /// (h w)^5 / 120 of the error for the closed loop's frequency w, near 1e-12 at the default
    /// w = 10 rad/s, and the step well inside RK4's stability limit (h w < 2.78); steps also
    /// end on every sample and every switch of the path's profile.
    #[arg(long, default_value_t = 1e-3, value_parser = parse_step, requires = "controller")]
    pub step: f64,
    /// The tracking error at t = 0, e = q_ref - q, in the actuators' units (m or rad; angles
    /// may carry `deg`): one value for every actuator, or one per actuator. Default 0.
    #[arg(long, allow_hyphen_values = true, requires = "controller")]
    pub initial_error: Option<crate::vector_arg::Values>,
    /// Go on for this long after the motion ends, s, with the reference at rest on the last
    /// point (a set point), so that the error's decay is visible.
    #[arg(long, default_value_t = 0.0, value_parser = parse_hold, requires = "controller")]
    pub hold: f64,
}

/// The control laws of `agebot simulate --controller`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ControllerArg {
    /// tau = M(q) (qdd_ref + Kd e_d + Kp e) + h(q, qd).
    ComputedTorque,
    /// tau = Kp e + Kd e_d + g(q).
    PdGravity,
}

fn parse_step(text: &str) -> Result<f64, String> {
    let v: f64 = text.parse().map_err(|e| format!("{e}"))?;
    if v.is_finite() && (1e-6..=0.1).contains(&v) {
        Ok(v)
    } else {
        Err("the step is in seconds, from 1e-6 to 0.1".into())
    }
}

fn parse_hold(text: &str) -> Result<f64, String> {
    let v: f64 = text.parse().map_err(|e| format!("{e}"))?;
    if v.is_finite() && (0.0..=3600.0).contains(&v) {
        Ok(v)
    } else {
        Err("the hold is in seconds, from 0 to 3600".into())
    }
}

fn parse_share(text: &str) -> Result<f64, String> {
    let v: f64 = text.parse().map_err(|e| format!("{e}"))?;
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err("the threshold is a fraction >= 0, e.g. 0.1 for 10 %".into())
    }
}

#[derive(Debug, Args)]
pub struct CodegenArgs {
    /// The robot description (YAML or URDF; `-` reads standard input).
    pub file: PathBuf,
    #[command(flatten)]
    pub chain: UrdfChain,
    /// The part to generate (default: every part).
    #[arg(long)]
    pub part: Option<String>,
    /// Code for a `#![no_std]` controller crate: no heap, maths through `libm`. It calls the
    /// `agebot-rt` crate (add it to the controller's dependencies) instead of `agebot-model`,
    /// and leaves out the `SerialBackend`/`ParallelBackend` adapters (they need `Vec`). The
    /// same as `#[robot(..., no_std)]`.
    #[arg(long)]
    pub no_std: bool,
}

#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The robot description (YAML or URDF; `-` reads standard input).
    pub file: PathBuf,
    #[command(flatten)]
    pub chain: UrdfChain,
}

/// Which implementation computes the numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Backend {
    /// The runtime interpreter of the YAML (the reference).
    Interpreted,
    /// The code generated at build time for the files of `robots/` (refused for any other
    /// file, or a file edited since the build).
    Generated,
}

/// The elbow branch of a closed-form IGM.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Elbow {
    /// sin(theta2) >= 0.
    Positive,
    /// sin(theta2) < 0.
    Negative,
}

#[derive(Debug, Args)]
pub struct EvalArgs {
    /// The robot description (YAML or URDF; `-` reads standard input).
    pub file: PathBuf,
    #[command(flatten)]
    pub chain: UrdfChain,
    /// The part to evaluate (default: the only part, when there is one), or `all` for the
    /// whole robot: its task (--x: every task group's coordinates in turn) or actuators (--q),
    /// with the exact hybrid statics of every part mounted on its parent.
    #[arg(long)]
    pub part: Option<String>,
    /// The implementation that computes the numbers.
    #[arg(long, value_enum, default_value_t = Backend::Interpreted)]
    pub backend: Backend,
    /// Joint coordinates, comma-separated (rad for revolute, m for prismatic joints); an angle
    /// may carry its unit as in a description (`90deg`, `90°`, `1.57rad`).
    #[arg(long, allow_hyphen_values = true, value_name = "V,V,...")]
    pub q: Option<Values>,
    /// Joint velocities (default zeros).
    #[arg(long, allow_hyphen_values = true, value_name = "V,V,...")]
    pub qd: Option<Values>,
    /// Joint accelerations (default zeros).
    #[arg(long, allow_hyphen_values = true, value_name = "V,V,...")]
    pub qdd: Option<Values>,
    /// Task or platform coordinates: runs the IGM, then the IIGM for --xd/--xdd.
    #[arg(long, allow_hyphen_values = true, value_name = "V,V,...", conflicts_with_all = ["q", "qd", "qdd"])]
    pub x: Option<Values>,
    /// Task or platform velocities (default zeros): with --x, or with --q for a parallel part.
    #[arg(long, allow_hyphen_values = true, value_name = "V,V,...")]
    pub xd: Option<Values>,
    /// Task or platform accelerations (default zeros), like --xd.
    #[arg(long, allow_hyphen_values = true, value_name = "V,V,...")]
    pub xdd: Option<Values>,
    /// The elbow branch of a serial part's closed-form IGM (default: the description's), with --x;
    /// refused for a numeric IGM (give --seed instead).
    #[arg(long, value_enum, requires = "x")]
    pub elbow: Option<Elbow>,
    /// The start of a numeric solver: joint coordinates for a serial part's numeric IGM (with
    /// --x), platform coordinates for a parallel part's DGM (with --q; default its home pose).
    #[arg(long, allow_hyphen_values = true, value_name = "V,V,...")]
    pub seed: Option<Values>,
    /// With --x on a serial part: every distinct IGM solution (closed form: each elbow branch;
    /// numeric: a deterministic multi-start, distinct modulo 2 pi), each checked by the DGM,
    /// nearest --seed (or q = 0) first; adds `solutions`.
    #[arg(long, requires = "x")]
    pub all_solutions: bool,
    /// A wrench [f_x, f_y, f_z, m_x, m_y, m_z] (N, N m) exerted by the flange, in the base
    /// frame; adds `joint_forces` = J^T F.
    #[arg(long, allow_hyphen_values = true, value_name = "F,F,F,M,M,M")]
    pub wrench: Option<Values>,
    /// Joint forces/torques (N for prismatic, N m for revolute joints) of a serial part, or
    /// actuator forces/torques of a parallel part; adds `forward_dynamics`, the joint (actuator)
    /// accelerations they produce at `q`, `qd` (parallel: `x`, `xd`, with
    /// `forward_dynamics_xdd`, the platform's); not yet for --part all.
    #[arg(long, allow_hyphen_values = true, value_name = "V,V,...")]
    pub tau: Option<Values>,
    /// Print one JSON object on stdout instead of a readable report.
    #[arg(long)]
    pub json: bool,
}
