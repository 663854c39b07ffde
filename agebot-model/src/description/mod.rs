//! The robot description as the user wrote it: serde types that mirror the YAML one to one.
//!
//! No logic and no hidden defaults live here: [`crate::model`] turns a description into a
//! checked model. Values that a later check may reject are wrapped in [`Spanned`] so that the
//! error can still point at their line. The format is documented in `docs/robot-format.md`.

mod composition;
mod indentation;
mod load;
mod located;
mod parallel;
mod quantity;
mod robot;
mod serial;

pub use composition::{MountDesc, RobotTaskDesc};
pub(crate) use load::parse_yaml;
pub use load::{LoadError, MAX_FILE_BYTES, from_str, read_bounded, read_source};
pub use parallel::{
    BranchDesc, ChainDesc, ChainIgmDesc, ChainIgmMethodDesc, ParallelPartDesc, PassiveBranchDesc,
    PlatformDesc, PlatformMotionDesc, RepeatDesc, RepeatFramesDesc,
};
pub use quantity::{Quantity, Unit};
pub use robot::RobotDesc;
pub use serial::{
    BodyDesc, Elbow, FrameDesc, IgmDesc, IgmMethodDesc, JointConvention, JointDesc, JointKindDesc,
    LimitsDesc, OrientationConvention, SerialPartDesc, TaskAxis, TaskCoordinateDesc, ToolDesc,
};

/// A value together with where it is written in the YAML file.
pub type Spanned<T> = serde_saphyr::Spanned<T>;
