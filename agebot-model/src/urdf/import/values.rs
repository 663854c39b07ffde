//! Reading URDF attribute values: numbers and triples of numbers, each error located at the
//! attribute's value and naming the element and the attribute.

use crate::diagnostics::{Diagnostic, Diagnostics, Location};
use nalgebra::Vector3;
use roxmltree::Node;

/// The 1-based line and column of byte `offset` of the document.
pub(super) fn location(node: &Node<'_, '_>, offset: usize) -> Location {
    let pos = node.document().text_pos_at(offset);
    Location {
        line: pos.row,
        column: pos.col,
    }
}

/// Where an element starts (its `<`).
pub(super) fn element_at(node: &Node<'_, '_>) -> Location {
    location(node, node.range().start)
}

/// Where the value of attribute `name` of `node` is written (the element when it is absent).
pub(super) fn attribute_at(node: &Node<'_, '_>, name: &str) -> Location {
    node.attribute_node(name).map_or_else(
        || element_at(node),
        |a| location(node, a.range_value().start),
    )
}

/// The largest magnitude of a number read, as the YAML loader's: beyond it a value is a typo
/// or a unit mistake, and products of such values overflow.
pub(super) const MAX_MAGNITUDE: f64 = 1e9;

/// `text` as a finite number of magnitude at most [`MAX_MAGNITUDE`].
fn number(text: &str) -> Option<f64> {
    text.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite() && v.abs() <= MAX_MAGNITUDE)
}

/// The attribute `name` of `node` as one finite number; `None` when absent. `path` is the
/// element's path in messages (`link[base]/inertial/mass`).
pub(super) fn scalar(
    cx: &mut Diagnostics,
    node: &Node<'_, '_>,
    path: &str,
    name: &str,
) -> Result<Option<f64>, ()> {
    let Some(text) = node.attribute(name) else {
        return Ok(None);
    };
    match number(text) {
        Some(v) => Ok(Some(v)),
        None => {
            cx.push(
                Diagnostic::new(
                    format!("{path}@{name}"),
                    format!(
                        "`{name}=\"{text}\"` is not a number (finite, at most 1e9 in magnitude)"
                    ),
                )
                .at(Some(attribute_at(node, name)))
                .help("write a plain number in SI units (m, rad, kg, kg m²)"),
            );
            Err(())
        }
    }
}

/// The attribute `name` of `node` as three finite numbers separated by spaces (`xyz`, `rpy`);
/// `None` when absent.
pub(super) fn triple(
    cx: &mut Diagnostics,
    node: &Node<'_, '_>,
    path: &str,
    name: &str,
) -> Result<Option<Vector3<f64>>, ()> {
    let Some(text) = node.attribute(name) else {
        return Ok(None);
    };
    let values: Vec<Option<f64>> = text.split_whitespace().map(number).collect();
    if values.len() == 3
        && let [Some(x), Some(y), Some(z)] = values[..]
    {
        return Ok(Some(Vector3::new(x, y, z)));
    }
    cx.push(
        Diagnostic::new(
            format!("{path}@{name}"),
            format!("`{name}=\"{text}\"` is not three numbers (finite, at most 1e9 in magnitude)"),
        )
        .at(Some(attribute_at(node, name)))
        .help(format!(
            "write `{name}=\"x y z\"`, three numbers separated by spaces"
        )),
    );
    Err(())
}

/// The first child element of `node` named `name`.
pub(super) fn child<'a, 'input>(node: &Node<'a, 'input>, name: &str) -> Option<Node<'a, 'input>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == name)
}
