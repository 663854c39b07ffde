//! The comparison file (docs/comparison-format.md): which designs `agebot compare` sets side by
//! side, along which scenarios, with which payload and which task group's workspace. These are
//! properties of a comparison, not of the tool: the bundled pairs state them in
//! `comparisons/*.yaml`, and designs without a file get a message saying what to pass.

use crate::description::{self, LoadError, Spanned};
use crate::diagnostics::{Diagnostic, Diagnostics, at};
use crate::model::Robot;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A comparison file as written, before validation.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComparisonDesc {
    /// The designs, relative to the comparison file (two or more; the claims read the second
    /// against the first).
    pub designs: Spanned<Vec<Spanned<String>>>,
    /// The scenarios every design runs, relative to the comparison file.
    pub scenarios: Spanned<Vec<Spanned<String>>>,
    /// The payload of the payload-to-moving-mass ratio.
    pub payload: PayloadDesc,
    /// The task group whose frame's workspace is measured (default: the first task group of
    /// the first design that every design has).
    #[serde(default)]
    pub workspace_group: Option<Spanned<String>>,
}

/// The payload: its mass, and where the figure comes from (shown in the report).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PayloadDesc {
    /// kg.
    pub mass: Spanned<f64>,
    /// Where the figure comes from, for the report's assumptions (`the paper's`).
    #[serde(default)]
    pub source: Option<String>,
}

/// A checked comparison file.
#[derive(Clone, Debug, PartialEq)]
pub struct ComparisonFile {
    /// The file as shown in messages.
    pub source_name: String,
    /// The designs, resolved against the file's directory.
    pub designs: Vec<PathBuf>,
    /// The scenarios, resolved against the file's directory.
    pub scenarios: Vec<PathBuf>,
    /// The payload, kg.
    pub payload: f64,
    /// Where the payload's figure comes from.
    pub payload_source: Option<String>,
    /// The workspace's task group, if stated.
    pub workspace_group: Option<String>,
    /// The file's text and the group's location, for [`ComparisonFile::check_group`]'s error.
    text: String,
    group_at: Option<crate::diagnostics::Location>,
}

/// The most designs a comparison file may list (each is run along every scenario).
pub const MAX_DESIGNS: usize = 16;

/// The most scenarios a comparison file may list.
pub const MAX_SCENARIOS: usize = 64;

impl ComparisonFile {
    /// Reads and checks a comparison file (its own fields; the designs and scenarios it names
    /// are read by the caller, each with its own located errors).
    ///
    /// # Errors
    /// [`LoadError`]: the file cannot be read, or every problem of its fields, located.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, LoadError> {
        let path = path.as_ref();
        let (shown, text) = description::read_source(path, "comparison file")?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Self::from_str(&shown, &text, &dir)
    }

    /// Parses and checks a comparison file; relative paths are resolved against `dir`.
    ///
    /// # Errors
    /// As [`ComparisonFile::from_path`].
    pub fn from_str(source_name: &str, text: &str, dir: &Path) -> Result<Self, LoadError> {
        let invalid = |diagnostics| LoadError::Invalid {
            kind: "comparison",
            source_name: source_name.to_string(),
            source_text: text.to_string(),
            diagnostics,
        };
        let d: ComparisonDesc = description::parse_yaml(
            text,
            "a comparison file needs `designs:`, `scenarios:` and `payload:`, see docs/comparison-format.md",
        )
        .map_err(|d| invalid(vec![d]))?;
        let mut cx = Diagnostics::default();
        let n = d.designs.value.len();
        if !(2..=MAX_DESIGNS).contains(&n) {
            cx.push(
                Diagnostic::new(
                    "designs",
                    format!("a comparison sets 2 to {MAX_DESIGNS} designs side by side, not {n}"),
                )
                .at(at(&d.designs))
                .help("list the robot files, e.g. `designs: [../robots/agebot.yaml, ../robots/agebot-2scara.yaml]`"),
            );
        }
        let n = d.scenarios.value.len();
        if !(1..=MAX_SCENARIOS).contains(&n) {
            cx.push(
                Diagnostic::new(
                    "scenarios",
                    format!("a comparison runs 1 to {MAX_SCENARIOS} scenarios, not {n}"),
                )
                .at(at(&d.scenarios))
                .help("list scenario files, e.g. `scenarios: [../scenarios/agebot-arm.yaml]`"),
            );
        }
        for (field, list) in [("designs", &d.designs), ("scenarios", &d.scenarios)] {
            for (i, s) in list.value.iter().enumerate() {
                if s.value.trim().is_empty() {
                    cx.push(
                        Diagnostic::new(format!("{field}[{i}]"), "the file name is empty")
                            .at(at(s)),
                    );
                }
            }
        }
        let payload = d.payload.mass.value;
        if !(payload.is_finite() && payload > 0.0) {
            cx.push(
                Diagnostic::new(
                    "payload.mass",
                    format!("the payload {payload} kg is not positive"),
                )
                .at(at(&d.payload.mass)),
            );
        }
        if !cx.is_empty() {
            return Err(invalid(cx.into_sorted()));
        }
        let resolve = |list: &Spanned<Vec<Spanned<String>>>| {
            list.value.iter().map(|s| dir.join(&s.value)).collect()
        };
        Ok(Self {
            source_name: source_name.to_string(),
            designs: resolve(&d.designs),
            scenarios: resolve(&d.scenarios),
            payload,
            payload_source: d.payload.source,
            workspace_group: d.workspace_group.as_ref().map(|g| g.value.clone()),
            text: text.to_string(),
            group_at: d.workspace_group.as_ref().and_then(at),
        })
    }

    /// Checks the stated workspace group against the designs: every design must have it.
    ///
    /// # Errors
    /// [`LoadError::Invalid`] located at `workspace_group:`, naming the design that lacks it
    /// and the groups it has.
    pub fn check_group(&self, robots: &[Robot]) -> Result<(), LoadError> {
        let Some(group) = &self.workspace_group else {
            return Ok(());
        };
        for robot in robots {
            if !robot.composition.task.iter().any(|g| &g.name == group) {
                let names: Vec<String> = robot
                    .composition
                    .task
                    .iter()
                    .map(|g| format!("`{}`", g.name))
                    .collect();
                return Err(LoadError::Invalid {
                    kind: "comparison",
                    source_name: self.source_name.clone(),
                    source_text: self.text.clone(),
                    diagnostics: vec![
                        Diagnostic::new(
                            "workspace_group",
                            format!("robot `{}` has no task group `{group}`", robot.name),
                        )
                        .at(self.group_at)
                        .help(format!(
                            "a task group of every design: `{}` has {}",
                            robot.name,
                            names.join(", ")
                        )),
                    ],
                });
            }
        }
        Ok(())
    }
}
