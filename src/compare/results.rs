//! The comparison's results as typed values: what `comparison.json` serialises (field names
//! are its keys, in its order) and what the Markdown and HTML render, so that a figure cannot
//! be printed from a mistyped key (issue 19, item 5).

use super::settings::Payload;
use super::{Design, Written};
use agebot_model::comparison::{CarrierMotion, QUALITY_STRIDE, Stiffness};
use agebot_model::model::JointKind;
use serde::Serialize;
use serde::ser::SerializeMap;

/// The whole comparison: `comparison.json`'s object.
#[derive(Clone, Debug, Serialize)]
pub struct Results {
    /// Every design's figures, in the order given.
    pub designs: Vec<DesignResults>,
    /// The stated assumptions the figures rest on.
    pub assumptions: Assumptions,
    /// The second design's claims against the first.
    pub claims: Vec<Claim>,
    /// The files written beside the JSON.
    pub files: Files,
}

/// One design's figures.
#[derive(Clone, Debug, Serialize)]
pub struct DesignResults {
    /// The description file, as given.
    pub file: String,
    /// The robot's name.
    pub robot: String,
    /// Everything that moves, kg.
    pub moving_mass_kg: f64,
    /// The stated payload, kg.
    pub payload_kg: f64,
    /// `payload_kg / moving_mass_kg`.
    pub payload_to_moving_mass: f64,
    /// Revolute actuators.
    pub rotary_gears: usize,
    /// Revolute actuators whose drive rides on a rotating body.
    pub rotary_gears_on_rotating_links: usize,
    /// The largest peak static torque of a revolute actuator over the scenarios, N m (0
    /// without one).
    pub largest_rotary_peak_static_n_m: f64,
    /// Per actuator, in the whole robot's order.
    pub actuators: Vec<ActuatorResults>,
    /// Per scenario, the kinetostatic quality.
    pub scenarios: Vec<ScenarioQuality>,
    /// The reachable workspace.
    pub workspace: WorkspaceResults,
}

/// One actuator's figures.
#[derive(Clone, Debug, Serialize)]
pub struct ActuatorResults {
    /// `part.joint`.
    pub name: String,
    /// `revolute` or `prismatic`.
    pub kind: &'static str,
    /// `N m` or `N`.
    pub unit: &'static str,
    /// The body its drive is fixed to.
    pub carried_by: String,
    /// How that body moves (`ground`, `translating`, `rotating`).
    pub carrier_motion: &'static str,
    /// Per scenario (by name, in the scenarios' order), its forces.
    #[serde(serialize_with = "by_name")]
    pub scenarios: Vec<(String, Forces)>,
}

/// One actuator's forces along one scenario (N or N m).
#[derive(Clone, Debug, Serialize)]
pub struct Forces {
    /// `max |tau|` of the static force.
    pub peak_static: f64,
    /// RMS of the static force.
    pub rms_static: f64,
    /// `max |tau_total|`.
    pub peak_total: f64,
    /// RMS of the total force.
    pub rms_total: f64,
    /// `max |total - static| / max |static|` (`None` without a static load).
    pub dynamic_share: Option<f64>,
    /// The description's effort limit, where it states one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub effort_limit: Option<f64>,
    /// `peak_total / effort_limit` (above 1: the actuator cannot follow the motion).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_total_over_effort: Option<f64>,
}

/// A design's kinetostatic quality along one scenario.
#[derive(Clone, Debug, Serialize)]
pub struct ScenarioQuality {
    /// The scenario's name.
    pub name: String,
    /// The task group it moves.
    pub group: String,
    /// Its samples.
    pub samples: usize,
    /// The largest condition number of the group's block of the task Jacobian.
    pub condition_max: Option<f64>,
    /// Its mean.
    pub condition_mean: Option<f64>,
    /// The smallest translational stiffness of the flange, N/m.
    pub stiffness_min_n_per_m: Option<f64>,
    /// The same at the first sample, N/m.
    pub stiffness_start_n_per_m: Option<f64>,
    /// Per parallel part, the singular values of `(J_e^b)^-1`.
    pub parallel: Vec<ParallelSingularValues>,
}

/// A parallel part's smallest and largest singular value of `(J_e^b)^-1` along a scenario.
#[derive(Clone, Debug, Serialize)]
pub struct ParallelSingularValues {
    /// The part.
    pub part: String,
    /// The smallest.
    pub sigma_min: f64,
    /// The largest.
    pub sigma_max: f64,
}

