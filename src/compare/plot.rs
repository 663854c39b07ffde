//! The comparison's figures: the reachable workspaces overlaid, and per scenario the static
//! actuator forces of every design.

use super::Design;
use crate::plot_line::{Joins, draw_line};
use crate::simulate::plot::{FONT, range, register_font};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

const COLOURS: [RGBColor; 6] = [
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xff, 0x7f, 0x0e),
    RGBColor(0x94, 0x67, 0xbd),
    RGBColor(0x8c, 0x56, 0x4b),
];

/// Writes the workspaces (one colour per design) with the scenario path, SVG or PNG.
pub fn workspace(
    designs: &[Design],
    path_xy: &[(f64, f64)],
    file: &Path,
    png: bool,
) -> Result<(), String> {
    register_font()?;
    let size = (800, 800);
    if png {
        let root = BitMapBackend::new(file, size).into_drawing_area();
        draw_workspace(&root, designs, path_xy, Joins::None).map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())
    } else {
        let root = SVGBackend::new(file, size).into_drawing_area();
        draw_workspace(&root, designs, path_xy, Joins::Polyline).map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())
    }
}

#[allow(clippy::cast_precision_loss, reason = "grid indices are small")]
fn draw_workspace<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    designs: &[Design],
    path_xy: &[(f64, f64)],
    joins: Joins,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for d in designs {
        let w = &d.workspace;
        for &(i, j) in &w.cells {
            let p = [
                w.origin[0] + i as f64 * w.cell,
                w.origin[1] + j as f64 * w.cell,
            ];
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a] + w.cell);
            }
        }
    }
    if !lo[0].is_finite() {
        return Ok(());
    }
    let side = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let group = designs.first().map_or("", |d| d.workspace.group.as_str());
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!(
                "reachable positions of `{group}` in the x-y plane (within the serial joints' position limits)"
            ),
            (FONT, 18),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(lo[0]..lo[0] + side, lo[1]..lo[1] + side)?;
    chart
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("y [m]")
        .label_style((FONT, 13))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for (k, d) in designs.iter().enumerate() {
        let w = &d.workspace;
        let colour = COLOURS[k % COLOURS.len()];
        let style = colour.mix(0.25).filled();
        chart
            .draw_series(w.cells.iter().map(|&(i, j)| {
                let x = w.origin[0] + i as f64 * w.cell;
                let y = w.origin[1] + j as f64 * w.cell;
                Rectangle::new([(x, y), (x + w.cell, y + w.cell)], style)
            }))?
            .label(format!("{}: {:.2} m²", d.robot.name, w.area))
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], colour.filled()));
    }
    if !path_xy.is_empty() {
        draw_line(&mut chart, path_xy, BLACK.stroke_width(2), None, joins)?
            .label("scenario path")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font((FONT, 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// Writes scenario `k`'s static forces: one column per design, revolute actuators (N m) above,
/// prismatic ones (N) below.
pub fn statics(designs: &[Design], k: usize, file: &Path, png: bool) -> Result<(), String> {
    register_font()?;
    let width = u32::try_from(designs.len()).unwrap_or(1).max(1) * 600;
    let size = (width, 700);
    if png {
        let root = BitMapBackend::new(file, size).into_drawing_area();
        draw_statics(&root, designs, k, Joins::None).map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())
    } else {
        let root = SVGBackend::new(file, size).into_drawing_area();
        draw_statics(&root, designs, k, Joins::Polyline).map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())
    }
}

fn draw_statics<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    designs: &[Design],
    k: usize,
    joins: Joins,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let scenario = designs
        .first()
        .and_then(|d| d.paths.get(k))
        .map_or("", |p| p.scenario.as_str());
    let (top, body) = root.split_vertically(40);
    top.titled(
        &format!("{scenario}: static actuator forces of the whole robot"),
        (FONT, 20),
    )?;
    let columns = body.split_evenly((2, designs.len().max(1)));
    for (c, d) in designs.iter().enumerate() {
        let Some(path) = d.paths.get(k) else { continue };
        let kinds: Vec<bool> = d
            .robot
            .actuated_kinds()
            .iter()
            .map(|k| *k == agebot_model::model::JointKind::Revolute)
            .collect();
        for (row, want_revolute) in [(0, true), (1, false)] {
            let area = &columns[row * designs.len() + c];
            let chosen: Vec<usize> = (0..path.actuators.len())
                .filter(|&a| kinds[a] == want_revolute)
                .collect();
            let end = path.series.last().map_or(1.0, |p| p.t).max(1e-9);
            let values = chosen
                .iter()
                .flat_map(|&a| path.series.iter().map(move |p| p.static_forces[a]));
            let (low, high) = range(values);
            let unit = if want_revolute { "N m" } else { "N" };
            let mut chart = ChartBuilder::on(area)
                .caption(format!("{} ({unit})", d.robot.name), (FONT, 15))
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..end, low..high)?;
            chart
                .configure_mesh()
                .x_desc("t [s]")
                .label_style((FONT, 12))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()?;
            for (n, &a) in chosen.iter().enumerate() {
                let colour = COLOURS[n % COLOURS.len()];
                let points: Vec<(f64, f64)> = path
                    .series
                    .iter()
                    .step_by(5)
                    .map(|p| (p.t, p.static_forces[a]))
                    .collect();
                // Clipped to the axes, without plotters' joins in a bitmap (crate::plot_line).
                draw_line(&mut chart, &points, colour.stroke_width(2), None, joins)?
                    .label(path.actuators[a].clone())
                    .legend(move |(x, y)| {
                        PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                    });
            }
            if !chosen.is_empty() {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperRight)
                    .label_font((FONT, 12))
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()?;
            }
        }
    }
    Ok(())
}
