//! A whole robot: its named parts.

use super::{Composition, Joint, JointKind, ParallelModel, PartId, SerialModel};
use crate::description::{self, LoadError};

/// A checked robot description.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// The robot's name.
    pub name: String,
    /// Free text from the description.
    pub description: Option<String>,
    /// The serial parts, in file order.
    pub serial: Vec<SerialModel>,
    /// The parallel parts, in file order.
    pub parallel: Vec<ParallelModel>,
    /// How the parts are mounted on each other, and the whole robot's task.
    pub composition: Composition,
}

/// The largest robot file accepted (see [`description::MAX_FILE_BYTES`]).
pub use description::MAX_FILE_BYTES;

impl Robot {
    /// Parses and validates a description. `source_name` is the file name used in messages.
    ///
    /// # Errors
    /// [`LoadError::Invalid`] with every problem found (syntax errors stop the parser, so a
    /// syntax error comes alone).
    pub fn from_str(source_name: &str, text: &str) -> Result<Self, LoadError> {
        let invalid = |diagnostics| LoadError::Invalid {
            kind: "robot description",
            source_name: source_name.to_string(),
            source_text: text.to_string(),
            diagnostics,
        };
        let desc = description::from_str(text).map_err(|d| invalid(vec![d]))?;
        super::build::robot(&desc).map_err(invalid)
    }

    /// Reads, parses and validates a robot file.
    ///
    /// # Errors
    /// [`LoadError::Io`] when the file cannot be read, is a directory, is larger than
    /// [`MAX_FILE_BYTES`] or is not UTF-8 text; [`LoadError::Invalid`] otherwise.
    pub fn from_path(path: impl AsRef<std::path::Path>) -> Result<Self, LoadError> {
        let (shown, text) = description::read_source(path.as_ref(), "robot file")?;
        Self::from_str(&shown, &text)
    }

    /// The serial part named `name`.
    #[must_use]
    pub fn serial_part(&self, name: &str) -> Option<&SerialModel> {
        self.serial.iter().find(|p| p.name == name)
    }

    /// The parallel part named `name`.
    #[must_use]
    pub fn parallel_part(&self, name: &str) -> Option<&ParallelModel> {
        self.parallel.iter().find(|p| p.name == name)
    }

    /// The names of all parts: the serial parts, then the parallel parts, each in file order.
    #[must_use]
    pub fn part_names(&self) -> Vec<&str> {
        let serial = self.serial.iter().map(|p| p.name.as_str());
        serial
            .chain(self.parallel.iter().map(|p| p.name.as_str()))
            .collect()
    }

    /// The name of a part.
    #[must_use]
    pub fn part_name(&self, id: PartId) -> &str {
        match id {
            PartId::Serial(i) => &self.serial[i].name,
            PartId::Parallel(i) => &self.parallel[i].name,
        }
    }

    /// The part named `name`.
    #[must_use]
    pub fn part_id(&self, name: &str) -> Option<PartId> {
        let serial = self.serial.iter().position(|p| p.name == name);
        serial.map(PartId::Serial).or_else(|| {
            let parallel = self.parallel.iter().position(|p| p.name == name);
            parallel.map(PartId::Parallel)
        })
    }

    /// The whole robot's actuated joints as `part.joint` (`arm.d1`, `wrist.leg1.l`), parts in
    /// [`Composition::order`]: the order of the whole robot's actuator vectors.
    #[must_use]
    pub fn actuated_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        for &id in &self.composition.order {
            match id {
                PartId::Serial(i) => {
                    let p = &self.serial[i];
                    names.extend(p.joints.iter().map(|j| format!("{}.{}", p.name, j.name)));
                }
                PartId::Parallel(i) => {
                    let p = &self.parallel[i];
                    names.extend(p.actuated_names().iter().map(|n| format!("{}.{n}", p.name)));
                }
            }
        }
        names
    }

    /// Revolute or prismatic, per actuator in the order of [`Self::actuated_names`].
    #[must_use]
    pub fn actuated_kinds(&self) -> Vec<JointKind> {
        self.actuated_joints().iter().map(|j| j.kind).collect()
    }

    /// Per coordinate of task group `group`, in order, whether it is an angle (rad; else a
    /// length, m).
    #[must_use]
    pub fn task_angles(&self, group: &super::TaskGroup) -> Vec<bool> {
        match &group.source {
            super::TaskSource::Part(PartId::Serial(i)) => self.serial[*i]
                .task
                .iter()
                .map(|t| t.axis.is_rotation())
                .collect(),
            super::TaskSource::Part(PartId::Parallel(i)) => {
                let motion = &self.parallel[*i].motion;
                (0..group.dim()).map(|k| motion.is_angle(k)).collect()
            }
            super::TaskSource::Frame { coordinates, .. } => {
                coordinates.iter().map(|t| t.axis.is_rotation()).collect()
            }
        }
    }

    /// The actuators' joints (their kinds, limits), in the order of [`Self::actuated_names`].
    #[must_use]
    pub fn actuated_joints(&self) -> Vec<&Joint> {
        let mut joints = Vec::new();
        for &id in &self.composition.order {
            match id {
                PartId::Serial(i) => joints.extend(&self.serial[i].joints),
                PartId::Parallel(i) => {
                    for c in &self.parallel[i].chains {
                        joints.extend(&c.serial.joints[..c.actuated]);
                    }
                }
            }
        }
        joints
    }

    /// The mass of everything that moves relative to the ground, kg: every link of the serial
    /// parts and every chain link and platform of the parallel parts, with the payloads that a
    /// mounted part does not replace.
    #[must_use]
    pub fn moving_mass(&self) -> f64 {
        let serial: f64 = self
            .serial
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let payload = if self.payload_replaced(PartId::Serial(i)) {
                    0.0
                } else {
                    p.payload.mass
                };
                p.moving_mass() - p.payload.mass + payload
            })
            .sum();
        serial
            + self
                .parallel
                .iter()
                .map(ParallelModel::moving_mass)
                .sum::<f64>()
    }

    /// True when a part mounted on `id`'s flange replaces its payload in the whole robot.
    #[must_use]
    pub fn payload_replaced(&self, id: PartId) -> bool {
        self.composition.children(id).any(|m| m.replaces_payload)
    }
}
