//! The figures a sweep measures on each design: those of `agebot compare`, one number each.

use crate::comparison::PathFigures;
use crate::model::Robot;

/// Every objective a sweep knows, as written in a sweep file; `ACTUATOR` is a whole-robot
/// actuator name (`arm.theta1`, `wrist.leg1.l`).
pub const OBJECTIVES: &[(&str, &str)] = &[
    ("moving_mass", "kg, every moving body (Robot::moving_mass)"),
    ("payload_ratio", "the sweep's payload over the moving mass"),
    (
        "peak_static.ACTUATOR",
        "N or N m, max |static force| over every scenario's samples",
    ),
    (
        "rms_static.ACTUATOR",
        "N or N m, the largest of the scenarios' RMS static forces",
    ),
    (
        "peak_total.ACTUATOR",
        "N or N m, max |total force| (whole-robot inverse dynamics)",
    ),
    (
        "rms_total.ACTUATOR",
        "N or N m, the largest of the scenarios' RMS total forces",
    ),
    (
        "condition_max",
        "the largest condition number of the scenarios' task-Jacobian blocks",
    ),
    (
        "stiffness_min",
        "N/m, the smallest translational flange stiffness along the scenarios",
    ),
    (
        "parallel_condition_max.PART",
        "the largest condition number of parallel part PART's (J_e^b)^-1 along the scenarios",
    ),
    (
        "stretch_margin_min.PART",
        "m, the smallest distance of a chain of PART (revolute joints) from its full stretch",
    ),
];

/// An objective with its actuator resolved.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Objective {
    /// `moving_mass`.
    MovingMass,
    /// `payload_ratio`.
    PayloadRatio,
    /// `peak_static.ACTUATOR`, by actuator index.
    PeakStatic(usize),
    /// `rms_static.ACTUATOR`.
    RmsStatic(usize),
    /// `peak_total.ACTUATOR`.
    PeakTotal(usize),
    /// `rms_total.ACTUATOR`.
    RmsTotal(usize),
    /// `condition_max`.
    ConditionMax,
    /// `stiffness_min`.
    StiffnessMin,
    /// `parallel_condition_max.PART`, by parallel part index.
    ParallelConditionMax(usize),
    /// `stretch_margin_min.PART`, by parallel part index.
    StretchMarginMin(usize),
}

impl Objective {
    /// Parses an objective name for `robot` (whose actuators name the per-actuator ones).
    ///
    /// # Errors
    /// A message listing the objectives, or the robot's actuators.
    pub fn parse(name: &str, robot: &Robot) -> Result<Self, String> {
        match name {
            "moving_mass" => return Ok(Self::MovingMass),
            "payload_ratio" => return Ok(Self::PayloadRatio),
            "condition_max" => return Ok(Self::ConditionMax),
            "stiffness_min" => return Ok(Self::StiffnessMin),
            _ => {}
        }
        let Some((figure, actuator)) = name.split_once('.') else {
            return Err(unknown(name));
        };
        if let Some(make) = match figure {
            "parallel_condition_max" => Some(Self::ParallelConditionMax as fn(usize) -> Self),
            "stretch_margin_min" => Some(Self::StretchMarginMin as fn(usize) -> Self),
            _ => None,
        } {
            let parts: Vec<&str> = robot.parallel.iter().map(|p| p.name.as_str()).collect();
            let i = parts.iter().position(|p| *p == actuator).ok_or_else(|| {
                format!(
                    "robot `{}` has no parallel part `{actuator}`; its parallel parts: {}",
                    robot.name,
                    parts.join(", ")
                )
            })?;
            // Rule: a stretch margin needs chains of constant length (revolute joints only).
            let prismatic = robot.parallel[i].chains.iter().any(|c| {
                c.serial
                    .joints
                    .iter()
                    .any(|j| j.kind == crate::model::JointKind::Prismatic)
            });
            if figure == "stretch_margin_min" && prismatic {
                return Err(format!(
                    "parallel part `{actuator}` has a chain with a prismatic joint: `stretch_margin_min` is for chains of revolute joints"
                ));
            }
            return Ok(make(i));
        }
        let make: fn(usize) -> Self = match figure {
            "peak_static" => Self::PeakStatic,
            "rms_static" => Self::RmsStatic,
            "peak_total" => Self::PeakTotal,
            "rms_total" => Self::RmsTotal,
            _ => return Err(unknown(name)),
        };
        let names = robot.actuated_names();
        names
            .iter()
            .position(|n| n == actuator)
            .map(make)
            .ok_or_else(|| {
                format!(
                    "robot `{}` has no actuator `{actuator}`; its actuators: {}",
                    robot.name,
                    names.join(", ")
                )
            })
    }

    /// The objective's value for a design with these scenario figures.
    ///
    /// # Errors
    /// When the figure does not exist for the design (no square task block, no position
    /// coordinates).
    pub fn value(&self, robot: &Robot, payload: f64, paths: &[PathFigures]) -> Result<f64, String> {
        let worst = |f: &dyn Fn(&PathFigures) -> f64| paths.iter().map(f).fold(0.0, f64::max);
        match *self {
            Self::MovingMass => Ok(robot.moving_mass()),
            Self::PayloadRatio => Ok(payload / robot.moving_mass()),
            Self::PeakStatic(k) => Ok(worst(&|p| p.peak_static[k])),
            Self::RmsStatic(k) => Ok(worst(&|p| p.rms_static[k])),
            Self::PeakTotal(k) => Ok(worst(&|p| p.peak_total[k])),
            Self::RmsTotal(k) => Ok(worst(&|p| p.rms_total[k])),
            Self::ConditionMax => paths
                .iter()
                .map(|p| p.condition.map(|c| c.0))
                .try_fold(0.0, |acc: f64, c| c.map(|c| acc.max(c)))
                .ok_or_else(|| "condition_max: a scenario's task block is not square".to_string()),
            Self::ParallelConditionMax(i) => Ok(worst(&|p| p.parallel_condition_max[i])),
            Self::StretchMarginMin(i) => paths
                .iter()
                .map(|p| p.stretch_margin_min[i])
                .try_fold(f64::INFINITY, |acc: f64, m| m.map(|m| acc.min(m)))
                .ok_or_else(|| {
                    "stretch_margin_min: a chain of the part has a prismatic joint".to_string()
                }),
            Self::StiffnessMin => paths
                .iter()
                .map(|p| p.stiffness_min)
                .try_fold(f64::INFINITY, |acc: f64, s| s.map(|s| acc.min(s)))
                .ok_or_else(|| {
                    "stiffness_min: a scenario's group has no position coordinates".to_string()
                }),
        }
    }
}

fn unknown(name: &str) -> String {
    let names: Vec<&str> = OBJECTIVES.iter().map(|(n, _)| *n).collect();
    format!(
        "unknown objective `{name}`; the objectives: {}",
        names.join(", ")
    )
}
