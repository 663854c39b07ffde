//! Reading the files a command names. Every file is read once, and at most
//! `agebot_model::model::MAX_FILE_BYTES`: `agebot check /dev/zero` stops at the limit and says so. A path `-` is
//! standard input, as Unix tools read it (`cat robot.yaml | agebot check -`); a stream can be
//! read once, so a command takes `-` for one of its files at most.

use crate::cli::UrdfChain;
use crate::report::Failure;
use agebot_model::description::{read_bounded, read_source};
use agebot_model::model::Robot;
use agebot_model::scenario::Scenario;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

/// The name standard input has in messages (`--> <stdin>:3:7`).
pub const STDIN_NAME: &str = "<stdin>";

/// Whether this process has read standard input already.
static STDIN_READ: AtomicBool = AtomicBool::new(false);

/// A file's text and the name messages show for it.
pub struct Text {
    /// The path as given, or [`STDIN_NAME`].
    pub shown: String,
    pub text: String,
}

/// A robot description and the text it was loaded from (its hash picks generated code).
pub struct LoadedRobot {
    pub robot: Robot,
    pub source: Text,
}

/// Whether `path` names standard input.
pub fn is_stdin(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// Reads `path` (or standard input for `-`) as text; `what` names the kind of file in
/// messages (`robot file`).
pub fn read(path: &Path, what: &str) -> Result<Text, Failure> {
    if !is_stdin(path) {
        let (shown, text) = read_source(path, what)?;
        return Ok(Text { shown, text });
    }
    if STDIN_READ.swap(true, Ordering::SeqCst) {
        return Err(Failure::Request(
            "standard input (`-`) can be read once: give the other files by their paths".into(),
        ));
    }
    let text = read_bounded(std::io::stdin().lock(), STDIN_NAME, what)?;
    Ok(Text {
        shown: STDIN_NAME.into(),
        text,
    })
}

/// Reads and validates a robot description: YAML, or a URDF file (by its `.urdf` extension,
/// or on standard input by its leading `<`), imported with `chain`'s choice of links and then
/// loaded like YAML. For a URDF, the source text is the imported YAML: its hash picks the
/// generated code of that chain (the same URDF with another `--tip` is another model).
pub fn robot(path: &Path, chain: &UrdfChain) -> Result<LoadedRobot, Failure> {
    let robot = library_robot(path, chain)?;
    let shown = robot.source_name();
    let (robot, text) = robot.into_parts();
    Ok(LoadedRobot {
        robot,
        source: Text { shown, text },
    })
}

/// [`robot`] as the library's facade holds it (`agebot eval` evaluates through it).
pub fn library_robot(path: &Path, chain: &UrdfChain) -> Result<agebot_model::Robot, Failure> {
    let source = read(path, "robot file")?;
    let is_urdf = agebot_model::urdf::import::is_urdf_path(path)
        || (is_stdin(path)
            && source
                .text
                .trim_start_matches('\u{feff}')
                .trim_start()
                .starts_with('<'));
    if !is_urdf && let Some(flag) = chain.flag() {
        return Err(Failure::Request(format!(
            "{flag} applies to a URDF file; `{}` is read as YAML (a URDF file ends in `.urdf`)",
            source.shown
        )));
    }
    let mut links = agebot_model::UrdfChain::default();
    links.base.clone_from(&chain.base);
    links.tip.clone_from(&chain.tip);
    links.gravity = gravity(chain)?;
    Ok(agebot_model::Robot::from_source(
        &source.shown,
        &source.text,
        is_urdf,
        &links,
    )?)
}

/// The `--gravity` of a URDF import, checked.
fn gravity(chain: &UrdfChain) -> Result<Option<[f64; 3]>, Failure> {
    match &chain.gravity {
        None => Ok(None),
        Some(g) => {
            g.check_plain("gravity").map_err(Failure::Request)?;
            match g.0[..] {
                [x, y, z] => Ok(Some([x, y, z])),
                _ => Err(Failure::Request(format!(
                    "--gravity has {} values; it takes 3 (m/s² in the root link's frame)",
                    g.0.len()
                ))),
            }
        }
    }
}

/// The YAML of the URDF `source`'s chain (`agebot import`).
pub fn imported(source: &Text, chain: &UrdfChain, name: Option<&str>) -> Result<String, Failure> {
    let options = agebot_model::urdf::import::ImportOptions {
        base: chain.base.as_deref(),
        tip: chain.tip.as_deref(),
        name,
        gravity: gravity(chain)?,
    };
    Ok(agebot_model::urdf::import::to_yaml(
        &source.shown,
        &source.text,
        &options,
    )?)
}

/// Reads a scenario file's text (checked against each robot by [`scenario`]).
pub fn scenario_text(path: &Path) -> Result<Text, Failure> {
    read(path, "scenario file")
}

/// Checks a scenario's text against `robot`.
pub fn scenario(text: &Text, robot: &Robot) -> Result<Scenario, Failure> {
    Scenario::from_str(&text.shown, &text.text, robot).map_err(Failure::from)
}
