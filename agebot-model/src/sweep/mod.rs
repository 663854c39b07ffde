//! Design sweeps: a base robot, parameters varied over a grid or a Latin hypercube, and for
//! every design the figures of `agebot compare` as objectives, with constraints on them
//! (docs/sweep-format.md).
//!
//! A design is the base description with the parameters (and the numbers tied to them)
//! written in, validated like any robot file; it runs the sweep's scenarios on the whole robot
//! ([`crate::comparison::along_scenario`], the exact hybrid statics and the whole robot's
//! inverse dynamics), and its objectives are read off those figures. A design that is invalid,
//! leaves the workspace or meets a singularity is an outcome with its reason, never an abort.

mod desc;
mod objectives;
mod optimise;
mod pareto;
mod path;
pub mod rows;
mod sampler;

pub use desc::{
    ConstraintDesc, Goal, ObjectiveDesc, ParameterDesc, SamplerDesc, SamplerMethod, SweepDesc,
    TiedDesc,
};
pub use objectives::{OBJECTIVES, Objective};
pub use optimise::{
    MAX_ITERATIONS, MAX_STARTS, Optimise, OptimiseDesc, TermDesc, bounds, from_bounded, to_bounded,
};
pub use pareto::{dominates, front};
pub use path::ParamPath;
pub use rows::status;
pub use sampler::{Values, grid, latin_hypercube};

use crate::comparison::{Stiffness, along_scenario};
use crate::description::{self, LoadError, Spanned};
use crate::diagnostics::{Diagnostic, Diagnostics, at};
use crate::model::Robot;
use crate::scenario::Scenario;
use std::path::{Path, PathBuf};

/// The most designs a sweep may have (a grid's product or a sampler's count): a typo in
/// `steps` must not fill the memory.
pub const MAX_DESIGNS: usize = 1_000_000;

/// One varied parameter, checked.
#[derive(Clone, Debug)]
pub struct Parameter {
    /// The column name.
    pub name: String,
    /// Where it goes.
    pub path: ParamPath,
    /// Its values or interval.
    pub values: Values,
    /// `(path, per_unit, plus)`: numbers set to `per_unit * value + plus`.
    pub tied: Vec<(ParamPath, f64, f64)>,
}

/// An objective to report, with its goal.
#[derive(Clone, Debug)]
pub struct NamedObjective {
    /// As written.
    pub name: String,
    /// Which figure.
    pub objective: Objective,
    /// Smaller or larger is better.
    pub goal: Goal,
}

/// A bound on an objective.
#[derive(Clone, Debug)]
pub struct Constraint {
    /// The bounded objective's name, as written.
    pub name: String,
    /// Which figure.
    pub objective: Objective,
    /// The smallest value allowed.
    pub min: Option<f64>,
    /// The largest value allowed.
    pub max: Option<f64>,
}

/// A checked sweep.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// The base robot file, resolved against the sweep file's directory.
    pub robot_file: PathBuf,
    /// The base robot's text, read as a tree.
    pub tree: serde_json::Value,
    /// The scenario files and their texts.
    pub scenarios: Vec<(PathBuf, String)>,
    /// The payload of `payload_ratio`, kg.
    pub payload: f64,
    /// The parameters.
    pub parameters: Vec<Parameter>,
    /// The objectives.
    pub objectives: Vec<NamedObjective>,
    /// The constraints.
    pub constraints: Vec<Constraint>,
    /// The designs' parameter values, in order.
    pub designs: Vec<Vec<f64>>,
    /// The `optimise:` section, if the file has one (`agebot optimise`).
    pub optimise: Option<Optimise>,
}

/// What one design gave.
///
/// Exhaustive on purpose: a design was evaluated or it failed, and a row of `designs.csv` is
/// written for either.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Evaluated: the objectives (in the sweep's order), and per constraint its margin
    /// (how far inside the bound: `max - value` or `value - min`, the smaller of the two;
    /// negative when violated).
    Evaluated {
        /// The objectives' values.
        objectives: Vec<f64>,
        /// The constraints' margins.
        margins: Vec<f64>,
    },
    /// Not evaluated: why (an invalid description, a motion out of reach, a singularity).
    Failed(String),
}

