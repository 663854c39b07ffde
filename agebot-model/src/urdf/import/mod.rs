//! URDF import: a URDF file becomes a robot description in agebot's YAML, one serial part
//! with URDF-style joints (`convention: urdf`), which the loader then reads like any other.
//!
//! The stages, one file each:
//! 1. `tree.rs`: the XML (read with `roxmltree`, which keeps every node's position) into a
//!    checked tree of links and joints, each with its line and column;
//! 2. `chain.rs`: the joints from the base link (the root, or `--base`) to the tip link
//!    (`--tip`, or the end of the only chain of moving joints);
//! 3. `fold.rs`: fixed joints into the next joint's origin or the tool frame, links fixed to
//!    a moving link or hanging off the chain into that link's mass properties
//!    ([`rigid_body`]: the parallel-axis theorem);
//! 4. `yaml.rs`: the description's text, with comments saying what was folded, locked, left
//!    out and ignored.
//!
//! Gravity: URDF has none; the description gets `[0, 0, -9.81]` in the root link's frame,
//! z up as ROS's REP 103 has it. Meshes and collision geometry are ignored (noted in the
//! comment). Every problem is a located diagnostic (`file:line:col`, the element's path such as
//! `joint[elbow]/axis@xyz`) naming the element.

mod chain;
mod fold;
pub mod rigid_body;
mod tree;
mod values;
mod yaml;

use crate::description::LoadError;
use crate::diagnostics::Diagnostic;

pub use yaml::GRAVITY;

/// The part's name when `--name` is not given.
pub const DEFAULT_PART: &str = "arm";

/// What to import from a URDF.
#[derive(Clone, Copy, Debug, Default)]
pub struct ImportOptions<'a> {
    /// The link the chain starts at (default: the URDF's root link).
    pub base: Option<&'a str>,
    /// The link the chain ends at, whose frame is the tool frame (default: see `chain.rs`).
    pub tip: Option<&'a str>,
    /// The serial part's name (default [`DEFAULT_PART`]).
    pub name: Option<&'a str>,
    /// Gravity in the root link's frame, m/s² (default [`GRAVITY`]: URDF states none).
    pub gravity: Option<[f64; 3]>,
}

/// True when `path` names a URDF file (its extension is `.urdf`, in any case): the loaders
/// import such a file instead of reading it as YAML.
#[must_use]
pub fn is_urdf_path(path: &std::path::Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
}

/// The robot description (YAML text) of the chain `options` selects in the URDF `text`;
/// `source_name` names the file in messages.
///
/// # Errors
/// [`LoadError::Invalid`] with every problem found, each located in the URDF text: malformed
/// XML, a bad value (a non-unit axis, a negative mass, an inertia that is not positive
/// definite), a tree that is not one tree (a loop, two roots, a joint naming a link that does
/// not exist), a `--base`/`--tip` that does not fit it, a mimic, floating or planar joint on
/// the chain.
pub fn to_yaml(
    source_name: &str,
    text: &str,
    options: &ImportOptions<'_>,
) -> Result<String, LoadError> {
    let invalid = |diagnostics: Vec<Diagnostic>| LoadError::Invalid {
        kind: "robot description",
        source_name: source_name.to_string(),
        source_text: text.to_string(),
        diagnostics,
    };
    let tree = tree::parse(text).map_err(invalid)?;
    let chain = chain::select(&tree, options.base, options.tip).map_err(invalid)?;
    let folded = fold::fold(&tree, &chain);
    // The file's name without its directories: the text (whose hash picks generated code)
    // is then the same whichever directory the file is named from.
    let file_name = std::path::Path::new(source_name)
        .file_name()
        .map_or(source_name.to_string(), |n| {
            n.to_string_lossy().into_owned()
        });
    let header = yaml::Header {
        source_name: &file_name,
        robot: &tree.name,
        part: options.name.unwrap_or(DEFAULT_PART),
        root: &tree.links[tree.root].name,
        base: &tree.links[chain.base].name,
        tip: &tree.links[chain.tip].name,
        gravity: options.gravity,
    };
    Ok(yaml::write(&header, &folded))
}

#[cfg(test)]
mod tests;
