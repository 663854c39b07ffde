//! Composition: which part is mounted on which frame of another, and the whole robot's task.
//!
//! ```yaml
//! mounts:
//!   - part: wrist                 # the mounted part
//!     on: arm.flange              # PART.flange | PART.platform | PART.JOINT | PART.CHAIN.JOINT
//!     xyz: [0, 0, 0]              # origin of the part's base frame in the mount frame, m
//!     rpy: [0, 90deg, 0]          # its orientation, R = Rz(yaw) Ry(pitch) Rx(roll) (as URDF)
//!     replaces_payload: true      # the parent's `payload` stood for this part
//! task:
//!   - {name: arm, part: arm, home: [-0.12, 1.98, 0, 17deg]}
//!   - {name: wrist, part: wrist}
//! ```

use super::{Quantity, Spanned, TaskCoordinateDesc};
use serde::Deserialize;

/// One part mounted on a frame of another part by a fixed transform.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MountDesc {
    /// The mounted part.
    pub part: Spanned<String>,
    /// The frame it is mounted on: `PART.flange` (a serial part's last frame), `PART.JOINT` (the
    /// frame of the link that joint moves), `PART.platform` (a parallel part's platform frame
    /// F_e) or `PART.CHAIN.JOINT` (a link of a parallel part's chain).
    pub on: Spanned<String>,
    /// The origin of the mounted part's base frame in the mount frame, m (default zero).
    #[serde(default)]
    pub xyz: Option<Spanned<Vec<f64>>>,
    /// The orientation of the mounted part's base frame in the mount frame, fixed-axis roll,
    /// pitch, yaw: `R = Rz(yaw) Ry(pitch) Rx(roll)` (default none).
    #[serde(default)]
    pub rpy: Option<Spanned<Vec<Quantity>>>,
    /// `true` when the parent's `payload` is the lumped stand-in for this part: the whole
    /// robot then drops it (the part analysed alone keeps it).
    #[serde(default)]
    pub replaces_payload: Option<Spanned<bool>>,
}

/// One group of the whole robot's task coordinates.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotTaskDesc {
    /// The group's name (scenarios select it by their `part:`).
    pub name: Spanned<String>,
    /// A part whose own task coordinates (serial) or platform coordinates (parallel) form the
    /// group, relative to that part's base frame.
    #[serde(default)]
    pub part: Option<Spanned<String>>,
    /// Or a frame (`PART.flange`, as `mounts[].on`) whose pose in the world frame gives the
    /// group's coordinates, listed under `coordinates`.
    #[serde(default)]
    pub frame: Option<Spanned<String>>,
    /// With `frame`: the coordinates, as a serial part's `task`.
    #[serde(default)]
    pub coordinates: Option<Spanned<Vec<TaskCoordinateDesc>>>,
    /// The group's reference value (where it rests while another group moves).
    #[serde(default)]
    pub home: Option<Spanned<Vec<Quantity>>>,
}