impl Outcome {
    /// Evaluated with every constraint met.
    #[must_use]
    pub fn feasible(&self) -> bool {
        matches!(self, Self::Evaluated { margins, .. } if margins.iter().all(|m| *m >= 0.0))
    }
}

impl Sweep {
    /// Reads and checks a sweep file, its robot and its scenarios.
    ///
    /// # Errors
    /// [`LoadError`] of the sweep file (every problem, located), or of the robot or a
    /// scenario it names.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, LoadError> {
        let path = path.as_ref();
        let (shown, text) = description::read_source(path, "sweep file")?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Self::from_str(&shown, &text, &dir)
    }

    /// Parses and checks a sweep; relative files are resolved against `dir`.
    ///
    /// # Errors
    /// As [`Sweep::from_path`].
    pub fn from_str(source_name: &str, text: &str, dir: &Path) -> Result<Self, LoadError> {
        let invalid = |diagnostics| LoadError::Invalid {
            kind: "sweep",
            source_name: source_name.to_string(),
            source_text: text.to_string(),
            diagnostics,
        };
        let d: SweepDesc = description::parse_yaml(
            text,
            "a sweep file needs `robot:`, `scenarios:`, `parameters:` and `objectives:`, see docs/sweep-format.md",
        )
        .map_err(|d| invalid(vec![d]))?;
        let robot_file = dir.join(&d.robot.value);
        let robot = Robot::from_path(&robot_file)?;
        let (_, robot_text) = description::read_source(&robot_file, "robot file")?;
        // YAML 1.2 booleans only: a task axis `y` is a string, as the typed loader reads it,
        // not YAML 1.1's `true`. The file was just read by the loader, within its budgets.
        let options = serde_saphyr::options! { strict_booleans: true };
        let tree: serde_json::Value = serde_saphyr::from_str_with_options(&robot_text, options)
            .map_err(|e| {
                invalid(vec![
                    Diagnostic::new(
                        "robot",
                        format!("cannot read `{}` as a tree: {e}", robot_file.display()),
                    )
                    .at(at(&d.robot)),
                ])
            })?;
        let mut scenarios = Vec::new();
        for s in &d.scenarios.value {
            let file = dir.join(&s.value);
            let (_, scenario_text) = description::read_source(&file, "scenario file")?;
            Scenario::from_str(&file.display().to_string(), &scenario_text, &robot)?;
            scenarios.push((file, scenario_text));
        }
        let mut cx = Diagnostics::default();
        if scenarios.is_empty() {
            cx.push(
                Diagnostic::new("scenarios", "a sweep runs at least one scenario")
                    .at(at(&d.scenarios))
                    .help("list scenario files, e.g. `scenarios: [../scenarios/agebot-arm.yaml]`"),
            );
        }
        let payload = d.payload.as_ref().map_or(5.0, |p| p.value);
        if !(payload.is_finite() && payload > 0.0) {
            cx.push(
                Diagnostic::new(
                    "payload",
                    format!("the payload {payload} kg is not positive"),
                )
                .at(d.payload.as_ref().and_then(at)),
            );
        }
        let method = d
            .sampler
            .as_ref()
            .map_or(SamplerMethod::Grid, |s| s.method.value);
        let parameters = parameters(&mut cx, &d, &tree, method);
        let objectives = objectives(&mut cx, &d, &robot);
        let constraints = constraints(&mut cx, &d, &robot);
        let optimise = d
            .optimise
            .as_ref()
            .and_then(|o| optimise::check(&mut cx, o, &objectives, &parameters));
        if !cx.is_empty() {
            return Err(invalid(cx.into_sorted()));
        }
        let designs = match designs(&mut cx, &d, &parameters) {
            Some(designs) if cx.is_empty() => designs,
            _ => return Err(invalid(cx.into_sorted())),
        };
        Ok(Self {
            robot_file,
            tree,
            scenarios,
            payload,
            parameters,
            objectives,
            constraints,
            designs,
            optimise,
        })
    }

    /// The description of design `values` (the base with the parameters written in), as text
    /// that [`Robot::from_str`] reads (JSON, which is YAML).
    ///
    /// # Errors
    /// A parameter path that does not resolve in the base (checked when the sweep was loaded,
    /// so only for a base edited since).
    pub fn design_text(&self, values: &[f64]) -> Result<String, String> {
        let mut tree = self.tree.clone();
        for (p, v) in self.parameters.iter().zip(values) {
            p.path.set(&mut tree, *v)?;
            for (path, per_unit, plus) in &p.tied {
                path.set(&mut tree, per_unit * v + plus)?;
            }
        }
        serde_json::to_string_pretty(&tree).map_err(|e| e.to_string())
    }

    /// Evaluates design `values`: loads it, runs the scenarios, reads the objectives and the
    /// constraints' margins.
    #[must_use]
    pub fn evaluate(&self, values: &[f64]) -> Outcome {
        match self.try_evaluate(values) {
            Ok(o) => o,
            Err(reason) => Outcome::Failed(reason),
        }
    }

    fn try_evaluate(&self, values: &[f64]) -> Result<Outcome, String> {
        let text = self.design_text(values)?;
        let robot = Robot::from_str("design", &text).map_err(|e| first_line(&e.to_string()))?;
        let mut paths = Vec::new();
        for (file, scenario_text) in &self.scenarios {
            let s = Scenario::from_str(&file.display().to_string(), scenario_text, &robot)
                .map_err(|e| first_line(&e.to_string()))?;
            paths.push(along_scenario(&robot, &s, Stiffness::default())?);
        }
        let value = |o: &Objective| o.value(&robot, self.payload, &paths);
        let objectives = self
            .objectives
            .iter()
            .map(|o| value(&o.objective))
            .collect::<Result<Vec<_>, _>>()?;
        let margins = self
            .constraints
            .iter()
            .map(|c| {
                let v = value(&c.objective)?;
                let above = c.min.map_or(f64::INFINITY, |m| v - m);
                let below = c.max.map_or(f64::INFINITY, |m| m - v);
                Ok(above.min(below))
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(Outcome::Evaluated {
            objectives,
            margins,
        })
    }

    /// The objectives of `outcome` as quantities to minimise (maximised ones negated), for
    /// [`front`].
    #[must_use]
    pub fn minimised(&self, objectives: &[f64]) -> Vec<f64> {
        self.objectives
            .iter()
            .zip(objectives)
            .map(|(o, v)| if o.goal == Goal::Max { -v } else { *v })
            .collect()
    }
}

fn first_line(message: &str) -> String {
    message.lines().next().unwrap_or(message).to_string()
}

/// Rules: at least one parameter; each names a number of the base description (a path that
/// resolves); gives `values` or `range` (with `steps` for a grid), not both; a range is
/// `[from, to]` with from < to; a random sampler needs ranges; tied paths resolve too.
fn parameters(
    cx: &mut Diagnostics,
    d: &SweepDesc,
    tree: &serde_json::Value,
    method: SamplerMethod,
) -> Vec<Parameter> {
    if d.parameters.value.is_empty() {
        cx.push(
            Diagnostic::new("parameters", "a sweep varies at least one parameter")
                .at(at(&d.parameters)),
        );
    }
    let mut out = Vec::new();
    for (i, p) in d.parameters.value.iter().enumerate() {
        let ppath = format!("parameters[{i}]");
        let before = cx.len();
        let path = resolve(cx, &format!("{ppath}.path"), &p.path, tree);
        let values = match (&p.values, &p.range, method) {
            (Some(v), None, SamplerMethod::Grid) => {
                if v.value.is_empty() || v.value.iter().any(|x| !x.is_finite()) {
                    cx.push(
                        Diagnostic::new(format!("{ppath}.values"), "`values` needs finite numbers")
                            .at(at(v)),
                    );
                }
                Values::List(v.value.clone())
            }
            (None, Some(r), _) => {
                let ok = r.value.len() == 2
                    && r.value.iter().all(|x| x.is_finite())
                    && r.value[0] < r.value[1];
                if !ok {
                    cx.push(
                        Diagnostic::new(
                            format!("{ppath}.range"),
                            "a range is `[from, to]`, two finite numbers with from < to",
                        )
                        .at(at(r)),
                    );
                    Values::List(Vec::new())
                } else if method == SamplerMethod::Grid {
                    match &p.steps {
                        Some(s) if s.value >= 2 => {
                            let n = s.value as usize;
                            #[allow(clippy::cast_precision_loss, reason = "a step count")]
                            let list = (0..n)
                                .map(|k| {
                                    r.value[0]
                                        + (r.value[1] - r.value[0]) * k as f64 / (n - 1) as f64
                                })
                                .collect();
                            Values::List(list)
                        }
                        other => {
                            cx.push(
                                Diagnostic::new(format!("{ppath}.steps"), "a grid over a range needs `steps`, at least 2 (both ends included)")
                                    .at(other.as_ref().and_then(at).or_else(|| at(r))),
                            );
                            Values::List(Vec::new())
                        }
                    }
                } else {
                    Values::Interval(r.value[0], r.value[1])
                }
            }
            (Some(v), None, SamplerMethod::LatinHypercube) => {
                cx.push(
                    Diagnostic::new(
                        format!("{ppath}.values"),
                        "a Latin hypercube draws from intervals: give `range: [from, to]`",
                    )
                    .at(at(v)),
                );
                Values::List(Vec::new())
            }
            (Some(v), Some(_), _) => {
                cx.push(
                    Diagnostic::new(
                        format!("{ppath}.values"),
                        "give `values` or `range`, not both",
                    )
                    .at(at(v)),
                );
                Values::List(Vec::new())
            }
            (None, None, _) => {
                cx.push(
                    Diagnostic::new(
                        ppath.clone(),
                        "a parameter needs `values: [..]` or `range: [from, to]`",
                    )
                    .at(at(&p.path)),
                );
                Values::List(Vec::new())
            }
        };
        let tied = p.tied.as_ref().map_or_else(Vec::new, |t| {
            t.value
                .iter()
                .enumerate()
                .filter_map(|(k, t)| {
                    let path = resolve(cx, &format!("{ppath}.tied[{k}].path"), &t.path, tree)?;
                    Some((
                        path,
                        t.per_unit.value,
                        t.plus.as_ref().map_or(0.0, |p| p.value),
                    ))
                })
                .collect()
        });
        if let (Some(path), true) = (path, cx.len() == before) {
            out.push(Parameter {
                name: p
                    .name
                    .as_ref()
                    .map_or_else(|| path.as_str().to_string(), |n| n.value.clone()),
                path,
                values,
                tied,
            });
        }
    }
    out
}

/// Rule: a path parses and names a number of the base description.
fn resolve(
    cx: &mut Diagnostics,
    field: &str,
    p: &Spanned<String>,
    tree: &serde_json::Value,
) -> Option<ParamPath> {
    let checked = ParamPath::parse(&p.value).and_then(|path| {
        path.set(&mut tree.clone(), 0.0)?;
        Ok(path)
    });
    match checked {
        Ok(path) => Some(path),
        Err(e) => {
            cx.push(
                Diagnostic::new(field, e)
                    .at(at(p))
                    .help("a path walks the robot file: `serial.PART.joints.JOINT.FIELD`, `parallel.PART.chains.CHAIN.attach[0]`, `mounts.PART.xyz[2]`"),
            );
            None
        }
    }
}

/// Rules: at least one objective, each a known figure (per-actuator ones naming an actuator of
/// the base robot), listed once.
fn objectives(cx: &mut Diagnostics, d: &SweepDesc, robot: &Robot) -> Vec<NamedObjective> {
    if d.objectives.value.is_empty() {
        cx.push(
            Diagnostic::new("objectives", "a sweep needs at least one objective")
                .at(at(&d.objectives)),
        );
    }
    let mut out: Vec<NamedObjective> = Vec::new();
    for (i, o) in d.objectives.value.iter().enumerate() {
        let (name, goal) = match o {
            ObjectiveDesc::Name(n) => (n, None),
            ObjectiveDesc::Full { name, goal } => (name, Some(goal.value)),
        };
        match Objective::parse(&name.value, robot) {
            Ok(objective) => {
                if out.iter().any(|x| x.name == name.value) {
                    cx.push(
                        Diagnostic::new(
                            format!("objectives[{i}]"),
                            format!("objective `{}` is listed twice", name.value),
                        )
                        .at(at(name).or_else(|| at(&d.objectives))),
                    );
                }
                let default = if matches!(
                    objective,
                    Objective::StiffnessMin
                        | Objective::PayloadRatio
                        | Objective::StretchMarginMin(_)
                ) {
                    Goal::Max
                } else {
                    Goal::Min
                };
                out.push(NamedObjective {
                    name: name.value.clone(),
                    objective,
                    goal: goal.unwrap_or(default),
                });
            }
            // An entry read through the untagged enum has lost its span: the list's is next best.
            Err(e) => cx.push(
                Diagnostic::new(format!("objectives[{i}]"), e)
                    .at(at(name).or_else(|| at(&d.objectives))),
            ),
        }
    }
    out
}

/// Rules: a constraint names a known figure and gives `max`, `min` or both (min <= max).
fn constraints(cx: &mut Diagnostics, d: &SweepDesc, robot: &Robot) -> Vec<Constraint> {
    let Some(list) = &d.constraints else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (i, c) in list.value.iter().enumerate() {
        let path = format!("constraints[{i}]");
        let objective = match Objective::parse(&c.objective.value, robot) {
            Ok(o) => o,
            Err(e) => {
                cx.push(Diagnostic::new(format!("{path}.objective"), e).at(at(&c.objective)));
                continue;
            }
        };
        let (min, max) = (
            c.min.as_ref().map(|m| m.value),
            c.max.as_ref().map(|m| m.value),
        );
        if min.is_none() && max.is_none() {
            cx.push(
                Diagnostic::new(path, "a constraint gives `max:`, `min:` or both")
                    .at(at(&c.objective)),
            );
            continue;
        }
        if let (Some(lo), Some(hi)) = (min, max)
            && lo > hi
        {
            cx.push(
                Diagnostic::new(
                    format!("{path}.min"),
                    format!("`min` {lo} is above `max` {hi}"),
                )
                .at(c.min.as_ref().and_then(at)),
            );
        }
        out.push(Constraint {
            name: c.objective.value.clone(),
            objective,
            min,
            max,
        });
    }
    out
}

/// Rules: a grid has at most [`MAX_DESIGNS`] combinations; a Latin hypercube gives `samples`
/// (1 to [`MAX_DESIGNS`]); `samples` and `seed` belong to random samplers.
fn designs(cx: &mut Diagnostics, d: &SweepDesc, parameters: &[Parameter]) -> Option<Vec<Vec<f64>>> {
    let sampler = d.sampler.as_ref();
    let method = sampler.map_or(SamplerMethod::Grid, |s| s.method.value);
    match method {
        SamplerMethod::Grid => {
            if let Some(s) = sampler.and_then(|s| s.samples.as_ref()) {
                cx.push(
                    Diagnostic::new(
                        "sampler.samples",
                        "a grid has every combination; `samples` is for `latin_hypercube`",
                    )
                    .at(at(s)),
                );
                return None;
            }
            let axes: Vec<Vec<f64>> = parameters
                .iter()
                .map(|p| match &p.values {
                    Values::List(v) => v.clone(),
                    Values::Interval(..) => Vec::new(),
                })
                .collect();
            let count = axes
                .iter()
                .try_fold(1usize, |acc, a| acc.checked_mul(a.len()));
            if count.is_none_or(|c| c > MAX_DESIGNS) {
                cx.push(
                    Diagnostic::new(
                        "parameters",
                        format!("the grid has more than {MAX_DESIGNS} designs"),
                    )
                    .at(at(&d.parameters))
                    .help("use fewer values, or `sampler: {method: latin_hypercube, samples: N}`"),
                );
                return None;
            }
            Some(grid(&axes))
        }
        SamplerMethod::LatinHypercube => {
            let s = sampler.expect("a sampler was written");
            let samples = match &s.samples {
                Some(n) if n.value >= 1 && n.value as usize <= MAX_DESIGNS => n.value as usize,
                other => {
                    cx.push(
                        Diagnostic::new(
                            "sampler.samples",
                            format!("a Latin hypercube needs `samples`, 1 to {MAX_DESIGNS}"),
                        )
                        .at(other.as_ref().and_then(at).or_else(|| at(&s.method))),
                    );
                    return None;
                }
            };
            let intervals: Vec<(f64, f64)> = parameters
                .iter()
                .map(|p| match p.values {
                    Values::Interval(a, b) => (a, b),
                    Values::List(_) => (0.0, 0.0),
                })
                .collect();
            Some(latin_hypercube(
                &intervals,
                samples,
                s.seed.as_ref().map_or(1, |s| s.value),
            ))
        }
    }
}
