//! The comparison report: one JSON value, rendered as Markdown and HTML, so that the three
//! always hold the same figures.

use super::{Design, Written};
use agebot_model::comparison::{CarrierMotion, Stiffness};
use agebot_model::model::JointKind;
use serde_json::{Value, json};

/// The report of a comparison.
pub struct Report {
    value: Value,
    /// Where the payload's figure comes from (`the paper's`, `--payload`).
    source: Option<String>,
}

fn unit(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "N m",
        JointKind::Prismatic => "N",
    }
}

/// The numbers as the Markdown prints them (the JSON keeps them whole).
pub fn fixed(v: f64, digits: usize) -> String {
    format!("{v:.digits$}")
}

impl Report {
    pub fn new(
        designs: &[Design],
        stiffness: Stiffness,
        payload: &super::settings::Payload,
        threshold: f64,
        written: &Written,
    ) -> Self {
        let source = payload.source.clone();
        let payload = payload.mass;
        let design_values: Vec<Value> = designs.iter().map(|d| design(d, payload)).collect();
        let claims = claims(&design_values, threshold);
        let file = |p: &std::path::Path| {
            p.file_name()
                .map_or_else(String::new, |f| f.to_string_lossy().into_owned())
        };
        let value = json!({
            "designs": design_values,
            "assumptions": {
                "payload_kg": payload,
                "gear_stiffness_n_m_per_rad": stiffness.revolute,
                "axis_stiffness_n_per_m": stiffness.prismatic,
                "links": "rigid in every design; the five-bar's loop enters through its kinematics",
                "statics": "exact whole-robot statics: every mounted part's real weight at its current configuration",
                "dynamics": "totals from the whole robot's inverse dynamics (every link, payload and platform, by virtual power; velocities and accelerations propagated exactly through the mounts from the path's), the wrist riding the arm; dynamic share = max |total - static| / max |static|",
                "quality_stride": agebot_model::comparison::QUALITY_STRIDE,
                "verdict_threshold": threshold,
            },
            "claims": claims,
            "files": {
                "markdown": file(&written.markdown),
                "html": file(&written.html),
                "workspace": [file(&written.workspace_svg), file(&written.workspace_png)],
                "statics": written.statics.iter().map(|(s, p)| json!([file(s), file(p)])).collect::<Vec<_>>(),
            },
        });
        Self { value, source }
    }

    pub fn json_text(&self) -> String {
        serde_json::to_string_pretty(&self.value).unwrap_or_else(|_| "{}".into())
    }

    pub fn markdown(&self) -> String {
        render(&self.value, self.source.as_deref(), Style::Markdown)
    }

    pub fn html(&self) -> String {
        let body = render(&self.value, self.source.as_deref(), Style::Html);
        format!(
            "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>agebot design comparison</title>\n<style>body{{font-family:sans-serif;max-width:1000px;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:3px 8px;text-align:right}}th{{background:#eee}}td:first-child{{text-align:left}}</style></head><body>\n{body}</body></html>\n"
        )
    }
}

