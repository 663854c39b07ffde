//! Command failures and their exit codes.

use std::fmt;
use std::process::ExitCode;

/// Why a command failed; printed on stderr.
#[derive(Debug)]
pub enum Failure {
    /// The description is invalid or a request has no answer: exit 1.
    Rejected(String),
    /// The command was used wrongly (unknown part, wrong number of values): exit 1, as
    /// the contract asks for errors of the request.
    Request(String),
}

impl Failure {
    pub fn exit_code(&self) -> ExitCode {
        match self {
            Self::Rejected(_) | Self::Request(_) => ExitCode::from(1),
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Rejected(m) => f.write_str(m),
            Self::Request(m) => write!(f, "error: {m}"),
        }
    }
}

/// Writes `text` to standard output. A reader that closes the pipe early (`agebot check FILE |
/// head -1`) has had what it wanted: that ends the command quietly, never with a panic (which
/// `print!` gives on a closed pipe).
///
/// # Errors
/// Any other failure to write, as a request error.
pub fn stdout(text: &str) -> Result<(), Failure> {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Failure::Request(format!(
            "cannot write to standard output: {e}"
        ))),
    }
}

impl From<agebot_model::description::LoadError> for Failure {
    fn from(e: agebot_model::description::LoadError) -> Self {
        match e {
            agebot_model::description::LoadError::Io { .. } => Self::Request(e.to_string()),
            agebot_model::description::LoadError::Invalid { .. } => Self::Rejected(e.to_string()),
            // A kind of failure a later library adds: reported, as a file that cannot be read.
            _ => Self::Request(e.to_string()),
        }
    }
}

impl From<agebot_model::Error> for Failure {
    fn from(e: agebot_model::Error) -> Self {
        match e {
            agebot_model::Error::Load(e) => e.into(),
            // The command names the file itself (`agebot eval` prefixes it).
            agebot_model::Error::Request { message, .. } => Self::Request(message),
            other => Self::Request(other.to_string()),
        }
    }
}
