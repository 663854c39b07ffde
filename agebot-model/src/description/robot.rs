//! The top level of a robot file.

use super::{ParallelPartDesc, SerialPartDesc, Spanned};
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
}
