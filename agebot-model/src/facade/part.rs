//! One handle for every part: serial, parallel, or the whole robot.

use super::json::Object;
use super::{
    Error, ParallelEvaluation, ParallelPart, SerialEvaluation, SerialPart, State, WholeEvaluation,
    WholePart,
};

/// Whether a part is a serial chain, a parallel mechanism, or the whole robot (`kind` in the
/// JSON).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum PartKind {
    /// A serial chain: `q`, `qd`, `qdd` are its joints'.
    Serial,
    /// A parallel mechanism: `x` is its platform's pose, `q` its actuators'.
    Parallel,
    /// The whole robot (`all`): `q` is every actuator's, `x` every task group's.
    Robot,
}

impl PartKind {
    /// `"serial"`, `"parallel"` or `"robot"`, as the JSON's `kind`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Serial => "serial",
            Self::Parallel => "parallel",
            Self::Robot => "robot",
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
    /// The whole robot.
    Whole(WholePart<'r>),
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
    /// The whole robot's.
    Whole(WholeEvaluation),
}

impl<'r> Part<'r> {
    /// The serial part's handle, for its allocation-free [`SerialPart::tick`]; `None` for
    /// another kind of part.
    #[must_use]
    pub fn as_serial_mut(&mut self) -> Option<&mut SerialPart<'r>> {
        match self {
            Self::Serial(p) => Some(p),
            _ => None,
        }
    }

    /// The parallel part's handle, for its allocation-free [`ParallelPart::tick`]; `None`
    /// for another kind of part.
    #[must_use]
    pub fn as_parallel_mut(&mut self) -> Option<&mut ParallelPart<'r>> {
        match self {
            Self::Parallel(p) => Some(p),
            _ => None,
        }
    }
}

impl Part<'_> {
    /// The part's name.
    #[must_use]
    pub fn name(&self) -> &str {
        match self {
            Self::Serial(p) => &p.model().name,
            Self::Parallel(p) => &p.model().name,
            Self::Whole(_) => super::whole::ALL,
        }
    }

    /// Serial or parallel.
    #[must_use]
    pub fn kind(&self) -> PartKind {
        match self {
            Self::Serial(_) => PartKind::Serial,
            Self::Parallel(_) => PartKind::Parallel,
            Self::Whole(_) => PartKind::Robot,
        }
    }

    /// The actuated joints in the order of `q`: a serial part's joints (`theta1`), a parallel
    /// part's actuated joints as `chain.joint`, the whole robot's as `part.joint`.
    #[must_use]
    pub fn actuated_names(&self) -> Vec<String> {
        match self {
            Self::Serial(p) => p.joint_names(),
            Self::Parallel(p) => p.actuated_names(),
            Self::Whole(p) => p.actuated_names(),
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
            Self::Whole(p) => Evaluation::Whole(p.evaluate(state)?),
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
            Self::Whole(e) => e.to_json(),
        }
    }

    /// A serial part's evaluation, or `None`.
    #[must_use]
    pub fn serial(&self) -> Option<&SerialEvaluation> {
        match self {
            Self::Serial(e) => Some(e),
            _ => None,
        }
    }

    /// A parallel part's evaluation, or `None`.
    #[must_use]
    pub fn parallel(&self) -> Option<&ParallelEvaluation> {
        match self {
            Self::Parallel(e) => Some(e),
            _ => None,
        }
    }

    /// The whole robot's evaluation, or `None`.
    #[must_use]
    pub fn whole(&self) -> Option<&WholeEvaluation> {
        match self {
            Self::Whole(e) => Some(e),
            _ => None,
        }
    }
}
