//! Parsing `#[robot(path = "...", part = "...")]` (or `yaml = "..."`, and the flag `no_std`;
//! for a URDF file `tip = "LINK"` and `base = "LINK"`, with `part` optional), keeping spans.

use proc_macro2::Span;
use syn::{Attribute, Ident, LitStr};

/// Where the description comes from.
pub enum Description {
    /// A file relative to `CARGO_MANIFEST_DIR`.
    Path(String),
    /// Inline YAML text.
    Inline(String),
}

/// The macro's arguments.
pub struct RobotArgs {
    pub description: Description,
    pub part: String,
    /// The span of the `path`/`yaml` literal: errors of the description point here.
    pub source_span: Span,
    pub part_span: Span,
    /// `no_std`: code for a `#![no_std]` crate (calls `agebot_rt`, no backend adapters).
    pub no_std: bool,
    /// For a URDF file: the chain's tip and base links (`agebot import --tip/--base`).
    pub tip: Option<String>,
    /// See `tip`.
    pub base: Option<String>,
}

/// True when the description is a URDF file (by its `.urdf` extension).
pub fn is_urdf(description: &Description) -> bool {
    match description {
        Description::Path(p) => agebot_model::urdf::import::is_urdf_path(std::path::Path::new(p)),
        Description::Inline(_) => false,
    }
}

impl RobotArgs {
    pub fn from_attributes(attrs: &[Attribute], ident: &Ident) -> syn::Result<Self> {
        let attr = attrs.iter().find(|a| a.path().is_ident("robot")).ok_or_else(|| {
            syn::Error::new(ident.span(), "#[derive(Robot)] needs `#[robot(path = \"robots/NAME.yaml\", part = \"PART\")]`")
        })?;
        let mut description = None;
        let mut part = None;
        let mut no_std = false;
        let mut tip = None;
        let mut base = None;
        attr.parse_nested_meta(|meta| {
            let key = meta
                .path
                .get_ident()
                .map(ToString::to_string)
                .unwrap_or_default();
            if key == "no_std" {
                // A flag, as `#[serde(default)]`: `no_std = true` would invite `no_std = false`.
                if !meta.input.is_empty() && !meta.input.peek(syn::Token![,]) {
                    return Err(meta.error("`no_std` is a flag: write `no_std` without a value"));
                }
                no_std = true;
                return Ok(());
            }
            let value: LitStr = meta.value()?.parse()?;
            match key.as_str() {
                "path" | "yaml" if description.is_some() => {
                    Err(meta.error("give either `path` or `yaml`, once"))
                }
                "path" => {
                    description = Some((Description::Path(value.value()), value.span()));
                    Ok(())
                }
                "yaml" => {
                    description = Some((Description::Inline(value.value()), value.span()));
                    Ok(())
                }
                "part" => {
                    part = Some((value.value(), value.span()));
                    Ok(())
                }
                "tip" => {
                    tip = Some(value.value());
                    Ok(())
                }
                "base" => {
                    base = Some(value.value());
                    Ok(())
                }
                _ => Err(meta.error(format!(
                    "unknown `robot` argument `{key}`; expected `path`, `yaml`, `part`, `no_std`, or for a URDF file `tip` and `base`"
                ))),
            }
        })?;
        let (description, source_span) = description.ok_or_else(|| {
            syn::Error::new_spanned(
                attr,
                "`#[robot(...)]` needs `path = \"...\"` or `yaml = \"...\"`",
            )
        })?;
        if (tip.is_some() || base.is_some()) && !is_urdf(&description) {
            return Err(syn::Error::new(
                source_span,
                "`tip` and `base` choose the chain of a URDF file (`path = \"....urdf\"`); this description is YAML",
            ));
        }
        // A URDF's imported part is `arm` unless named (`agebot import --name`).
        let (part, part_span) = match part {
            Some(p) => p,
            None if is_urdf(&description) => (
                agebot_model::urdf::import::DEFAULT_PART.to_string(),
                source_span,
            ),
            None => {
                return Err(syn::Error::new_spanned(
                    attr,
                    "`#[robot(...)]` needs `part = \"...\"`",
                ));
            }
        };
        Ok(Self {
            description,
            part,
            source_span,
            part_span,
            no_std,
            tip,
            base,
        })
    }
}
