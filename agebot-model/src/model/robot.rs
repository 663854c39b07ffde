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

/// The largest robot file accepted: a description is a few kilobytes; refusing a huge file
/// up front keeps a mistaken path (a log, a mesh) from taking the machine's memory.
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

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
        let path = path.as_ref();
        let shown = path.display().to_string();
        let io = |reason: String| LoadError::Io {
            path: shown.clone(),
            reason,
        };
        let meta = std::fs::metadata(path).map_err(|e| io(e.to_string()))?;
        if meta.is_dir() {
            return Err(io("it is a directory, not a robot file".into()));
        }
        if meta.len() > MAX_FILE_BYTES {
            return Err(io(format!(
                "the file has {} bytes; robot descriptions are limited to {MAX_FILE_BYTES}",
                meta.len()
            )));
        }
        let bytes = std::fs::read(path).map_err(|e| io(e.to_string()))?;
        let text = String::from_utf8(bytes).map_err(|e| {
            io(format!(
                "it is not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ))
        })?;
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