fn design(d: &Design, payload: f64) -> Value {
    let kinds = d.robot.actuated_kinds();
    let limits: Vec<_> = d.robot.actuated_joints().iter().map(|j| j.limits).collect();
    let moving = d.robot.moving_mass();
    let actuators: Vec<Value> = d
        .carriers
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let scenarios: serde_json::Map<String, Value> = d
                .paths
                .iter()
                .map(|p| {
                    (
                        p.scenario.clone(),
                        {
                            let mut f = json!({
                                "peak_static": p.peak_static[k],
                                "rms_static": p.rms_static[k],
                                "peak_total": p.peak_total[k],
                                "rms_total": p.rms_total[k],
                                "dynamic_share": p.dynamic_share[k],
                            });
                            // Where the description gives an effort limit: the peak total
                            // force against it (above 1: the actuator cannot follow the motion).
                            if let Some(effort) = limits[k].effort {
                                f["effort_limit"] = json!(effort);
                                f["peak_total_over_effort"] = json!(p.peak_total[k] / effort);
                            }
                            f
                        },
                    )
                })
                .collect();
            json!({
                "name": c.actuator,
                "kind": match kinds[k] { JointKind::Revolute => "revolute", JointKind::Prismatic => "prismatic" },
                "unit": unit(kinds[k]),
                "carried_by": c.body,
                "carrier_motion": c.motion.as_str(),
                "scenarios": scenarios,
            })
        })
        .collect();
    let rotary = kinds.iter().filter(|k| **k == JointKind::Revolute).count();
    let rotary_on_rotating = d
        .carriers
        .iter()
        .zip(&kinds)
        .filter(|(c, k)| **k == JointKind::Revolute && c.motion == CarrierMotion::Rotating)
        .count();
    let largest_rotary = d
        .paths
        .iter()
        .flat_map(|p| {
            p.peak_static
                .iter()
                .zip(&kinds)
                .filter(|(_, k)| **k == JointKind::Revolute)
                .map(|(v, _)| *v)
        })
        .fold(0.0, f64::max);
    let scenarios: Vec<Value> = d
        .paths
        .iter()
        .map(|p| {
            json!({
                "name": p.scenario,
                "group": p.group,
                "samples": p.series.len(),
                "condition_max": p.condition.map(|c| c.0),
                "condition_mean": p.condition.map(|c| c.1),
                "stiffness_min_n_per_m": p.stiffness_min,
                "stiffness_start_n_per_m": p.stiffness_start,
                "parallel": p.parallel_singular_values.iter().map(|(n, lo, hi)| json!({"part": n, "sigma_min": lo, "sigma_max": hi})).collect::<Vec<_>>(),
            })
        })
        .collect();
    json!({
        "file": d.file.display().to_string(),
        "robot": d.robot.name,
        "moving_mass_kg": moving,
        "payload_kg": payload,
        "payload_to_moving_mass": payload / moving,
        "rotary_gears": rotary,
        "rotary_gears_on_rotating_links": rotary_on_rotating,
        "largest_rotary_peak_static_n_m": largest_rotary,
        "actuators": actuators,
        "scenarios": scenarios,
        "workspace": {
            "group": d.workspace.group,
            "area_m2": d.workspace.area,
            "cell_m": d.workspace.cell,
            "draws": d.workspace.drawn,
            "valid": d.workspace.valid,
        },
    })
}

/// Which way a measure is better.
#[derive(Clone, Copy)]
struct Better {
    /// True when a smaller value is the better one (mass, torque).
    lower: bool,
    /// The words for the second design's value being smaller and larger (`lower`, `higher`).
    words: (&'static str, &'static str),
}

/// The claims for the second design against the first: the paper's three (lower mass, higher
/// rigidity, cheaper gears) are how the AGEBOT pair reads them, and they read the same for any
/// two designs. A claim is decided only when the two values differ by more than `threshold`
/// relative to the larger; closer, the verdict is "no difference" (numerical error between
/// two descriptions of the same kinematics is about 1e-10, and would otherwise decide it).
fn claims(designs: &[Value], threshold: f64) -> Vec<Value> {
    let (Some(a), Some(b)) = (designs.first(), designs.get(1)) else {
        return Vec::new();
    };
    let names = (
        a["robot"].as_str().unwrap_or("first").to_string(),
        b["robot"].as_str().unwrap_or("second").to_string(),
    );
    let num = |v: &Value, k: &str| v[k].as_f64().unwrap_or(f64::NAN);
    let claim = |claim: &str, measure: &str, first: f64, second: f64, better: Better| {
        claim_value(claim, measure, (first, second), better, threshold, &names)
    };
    let lower = |words| Better { lower: true, words };
    let stiff = |v: &Value| v["scenarios"][0]["stiffness_min_n_per_m"].as_f64();
    let mut out = vec![claim(
        "lower mass",
        "moving mass, kg",
        num(a, "moving_mass_kg"),
        num(b, "moving_mass_kg"),
        lower(("lower", "higher")),
    )];
    if let (Some(sa), Some(sb)) = (stiff(a), stiff(b)) {
        out.push(claim(
            "higher rigidity",
            "smallest translational stiffness of the flange along the first scenario, N/m",
            sa,
            sb,
            Better {
                lower: false,
                words: ("lower", "higher"),
            },
        ));
    }
    out.push(claim(
        "cheaper gears (fewer on moving links)",
        "rotary gears on rotating links",
        num(a, "rotary_gears_on_rotating_links"),
        num(b, "rotary_gears_on_rotating_links"),
        lower(("fewer", "more")),
    ));
    out.push(claim(
        "cheaper gears (smaller torques)",
        "largest peak static torque of a rotary gear, N m",
        num(a, "largest_rotary_peak_static_n_m"),
        num(b, "largest_rotary_peak_static_n_m"),
        lower(("smaller", "larger")),
    ));
    out
}

