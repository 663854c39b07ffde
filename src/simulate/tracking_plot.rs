//! The tracking-error figure of a torque-driven simulation: one panel per actuator, the error
//! `e = q_ref - q` against time, in the layout of the force figure ([`super::plot`]).

use super::plot::{FONT, TITLE_HEIGHT, range, register_font};
use crate::plot_line::{Joins, draw_line};
use agebot_model::simulation::{Simulation, Tracking};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

const ERROR: RGBColor = RGBColor(0x2c, 0xa0, 0x2c);

fn size(simulation: &Simulation) -> (u32, u32) {
    super::plot::size(simulation)
}

/// Writes the figure as SVG.
pub fn write_svg(simulation: &Simulation, tracking: &Tracking, path: &Path) -> Result<(), String> {
    register_font()?;
    let root = SVGBackend::new(path, size(simulation)).into_drawing_area();
    draw(&root, simulation, tracking, Joins::Polyline).map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}

/// Writes the figure as PNG.
pub fn write_png(simulation: &Simulation, tracking: &Tracking, path: &Path) -> Result<(), String> {
    register_font()?;
    let root = BitMapBackend::new(path, size(simulation)).into_drawing_area();
    draw(&root, simulation, tracking, Joins::None).map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    simulation: &Simulation,
    tracking: &Tracking,
    joins: Joins,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let title = format!(
        "{} ({}): tracking error e = q_ref - q, {}",
        simulation.scenario,
        simulation.part,
        tracking.options.controller.name()
    );
    let (top, body) = root.split_vertically(TITLE_HEIGHT);
    top.titled(&title, (FONT, 20))?;
    let panels = body.split_evenly((simulation.actuators.len().max(1), 1));
    let end = tracking.samples.last().map_or(1.0, |s| s.t).max(1e-9);
    for (k, (panel, actuator)) in panels.iter().zip(&simulation.actuators).enumerate() {
        let points: Vec<(f64, f64)> = tracking.samples.iter().map(|s| (s.t, s.error[k])).collect();
        let (low, high) = range(points.iter().map(|p| p.1));
        let mut chart = ChartBuilder::on(panel)
            .margin_left(10)
            .margin_right(20)
            .margin_top(8)
            .x_label_area_size(32)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..end, low..high)?;
        chart
            .configure_mesh()
            .x_desc("t [s]")
            .y_desc(format!("e {} [{}]", actuator.name, actuator.position_unit))
            .label_style((FONT, 13))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        draw_line(&mut chart, &points, ERROR.stroke_width(2), None, joins)?;
    }
    Ok(())
}
