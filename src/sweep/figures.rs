//! The sweep's figures and its HTML summary: the Pareto front of the first two objectives
//! (`front.svg`, `.png`) and every objective against every parameter (`scatter.svg`, `.png`),
//! feasible designs as dots, the Pareto designs (over every objective) as filled circles,
//! designs that violate a constraint as crosses.

use crate::figure::{Figure, write_svg_and_png};
use crate::plot_line::{Joins, draw_line};
use crate::report::Failure;
use crate::simulate::plot::{FONT, range};
use agebot_model::sweep::{Goal, Outcome, Sweep, front};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::Path;

const FEASIBLE: RGBColor = RGBColor(0x7f, 0x7f, 0x7f);
const PARETO: RGBColor = RGBColor(0x1f, 0x77, 0xb4);
const INFEASIBLE: RGBColor = RGBColor(0xd6, 0x27, 0x28);

/// The evaluated designs, split by what the figures show them as.
struct Points<'a> {
    sweep: &'a Sweep,
    /// `(design, objectives)` of every evaluated design.
    evaluated: Vec<(usize, &'a [f64])>,
    feasible: Vec<bool>,
    pareto: Vec<bool>,
}

impl<'a> Points<'a> {
    fn new(sweep: &'a Sweep, outcomes: &'a [Outcome], pareto: &[usize]) -> Self {
        let mut points = Self {
            sweep,
            evaluated: Vec::new(),
            feasible: Vec::new(),
            pareto: Vec::new(),
        };
        for (i, o) in outcomes.iter().enumerate() {
            if let Outcome::Evaluated { objectives, .. } = o {
                points.evaluated.push((i, objectives));
                points.feasible.push(o.feasible());
                points.pareto.push(pareto.contains(&i));
            }
        }
        points
    }

    /// `(x, y)` of the evaluated designs of each class: infeasible, feasible, Pareto.
    fn classes(&self, x: impl Fn(usize, &[f64]) -> f64, y: usize) -> [Vec<(f64, f64)>; 3] {
        let mut out = [Vec::new(), Vec::new(), Vec::new()];
        for (k, &(i, o)) in self.evaluated.iter().enumerate() {
            let class = if self.pareto[k] {
                2
            } else {
                usize::from(self.feasible[k])
            };
            out[class].push((x(i, o), o[y]));
        }
        out
    }
}

/// Draws the three classes of points on a chart.
fn draw_points<DB: DrawingBackend>(
    chart: &mut crate::plot_line::Chart<'_, DB>,
    classes: &[Vec<(f64, f64)>; 3],
    radius: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart.draw_series(
        classes[0]
            .iter()
            .map(|&p| Cross::new(p, radius, INFEASIBLE.stroke_width(1))),
    )?;
    chart.draw_series(
        classes[1]
            .iter()
            .map(|&p| Circle::new(p, radius, FEASIBLE.stroke_width(1))),
    )?;
    chart.draw_series(
        classes[2]
            .iter()
            .map(|&p| Circle::new(p, radius + 1, PARETO.filled())),
    )?;
    Ok(())
}

fn label(sweep: &Sweep, objective: usize) -> String {
    let o = &sweep.objectives[objective];
    let goal = if o.goal == Goal::Max { "max" } else { "min" };
    format!("{} ({goal})", o.name)
}

/// The first two objectives against each other, with the front of that pair as a staircase.
struct FrontFigure<'a>(&'a Points<'a>);

impl Figure for FrontFigure<'_> {
    fn size(&self) -> (u32, u32) {
        (800, 700)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        joins: Joins,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let points = self.0;
        let sweep = points.sweep;
        root.fill(&WHITE)?;
        let classes = points.classes(|_, o| o[0], 1);
        let all = || classes.iter().flatten();
        let (x0, x1) = range(all().map(|p| p.0));
        let (y0, y1) = range(all().map(|p| p.1));
        let mut chart = ChartBuilder::on(root)
            .caption(
                format!(
                    "{} designs: Pareto front of `{}` and `{}`",
                    points.evaluated.len(),
                    sweep.objectives[0].name,
                    sweep.objectives[1].name
                ),
                (FONT, 18),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(label(sweep, 0))
            .y_desc(label(sweep, 1))
            .label_style((FONT, 13))
            .draw()?;
        // The front of this pair alone, among the feasible designs, joined as a staircase.
        let sign = |k: usize| {
            if sweep.objectives[k].goal == Goal::Max {
                -1.0
            } else {
                1.0
            }
        };
        let feasible: Vec<(f64, f64)> = classes[1].iter().chain(&classes[2]).copied().collect();
        let minimised: Vec<Vec<f64>> = feasible
            .iter()
            .map(|p| vec![sign(0) * p.0, sign(1) * p.1])
            .collect();
        let mut pair: Vec<(f64, f64)> =
            front(&minimised).into_iter().map(|k| feasible[k]).collect();
        pair.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut stairs = Vec::new();
        for w in pair.windows(2) {
            stairs.push(w[0]);
            stairs.push((w[1].0, w[0].1));
        }
        stairs.extend(pair.last());
        if stairs.len() > 1 {
            draw_line(
                &mut chart,
                &stairs,
                PARETO.stroke_width(1),
                Some((6.0, 4.0)),
                joins,
            )?;
        }
        draw_points(&mut chart, &classes, 4)?;
        Ok(())
    }
}

