//! The summary of a simulation: per actuator the peaks and the dynamic share, and whether the
//! paper's "dynamic effects can be neglected" holds, as Markdown and as JSON.

use super::Written;
use agebot_model::scenario::Scenario;
use agebot_model::simulation::{ActuatorSummary, Simulation, Tracking, summarize_tracking};
use serde_json::{Value, json};
use std::fmt::Write as _;

/// What `agebot simulate` reports for one scenario.
pub struct Report<'a> {
    scenario: &'a Scenario,
    simulation: &'a Simulation,
    summary: &'a [ActuatorSummary],
    threshold: f64,
    written: &'a Written,
    /// With `--controller`: the torque-driven run.
    tracking: Option<&'a Tracking>,
}

impl<'a> Report<'a> {
    pub fn new(
        scenario: &'a Scenario,
        simulation: &'a Simulation,
        summary: &'a [ActuatorSummary],
        threshold: f64,
        written: &'a Written,
        tracking: Option<&'a Tracking>,
    ) -> Self {
        Self {
            scenario,
            simulation,
            summary,
            threshold,
            written,
            tracking,
        }
    }

    /// The files written, by kind (the tracking figure's only with a controller).
    fn files(&self) -> Vec<(&'static str, String)> {
        let w = self.written;
        let mut files: Vec<_> = [
            ("csv", &w.csv),
            ("svg", &w.svg),
            ("png", &w.png),
            ("markdown", &w.markdown),
            ("json", &w.json),
        ]
        .map(|(kind, path)| (kind, path.display().to_string()))
        .into();
        if let Some((svg, png)) = &w.tracking {
            files.push(("tracking_svg", svg.display().to_string()));
            files.push(("tracking_png", png.display().to_string()));
        }
        files
    }

