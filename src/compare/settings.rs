//! What a comparison runs on: its designs, scenarios, payload and workspace group, from the
//! flags and a comparison file (docs/comparison-format.md). Nothing is assumed for designs
//! that state none: the message says what to pass.

use crate::cli::CompareArgs;
use crate::report::Failure;
use agebot_model::comparison::ComparisonFile;
use std::path::{Path, PathBuf};

/// The directory searched for a comparison file naming the given designs, relative to the
/// working directory (as the bundled paths are).
pub const COMPARISON_DIR: &str = "comparisons";

/// The payload as stated, and where its figure comes from.
#[derive(Clone, Debug)]
pub struct Payload {
    /// kg.
    pub mass: f64,
    /// `the paper's`, `--payload`, ...
    pub source: Option<String>,
}

/// A comparison's settings, resolved.
pub struct Settings {
    /// The designs, as given (or as the comparison file resolves them).
    pub designs: Vec<PathBuf>,
    /// The scenario files, or the message saying what to pass (reported once the designs
    /// have loaded, so that a design's own error comes first).
    pub scenarios: Result<Vec<PathBuf>, String>,
    /// The payload and where its figure comes from, or the message saying what to pass.
    pub payload: Result<Payload, String>,
    /// The workspace's task group, if stated.
    pub workspace_group: Option<String>,
    /// The comparison file the settings came from, for its located checks.
    pub file: Option<ComparisonFile>,
}

/// Resolves the settings: `--comparison`'s file, else (without `--scenario`) the file of
/// [`COMPARISON_DIR`] that names the given designs; flags override the file.
pub fn resolve(args: &CompareArgs) -> Result<Settings, Failure> {
    let file = match &args.comparison {
        Some(path) => Some(ComparisonFile::from_path(path)?),
        None if args.scenario.is_empty() => find(&args.designs)?,
        None => None,
    };
    let designs = if args.designs.is_empty() {
        file.as_ref().map(|f| f.designs.clone()).unwrap_or_default()
    } else {
        args.designs.clone()
    };
    let scenarios = if args.scenario.is_empty() {
        match &file {
            Some(f) => Ok(f.scenarios.clone()),
            None => Err(nothing_stated(&designs)),
        }
    } else {
        Ok(args.scenario.clone())
    };
    let payload = match (args.payload, &file) {
        (Some(mass), _) => Ok(Payload {
            mass,
            source: Some("--payload".into()),
        }),
        (None, Some(f)) => Ok(Payload {
            mass: f.payload,
            source: f.payload_source.clone(),
        }),
        (None, None) => Err(
            "no payload for the payload-to-moving-mass ratio: pass --payload KG, or state `payload:` in a comparison file (--comparison FILE, docs/comparison-format.md)".into(),
        ),
    };
    let workspace_group = args
        .workspace_group
        .clone()
        .or_else(|| file.as_ref().and_then(|f| f.workspace_group.clone()));
    Ok(Settings {
        designs,
        scenarios,
        payload,
        workspace_group,
        file,
    })
}

/// The message for designs that no comparison file names, run without `--scenario`.
fn nothing_stated(designs: &[PathBuf]) -> String {
    let names: Vec<String> = designs
        .iter()
        .map(|d| format!("`{}`", d.display()))
        .collect();
    format!(
        "no scenarios to compare {} on: no comparison file in `{COMPARISON_DIR}/` names these designs. Pass --scenario FILE... and --payload KG (and --workspace-group GROUP to choose the task group whose workspace is measured), or --comparison FILE stating them (docs/comparison-format.md)",
        names.join(" and ")
    )
}

/// The comparison file of [`COMPARISON_DIR`] whose designs are the given ones (the same files,
/// in any order): none when the directory is missing or no file names them; an error when a
/// file there is invalid or two name them.
fn find(designs: &[PathBuf]) -> Result<Option<ComparisonFile>, Failure> {
    let Ok(entries) = std::fs::read_dir(COMPARISON_DIR) else {
        return Ok(None);
    };
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    paths.sort();
    let wanted = canonical_set(designs);
    let Some(wanted) = wanted else {
        return Ok(None);
    };
    let mut found: Option<ComparisonFile> = None;
    for path in paths {
        let file = ComparisonFile::from_path(&path)?;
        if canonical_set(&file.designs).as_ref() != Some(&wanted) {
            continue;
        }
        if let Some(first) = &found {
            return Err(Failure::Request(format!(
                "`{}` and `{}` both name these designs; choose one with --comparison",
                first.source_name, file.source_name
            )));
        }
        found = Some(file);
    }
    Ok(found)
}

/// The files' canonical paths, sorted (`None` when one cannot be resolved: it is reported
/// when the design is loaded).
fn canonical_set(files: &[PathBuf]) -> Option<Vec<PathBuf>> {
    let mut set = files
        .iter()
        .map(|f| Path::new(f).canonicalize().ok())
        .collect::<Option<Vec<_>>>()?;
    set.sort();
    Some(set)
}
