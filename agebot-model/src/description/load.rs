//! Parsing a robot file into its description, with located, path-naming errors.

use super::RobotDesc;
use crate::diagnostics::{Diagnostic, Location};
use crate::suggest::did_you_mean;
use std::cell::RefCell;

/// Why a robot file could not be loaded.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LoadError {
    /// The file could not be read.
    #[error("cannot read `{path}`: {reason}")]
    Io {
        /// The path as given.
        path: String,
        /// What the operating system said, or why the file was refused.
        reason: String,
    },
    /// The file was read but is not a valid description; every problem found is listed.
    #[error("{}", crate::diagnostics::render_all_of(.diagnostics, .source_name, .source_text, .kind))]
    Invalid {
        /// What the file should have been: `robot description`, `scenario`.
        kind: &'static str,
        /// The file name shown in messages.
        source_name: String,
        /// The file's text (for excerpts).
        source_text: String,
        /// The problems, sorted by location.
        diagnostics: Vec<Diagnostic>,
    },
}

/// Parses YAML text into a [`RobotDesc`].
///
/// Syntax and type errors (the parser stops at the first one) come back as one
/// [`Diagnostic`] with the line, column and field path; unknown fields and unknown values get a
/// did-you-mean. The parser is panic-free and enforces budgets against alias bombs, deep
/// nesting and huge inputs; duplicate keys are rejected.
///
/// # Errors
/// The diagnostic of the first syntax or type error.
pub fn from_str(text: &str) -> Result<RobotDesc, Diagnostic> {
    parse_yaml(
        text,
        "a robot file needs at least `name:` and one part, see docs/robot-format.md",
    )
}

/// Parses YAML text into any description type, with the errors of [`from_str`];
/// `empty_help` is the hint for an empty or truncated file.
pub(crate) fn parse_yaml<T: serde::de::DeserializeOwned>(
    text: &str,
    empty_help: &str,
) -> Result<T, Diagnostic> {
    let options = serde_saphyr::options! { with_snippet: false };
    let path = RefCell::new(String::new());
    let result = serde_saphyr::with_deserializer_from_str_with_options(text, options, |de| {
        serde_path_to_error::deserialize(de).map_err(|e| {
            *path.borrow_mut() = e.path().to_string();
            e.into_inner()
        })
    });
    result.map_err(|e| {
        let mut location = e.location().as_ref().and_then(Location::from_yaml);
        // `Spanned<T>` shows up as a `.value` segment; the user never wrote it.
        let path = path.into_inner().replace(".value", "");
        // `?` is serde_path_to_error's segment for a key the parser never read.
        let path = path.strip_suffix(".?").map_or(path.clone(), str::to_string);
        let path = if path == "." || path == "?" {
            String::new()
        } else {
            path
        };
        let message = e.to_string();
        // A missing field has no text: point at the mapping that lacks it (where it starts),
        // not where the parser noticed (its last key).
        if message.contains("missing field `")
            && let Some(start) = super::located::start_of(text, &path)
        {
            location = Some(start);
        }
        let diagnostic = diagnostic_from_parser(&message, path, location, empty_help);
        // An indentation mistake is reported where the parser noticed it, in its terms: the
        // hint names the line that is wrong and the indentation it needs.
        match location.and_then(|l| super::indentation::hint(text, &message, l.line)) {
            Some(hint) => diagnostic.help(hint),
            None => diagnostic,
        }
    })
}

/// The largest description file accepted: a description is a few kilobytes; refusing a huge
/// file up front keeps a mistaken path (a log, a mesh) from taking the machine's memory.
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// Reads a description file as text: `(the name shown in messages, the text)`. `what` names
/// the kind of file in messages (`robot file`, `scenario file`).
///
/// # Errors
/// [`LoadError::Io`] when the file cannot be read, is a directory, is larger than
/// [`MAX_FILE_BYTES`] or is not UTF-8 text.
pub fn read_source(path: &std::path::Path, what: &str) -> Result<(String, String), LoadError> {
    let shown = path.display().to_string();
    let io = |reason: String| LoadError::Io {
        path: shown.clone(),
        reason,
    };
    let meta = std::fs::metadata(path).map_err(|e| io(e.to_string()))?;
    if meta.is_dir() {
        return Err(io(format!("it is a directory, not a {what}")));
    }
    // A regular file's size is known up front; a device or a pipe (`/dev/zero`, a FIFO) says
    // 0 and is bounded while it is read.
    if meta.len() > MAX_FILE_BYTES {
        return Err(io(format!(
            "the file has {} bytes; a {what} is limited to {MAX_FILE_BYTES}",
            meta.len()
        )));
    }
    let file = std::fs::File::open(path).map_err(|e| io(e.to_string()))?;
    let text = read_bounded(file, &shown, what)?;
    Ok((shown, text))
}

