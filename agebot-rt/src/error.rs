//! Why a numeric request of generated code has no answer, without a heap.

use core::fmt;

/// A request that generated code cannot answer at this configuration: never NaN, an error
/// instead. The `no_std` counterpart of `agebot_model::runtime::KinematicsError` (which it
/// converts into): the same variants, with static text instead of formatted messages.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KinematicsError {
    /// The target is out of the part's reach.
    Unreachable {
        /// Which constraint fails.
        reason: &'static str,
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
}

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unreachable { reason, margin } => write!(
                f,
                "the target is out of reach: {reason} ({margin:.6} m beyond the reachable boundary)"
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
            Self::ChainSingular { chain, condition } => write!(
                f,
                "chain `{chain}` is singular at this configuration (condition number {condition:.3e})"
            ),
            Self::NonFinite { name } => write!(f, "input `{name}` has a non-finite value"),
        }
    }
}

impl core::error::Error for KinematicsError {}
