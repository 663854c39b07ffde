//! The comparison report: the typed [`Results`], serialised as `comparison.json` and rendered
//! as Markdown and HTML, so that the three always hold the same figures.

use super::results::{DesignResults, Results};

/// The report of a comparison.
pub struct Report {
    results: Results,
}

/// The numbers as the Markdown prints them (the JSON keeps them whole).
pub fn fixed(v: f64, digits: usize) -> String {
    format!("{v:.digits$}")
}

impl Report {
    pub fn new(results: Results) -> Self {
        Self { results }
    }

    pub fn json_text(&self) -> String {
        serde_json::to_string_pretty(&self.results).unwrap_or_else(|_| "{}".into())
    }

    pub fn markdown(&self) -> String {
        render(&self.results, Style::Markdown)
    }

    pub fn html(&self) -> String {
        let body = render(&self.results, Style::Html);
        format!(
            "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>agebot design comparison</title>\n<style>body{{font-family:sans-serif;max-width:1000px;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:3px 8px;text-align:right}}th{{background:#eee}}td:first-child{{text-align:left}}</style></head><body>\n{body}</body></html>\n"
        )
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Style {
    Markdown,
    Html,
}

/// Markdown and HTML from one walk over the results, so that both show the same figures.
fn render(v: &Results, style: Style) -> String {
    let mut out = String::new();
    let heading = |out: &mut String, level: usize, text: &str| match style {
        Style::Markdown => out.push_str(&format!("{} {text}\n\n", "#".repeat(level))),
        Style::Html => out.push_str(&format!("<h{level}>{}</h{level}>\n", escape(text))),
    };
    let paragraph = |out: &mut String, text: &str| match style {
        Style::Markdown => out.push_str(&format!("{text}\n\n")),
        Style::Html => out.push_str(&format!("<p>{}</p>\n", escape(text))),
    };
    let table = |out: &mut String, head: &[String], rows: &[Vec<String>]| match style {
        Style::Markdown => {
            out.push_str(&format!("| {} |\n", head.join(" | ")));
            out.push_str(&format!("|{}\n", "---|".repeat(head.len())));
            for r in rows {
                out.push_str(&format!("| {} |\n", r.join(" | ")));
            }
            out.push('\n');
        }
        Style::Html => {
            out.push_str("<table><tr>");
            for h in head {
                out.push_str(&format!("<th>{}</th>", escape(h)));
            }
            out.push_str("</tr>\n");
            for r in rows {
                out.push_str("<tr>");
                for c in r {
                    out.push_str(&format!("<td>{}</td>", escape(c)));
                }
                out.push_str("</tr>\n");
            }
            out.push_str("</table>\n");
        }
    };
    let image = |out: &mut String, file: &str, alt: &str| match style {
        Style::Markdown => out.push_str(&format!("![{alt}]({file})\n\n")),
        Style::Html => out.push_str(&format!(
            "<p><img src=\"{}\" alt=\"{}\" width=\"900\"></p>\n",
            escape(file),
            escape(alt)
        )),
    };
    let designs = &v.designs;
    let names: Vec<String> = designs.iter().map(|d| d.robot.clone()).collect();
    heading(
        &mut out,
        1,
        &format!("Design comparison: {}", names.join(" vs ")),
    );
    paragraph(
        &mut out,
        "Whole robots (every mounted part's real weight and motion at its configuration), SI units: N for prismatic, N m for revolute actuators; forces are what the actuators apply. Static: the exact hybrid statics; total: the whole robot's inverse dynamics along the scenario (see the assumptions).",
    );
    heading(&mut out, 2, "Claims: the second design against the first");
    paragraph(
        &mut out,
        &format!(
            "Each claim says the second design is better than the first on one measure; for the standard AGEBOT and its 2SCARA alternative these are the paper's three claims (§IV). A claim is decided when the two values differ by more than {} % of the larger (--verdict-threshold); closer, the verdict is \"no difference\".",
            fixed(100.0 * v.assumptions.verdict_threshold, 1)
        ),
    );
    let claim_rows: Vec<Vec<String>> = v
        .claims
        .iter()
        .map(|c| {
            vec![
                c.claim.to_string(),
                c.verdict.to_string(),
                c.statement.clone(),
                c.measure.to_string(),
                fixed(c.first, c.digits),
                fixed(c.second, c.digits),
                fixed(c.ratio, 3),
            ]
        })
        .collect();
    let mut head = vec![
        "claim".to_string(),
        "verdict".into(),
        "reading".into(),
        "measure".into(),
    ];
    head.extend(names.iter().take(2).cloned());
    head.push("ratio".into());
    table(&mut out, &head, &claim_rows);
    heading(&mut out, 2, "Masses and gears");
    let row = |label: &str, f: &dyn Fn(&DesignResults) -> String| {
        std::iter::once(label.to_string())
            .chain(designs.iter().map(f))
            .collect::<Vec<_>>()
    };
    let summary = vec![
        row("moving mass [kg]", &|d| fixed(d.moving_mass_kg, 1)),
        row("payload / moving mass", &|d| {
            fixed(d.payload_to_moving_mass, 4)
        }),
        row("rotary gears", &|d| d.rotary_gears.to_string()),
        row("rotary gears on rotating links", &|d| {
            d.rotary_gears_on_rotating_links.to_string()
        }),
        row("largest rotary peak static [N m]", &|d| {
            fixed(d.largest_rotary_peak_static_n_m, 1)
        }),
        row("workspace area [m²]", &|d| fixed(d.workspace.area_m2, 2)),
    ];
    let mut head = vec![String::new()];
    head.extend(names.iter().cloned());
    table(&mut out, &head, &summary);
    for d in designs {
        heading(&mut out, 2, &format!("{} ({})", d.robot, d.file));
        let mut head = vec![
            "actuator".to_string(),
            "unit".into(),
            "drive carried by".into(),
        ];
        for s in &d.scenarios {
            let s = &s.name;
            head.push(format!("{s}: peak static"));
            head.push(format!("{s}: RMS static"));
            head.push(format!("{s}: peak total"));
            head.push(format!("{s}: dynamic share"));
            head.push(format!("{s}: peak total / effort limit"));
        }
        let rows: Vec<Vec<String>> = d
            .actuators
            .iter()
            .map(|a| {
                let mut r = vec![a.name.clone(), a.unit.to_string(), carrier_text(a)];
                for (_, f) in &a.scenarios {
                    r.push(fixed(f.peak_static, 1));
                    r.push(fixed(f.rms_static, 1));
                    r.push(fixed(f.peak_total, 1));
                    r.push(f.dynamic_share.map_or_else(
                        || "no static load".into(),
                        |v| format!("{:.1} %", 100.0 * v),
                    ));
                    r.push(
                        f.peak_total_over_effort
                            .map_or_else(|| "no limit".into(), |v| format!("{:.0} %", 100.0 * v)),
                    );
                }
                r
            })
            .collect();
        table(&mut out, &head, &rows);
        let head: Vec<String> = [
            "scenario",
            "samples",
            "condition max",
            "condition mean",
            "stiffness min [N/mm]",
            "stiffness at start [N/mm]",
            "parallel parts: sigma of (J_e^b)^-1, min..max",
        ]
        .iter()
        .map(|s| (*s).to_string())
        .collect();
        let opt = |x: Option<f64>, scale: f64, digits: usize| {
            x.map_or_else(|| "-".to_string(), |v| fixed(v * scale, digits))
        };
        let rows: Vec<Vec<String>> = d
            .scenarios
            .iter()
            .map(|s| {
                let parallel = s
                    .parallel
                    .iter()
                    .map(|p| {
                        format!(
                            "{} {}..{}",
                            p.part,
                            fixed(p.sigma_min, 3),
                            fixed(p.sigma_max, 3)
                        )
                    })
                    .collect::<Vec<_>>()
                    .join("; ");
                vec![
                    s.name.clone(),
                    s.samples.to_string(),
                    opt(s.condition_max, 1.0, 2),
                    opt(s.condition_mean, 1.0, 2),
                    opt(s.stiffness_min_n_per_m, 1e-3, 1),
                    opt(s.stiffness_start_n_per_m, 1e-3, 1),
                    parallel,
                ]
            })
            .collect();
        table(&mut out, &head, &rows);
    }
    heading(&mut out, 2, "Figures");
    image(
        &mut out,
        &v.files.workspace[1],
        "reachable workspace of the flange in the arm's plane",
    );
    for [_, png] in &v.files.statics {
        image(&mut out, png, "static actuator forces along the scenario");
    }
    heading(&mut out, 2, "Assumptions");
    let a = &v.assumptions;
    // The payload as the JSON writes it (`5.0`), so that the two read the same.
    let payload = serde_json::Value::from(a.payload_kg);
    let lines = [
        match &a.payload_source {
            Some(source) => format!("payload: {payload} kg ({source})"),
            None => format!("payload: {payload} kg"),
        },
        format!(
            "every rotary gear: {:e} N m/rad; every linear axis: {:e} N/m; links rigid",
            a.gear_stiffness_n_m_per_rad, a.axis_stiffness_n_per_m
        ),
        format!(
            "stiffness: smallest eigenvalue of the position block of K_x = (J K_q^-1 J^T)^-1 of the moving group, the flange free to turn; condition numbers of the group's block of the task Jacobian (m and rad together), every {}th sample",
            a.quality_stride
        ),
        a.dynamics.to_string(),
    ];
    match style {
        Style::Markdown => lines.iter().for_each(|l| out.push_str(&format!("- {l}\n"))),
        Style::Html => {
            out.push_str("<ul>");
            lines
                .iter()
                .for_each(|l| out.push_str(&format!("<li>{}</li>", escape(l))));
            out.push_str("</ul>\n");
        }
    }
    out
}

/// `arm.theta1 (rotating)`, or `ground`.
fn carrier_text(a: &super::results::ActuatorResults) -> String {
    if a.carried_by == a.carrier_motion {
        a.carried_by.clone()
    } else {
        format!("{} ({})", a.carried_by, a.carrier_motion)
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
