//! A scenario file as written: serde types that mirror the YAML (docs/scenario-format.md).

use crate::description::{Elbow, Quantity, Spanned};
use serde::Deserialize;

/// A motion of one part of a robot, to simulate.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioDesc {
    /// The scenario's name (used for the output files).
    pub name: Spanned<String>,
    /// Free text.
    #[serde(default)]
    pub description: Option<String>,
    /// The part of the robot that moves.
    pub part: Spanned<String>,
    /// Samples per second, Hz.
    pub sample_rate: Spanned<f64>,
    /// The path's velocity and acceleration limits.
    pub limits: LimitsDesc,
    /// The elbow branch of a serial part's closed-form IGM (default: the robot's).
    #[serde(default)]
    pub elbow: Option<Spanned<Elbow>>,
    /// The points of a line motion, in the part's task (or platform) coordinates.
    #[serde(default)]
    pub points: Option<Spanned<Vec<PointDesc>>>,
    /// A spherical platform's motion given by directions of its z axis.
    #[serde(default)]
    pub directions: Option<Spanned<DirectionsDesc>>,
}

/// The path's limits, in the coordinates' units per s and per s².
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsDesc {
    /// The largest path speed.
    pub velocity: Spanned<f64>,
    /// The largest path acceleration.
    pub acceleration: Spanned<f64>,
}

/// One point of a line motion.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointDesc {
    /// Its name (`A`).
    pub name: Spanned<String>,
    /// Its coordinates, one per task (or platform) coordinate; angles may carry `deg`.
    pub at: Spanned<Vec<Spanned<Quantity>>>,
}

/// The paper's wrist motion: from `start`, align the platform's z axis with each vector in turn
/// at a constant `gamma`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectionsDesc {
    /// The platform coordinates the motion starts from (default: the part's home pose).
    #[serde(default)]
    pub start: Option<Spanned<Vec<Spanned<Quantity>>>>,
    /// The constant third Euler angle, rad (or `deg`).
    #[serde(default)]
    pub gamma: Option<Spanned<Quantity>>,
    /// The directions, in the part's base frame.
    pub vectors: Spanned<Vec<DirectionDesc>>,
}

/// One direction of the platform's z axis.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectionDesc {
    /// Its name (`d1`).
    pub name: Spanned<String>,
    /// The direction in the part's base frame (any length).
    pub z: Spanned<Vec<f64>>,
}
