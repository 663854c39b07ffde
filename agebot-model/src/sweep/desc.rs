//! The sweep file as written (docs/sweep-format.md), before validation.

use crate::description::Spanned;
use serde::Deserialize;

/// A sweep: a base robot, the parameters to vary, what to measure and what to require.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepDesc {
    /// The base robot description, relative to the sweep file.
    pub robot: Spanned<String>,
    /// The scenarios every design runs, relative to the sweep file.
    pub scenarios: Spanned<Vec<Spanned<String>>>,
    /// The payload of the payload-to-moving-mass ratio, kg (default 5, the paper's).
    #[serde(default)]
    pub payload: Option<Spanned<f64>>,
    /// The parameters.
    pub parameters: Spanned<Vec<ParameterDesc>>,
    /// The objectives (names, or `{name, goal}`).
    pub objectives: Spanned<Vec<ObjectiveDesc>>,
    /// The constraints on objectives.
    #[serde(default)]
    pub constraints: Option<Spanned<Vec<ConstraintDesc>>>,
    /// How designs are drawn (default: the full grid).
    #[serde(default)]
    pub sampler: Option<SamplerDesc>,
    /// What `agebot optimise` minimises, and its budget.
    #[serde(default)]
    pub optimise: Option<super::optimise::OptimiseDesc>,
}

/// One varied parameter.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterDesc {
    /// The column name in the output (default: the path).
    #[serde(default)]
    pub name: Option<Spanned<String>>,
    /// Where in the robot description: `serial.arm.joints.theta2.a`.
    pub path: Spanned<String>,
    /// The values of a grid or a list.
    #[serde(default)]
    pub values: Option<Spanned<Vec<f64>>>,
    /// `[from, to]`: a grid of `steps` values, or the interval a random sampler draws from.
    #[serde(default)]
    pub range: Option<Spanned<Vec<f64>>>,
    /// The number of grid values over `range`, both ends included (at least 2).
    #[serde(default)]
    pub steps: Option<Spanned<u32>>,
    /// Other numbers of the description tied to this one.
    #[serde(default)]
    pub tied: Option<Spanned<Vec<TiedDesc>>>,
}

/// A number of the description set from a parameter: `per_unit * value + plus`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TiedDesc {
    /// Where in the robot description.
    pub path: Spanned<String>,
    /// The factor (a link's mass per metre, -0.5 for a centre of gravity at mid-length).
    pub per_unit: Spanned<f64>,
    /// A constant added (default 0).
    #[serde(default)]
    pub plus: Option<Spanned<f64>>,
}

/// An objective: its name, or its name and goal.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
#[non_exhaustive]
pub enum ObjectiveDesc {
    /// `moving_mass`: minimised, or maximised for the figures where more is better.
    Name(Spanned<String>),
    /// `{name: stiffness_min, goal: max}`.
    Full {
        /// The objective's name.
        name: Spanned<String>,
        /// `min` or `max`.
        goal: Spanned<Goal>,
    },
}

/// Whether an objective is to be made small or large.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum Goal {
    /// Smaller is better.
    Min,
    /// Larger is better.
    Max,
}

/// A bound on an objective's value.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintDesc {
    /// The objective it bounds (any objective name, listed as an objective or not).
    pub objective: Spanned<String>,
    /// The largest value allowed.
    #[serde(default)]
    pub max: Option<Spanned<f64>>,
    /// The smallest value allowed.
    #[serde(default)]
    pub min: Option<Spanned<f64>>,
}

/// How designs are drawn.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SamplerDesc {
    /// `grid` (every combination) or `latin_hypercube`.
    pub method: Spanned<SamplerMethod>,
    /// The number of designs of a random sampler.
    #[serde(default)]
    pub samples: Option<Spanned<u32>>,
    /// The seed of a random sampler (default 1).
    #[serde(default)]
    pub seed: Option<Spanned<u64>>,
}

/// A sampler.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum SamplerMethod {
    /// Every combination of the parameters' values.
    Grid,
    /// `samples` designs, each parameter's range cut into `samples` strata, one draw in each,
    /// the strata paired at random (McKay, Beckman & Conover, Technometrics 21, 1979).
    LatinHypercube,
}