/// The reachable workspace's figures.
#[derive(Clone, Debug, Serialize)]
pub struct WorkspaceResults {
    /// The task group measured.
    pub group: String,
    /// Its area, m².
    pub area_m2: f64,
    /// The grid's cell side, m.
    pub cell_m: f64,
    /// Configurations drawn.
    pub draws: usize,
    /// Of them, valid.
    pub valid: usize,
}

/// What the figures assume.
#[derive(Clone, Debug, Serialize)]
pub struct Assumptions {
    /// The payload, kg.
    pub payload_kg: f64,
    /// Where the payload's figure comes from (the report's text; not in the JSON, whose keys
    /// are kept as they were).
    #[serde(skip)]
    pub payload_source: Option<String>,
    /// Every rotary gear's stiffness, N m/rad.
    pub gear_stiffness_n_m_per_rad: f64,
    /// Every linear axis's stiffness, N/m.
    pub axis_stiffness_n_per_m: f64,
    /// The links' model.
    pub links: &'static str,
    /// The statics' model.
    pub statics: &'static str,
    /// The dynamics' model.
    pub dynamics: &'static str,
    /// The Jacobian figures' sample stride.
    pub quality_stride: usize,
    /// The relative difference under which a claim is "no difference".
    pub verdict_threshold: f64,
}

/// One claim of the second design against the first.
#[derive(Clone, Debug, Serialize)]
pub struct Claim {
    /// `lower mass`, ...
    pub claim: &'static str,
    /// Decided and in the claim's favour.
    pub supported: bool,
    /// `supported`, `not supported` or `no difference`.
    pub verdict: &'static str,
    /// The sentence that reads it for the two designs.
    pub statement: String,
    /// The first design's value.
    pub first: f64,
    /// The second design's value.
    pub second: f64,
    /// `second / first`.
    pub ratio: f64,
    /// `(second - first) / max(|first|, |second|)`.
    pub relative_difference: f64,
    /// The verdict's threshold.
    pub threshold: f64,
    /// What is measured, with its unit.
    pub measure: &'static str,
    /// Decimals the report prints the two values with (0 for a count).
    #[serde(skip)]
    pub digits: usize,
}

/// The files a comparison writes, by name.
#[derive(Clone, Debug, Serialize)]
pub struct Files {
    /// `comparison.md`.
    pub markdown: String,
    /// `comparison.html`.
    pub html: String,
    /// The workspace figure, `[svg, png]`.
    pub workspace: [String; 2],
    /// Per scenario, its statics figure `[svg, png]`.
    pub statics: Vec<[String; 2]>,
}

/// A list of `(name, value)` as a JSON object, in the list's order.
fn by_name<S: serde::Serializer>(
    list: &[(String, Forces)],
    serializer: S,
) -> Result<S::Ok, S::Error> {
    let mut map = serializer.serialize_map(Some(list.len()))?;
    for (name, forces) in list {
        map.serialize_entry(name, forces)?;
    }
    map.end()
}

fn unit(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "N m",
        JointKind::Prismatic => "N",
    }
}

impl Results {
    /// The results of `designs` measured with `stiffness`, the payload, and the claims decided
    /// at `threshold`.
    pub fn new(
        designs: &[Design],
        stiffness: Stiffness,
        payload: &Payload,
        threshold: f64,
        written: &Written,
    ) -> Self {
        let designs: Vec<DesignResults> = designs.iter().map(|d| design(d, payload.mass)).collect();
        let claims = claims(&designs, threshold);
        let file = |p: &std::path::Path| {
            p.file_name()
                .map_or_else(String::new, |f| f.to_string_lossy().into_owned())
        };
        Self {
            designs,
            assumptions: Assumptions {
                payload_kg: payload.mass,
                payload_source: payload.source.clone(),
                gear_stiffness_n_m_per_rad: stiffness.revolute,
                axis_stiffness_n_per_m: stiffness.prismatic,
                links: "rigid in every design; the five-bar's loop enters through its kinematics",
                statics: "exact whole-robot statics: every mounted part's real weight at its current configuration",
                dynamics: "totals from the whole robot's inverse dynamics (every link, payload and platform, by virtual power; velocities and accelerations propagated exactly through the mounts from the path's), the wrist riding the arm; dynamic share = max |total - static| / max |static|",
                quality_stride: QUALITY_STRIDE,
                verdict_threshold: threshold,
            },
            claims,
            files: Files {
                markdown: file(&written.markdown),
                html: file(&written.html),
                workspace: [file(&written.workspace_svg), file(&written.workspace_png)],
                statics: written
                    .statics
                    .iter()
                    .map(|(s, p)| [file(s), file(p)])
                    .collect(),
            },
        }
    }
}