/// Every objective (rows) against every parameter (columns).
struct ScatterFigure<'a>(&'a Points<'a>);

const PANEL: (u32, u32) = (320, 240);

impl Figure for ScatterFigure<'_> {
    fn size(&self) -> (u32, u32) {
        let sweep = self.0.sweep;
        let count = |n: usize| u32::try_from(n).unwrap_or(1).max(1);
        (
            (PANEL.0 * count(sweep.parameters.len())).max(900),
            40 + PANEL.1 * count(sweep.objectives.len()),
        )
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _joins: Joins,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let points = self.0;
        let sweep = points.sweep;
        root.fill(&WHITE)?;
        let (title, body) = root.split_vertically(40);
        title.titled(
            "objectives against parameters (filled: Pareto designs; crosses: a constraint violated)",
            (FONT, 18),
        )?;
        let panels = body.split_evenly((sweep.objectives.len(), sweep.parameters.len()));
        for (n, panel) in panels.iter().enumerate() {
            let (objective, parameter) = (n / sweep.parameters.len(), n % sweep.parameters.len());
            let classes = points.classes(|i, _| sweep.designs[i][parameter], objective);
            let all = || classes.iter().flatten();
            let (x0, x1) = range(all().map(|p| p.0));
            let (y0, y1) = range(all().map(|p| p.1));
            let mut chart = ChartBuilder::on(panel)
                .margin(8)
                .x_label_area_size(35)
                .y_label_area_size(60)
                .build_cartesian_2d(x0..x1, y0..y1)?;
            chart
                .configure_mesh()
                .x_desc(sweep.parameters[parameter].name.as_str())
                .y_desc(sweep.objectives[objective].name.as_str())
                .x_labels(4)
                .y_labels(5)
                .label_style((FONT, 11))
                .draw()?;
            draw_points(&mut chart, &classes, 3)?;
        }
        Ok(())
    }
}

/// Writes `front` (with two objectives or more) and `scatter` as SVG and PNG into `dir`.
///
/// # Errors
/// A file that cannot be written.
pub fn write(
    sweep: &Sweep,
    outcomes: &[Outcome],
    pareto: &[usize],
    dir: &Path,
) -> Result<(), Failure> {
    let points = Points::new(sweep, outcomes, pareto);
    if points.evaluated.is_empty() {
        return Ok(());
    }
    if sweep.objectives.len() >= 2 {
        write_svg_and_png(&FrontFigure(&points), &dir.join("front")).map_err(Failure::Request)?;
    }
    write_svg_and_png(&ScatterFigure(&points), &dir.join("scatter")).map_err(Failure::Request)
}

/// The summary as a web page: its Markdown (headings, paragraphs, tables, code spans) in
/// HTML, with the figures.
pub fn html(summary_md: &str, sweep: &Sweep) -> String {
    let escape = |s: &str| {
        s.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
    };
    // `code` spans, after escaping (backticks are not escaped).
    let inline = |s: &str| {
        let mut out = String::new();
        for (k, piece) in escape(s).split('`').enumerate() {
            if k % 2 == 1 {
                let _ = write!(out, "<code>{piece}</code>");
            } else {
                out.push_str(piece);
            }
        }
        out
    };
    let mut page = String::from(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>agebot sweep</title>\n<style>body{font-family:sans-serif;max-width:72em;margin:2em auto}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}img{max-width:100%}</style></head><body>\n",
    );
    let mut in_table = false;
    for line in summary_md.lines() {
        if let Some(cells) = line.strip_prefix('|') {
            let cells: Vec<&str> = cells
                .trim_end_matches('|')
                .split('|')
                .map(str::trim)
                .collect();
            if cells.iter().all(|c| c.chars().all(|ch| ch == '-')) {
                continue;
            }
            let tag = if in_table { "td" } else { "th" };
            if !in_table {
                page.push_str("<table>\n");
                in_table = true;
            }
            page.push_str("<tr>");
            for c in cells {
                let _ = write!(page, "<{tag}>{}</{tag}>", inline(c));
            }
            page.push_str("</tr>\n");
            continue;
        }
        if in_table {
            page.push_str("</table>\n");
            in_table = false;
        }
        if let Some(h) = line.strip_prefix("## ") {
            let _ = writeln!(page, "<h2>{}</h2>", inline(h));
        } else if let Some(h) = line.strip_prefix("# ") {
            let _ = writeln!(page, "<h1>{}</h1>", inline(h));
        } else if !line.trim().is_empty() {
            let _ = writeln!(page, "<p>{}</p>", inline(line));
        }
    }
    if in_table {
        page.push_str("</table>\n");
    }
    if sweep.objectives.len() >= 2 {
        page.push_str("<h2>Front of the first two objectives</h2>\n<p><img src=\"front.svg\" alt=\"Pareto front\"></p>\n");
    }
    page.push_str("<h2>Objectives against parameters</h2>\n<p><img src=\"scatter.svg\" alt=\"objectives against parameters\"></p>\n</body></html>\n");
    page
}
