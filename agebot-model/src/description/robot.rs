//! The top level of a robot file.

use super::{MountDesc, ParallelPartDesc, RobotTaskDesc, SerialPartDesc, Spanned};
use serde::Deserialize;

/// A robot file: a name and its named parts.
///
/// Serial parts are listed under `serial`; parallel parts (closed loops) get their own list in
/// the same file, so one robot file describes the whole serio-parallel machine.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotDesc {
    /// The robot's name.
    pub name: Spanned<String>,
    /// Free text: what the robot is and where its values come from.
    #[serde(default)]
    pub description: Option<String>,
    /// The serial parts (DH chains with all joints actuated).
    #[serde(default)]
    pub serial: Vec<SerialPartDesc>,
    /// The parallel parts (closed loops: chains that meet a common platform).
    #[serde(default)]
    pub parallel: Vec<ParallelPartDesc>,
    /// Which part is mounted on which frame of another (the robot is a tree of parts).
    #[serde(default)]
    pub mounts: Vec<MountDesc>,
    /// The whole robot's task coordinates, in groups (default: one group per root part).
    #[serde(default)]
    pub task: Vec<RobotTaskDesc>,
}
