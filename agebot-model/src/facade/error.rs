//! The facade's one error type.

use crate::description::LoadError;

/// Why loading a robot or evaluating a part failed. Its message (`Display`) is the one the
/// command line prints for the same file and request (without the command line's `error: `
/// prefix).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The file could not be read, or is not a valid description (YAML or URDF): every problem
    /// found, each at its `file:line:column` and field.
    #[error(transparent)]
    Load(#[from] LoadError),
    /// A request the part cannot answer: a value of the wrong length, an unknown part, an
    /// unreachable pose, a singular configuration. `file` is the description's path as given.
    #[error("{}", prefixed(.file, .message))]
    Request {
        /// The robot file the request is about, as given.
        file: String,
        /// What is wrong, as the command line says it (naming a value by its flag, `--q`).
        message: String,
    },
}

/// `file: message`, unless the message names the file already (as `agebot eval` prints it).
fn prefixed(file: &str, message: &str) -> String {
    if message.contains(file) {
        message.to_string()
    } else {
        format!("{file}: {message}")
    }
}

impl Error {
    /// A request error about `file`.
    pub(crate) fn request(file: &str, message: impl Into<String>) -> Self {
        Self::Request {
            file: file.to_string(),
            message: message.into(),
        }
    }
}
