//! The backend `--backend` asks for: the interpreter, or the code compiled in for a file.
//!
//! Generated code is used only for a file whose text is exactly what was compiled in: anything
//! else would be a stale answer.

use crate::cli::Backend;
use crate::report::Failure;
use agebot_model::backend::{
    InterpretedParallel, InterpretedSerial, ParallelBackend, SerialBackend,
};
use agebot_model::model::{ParallelModel, SerialModel};
use std::path::Path;

/// The backend of serial part `part`, loaded from `file`.
pub fn serial_backend<'m>(
    part: &'m SerialModel,
    backend: Backend,
    file: &Path,
) -> Result<Box<dyn SerialBackend + 'm>, Failure> {
    match backend {
        Backend::Interpreted => Ok(Box::new(InterpretedSerial::new(part))),
        Backend::Generated => agebot::generated::serial_backend(source_hash(file)?, &part.name)
            .ok_or_else(|| not_compiled(&part.name, file)),
    }
}

/// [`serial_backend`] for a parallel part.
pub fn parallel_backend<'m>(
    part: &'m ParallelModel,
    backend: Backend,
    file: &Path,
) -> Result<Box<dyn ParallelBackend + 'm>, Failure> {
    match backend {
        Backend::Interpreted => Ok(Box::new(InterpretedParallel::new(part))),
        Backend::Generated => agebot::generated::parallel_backend(source_hash(file)?, &part.name)
            .ok_or_else(|| not_compiled(&part.name, file)),
    }
}

fn source_hash(file: &Path) -> Result<u64, Failure> {
    let text = std::fs::read_to_string(file).map_err(|e| Failure::Request(e.to_string()))?;
    Ok(agebot_model::codegen::source_hash(&text))
}

fn not_compiled(part: &str, file: &Path) -> Failure {
    Failure::Request(format!(
        "no generated code for part `{part}` of `{}` as it is now: the compiled-in descriptions are {}; \
         a file edited since the build needs a rebuild (`cargo build --release`), any other file --backend interpreted",
        file.display(),
        agebot::generated::compiled_list()
    ))
}
