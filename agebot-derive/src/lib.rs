//! `#[derive(Robot)]`: build-time code generation for agebot robots (see the code-generation
//! issue). For now the crate only reserves the name; the generator lives in `agebot-model`.