/// One claim: the two values, the verdict at `threshold`, and a sentence that reads it for
/// these two designs.
fn claim_value(
    claim: &str,
    measure: &str,
    (first, second): (f64, f64),
    better: Better,
    threshold: f64,
    (name_a, name_b): &(String, String),
) -> Value {
    let scale = first.abs().max(second.abs());
    let relative = if scale == 0.0 {
        0.0
    } else {
        (second - first) / scale
    };
    let decided = relative.abs() > threshold;
    let second_lower = second < first;
    let supported = decided && second_lower == better.lower;
    let verdict = if !decided {
        "no difference"
    } else if supported {
        "supported"
    } else {
        "not supported"
    };
    let statement = if decided {
        let word = if second_lower {
            better.words.0
        } else {
            better.words.1
        };
        let change = if first == 0.0 {
            String::new()
        } else {
            format!("{:.1} % ", 100.0 * ((second - first) / first).abs())
        };
        format!("{name_b}: {change}{word} than {name_a}")
    } else {
        format!(
            "{name_b} and {name_a} within {} %",
            fixed(100.0 * threshold, 1)
        )
    };
    json!({
        "claim": claim,
        "supported": supported,
        "verdict": verdict,
        "statement": statement,
        "first": first, "second": second, "ratio": second / first,
        "relative_difference": relative,
        "threshold": threshold,
        "measure": measure,
    })
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Style {
    Markdown,
    Html,
}

/// Markdown and HTML from one walk over the report, so that both show the same figures.
fn render(v: &Value, source: Option<&str>, style: Style) -> String {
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
    let designs = v["designs"].as_array().cloned().unwrap_or_default();
    let names: Vec<String> = designs
        .iter()
        .map(|d| d["robot"].as_str().unwrap_or("?").to_string())
        .collect();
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
    let threshold = v["assumptions"]["verdict_threshold"]
        .as_f64()
        .unwrap_or(0.0);
    paragraph(
        &mut out,
        &format!(
            "Each claim says the second design is better than the first on one measure; for the standard AGEBOT and its 2SCARA alternative these are the paper's three claims (§IV). A claim is decided when the two values differ by more than {} % of the larger (--verdict-threshold); closer, the verdict is \"no difference\".",
            fixed(100.0 * threshold, 1)
        ),
    );
    let claim_rows: Vec<Vec<String>> = v["claims"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|c| {
            let digits = if c["measure"]
                .as_str()
                .is_some_and(|m| m.contains("gears on"))
            {
                0
            } else {
                1
            };
            vec![
                c["claim"].as_str().unwrap_or("").to_string(),
                c["verdict"].as_str().unwrap_or("").to_string(),
                c["statement"].as_str().unwrap_or("").to_string(),
                c["measure"].as_str().unwrap_or("").to_string(),
                fixed(c["first"].as_f64().unwrap_or(f64::NAN), digits),
                fixed(c["second"].as_f64().unwrap_or(f64::NAN), digits),
                fixed(c["ratio"].as_f64().unwrap_or(f64::NAN), 3),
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
    let rows = |f: &dyn Fn(&Value) -> String| designs.iter().map(f).collect::<Vec<_>>();
    let mut summary = vec![
        std::iter::once("moving mass [kg]".to_string())
            .chain(rows(&|d| {
                fixed(d["moving_mass_kg"].as_f64().unwrap_or(0.0), 1)
            }))
            .collect::<Vec<_>>(),
        std::iter::once("payload / moving mass".to_string())
            .chain(rows(&|d| {
                fixed(d["payload_to_moving_mass"].as_f64().unwrap_or(0.0), 4)
            }))
            .collect(),
        std::iter::once("rotary gears".to_string())
            .chain(rows(&|d| d["rotary_gears"].to_string()))
            .collect(),
        std::iter::once("rotary gears on rotating links".to_string())
            .chain(rows(&|d| d["rotary_gears_on_rotating_links"].to_string()))
            .collect(),
        std::iter::once("largest rotary peak static [N m]".to_string())
            .chain(rows(&|d| {
                fixed(
                    d["largest_rotary_peak_static_n_m"].as_f64().unwrap_or(0.0),
                    1,
                )
            }))
            .collect(),
        std::iter::once("workspace area [m²]".to_string())
            .chain(rows(&|d| {
                fixed(d["workspace"]["area_m2"].as_f64().unwrap_or(0.0), 2)
            }))
            .collect(),
    ];
    summary
        .iter_mut()
        .for_each(|r| r.truncate(designs.len() + 1));
    let mut head = vec![String::new()];
    head.extend(names.iter().cloned());
    table(&mut out, &head, &summary);
    for d in &designs {
        heading(
            &mut out,
            2,
            &format!(
                "{} ({})",
                d["robot"].as_str().unwrap_or("?"),
                d["file"].as_str().unwrap_or("?")
            ),
        );
        let scen: Vec<String> = d["scenarios"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|s| s["name"].as_str().unwrap_or("?").to_string())
            .collect();
        let mut head = vec![
            "actuator".to_string(),
            "unit".into(),
            "drive carried by".into(),
        ];
        for s in &scen {
            head.push(format!("{s}: peak static"));
            head.push(format!("{s}: RMS static"));
            head.push(format!("{s}: peak total"));
            head.push(format!("{s}: dynamic share"));
            head.push(format!("{s}: peak total / effort limit"));
        }
        let rows: Vec<Vec<String>> = d["actuators"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|a| {
                let mut r = vec![
                    a["name"].as_str().unwrap_or("").to_string(),
                    a["unit"].as_str().unwrap_or("").to_string(),
                    carrier_text(a),
                ];
                for s in &scen {
                    let f = &a["scenarios"][s];
                    r.push(fixed(f["peak_static"].as_f64().unwrap_or(0.0), 1));
                    r.push(fixed(f["rms_static"].as_f64().unwrap_or(0.0), 1));
                    r.push(fixed(f["peak_total"].as_f64().unwrap_or(0.0), 1));
                    r.push(f["dynamic_share"].as_f64().map_or_else(
                        || "no static load".into(),
                        |v| format!("{:.1} %", 100.0 * v),
                    ));
                    r.push(
                        f["peak_total_over_effort"]
                            .as_f64()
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
        let opt = |x: &Value, scale: f64, digits: usize| {
            x.as_f64()
                .map_or_else(|| "-".to_string(), |v| fixed(v * scale, digits))
        };
        let rows: Vec<Vec<String>> = d["scenarios"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|s| {
                let parallel = s["parallel"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .map(|p| {
                        format!(
                            "{} {}..{}",
                            p["part"].as_str().unwrap_or("?"),
                            fixed(p["sigma_min"].as_f64().unwrap_or(0.0), 3),
                            fixed(p["sigma_max"].as_f64().unwrap_or(0.0), 3)
                        )
                    })
                    .collect::<Vec<_>>()
                    .join("; ");
                vec![
                    s["name"].as_str().unwrap_or("").to_string(),
                    s["samples"].to_string(),
                    opt(&s["condition_max"], 1.0, 2),
                    opt(&s["condition_mean"], 1.0, 2),
                    opt(&s["stiffness_min_n_per_m"], 1e-3, 1),
                    opt(&s["stiffness_start_n_per_m"], 1e-3, 1),
                    parallel,
                ]
            })
            .collect();
        table(&mut out, &head, &rows);
    }
    heading(&mut out, 2, "Figures");
    let files = &v["files"];
    if let Some(png) = files["workspace"][1].as_str() {
        image(
            &mut out,
            png,
            "reachable workspace of the flange in the arm's plane",
        );
    }
    for f in files["statics"].as_array().into_iter().flatten() {
        if let Some(png) = f[1].as_str() {
            image(&mut out, png, "static actuator forces along the scenario");
        }
    }
    heading(&mut out, 2, "Assumptions");
    let a = &v["assumptions"];
    let lines = [
        match source {
            Some(source) => format!("payload: {} kg ({source})", a["payload_kg"]),
            None => format!("payload: {} kg", a["payload_kg"]),
        },
        format!(
            "every rotary gear: {:e} N m/rad; every linear axis: {:e} N/m; links rigid",
            a["gear_stiffness_n_m_per_rad"].as_f64().unwrap_or(0.0),
            a["axis_stiffness_n_per_m"].as_f64().unwrap_or(0.0)
        ),
        format!(
            "stiffness: smallest eigenvalue of the position block of K_x = (J K_q^-1 J^T)^-1 of the moving group, the flange free to turn; condition numbers of the group's block of the task Jacobian (m and rad together), every {}th sample",
            a["quality_stride"]
        ),
        a["dynamics"].as_str().unwrap_or("").to_string(),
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
fn carrier_text(a: &Value) -> String {
    let body = a["carried_by"].as_str().unwrap_or("");
    let motion = a["carrier_motion"].as_str().unwrap_or("");
    if body == motion {
        body.to_string()
    } else {
        format!("{body} ({motion})")
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
