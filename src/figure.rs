//! One figure, two files: a figure is drawn once, generically over plotters' backends, and
//! written as SVG (polylines, small files that viewers clip) and PNG (joinless pieces, see
//! [`crate::plot_line`]) by one function, instead of a pair of writers per figure.

use crate::plot_line::Joins;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// A figure of the tool's output.
pub trait Figure {
    /// Width and height, px.
    fn size(&self) -> (u32, u32);

    /// Draws the figure on `root`; `joins` says how lines are drawn on this backend.
    ///
    /// # Errors
    /// The backend's.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        joins: Joins,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>;
}

/// Writes `figure` as `{stem}.svg` and `{stem}.png`.
///
/// # Errors
/// A message naming the file that could not be written.
pub fn write_svg_and_png(figure: &impl Figure, stem: &Path) -> Result<(), String> {
    crate::simulate::plot::register_font()?;
    let svg = stem.with_extension("svg");
    let png = stem.with_extension("png");
    let failed = |file: &Path, e: String| format!("cannot write `{}`: {e}", file.display());
    {
        let root = SVGBackend::new(&svg, figure.size()).into_drawing_area();
        figure
            .draw(&root, Joins::Polyline)
            .and_then(|()| root.present())
            .map_err(|e| failed(&svg, e.to_string()))?;
    }
    let root = BitMapBackend::new(&png, figure.size()).into_drawing_area();
    figure
        .draw(&root, Joins::None)
        .and_then(|()| root.present())
        .map_err(|e| failed(&png, e.to_string()))
}
