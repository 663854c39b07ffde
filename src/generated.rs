//! The robots of `robots/` compiled in by `#[derive(Robot)]`, and the registry that lets
//! `agebot eval --backend generated` find them by the text of a description.
//!
//! A file is recognised by the hash of its content, so an edited file is refused rather than
//! answered by stale code.

use agebot_model::backend::SerialBackend;

/// The AGEBOT arm, generated from `robots/agebot.yaml`.
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/agebot.yaml", part = "arm")]
pub struct AgebotArm;

/// One compiled-in part.
pub struct Compiled {
    /// The description file, relative to the repository.
    pub file: &'static str,
    /// The part.
    pub part: &'static str,
    /// The hash of the file's text when it was compiled.
    pub source_hash: u64,
    /// The generated code behind the backend trait.
    pub backend: fn() -> Box<dyn SerialBackend>,
}

/// Every compiled-in part.
pub const COMPILED: &[Compiled] = &[Compiled {
    file: "robots/agebot.yaml",
    part: AgebotArm::PART,
    source_hash: AgebotArm::SOURCE_HASH,
    backend: || Box::new(AgebotArm),
}];

/// The generated backend for part `part` of a description whose text hashes to `hash`.
pub fn serial_backend(hash: u64, part: &str) -> Option<Box<dyn SerialBackend>> {
    COMPILED
        .iter()
        .find(|c| c.source_hash == hash && c.part == part)
        .map(|c| (c.backend)())
}

/// A sentence listing the compiled-in files and parts, for error messages.
pub fn compiled_list() -> String {
    COMPILED
        .iter()
        .map(|c| format!("`{}` (part `{}`)", c.file, c.part))
        .collect::<Vec<_>>()
        .join(", ")
}
