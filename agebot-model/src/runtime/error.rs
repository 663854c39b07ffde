//! Why a numeric request has no answer.

/// Above this condition number a Jacobian is treated as singular: 1/sqrt(eps), where a solve
/// keeps fewer than half of the 16 digits of `f64` (one threshold with generated code,
/// `agebot-rt`).
pub use agebot_rt::SINGULAR_CONDITION;

/// At or below this ratio of an LDL^T pivot of the mass matrix to its diagonal entry the mass
/// matrix is singular (one threshold with generated code, `agebot-rt`).
pub use agebot_rt::MASS_MATRIX_PIVOT;

/// A request that the model cannot answer at this configuration. Never NaN: an error instead.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum KinematicsError {
    /// The target pose is out of the chain's reach.
    #[error("the target is out of reach: {reason} ({margin:.6} m beyond the reachable boundary)")]
    Unreachable {
        /// Which constraint fails and the geometry involved.
        reason: String,
        /// How far beyond the reachable set the target is, in m (> 0).
        margin: f64,
    },
    /// The task Jacobian is singular (or nearly): the velocities are not determined.
    #[error("the task Jacobian is singular at this configuration (condition number {})", format_condition(*.condition))]
    Singular {
        /// sigma_max / sigma_min of the task Jacobian (infinite when sigma_min is 0).
        condition: f64,
    },
    /// An iterative solver did not converge.
    #[error("no solution found: {reason} after {iterations} iterations (residual {residual:.3e})")]
    NoConvergence {
        /// Why it stopped.
        reason: String,
        /// Iterations spent.
        iterations: usize,
        /// The norm of the remaining residual.
        residual: f64,
    },
    /// The request does not apply to this part (e.g. an IIGM without a square task).
    #[error("{reason}")]
    Unsupported {
        /// Why.
        reason: String,
    },
    /// A chain of a parallel part cannot reach its attachment point at the requested pose.
    #[error(
        "chain `{chain}` cannot reach its attachment point: {reason} ({margin:.6} m beyond its reach)"
    )]
    ChainUnreachable {
        /// The chain's name (`leg2`).
        chain: String,
        /// Which constraint fails and the geometry involved.
        reason: String,
        /// How far beyond the chain's reach the attachment point is, in m (> 0).
        margin: f64,
    },
    /// A chain of a parallel part is singular (its closure Jacobian loses rank): its joint
    /// velocities, and the statics through it, are not determined.
    #[error("chain `{chain}` is singular at this configuration (condition number {})", format_condition(*.condition))]
    ChainSingular {
        /// The chain's name.
        chain: String,
        /// sigma_max / sigma_min of the chain's closure Jacobian (infinite when rank-deficient).
        condition: f64,
    },
    /// The DGM closed the loops only with a chain on another branch than the one the robot
    /// file states (another working mode of the mechanism), and no assembly of the stated
    /// working mode was found for these actuator positions.
    #[error(
        "the actuator positions assemble the mechanism near the seed only with chain(s) {chains} on another branch than the robot file's `igm: {{branch: ...}}` (another working mode), and no assembly of the stated working mode was found; give a seed near one, or check the branches"
    )]
    OtherWorkingMode {
        /// The chains off their branch, as `` `left`, `right` ``.
        chains: String,
    },
    /// An input is NaN or infinite.
    #[error("input `{name}` has a non-finite value")]
    NonFinite {
        /// The input's name.
        name: String,
    },
    /// The joint-space mass matrix is not positive definite: joint `joint` (1-based) carries
    /// no inertia of its own (a massless chain, or a link without inertia turning about an
    /// axis through its centre of gravity), so forward dynamics has no unique answer.
    #[error(
        "the mass matrix is singular: joint {joint} carries no inertia independent of the joints before it (pivot ratio {ratio:.3e}); forward dynamics needs every joint to move mass or inertia"
    )]
    MassMatrixSingular {
        /// The joint whose LDL^T pivot failed, 1-based as in the paper.
        joint: usize,
        /// The pivot over the diagonal entry, `d_j / M_jj` (0 when `M_jj` is 0; at most
        /// [`MASS_MATRIX_PIVOT`] or NaN).
        ratio: f64,
    },
    /// An input has the wrong number of values for the part (a slice of another part's size):
    /// the interpreter and generated code refuse it alike, never pad or truncate it.
    #[error("input `{name}` has {found} values; this part takes {expected}")]
    InputLength {
        /// The input's name (`q`, `chain_q`).
        name: String,
        /// The values the part takes.
        expected: usize,
        /// The values given.
        found: usize,
    },
}

impl KinematicsError {
    /// `Ok` when `values` has `expected` entries, else [`KinematicsError::InputLength`] naming
    /// the input: the one check of slice lengths that both backends run.
    ///
    /// # Errors
    /// [`KinematicsError::InputLength`].
    pub fn check_length(name: &str, values: &[f64], expected: usize) -> Result<(), Self> {
        if values.len() == expected {
            Ok(())
        } else {
            Err(Self::InputLength {
                name: name.to_string(),
                expected,
                found: values.len(),
            })
        }
    }
}

fn format_condition(c: f64) -> String {
    if c.is_finite() {
        format!("{c:.3e}")
    } else {
        "infinite: the Jacobian loses rank".into()
    }
}

/// The errors of generated code (and of the solvers shared with it) carry static text and
/// figures as numbers; this is the same error with owned text, the figures formatted.
impl From<agebot_rt::KinematicsError> for KinematicsError {
    fn from(e: agebot_rt::KinematicsError) -> Self {
        use agebot_rt::KinematicsError as Rt;
        match e {
            Rt::Unreachable { reason, margin } => Self::Unreachable {
                reason: reason.into(),
                margin,
            },
            Rt::UnreachableBy { figures, margin } => Self::Unreachable {
                reason: figures.to_string(),
                margin,
            },
            Rt::ChainUnreachableBy {
                chain,
                figures,
                margin,
            } => Self::ChainUnreachable {
                chain: chain.into(),
                reason: figures.to_string(),
                margin,
            },
            Rt::Singular { condition } => Self::Singular { condition },
            Rt::NoConvergence {
                reason,
                iterations,
                residual,
            } => Self::NoConvergence {
                reason: reason.into(),
                iterations,
                residual,
            },
            Rt::Unsupported { reason } => Self::Unsupported {
                reason: reason.into(),
            },
            Rt::ChainUnreachable {
                chain,
                reason,
                margin,
            } => Self::ChainUnreachable {
                chain: chain.into(),
                reason: reason.into(),
                margin,
            },
            Rt::ChainSingular { chain, condition } => Self::ChainSingular {
                chain: chain.into(),
                condition,
            },
            Rt::NonFinite { name } => Self::NonFinite { name: name.into() },
            Rt::MassMatrixSingular { joint, ratio } => Self::MassMatrixSingular { joint, ratio },
        }
    }
}