/// Reads a description from any reader (a file, standard input) as UTF-8 text, at most
/// [`MAX_FILE_BYTES`]: past the limit it stops reading and refuses, so an endless stream
/// (`/dev/zero`, a pipe) costs at most the limit in memory. `shown` names the source in
/// messages, `what` its kind (`robot file`).
///
/// # Errors
/// [`LoadError::Io`] when reading fails, the text is longer than [`MAX_FILE_BYTES`] or is not
/// UTF-8.
pub fn read_bounded(
    reader: impl std::io::Read,
    shown: &str,
    what: &str,
) -> Result<String, LoadError> {
    use std::io::Read as _;
    let io = |reason: String| LoadError::Io {
        path: shown.to_string(),
        reason,
    };
    let mut bytes = Vec::new();
    reader
        .take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| io(e.to_string()))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(io(format!(
            "it holds more than {MAX_FILE_BYTES} bytes (read stopped there); a {what} is limited to {MAX_FILE_BYTES}"
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        io(format!(
            "it is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// Turns the parser's message into ours: the location prefix is dropped (the renderer prints
/// it), and serde's "unknown field/variant ..., expected one of ..." gets a did-you-mean.
fn diagnostic_from_parser(
    raw: &str,
    path: String,
    location: Option<Location>,
    empty_help: &str,
) -> Diagnostic {
    let first_line = raw.lines().next().unwrap_or(raw);
    let message = strip_location_suffix(strip_location_prefix(first_line)).to_string();
    if let Some((message, help)) = reworded(&message) {
        return Diagnostic::new(path, message).at(location).help(help);
    }
    let message = match message.strip_prefix(NOT_A_QUANTITY) {
        Some(found) => format!("{NOT_A_QUANTITY}{found} ({})", unit_hint(&path)),
        None => message,
    };
    let mut diagnostic = Diagnostic::new(path, message.clone()).at(location);
    if let Some((word, expected)) = unknown_word_and_expected(&message) {
        let candidates: Vec<&str> = expected
            .split(',')
            .map(|c| c.trim().trim_matches('`'))
            .filter(|c| !c.is_empty())
            .collect();
        if let Some(best) = did_you_mean(word, candidates.iter().copied()) {
            diagnostic = diagnostic.help(format!("did you mean `{best}`?"));
        }
    }
    if message.contains("end of input") || message.is_empty() {
        diagnostic = diagnostic.help(empty_help);
    }
    diagnostic
}

/// How [`super::Quantity`]'s refusal of a string starts; the field's kind completes it.
const NOT_A_QUANTITY: &str = "expected a number or an angle like `90deg`, found ";

/// What a number field at `path` takes, for a value that is neither a number nor an angle
/// with its unit (`0.44m`, `-90grad`): the fields of lengths, of angles, and the lists that
/// mix both (a point `at: [x, y, z, phi]`, a joint `offset`, which follows the joint's type).
fn unit_hint(path: &str) -> &'static str {
    let field = path
        .rsplit('.')
        .next()
        .unwrap_or("")
        .split('[')
        .next()
        .unwrap_or("");
    match field {
        "a" | "d" => "lengths are plain numbers in metres",
        "alpha" | "theta" | "zero" | "twist" | "gamma" | "rpy" | "rotation" => {
            "an angle: radians as a plain number, or with its unit: `90deg`, `90°`, `1.5708rad`"
        }
        _ => {
            "lengths are plain numbers in metres; angles are radians, or carry `deg`, `°` or `rad`"
        }
    }
}

/// The parser's messages that speak of its own API or its internals, in the user's terms.
fn reworded(message: &str) -> Option<(String, &'static str)> {
    // `.nan`, `.inf`: the parser refuses non-finite floats, in its own words.
    if let Some(rest) = message.strip_prefix("non-finite float `")
        && let Some((value, _)) = rest.split_once('`')
    {
        return Some((
            format!("`{value}` is not a finite number"),
            "write a finite number (`.nan` and `.inf` are YAML's NaN and infinity)",
        ));
    }
    if let Some(rest) = message.strip_prefix("duplicate mapping key: ") {
        let key = rest
            .split(", set DuplicateKeyPolicy")
            .next()
            .unwrap_or(rest);
        return Some((
            format!("duplicate key `{key}`"),
            "a key appears once in a mapping; remove or rename the repeated one",
        ));
    }
    let (message, help) = match message {
        m if m.starts_with("multiple YAML documents detected") => (
            "the file holds several YAML documents",
            "a robot file is one document: remove the `---` separators, or split the file",
        ),
        "expected string scalar" => (
            "expected a string",
            "write a plain value, e.g. `name: arm` (not a list or a mapping)",
        ),
        "expected mapping start" => (
            "expected a mapping",
            "write `key: value` entries here (see docs/robot-format.md)",
        ),
        "expected sequence start" => (
            "expected a list",
            "write a list here: `[a, b]` or lines starting with `- `",
        ),
        "invalid floating point" => ("expected a number", "write a plain number, e.g. `2.5`"),
        "invalid u32" => (
            "expected a whole number from 0 to 4294967295",
            "write a plain non-negative integer, e.g. `3`",
        ),
        _ => return None,
    };
    Some((message.to_string(), help))
}

fn strip_location_prefix(message: &str) -> &str {
    // The parser prefixes "line N column M: " when it knows the position.
    if let Some(rest) = message.strip_prefix("line ")
        && let Some((_, tail)) = rest.split_once(": ")
        && rest.split_whitespace().nth(1) == Some("column")
    {
        return tail;
    }
    message
}

fn strip_location_suffix(message: &str) -> &str {
    // ... and sometimes appends " at line N, column M" (or " at line N").
    if let Some(i) = message.rfind(" at line ") {
        let tail = &message[i + " at line ".len()..];
        if tail
            .chars()
            .all(|c| c.is_ascii_digit() || c == ',' || c == ' ' || "column".contains(c))
        {
            return &message[..i];
        }
    }
    message
}

/// From "unknown field `alpah`, expected one of `a`, `b`" returns ("alpah", "`a`, `b`").
fn unknown_word_and_expected(message: &str) -> Option<(&str, &str)> {
    let rest = message
        .strip_prefix("unknown field `")
        .or_else(|| message.strip_prefix("unknown variant `"))?;
    let (word, rest) = rest.split_once('`')?;
    let expected = rest
        .strip_prefix(", expected one of ")
        .or_else(|| rest.strip_prefix(", expected "))?;
    Some((word, expected))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_field_gets_path_line_and_suggestion() {
        let text = "name: r\nserial:\n  - name: arm\n    gravity: [0, 0, -9.81]\n    joints:\n      - name: q1\n        type: revolute\n        alpah: 0\n";
        let d = from_str(text).unwrap_err();
        assert!(d.message.contains("unknown field `alpah`"), "{d:?}");
        assert_eq!(d.location, Some(Location { line: 8, column: 9 }));
        assert_eq!(d.path, "serial[0].joints[0].alpah");
        assert_eq!(d.help.as_deref(), Some("did you mean `alpha`?"));
    }

    #[test]
    fn unknown_joint_type_suggests_the_nearest() {
        let text = "name: r\nserial:\n  - name: arm\n    gravity: [0, 0, -9.81]\n    joints:\n      - name: q1\n        type: revolut\n";
        let d = from_str(text).unwrap_err();
        assert!(d.message.contains("unknown variant `revolut`"), "{d:?}");
        assert_eq!(d.help.as_deref(), Some("did you mean `revolute`?"));
        assert_eq!(d.location.map(|l| l.line), Some(7));
    }
}
