//! Loading a robot: a YAML description, or a URDF chain imported as `agebot import` does.

use super::whole::ALL;
use super::{Error, ParallelPart, Part, SerialPart, WholePart};
use crate::description::read_source;
use crate::model;
use crate::suggest::did_you_mean;
use crate::urdf::import::{ImportOptions, is_urdf_path, to_yaml};
use std::path::Path;

/// Which chain of a URDF file to import (`agebot eval --base/--tip/--gravity`); ignored for
/// YAML. The defaults are the importer's: the root link, the end of the only chain of moving
/// joints, gravity `[0, 0, -9.81]`.
#[derive(Clone, Debug, Default)]
#[non_exhaustive]
pub struct UrdfChain {
    /// The link the chain starts at.
    pub base: Option<String>,
    /// The link the chain ends at (the tool frame).
    pub tip: Option<String>,
    /// Gravity in the root link's frame, m/s².
    pub gravity: Option<[f64; 3]>,
}

impl UrdfChain {
    /// The chain that ends at link `tip`.
    #[must_use]
    pub fn to_tip(tip: &str) -> Self {
        Self {
            tip: Some(tip.to_string()),
            ..Self::default()
        }
    }
}

/// A validated robot description and the file it came from.
#[derive(Clone, Debug)]
pub struct Robot {
    model: model::Robot,
    /// The path as given: request errors name it.
    file: String,
    /// The YAML the model was loaded from (for a URDF file, the imported YAML): its hash
    /// picks the generated code of this robot.
    source_text: String,
    /// Whether the file is a URDF, whose YAML the importer wrote.
    imported: bool,
}

impl Robot {
    /// Reads and validates the robot file at `path`: YAML, or a URDF file (by its `.urdf`
    /// extension) whose chain the importer's defaults select.
    ///
    /// # Errors
    /// [`Error::Load`]: the file cannot be read, or every problem found in it, each at its
    /// `file:line:column` and field.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, Error> {
        Self::from_path_with(path, &UrdfChain::default())
    }

    /// [`Robot::from_path`] with the chain of a URDF file chosen.
    ///
    /// # Errors
    /// As [`Robot::from_path`].
    pub fn from_path_with(path: impl AsRef<Path>, chain: &UrdfChain) -> Result<Self, Error> {
        let path = path.as_ref();
        let (shown, text) = read_source(path, "robot file")?;
        Self::from_source(&shown, &text, is_urdf_path(path), chain)
    }

    /// Validates the description `text`; `origin` names it in messages (a path, `<stdin>`).
    /// The text is a URDF when `origin` ends in `.urdf` or the text starts with `<`.
    ///
    /// # Errors
    /// [`Error::Load`] with every problem found.
    pub fn from_str(origin: &str, text: &str) -> Result<Self, Error> {
        Self::from_str_with(origin, text, &UrdfChain::default())
    }

    /// [`Robot::from_str`] with the chain of a URDF text chosen.
    ///
    /// # Errors
    /// As [`Robot::from_str`].
    pub fn from_str_with(origin: &str, text: &str, chain: &UrdfChain) -> Result<Self, Error> {
        let urdf = is_urdf_path(Path::new(origin))
            || text
                .trim_start_matches('\u{feff}')
                .trim_start()
                .starts_with('<');
        Self::from_source(origin, text, urdf, chain)
    }

    /// The loader of every other constructor and of the command line: `text` read from
    /// `origin`, a URDF when `urdf`. A URDF's chain is imported to YAML and loaded as such;
    /// messages about that YAML name it `origin (imported)`.
    ///
    /// # Errors
    /// [`Error::Load`] with every problem found.
    pub fn from_source(
        origin: &str,
        text: &str,
        urdf: bool,
        chain: &UrdfChain,
    ) -> Result<Self, Error> {
        if !urdf {
            let model = model::Robot::from_str(origin, text)?;
            return Ok(Self {
                model,
                file: origin.to_string(),
                source_text: text.to_string(),
                imported: false,
            });
        }
        let options = ImportOptions {
            base: chain.base.as_deref(),
            tip: chain.tip.as_deref(),
            name: None,
            gravity: chain.gravity,
        };
        let yaml = to_yaml(origin, text, &options)?;
        // A description the importer wrote and the loader refuses is shown as the YAML it is.
        let model = model::Robot::from_str(&format!("{origin} (imported)"), &yaml)?;
        Ok(Self {
            model,
            file: origin.to_string(),
            source_text: yaml,
            imported: true,
        })
    }

    /// The validated model.
    #[must_use]
    pub fn model(&self) -> &model::Robot {
        &self.model
    }

    /// The model and the YAML text it was loaded from.
    #[must_use]
    pub fn into_parts(self) -> (model::Robot, String) {
        (self.model, self.source_text)
    }

    /// The YAML text the model was loaded from (imported, for a URDF file).
    #[must_use]
    pub fn source_text(&self) -> &str {
        &self.source_text
    }

    /// The name the description's messages give its text: the file as given, or for a URDF
    /// file `file (imported)` (the YAML the importer wrote).
    #[must_use]
    pub fn source_name(&self) -> String {
        if self.imported {
            format!("{} (imported)", self.file)
        } else {
            self.file.clone()
        }
    }

    /// The file as given (messages name it).
    #[must_use]
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The robot's name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.model.name
    }

    /// The parts' names, as the description lists them.
    #[must_use]
    pub fn parts(&self) -> Vec<&str> {
        self.model.part_names()
    }

    /// The part `name`, evaluated by the interpreter; `all` (a name no part may have) is the
    /// whole robot, as `agebot eval --part all`.
    ///
    /// # Errors
    /// [`Error::Request`] for a name the robot has no part of (with the list of its parts and
    /// the nearest name).
    pub fn part(&self, name: &str) -> Result<Part<'_>, Error> {
        if let Some(p) = self.model.serial_part(name) {
            return Ok(Part::Serial(SerialPart::new(p, &self.file)));
        }
        if let Some(p) = self.model.parallel_part(name) {
            return Ok(Part::Parallel(ParallelPart::new(p, &self.file)));
        }
        if name == ALL {
            return Ok(Part::Whole(WholePart::new(&self.model, &self.file)));
        }
        Err(Error::request(&self.file, unknown_part(&self.model, name)))
    }
}

/// The message for a part name `robot` has not: its parts, and the nearest name.
#[must_use]
pub fn unknown_part(robot: &model::Robot, name: &str) -> String {
    let names = robot.part_names();
    let hint = did_you_mean(name, names.iter().copied())
        .map_or(String::new(), |s| format!("; did you mean `{s}`?"));
    format!(
        "robot `{}` has no part `{name}` (its parts: {}){hint}",
        robot.name,
        part_list(&names)
    )
}

/// Part names as the messages list them: `` `arm`, `wrist` ``.
#[must_use]
pub fn part_list(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}
