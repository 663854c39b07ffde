//! Parsing `#[robot(path = "...", part = "...")]` (or `yaml = "..."`, and the flag `no_std`),
//! keeping spans.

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
}

impl RobotArgs {
    pub fn from_attributes(attrs: &[Attribute], ident: &Ident) -> syn::Result<Self> {
        let attr = attrs.iter().find(|a| a.path().is_ident("robot")).ok_or_else(|| {
            syn::Error::new(ident.span(), "#[derive(Robot)] needs `#[robot(path = \"robots/NAME.yaml\", part = \"PART\")]`")
        })?;
        let mut description = None;
        let mut part = None;
        let mut no_std = false;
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
                _ => Err(meta.error(format!(
                    "unknown `robot` argument `{key}`; expected `path`, `yaml`, `part` or `no_std`"
                ))),
            }
        })?;
        let (description, source_span) = description.ok_or_else(|| {
            syn::Error::new_spanned(
                attr,
                "`#[robot(...)]` needs `path = \"...\"` or `yaml = \"...\"`",
            )
        })?;
        let (part, part_span) = part.ok_or_else(|| {
            syn::Error::new_spanned(attr, "`#[robot(...)]` needs `part = \"...\"`")
        })?;
        Ok(Self {
            description,
            part,
            source_span,
            part_span,
            no_std,
        })
    }
}