fn design(d: &Design, payload: f64) -> DesignResults {
    let kinds = d.robot.actuated_kinds();
    let limits: Vec<_> = d.robot.actuated_joints().iter().map(|j| j.limits).collect();
    let moving = d.robot.moving_mass();
    let actuators = d
        .carriers
        .iter()
        .enumerate()
        .map(|(k, c)| ActuatorResults {
            name: c.actuator.clone(),
            kind: match kinds[k] {
                JointKind::Revolute => "revolute",
                JointKind::Prismatic => "prismatic",
            },
            unit: unit(kinds[k]),
            carried_by: c.body.clone(),
            carrier_motion: c.motion.as_str(),
            scenarios: d
                .paths
                .iter()
                .map(|p| {
                    let effort = limits[k].effort;
                    let forces = Forces {
                        peak_static: p.peak_static[k],
                        rms_static: p.rms_static[k],
                        peak_total: p.peak_total[k],
                        rms_total: p.rms_total[k],
                        dynamic_share: p.dynamic_share[k],
                        effort_limit: effort,
                        peak_total_over_effort: effort.map(|e| p.peak_total[k] / e),
                    };
                    (p.scenario.clone(), forces)
                })
                .collect(),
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
    let scenarios = d
        .paths
        .iter()
        .map(|p| ScenarioQuality {
            name: p.scenario.clone(),
            group: p.group.clone(),
            samples: p.series.len(),
            condition_max: p.condition.map(|c| c.0),
            condition_mean: p.condition.map(|c| c.1),
            stiffness_min_n_per_m: p.stiffness_min,
            stiffness_start_n_per_m: p.stiffness_start,
            parallel: p
                .parallel_singular_values
                .iter()
                .map(|(n, lo, hi)| ParallelSingularValues {
                    part: n.clone(),
                    sigma_min: *lo,
                    sigma_max: *hi,
                })
                .collect(),
        })
        .collect();
    DesignResults {
        file: d.file.display().to_string(),
        robot: d.robot.name.clone(),
        moving_mass_kg: moving,
        payload_kg: payload,
        payload_to_moving_mass: payload / moving,
        rotary_gears: rotary,
        rotary_gears_on_rotating_links: rotary_on_rotating,
        largest_rotary_peak_static_n_m: largest_rotary,
        actuators,
        scenarios,
        workspace: WorkspaceResults {
            group: d.workspace.group.clone(),
            area_m2: d.workspace.area,
            cell_m: d.workspace.cell,
            draws: d.workspace.drawn,
            valid: d.workspace.valid,
        },
    }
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
fn claims(designs: &[DesignResults], threshold: f64) -> Vec<Claim> {
    let (Some(a), Some(b)) = (designs.first(), designs.get(1)) else {
        return Vec::new();
    };
    let names = (a.robot.as_str(), b.robot.as_str());
    let claim = |claim, measure, first, second, better, digits| {
        claim_value(
            claim,
            measure,
            (first, second),
            better,
            (threshold, digits),
            names,
        )
    };
    let lower = |words| Better { lower: true, words };
    #[allow(clippy::cast_precision_loss, reason = "a count of gears")]
    let count = |n: usize| n as f64;
    let stiff = |d: &DesignResults| d.scenarios.first().and_then(|s| s.stiffness_min_n_per_m);
    let mut out = vec![claim(
        "lower mass",
        "moving mass, kg",
        a.moving_mass_kg,
        b.moving_mass_kg,
        lower(("lower", "higher")),
        1,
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
            1,
        ));
    }
    out.push(claim(
        "cheaper gears (fewer on moving links)",
        "rotary gears on rotating links",
        count(a.rotary_gears_on_rotating_links),
        count(b.rotary_gears_on_rotating_links),
        lower(("fewer", "more")),
        0,
    ));
    out.push(claim(
        "cheaper gears (smaller torques)",
        "largest peak static torque of a rotary gear, N m",
        a.largest_rotary_peak_static_n_m,
        b.largest_rotary_peak_static_n_m,
        lower(("smaller", "larger")),
        1,
    ));
    out
}

/// One claim: the two values, the verdict at `threshold`, and a sentence that reads it for
/// these two designs; `digits` is how the report prints the values.
fn claim_value(
    claim: &'static str,
    measure: &'static str,
    (first, second): (f64, f64),
    better: Better,
    (threshold, digits): (f64, usize),
    (name_a, name_b): (&str, &str),
) -> Claim {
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
            super::report::fixed(100.0 * threshold, 1)
        )
    };
    Claim {
        claim,
        supported,
        verdict,
        statement,
        first,
        second,
        ratio: second / first,
        relative_difference: relative,
        threshold,
        measure,
        digits,
    }
}
