//! One handle for every part: serial or parallel.

use super::json::Object;
use super::{Error, ParallelEvaluation, ParallelPart, SerialEvaluation, SerialPart, State};

/// Whether a part is a serial chain or a parallel mechanism (`kind` in the JSON).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum PartKind {
    /// A serial chain: `q`, `qd`, `qdd` are its joints'.
    Serial,
    /// A parallel mechanism: `x` is its platform's pose, `q` its actuators'.
    Parallel,
}

impl PartKind {
    /// `"serial"` or `"parallel"`, as the JSON's `kind`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Serial => "serial",
            Self::Parallel => "parallel",
        }
    }
}

/// A part of a [`super::Robot`], ready to evaluate; it keeps its backend and workspace from
/// one evaluation to the next.
#[derive(Debug)]
#[non_exhaustive]
pub enum Part<'r> {
    /// A serial part.
    Serial(SerialPart<'r>),
    /// A parallel part.
    Parallel(ParallelPart<'r>),
}

/// The quantities of one part at one state.
// Returned once per evaluation and matched at once: boxing the larger variant would only add
// an allocation.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
#[non_exhaustive]
pub enum Evaluation {
    /// A serial part's.
    Serial(SerialEvaluation),
    /// A parallel part's.
    Parallel(ParallelEvaluation),
}

impl Part<'_> {
    /// The part's name.
    #[must_use]
    pub fn name(&self) -> &str {
        match self {
            Self::Serial(p) => &p.model().name,
            Self::Parallel(p) => &p.model().name,
        }
    }

    /// Serial or parallel.
    #[must_use]
    pub fn kind(&self) -> PartKind {
        match self {
            Self::Serial(_) => PartKind::Serial,
            Self::Parallel(_) => PartKind::Parallel,
        }
    }

    /// The actuated joints in the order of `q`: a serial part's joints (`theta1`), a parallel
    /// part's actuated joints as `chain.joint`.
    #[must_use]
    pub fn actuated_names(&self) -> Vec<String> {
        match self {
            Self::Serial(p) => p.joint_names(),
            Self::Parallel(p) => p.actuated_names(),
        }
    }

    /// Evaluates the part at `state` (see [`State`] for what each kind of part reads).
    ///
    /// # Errors
    /// [`Error::Request`] with the command line's message.
    pub fn evaluate(&mut self, state: &State<'_>) -> Result<Evaluation, Error> {
        Ok(match self {
            Self::Serial(p) => Evaluation::Serial(p.evaluate(state)?),
            Self::Parallel(p) => Evaluation::Parallel(p.evaluate(state)?),
        })
    }
}

impl Evaluation {
    /// The object `agebot eval --json` prints.
    #[must_use]
    pub fn to_json(&self) -> Object {
        match self {
            Self::Serial(e) => e.to_json(),
            Self::Parallel(e) => e.to_json(),
        }
    }

    /// A serial part's evaluation, or `None`.
    #[must_use]
    pub fn serial(&self) -> Option<&SerialEvaluation> {
        match self {
            Self::Serial(e) => Some(e),
            Self::Parallel(_) => None,
        }
    }

    /// A parallel part's evaluation, or `None`.
    #[must_use]
    pub fn parallel(&self) -> Option<&ParallelEvaluation> {
        match self {
            Self::Parallel(e) => Some(e),
            Self::Serial(_) => None,
        }
    }
}
