//! `#[derive(Robot)]`: straight-line, fixed-size, allocation-free code for one part of a
//! robot description, generated at build time.
//!
//! ```ignore
//! #[derive(agebot_derive::Robot)]
//! #[robot(path = "robots/agebot.yaml", part = "arm")]
//! pub struct AgebotArm;
//!
//! let g = AgebotArm::gravity(&[0.0, 0.3, -0.5, 0.2]);
//! ```
//!
//! `path` is relative to the crate's `Cargo.toml` (`CARGO_MANIFEST_DIR`); `yaml = "..."` gives
//! the description inline instead. A `path` ending in `.urdf` is a URDF file, imported as
//! `agebot import` does (`#[robot(path = "robot.urdf", tip = "tool0")]`; `base = "LINK"`
//! starts the chain elsewhere; `part` is optional, `arm` by default). The flag `no_std` (`#[robot(path = "...", part = "...",
//! no_std)]`) generates code for a `#![no_std]` crate: it calls the `agebot-rt` crate (a
//! dependency of that crate; no heap, maths through `libm`) and leaves out the
//! `SerialBackend`/`ParallelBackend` adapters, which need `Vec`. The build depends on the file: editing it rebuilds. A bad
//! description is a compile error at the attribute, naming the YAML file, line and field, and
//! the only one: the part's functions are emitted beside it as stubs generic over their sizes,
//! so that the call sites do not add errors of their own (`fallback.rs`).
//! The generator itself lives in `agebot_model::codegen`; this crate only locates the
//! description and reports errors (it never panics).

mod attr;
mod fallback;
mod source;

use proc_macro::TokenStream;

/// Generates the models of a robot part as associated functions of the annotated type.
#[proc_macro_derive(Robot, attributes(robot))]
pub fn derive_robot(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as syn::DeriveInput);
    expand(&input)
        .unwrap_or_else(syn::Error::into_compile_error)
        .into()
}

fn expand(input: &syn::DeriveInput) -> syn::Result<proc_macro2::TokenStream> {
    let args = attr::RobotArgs::from_attributes(&input.attrs, &input.ident)?;
    let loaded = match source::load(&args) {
        Ok(loaded) => loaded,
        Err(error) => {
            let mut out = error.into_compile_error();
            out.extend(fallback::items(&input.ident, None, &args.part, args.no_std));
            return Ok(out);
        }
    };
    // On a description error: the error, and the functions as stubs so that the call sites
    // add no errors of their own (fallback.rs).
    let with_fallback = |error: syn::Error| {
        let mut out = error.into_compile_error();
        out.extend(fallback::items(
            &input.ident,
            Some(&loaded.text),
            &args.part,
            args.no_std,
        ));
        out
    };
    // A URDF is imported as `agebot import` does, and its YAML loaded and hashed: the hash is
    // that of the chain the command line imports with the same `--tip`/`--base`.
    let (display_name, text) = if attr::is_urdf(&args.description) {
        let options = agebot_model::urdf::import::ImportOptions {
            base: args.base.as_deref(),
            tip: args.tip.as_deref(),
            name: Some(&args.part)
                .filter(|p| *p != agebot_model::urdf::import::DEFAULT_PART)
                .map(String::as_str),
            gravity: None,
        };
        match agebot_model::urdf::import::to_yaml(&loaded.display_name, &loaded.text, &options) {
            Ok(yaml) => (format!("{} (imported)", loaded.display_name), yaml),
            Err(e) => return Ok(with_fallback(description_errors(&e, args.source_span))),
        }
    } else {
        (loaded.display_name.clone(), loaded.text.clone())
    };
    let src = agebot_model::codegen::Source {
        display_name: &loaded.display_name,
        absolute_path: loaded.absolute_path.as_deref(),
        text: &text,
    };
    let robot = match agebot_model::model::Robot::from_str(&display_name, &text) {
        Ok(robot) => robot,
        Err(e) => return Ok(with_fallback(description_errors(&e, args.source_span))),
    };
    let options = agebot_model::codegen::Options {
        no_std: args.no_std,
    };
    Ok(
        agebot_model::codegen::expand_with(&robot, &args.part, &input.ident, &src, options)
            .unwrap_or_else(|message| with_fallback(syn::Error::new(args.part_span, message))),
    )
}

/// One compile error per problem of the description, all at the `path`/`yaml` literal, each
/// naming the YAML file, line and field (rustc prints the `error:` itself).
fn description_errors(
    e: &agebot_model::description::LoadError,
    span: proc_macro2::Span,
) -> syn::Error {
    use agebot_model::description::LoadError;
    let messages: Vec<String> = match e {
        LoadError::Invalid {
            source_name,
            source_text,
            diagnostics,
            ..
        } => diagnostics
            .iter()
            .map(|d| {
                d.render(source_name, source_text)
                    .trim_start_matches("error: ")
                    .trim_end()
                    .to_string()
            })
            .collect(),
        // Unreadable files, and any kind of failure a later version adds: its own message.
        _ => vec![e.to_string()],
    };
    let mut errors = messages.into_iter().map(|m| syn::Error::new(span, m));
    let mut first = errors
        .next()
        .unwrap_or_else(|| syn::Error::new(span, e.to_string()));
    for more in errors {
        first.combine(more);
    }
    first
}
