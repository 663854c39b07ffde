//! Serio-parallel composition: the robot as a tree of parts, each mounted on a frame of its
//! parent by a fixed transform, and the whole robot's task coordinates.
//!
//! The world frame is the base frame of the root parts (those mounted on nothing). A mounted
//! part's base frame is `t_world_parent_frame * transform`; its gravity in the whole robot is
//! the roots' gravity turned into that frame, so it changes with the parent's configuration
//! (the wrist on the arm's flange). A part's own `gravity` is what it feels when analysed alone.

use super::TaskCoordinate;
use crate::math::Frame;

/// A part of the robot: an index into [`super::Robot::serial`] or [`super::Robot::parallel`].
///
/// Exhaustive on purpose: a part is one of the two kinds the model stores.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PartId {
    /// `robot.serial[i]`.
    Serial(usize),
    /// `robot.parallel[i]`.
    Parallel(usize),
}

/// A frame of a part that another part can be mounted on (or a task group can measure).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Site {
    /// Frame `F_k` of a serial part (`1..=nq`; `nq` is the flange): the frame of the link that
    /// joint `k` moves.
    SerialFrame(usize),
    /// The platform frame F_e of a parallel part.
    Platform,
    /// Frame `F_k` (`1..=nq`) of chain `chain` of a parallel part, the link joint `k` moves.
    ChainFrame {
        /// The chain's index.
        chain: usize,
        /// The frame, 1-based like [`Site::SerialFrame`].
        frame: usize,
    },
}

/// One part mounted on a frame of another.
#[derive(Clone, Debug, PartialEq)]
pub struct Mount {
    /// The mounted part.
    pub part: PartId,
    /// The part it is mounted on.
    pub parent: PartId,
    /// The parent's frame that carries it.
    pub site: Site,
    /// `t_site_base`: the pose of the mounted part's base frame in the site frame (for a
    /// serial part's frame, the DH frame F_k: a mount the description states on a modified-DH
    /// or URDF-style link frame has that frame's offset folded in).
    pub transform: Frame<f64>,
    /// The parent's flange payload stood for this part; the whole robot drops it.
    pub replaces_payload: bool,
}

/// What a task group measures.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum TaskSource {
    /// The part's own coordinates relative to its base: a serial part's task coordinates, a
    /// parallel part's platform coordinates X.
    Part(PartId),
    /// Coordinates of a frame's pose in the world frame.
    Frame {
        /// The part that owns the frame.
        part: PartId,
        /// The frame.
        site: Site,
        /// The coordinates, as a serial part's task (in the world frame).
        coordinates: Vec<TaskCoordinate>,
    },
}

/// A named group of the whole robot's task coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskGroup {
    /// The group's name (a scenario's `part:` selects it).
    pub name: String,
    /// What it measures.
    pub source: TaskSource,
    /// Its names of the coordinates.
    pub names: Vec<String>,
    /// Where the group rests while other groups move (`None`: not given).
    pub home: Option<Vec<f64>>,
}

impl TaskGroup {
    /// The number of coordinates.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.names.len()
    }
}

/// The tree of parts.
///
/// Invariants (checked when the robot is loaded): each part is mounted at most once, on a
/// frame that exists, of a part that is not itself or a descendant; the roots' gravities are
/// equal; `order` lists every part once, each after its parent.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Composition {
    /// The mounts, in file order.
    pub mounts: Vec<Mount>,
    /// Every part, parents before children (roots in file order, then breadth first).
    pub order: Vec<PartId>,
    /// The whole robot's task, in groups.
    pub task: Vec<TaskGroup>,
}

impl Composition {
    /// The mount of `part`, `None` for a root.
    #[must_use]
    pub fn mount_of(&self, part: PartId) -> Option<&Mount> {
        self.mounts.iter().find(|m| m.part == part)
    }

    /// The parts mounted on `part`.
    pub fn children(&self, part: PartId) -> impl Iterator<Item = &Mount> {
        self.mounts.iter().filter(move |m| m.parent == part)
    }

    /// The parts that `part` groups of `groups` fix, in group order.
    #[must_use]
    pub fn fixed_by_parts(groups: &[TaskGroup]) -> Vec<PartId> {
        groups
            .iter()
            .filter_map(|g| match g.source {
                TaskSource::Part(p) => Some(p),
                TaskSource::Frame { .. } => None,
            })
            .collect()
    }

    /// The parts that the `frame` groups of `groups` solve together: those at or above a
    /// measured frame that no `part` group fixes, in tree order.
    #[must_use]
    pub fn solved_by_frames(&self, groups: &[TaskGroup]) -> Vec<PartId> {
        let fixed = Self::fixed_by_parts(groups);
        let frames: Vec<PartId> = groups
            .iter()
            .filter_map(|g| match g.source {
                TaskSource::Frame { part, .. } => Some(part),
                TaskSource::Part(_) => None,
            })
            .collect();
        self.order
            .iter()
            .copied()
            .filter(|&p| !fixed.contains(&p) && frames.iter().any(|&f| self.descends_from(f, p)))
            .collect()
    }

    /// True when `part` is `ancestor` or mounted (through any number of parts) on it.
    #[must_use]
    pub fn descends_from(&self, mut part: PartId, ancestor: PartId) -> bool {
        loop {
            if part == ancestor {
                return true;
            }
            match self.mount_of(part) {
                Some(m) => part = m.parent,
                None => return false,
            }
        }
    }
}
