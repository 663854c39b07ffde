//! A whole robot: its named parts.

use super::{ParallelModel, SerialModel};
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
}