    /// The tracking section of the Markdown: the controller, and per actuator the peak, RMS
    /// and final error and the peak applied force.
    fn tracking_markdown(&self, out: &mut String) {
        let Some(t) = self.tracking else { return };
        let o = &t.options;
        let _ = writeln!(
            out,
            "
Driven by forces: `{}` controller, w = {} rad/s, zeta = {}{}, RK4 with {} steps of at \
             most {} s ({} s at most taken), {} output samples ({} s held at the last point). \
             Error e = q_ref − q (m or rad); RMS over the output samples.\n",
            o.controller.name(),
            o.gains.natural_frequency,
            o.gains.damping_ratio,
            if t.gain_scale.is_empty() {
                String::new()
            } else {
                format!(
                    ", gains scaled by M_ii(q_0) = [{}]",
                    t.gain_scale
                        .iter()
                        .map(|v| format!("{v:.4}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            },
            t.steps,
            o.max_step,
            t.largest_step,
            t.samples.len(),
            o.hold,
        );
        let _ = writeln!(
            out,
            "| actuator | initial error | peak error (at t) | RMS error | final error | peak applied |"
        );
        let _ = writeln!(out, "|---|---:|---:|---:|---:|---:|");
        for ((a, s), e0) in self
            .simulation
            .actuators
            .iter()
            .zip(summarize_tracking(t))
            .zip(&o.initial_error)
        {
            let _ = writeln!(
                out,
                "| {} | {:.3e} {u} | {:.3e} {u} ({:.3} s) | {:.3e} {u} | {:.3e} {u} | {:.3} {} |",
                a.name,
                e0,
                s.peak_error,
                s.peak_error_at,
                s.rms_error,
                s.final_error,
                s.peak_torque,
                a.force_unit,
                u = a.position_unit,
            );
        }
    }

    /// The tracking section of the JSON.
    fn tracking_json(&self) -> Option<Value> {
        let t = self.tracking?;
        let o = &t.options;
        Some(json!({
            "controller": o.controller.name(),
            "natural_frequency": o.gains.natural_frequency,
            "damping_ratio": o.gains.damping_ratio,
            "kp": o.gains.kp(),
            "kd": o.gains.kd(),
            "gain_scale": t.gain_scale,
            "max_step": o.max_step,
            "largest_step": t.largest_step,
            "steps": t.steps,
            "hold": o.hold,
            "samples": t.samples.len(),
            "actuators": self.simulation.actuators.iter().zip(summarize_tracking(t)).zip(&o.initial_error).map(|((a, s), e0)| json!({
                "name": a.name,
                "unit": a.position_unit,
                "force_unit": a.force_unit,
                "initial_error": e0,
                "peak_error": s.peak_error,
                "peak_error_at": s.peak_error_at,
                "rms_error": s.rms_error,
                "final_error": s.final_error,
                "peak_applied": s.peak_torque,
            })).collect::<Vec<_>>(),
        }))
    }

    /// The actuators that carry a static load, and whether all their dynamic shares are
    /// within the threshold.
    fn verdict(&self) -> bool {
        self.summary
            .iter()
            .filter(|a| a.dynamic_share.is_some())
            .all(|a| a.negligible(self.threshold))
    }

    fn unloaded(&self) -> Vec<&ActuatorSummary> {
        self.summary
            .iter()
            .filter(|a| a.dynamic_share.is_none())
            .collect()
    }

    /// Whether the motion stays within every limit of every actuator (true without limits).
    pub fn within_limits(&self) -> bool {
        self.summary
            .iter()
            .all(|a| a.margins().iter().all(|m| m.within))
    }

    pub fn markdown(&self) -> String {
        let s = self.simulation;
        let mut out = String::new();
        let _ = writeln!(out, "## Scenario `{}`: part `{}`\n", s.scenario, s.part);
        if let Some(d) = &self.scenario.description {
            let _ = writeln!(out, "{}\n", d.trim());
        }
        let _ = writeln!(
            out,
            "{} samples over {:.3} s at {} Hz through {} ({} backend). Forces are what the \
             actuators apply (N for prismatic, N m for revolute joints); static = gravity \
             compensation, total = inverse dynamics; dynamic share = max |total − static| / \
             max |static|.\n",
            s.samples.len(),
            self.scenario.path.duration(),
            self.scenario.sample_rate,
            self.scenario.point_names.join(" → "),
            s.backend,
        );
        let _ = writeln!(
            out,
            "| actuator | unit | peak static | peak total | peak dynamic (at t) | dynamic share |"
        );
        let _ = writeln!(out, "|---|---|---:|---:|---:|---:|");
        for a in self.summary {
            let share = a.dynamic_share.map_or_else(
                || "no static load".to_string(),
                |v| format!("{:.2} %", 100.0 * v),
            );
            let _ = writeln!(
                out,
                "| {} | {} | {:.3} | {:.3} | {:.3} ({:.3} s) | {} |",
                a.name,
                a.unit,
                a.peak_static,
                a.peak_total,
                a.peak_dynamic,
                a.peak_dynamic_at,
                share
            );
        }
        let percent = 100.0 * self.threshold;
        let _ = writeln!(
            out,
            "\nDynamic effects negligible (every loaded actuator's dynamic share at most {percent} %): **{}**.",
            if self.verdict() { "yes" } else { "no" }
        );
        for a in self.unloaded() {
            let _ = writeln!(
                out,
                "`{}` carries no static load: its whole force is dynamic, up to {:.3} {}.",
                a.name, a.peak_dynamic, a.unit
            );
        }
        let limited: Vec<_> = self
            .summary
            .iter()
            .flat_map(|a| a.margins().into_iter().map(move |m| (a, m)))
            .collect();
        if !limited.is_empty() {
            let _ = writeln!(
                out,
                "\nAgainst the joints' limits (`limits:`; effort: the peak total force; ratio = peak / limit; position: the extreme q on each side):\n"
            );
            let _ = writeln!(out, "| actuator | limit | peak | limit | ratio | within |");
            let _ = writeln!(out, "|---|---|---:|---:|---:|---|");
            for (a, m) in &limited {
                let _ = writeln!(
                    out,
                    "| {} | {} | {:.4} | {:.4} | {} | {} |",
                    a.name,
                    m.kind.name(),
                    m.peak,
                    m.bound,
                    m.ratio()
                        .map_or_else(|| "–".to_string(), |r| format!("{r:.3}")),
                    if m.within { "yes" } else { "**no**" }
                );
            }
            let _ = writeln!(
                out,
                "\nWithin every limit: **{}**.",
                if self.within_limits() { "yes" } else { "no" }
            );
        }
        self.tracking_markdown(&mut out);
        let _ = writeln!(out, "\nFiles:");
        for (_, f) in &self.files() {
            let _ = writeln!(out, "- `{f}`");
        }
        out
    }

    pub fn json(&self) -> Value {
        let mut value = self.prescribed_json();
        if let (Some(tracking), Some(map)) = (self.tracking_json(), value.as_object_mut()) {
            map.insert("tracking".to_string(), tracking);
        }
        value
    }

    fn prescribed_json(&self) -> Value {
        let s = self.simulation;
        json!({
            "scenario": s.scenario,
            "part": s.part,
            "backend": s.backend,
            "samples": s.samples.len(),
            "duration": self.scenario.path.duration(),
            "sample_rate": self.scenario.sample_rate,
            "points": self.scenario.point_names,
            "threshold": self.threshold,
            "actuators": self.summary.iter().map(|a| json!({
                "name": a.name,
                "unit": a.unit,
                "peak_static": a.peak_static,
                "peak_total": a.peak_total,
                "peak_dynamic": a.peak_dynamic,
                "peak_dynamic_at": a.peak_dynamic_at,
                "dynamic_share": a.dynamic_share,
                "negligible": a.negligible(self.threshold),
                "peak_velocity": a.peak_velocity,
                "peak_acceleration": a.peak_acceleration,
                "position_min": a.position_range.0,
                "position_max": a.position_range.1,
                "limit_margins": a.margins().iter().map(|m| json!({
                    "limit": m.kind.name(),
                    "peak": m.peak,
                    "bound": m.bound,
                    "ratio": m.ratio(),
                    "within": m.within,
                })).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "within_limits": self.within_limits(),
            "dynamic_effects_negligible": self.verdict(),
            "unloaded_actuators": self.unloaded().iter().map(|a| a.name.clone()).collect::<Vec<_>>(),
            "files": self.files().into_iter().map(|(k, v)| (k.to_string(), Value::from(v))).collect::<serde_json::Map<_, _>>(),
        })
    }

    pub fn json_text(&self) -> String {
        serde_json::to_string_pretty(&self.json()).unwrap_or_default()
    }
}
