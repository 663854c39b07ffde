//! Reading URDF attribute values: numbers and triples of numbers, each error located at the
//! attribute's value and naming the element and the attribute.

use crate::diagnostics::{Diagnostic, Diagnostics, Location};
use nalgebra::Vector3;
use roxmltree::Node;

/// The most problems kept for one file: beyond, they are counted, not kept (a generated file
/// can repeat one mistake a million times; twenty are printed anyway).
const MAX_KEPT: usize = 1000;

/// Reading one document: the problems found so far, and the line index that turns byte
/// offsets into lines and columns.
///
/// roxmltree's own `text_pos_at` scans the text from its start at every call, which made a
/// 20,000-joint file take a minute; the index answers in O(log lines), and a column on a line
/// that is not ASCII is counted from the previous answer on that line when it lies before
/// (elements are read in document order), so reading a file stays linear.
pub(super) struct Reader<'a> {
    text: &'a str,
    /// The byte offset where each line starts.
    starts: Vec<usize>,
    /// Whether each line is ASCII (its columns are byte counts).
    ascii: Vec<bool>,
    /// The last column counted on a non-ASCII line: (line, byte offset, column).
    last: std::cell::Cell<(usize, usize, u32)>,
    diagnostics: Diagnostics,
    dropped: usize,
}

impl<'a> Reader<'a> {
    pub(super) fn new(text: &'a str) -> Self {
        let mut starts = vec![0];
        let mut ascii = vec![true];
        for (i, b) in text.bytes().enumerate() {
            if b == b'\n' {
                starts.push(i + 1);
                ascii.push(true);
            } else if !b.is_ascii()
                && let Some(line) = ascii.last_mut()
            {
                *line = false;
            }
        }
        Self {
            text,
            starts,
            ascii,
            last: std::cell::Cell::new((usize::MAX, 0, 1)),
            diagnostics: Diagnostics::default(),
            dropped: 0,
        }
    }

    /// The 1-based line and column (in characters) of byte `offset`.
    pub(super) fn location(&self, offset: usize) -> Location {
        let line = self.starts.partition_point(|&s| s <= offset).max(1) - 1;
        let start = self.starts[line];
        let column = if self.ascii[line] {
            offset - start + 1
        } else {
            let (last_line, last_offset, last_column) = self.last.get();
            let (from, base) = if last_line == line && last_offset <= offset {
                (last_offset, last_column as usize)
            } else {
                (start, 1)
            };
            let column = base + self.text.get(from..offset).map_or(0, |t| t.chars().count());
            self.last
                .set((line, offset, u32::try_from(column).unwrap_or(u32::MAX)));
            column
        };
        Location {
            line: u32::try_from(line + 1).unwrap_or(u32::MAX),
            column: u32::try_from(column).unwrap_or(u32::MAX),
        }
    }

    /// Where an element starts (its `<`).
    pub(super) fn element_at(&self, node: &Node<'_, '_>) -> Location {
        self.location(node.range().start)
    }

    /// Where the value of attribute `name` of `node` is written (the element when it is
    /// absent).
    pub(super) fn attribute_at(&self, node: &Node<'_, '_>, name: &str) -> Location {
        node.attribute_node(name).map_or_else(
            || self.element_at(node),
            |a| self.location(a.range_value().start),
        )
    }

    /// Records a problem (at most [`MAX_KEPT`]).
    pub(super) fn push(&mut self, diagnostic: Diagnostic) {
        if self.diagnostics.len() < MAX_KEPT {
            self.diagnostics.push(diagnostic);
        } else {
            self.dropped += 1;
        }
    }

    /// The number of problems found so far.
    pub(super) fn len(&self) -> usize {
        self.diagnostics.len() + self.dropped
    }

    /// True when no problem was found.
    pub(super) fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The problems, sorted by where they are written; when some were not kept, a first one
    /// (printed, where the list is cut at twenty) says how many, at the first one's place.
    pub(super) fn into_sorted(self) -> Vec<Diagnostic> {
        let mut all = self.diagnostics.into_sorted();
        if self.dropped > 0 {
            let at = all.first().and_then(|d| d.location);
            all.insert(
                0,
                Diagnostic::new(
                    "",
                    format!(
                        "{} more problems of the same file are not listed",
                        self.dropped
                    ),
                )
                .at(at)
                .help("fix the ones above, or the tool that wrote the file"),
            );
        }
        all
    }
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
    cx: &mut Reader<'_>,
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
                .at(Some(cx.attribute_at(node, name)))
                .help("write a plain number in SI units (m, rad, kg, kg m²)"),
            );
            Err(())
        }
    }
}

/// The attribute `name` of `node` as three finite numbers separated by spaces (`xyz`, `rpy`);
/// `None` when absent.
pub(super) fn triple(
    cx: &mut Reader<'_>,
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
        .at(Some(cx.attribute_at(node, name)))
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
