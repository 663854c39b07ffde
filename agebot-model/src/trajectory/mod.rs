//! Reference motions in task (or platform) coordinates, sampled for a simulation.
//!
//! The paper's motions (§III): straight lines through a list of points, stopping at each, with
//! a bang-bang acceleration profile under velocity and acceleration limits ("line motion has
//! mixed units": the limits apply to the path length in the coordinates as written, m and rad
//! together); for the wrist, points whose platform z axis is aligned with given directions at a
//! constant gamma ([`euler_for_direction`]).
//!
//! ```
//! use agebot_model::trajectory::{Limits, LinePath};
//!
//! let path = LinePath::new(vec![vec![0.0, 0.0], vec![3.0, 4.0]], Limits::new(1.0, 1.0)?)?;
//! // 5 units at 1 unit/s with 1 s to accelerate and 1 s to stop: 6 s.
//! assert!((path.duration() - 6.0).abs() < 1e-12);
//! let mid = path.sample(3.0);
//! assert!((mid.x[0] - 1.5).abs() < 1e-12 && (mid.xd[1] - 0.8).abs() < 1e-12);
//! # Ok::<(), agebot_model::trajectory::TrajectoryError>(())
//! ```

mod direction;
mod line_path;
mod profile;

pub use direction::{euler_for_direction, platform_z_axis};
pub use line_path::{LinePath, PathSample};
pub use profile::{BangBang, Limits};

/// Why a motion cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TrajectoryError {
    /// A limit is not a positive, finite number.
    #[error("the {which} limit must be a positive, finite number, found {value}")]
    BadLimit {
        /// `velocity` or `acceleration`.
        which: &'static str,
        /// The value given.
        value: f64,
    },
    /// Fewer than two points: there is no motion.
    #[error("a line motion needs at least two points, found {0}")]
    TooFewPoints(usize),
    /// A point has another number of coordinates than the first.
    #[error("point {index} has {found} coordinates, the first point has {expected}")]
    Dimension {
        /// The point's index, from 0.
        index: usize,
        /// The first point's number of coordinates.
        expected: usize,
        /// This point's.
        found: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("point {index} has a coordinate that is not a finite number")]
    NotFinite {
        /// The point's index, from 0.
        index: usize,
    },
    /// A direction vector is zero or not finite.
    #[error("the direction vector has no direction (zero length or not finite)")]
    NoDirection,
}
