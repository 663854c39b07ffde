//! Why a numeric request of generated code has no answer, without a heap.

use core::fmt;

/// A request that generated code cannot answer at this configuration: never NaN, an error
/// instead. The `no_std`, allocation-free counterpart of `agebot_model::runtime::KinematicsError`
/// (which it converts into): the same variants, with static text or, in `UnreachableBy` and
/// `ChainUnreachableBy`, the figures as numbers, instead of formatted messages.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KinematicsError {
    /// The target is out of the part's reach.
    Unreachable {
        /// Which constraint fails.
        reason: &'static str,
        /// How far beyond the reachable set the target is, in m (> 0).
        margin: f64,
    },
    /// [`Self::Unreachable`] with the figures of the failed constraint kept as numbers, so the
    /// message states them without formatting text here.
    UnreachableBy {
        /// The failed constraint and its figures.
        figures: Reach,
        /// How far beyond the reachable set the target is, in m (> 0).
        margin: f64,
    },
    /// The (task or platform) Jacobian is singular or nearly: condition number above 1e8.
    Singular {
        /// sigma_max / sigma_min (infinite when it loses rank).
        condition: f64,
    },
    /// An iterative solver did not converge.
    NoConvergence {
        /// Why it stopped.
        reason: &'static str,
        /// Iterations spent.
        iterations: usize,
        /// The norm of the remaining residual.
        residual: f64,
    },
    /// The request does not apply to this part.
    Unsupported {
        /// Why.
        reason: &'static str,
    },
    /// A chain of a parallel part cannot reach its attachment point.
    ChainUnreachable {
        /// The chain's name.
        chain: &'static str,
        /// Which constraint fails.
        reason: &'static str,
        /// How far beyond the chain's reach the attachment point is, in m (> 0).
        margin: f64,
    },
    /// [`Self::ChainUnreachable`] with the figures kept as numbers.
    ChainUnreachableBy {
        /// The chain's name.
        chain: &'static str,
        /// The failed constraint and its figures.
        figures: Reach,
        /// How far beyond the chain's reach the attachment point is, in m (> 0).
        margin: f64,
    },
    /// A chain of a parallel part is singular (its closure Jacobian loses rank).
    ChainSingular {
        /// The chain's name.
        chain: &'static str,
        /// The condition number of the chain's closure Jacobian.
        condition: f64,
    },
    /// An input is NaN or infinite.
    NonFinite {
        /// The input's name.
        name: &'static str,
    },
    /// The joint-space mass matrix is not positive definite: joint `joint` (1-based) carries
    /// no inertia of its own (a massless chain, or a link without inertia turning about an
    /// axis through its centre of gravity), so forward dynamics has no unique answer.
    MassMatrixSingular {
        /// The joint whose LDL^T pivot failed, 1-based as in the paper.
        joint: usize,
        /// The pivot over the diagonal entry, `d_j / M_jj` (0 when `M_jj` is 0; at most
        /// [`crate::MASS_MATRIX_PIVOT`] or NaN).
        ratio: f64,
    },
}

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unreachable { reason, margin } => write!(
                f,
                "the target is out of reach: {reason} ({margin:.6} m beyond the reachable boundary)"
            ),
            Self::UnreachableBy { figures, margin } => write!(
                f,
                "the target is out of reach: {figures} ({margin:.6} m beyond the reachable boundary)"
            ),
            Self::Singular { condition } => write!(
                f,
                "the Jacobian is singular at this configuration (condition number {condition:.3e})"
            ),
            Self::NoConvergence {
                reason,
                iterations,
                residual,
            } => write!(
                f,
                "no solution found: {reason} after {iterations} iterations (residual {residual:.3e})"
            ),
            Self::Unsupported { reason } => f.write_str(reason),
            Self::ChainUnreachable {
                chain,
                reason,
                margin,
            } => write!(
                f,
                "chain `{chain}` cannot reach its attachment point: {reason} ({margin:.6} m beyond its reach)"
            ),
            Self::ChainUnreachableBy {
                chain,
                figures,
                margin,
            } => write!(
                f,
                "chain `{chain}` cannot reach its attachment point: {figures} ({margin:.6} m beyond its reach)"
            ),
            Self::ChainSingular { chain, condition } => write!(
                f,
                "chain `{chain}` is singular at this configuration (condition number {condition:.3e})"
            ),
            Self::NonFinite { name } => write!(f, "input `{name}` has a non-finite value"),
            Self::MassMatrixSingular { joint, ratio } => write!(
                f,
                "the mass matrix is singular: joint {joint} carries no inertia independent of the joints before it (pivot ratio {ratio:.3e}); forward dynamics needs every joint to move mass or inertia"
            ),
        }
    }
}

impl core::error::Error for KinematicsError {}

/// Why a target is out of reach, with its figures (m): the reason of
/// [`KinematicsError::UnreachableBy`] and [`KinematicsError::ChainUnreachableBy`], formatted
/// only when displayed. One text for the interpreter and generated code.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reach {
    /// The wrist point of a planar P R R R arm (joint 4 axis) at `reach` from joint 2, whose
    /// links 2–3 reach the annulus `[near, far]` (paper eqs. 6–8).
    Wrist {
        /// Distance from joint 2.
        reach: f64,
        /// `|l2 - l3|`.
        near: f64,
        /// `l2 + l3`.
        far: f64,
    },
    /// A planar R R chain's attachment point at `reach` from joint 1, whose links reach the
    /// annulus `[near, far]`.
    Links {
        /// Distance from joint 1.
        reach: f64,
        /// `|a1 - a2|`.
        near: f64,
        /// `a1 + a2`.
        far: f64,
    },
    /// A P U S chain's attachment point at `distance` from the slider axis, farther than its
    /// rod is long (eq. 11); an infinite `distance` is beyond `sqrt(f64::MAX)`.
    Rod {
        /// Distance from the slider axis.
        distance: f64,
        /// The rod length.
        rod: f64,
    },
    /// A Delta arm's (R U S chain's) attachment point `near` to `far` m from the circle its
    /// elbow turns on, a rod of length `rod` not in between.
    Elbow {
        /// The least distance from the point to the elbow's circle.
        near: f64,
        /// The greatest distance.
        far: f64,
        /// The rod length.
        rod: f64,
    },
}

/// `sqrt(f64::MAX)`, the least distance of an overflowing [`Reach::Rod`] (a constant: `core`
/// has no `sqrt` in every configuration).
const SQRT_MAX: f64 = 1.340_780_792_994_259_6e154;

impl fmt::Display for Reach {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Wrist { reach, near, far } => write!(
                f,
                "the wrist point (joint 4 axis) is {reach:.6} m from joint 2, joints 2-3 reach {near:.6} to {far:.6} m"
            ),
            Self::Links { reach, near, far } => write!(
                f,
                "the point is {reach:.6} m from joint 1, the links reach {near:.6} to {far:.6} m"
            ),
            Self::Rod { distance, rod } if distance.is_finite() => write!(
                f,
                "the point is {distance:.6} m from the slider axis, the rod {rod:.6} m long"
            ),
            Self::Elbow { near, far, rod } => write!(
                f,
                "the point is {near:.6} to {far:.6} m from the elbow's circle, the rod {rod:.6} m long"
            ),
            Self::Rod { rod, .. } => write!(
                f,
                "the point is more than {SQRT_MAX:.3e} m from the slider axis, the rod {rod:.6} m long"
            ),
        }
    }
}
