//! The whole robot along a scenario: static forces, kinetostatic quality, drive carriers.

use super::Stiffness;
use crate::math::Frame;
use crate::model::{JointKind, PartId, Robot, TaskGroup};
use crate::runtime::parallel::condition_number;
use crate::runtime::whole::{
    Configuration, Workspace, gravity, inverse_dynamics, rpy_derivatives, task_jacobian,
};
use crate::scenario::Scenario;
use crate::trajectory::PathSample;
use nalgebra::{DMatrix, Vector3};

/// The Jacobian-based figures (condition number, stiffness, singular values) are taken every
/// this many samples (every 10 ms at 1 kHz): each needs a task Jacobian by differences, and the
/// motions are smooth on that scale.
pub const QUALITY_STRIDE: usize = 10;

/// One sample's static forces.
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesPoint {
    /// Time, s.
    pub t: f64,
    /// Every actuator's static force (N or N m), the whole robot's order.
    pub static_forces: Vec<f64>,
    /// Every actuator's total force along the motion, gravity included (the whole robot's
    /// exact inverse dynamics, [`crate::runtime::whole::inverse_dynamics`], from the path's
    /// position, rate and acceleration).
    pub total_forces: Vec<f64>,
}

/// What one robot does along one scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct PathFigures {
    /// The scenario.
    pub scenario: String,
    /// The task group it moves.
    pub group: String,
    /// The whole robot's actuators.
    pub actuators: Vec<String>,
    /// Per actuator, `max |tau|` over the samples.
    pub peak_static: Vec<f64>,
    /// Per actuator, the RMS of tau over the samples.
    pub rms_static: Vec<f64>,
    /// Per actuator, `max |tau_total|` over the samples.
    pub peak_total: Vec<f64>,
    /// Per actuator, the RMS of the total force.
    pub rms_total: Vec<f64>,
    /// Per actuator, `max |tau_total - tau_static| / max |tau_static|` (`None` without a
    /// static load).
    pub dynamic_share: Vec<Option<f64>>,
    /// Every sample.
    pub series: Vec<SeriesPoint>,
    /// The largest and the mean condition number of the group's block of the task Jacobian
    /// (`None` when the block is not square).
    pub condition: Option<(f64, f64)>,
    /// The smallest translational stiffness of the group's frame along the path, N/m (`None`
    /// for a group without position coordinates).
    pub stiffness_min: Option<f64>,
    /// The same at the first sample, N/m.
    pub stiffness_start: Option<f64>,
    /// Per parallel part (name), the smallest and largest singular value of `(J_e^b)^-1` along
    /// the path: the first goes to zero at a serial (leg) singularity, the second to infinity
    /// at a parallel one.
    pub parallel_singular_values: Vec<(String, f64, f64)>,
    /// Per parallel part, the largest condition number `sigma_max / sigma_min` of
    /// `(J_e^b)^-1` at the sampled configurations (every [`QUALITY_STRIDE`]-th sample).
    pub parallel_condition_max: Vec<f64>,
    /// Per parallel part, the smallest distance of a chain from its full stretch along the
    /// path, m: over its chains and every sample, `sum(|a| + |d|) - |o_n - o_0|` (the chain's
    /// straight length less the distance from its first joint's frame to its end); `None`
    /// when a chain has a prismatic joint (its length is a joint value, not a constant).
    pub stretch_margin_min: Vec<Option<f64>>,
    /// The drive carriers' frames at the sampled configurations (see [`super::carriers`]).
    pub carrier_frames: Vec<Vec<Frame<f64>>>,
    /// Names and carrier bodies of the actuators.
    pub carrier_names: Vec<(String, String)>,
}

/// The time derivatives of a sample's coordinates: a path with an orientation gives the
/// angular velocity and acceleration in the chart's slots ([`PathSample`]), turned here into
/// the roll-pitch-yaw rates the whole robot's task motion takes.
fn chart_rates(
    sample: &PathSample,
    orientation: Option<[usize; 3]>,
) -> Result<(Vec<f64>, Vec<f64>), String> {
    let (mut xd, mut xdd) = (sample.xd.clone(), sample.xdd.clone());
    if let Some(slots) = orientation {
        let pick = |v: &[f64]| Vector3::new(v[slots[0]], v[slots[1]], v[slots[2]]);
        let rpy = [sample.x[slots[0]], sample.x[slots[1]], sample.x[slots[2]]];
        let (d1, d2) = rpy_derivatives(rpy, &pick(&sample.xd), &pick(&sample.xdd))
            .ok_or("the roll-pitch-yaw chart is singular (pitch = ±90°)")?;
        for (k, &s) in slots.iter().enumerate() {
            xd[s] = d1[k];
            xdd[s] = d2[k];
        }
    }
    Ok((xd, xdd))
}

/// The whole task's coordinates, rates and accelerations at a sample of `scenario` (the path
/// of one task group, whose orientation slots are turned into chart rates), every
/// other group at its `home` and at rest: the input of
/// [`crate::runtime::whole::task_motion`].
///
/// # Errors
/// A group without a `home`, a scenario of no group, or the chart's singularity.
pub fn whole_task_motion(
    robot: &Robot,
    scenario: &Scenario,
    sample: &PathSample,
) -> Result<[Vec<f64>; 3], String> {
    let groups = &robot.composition.task;
    let Some(moving) = groups.iter().position(|g| g.name == scenario.part) else {
        return Err(format!(
            "robot `{}` has no task group `{}` for scenario `{}`",
            robot.name, scenario.part, scenario.name
        ));
    };
    let (xd, xdd) = chart_rates(sample, scenario.path.orientation())?;
    let mut out = [Vec::new(), Vec::new(), Vec::new()];
    for (gi, g) in groups.iter().enumerate() {
        if gi == moving {
            out[0].extend_from_slice(&sample.x);
            out[1].extend_from_slice(&xd);
            out[2].extend_from_slice(&xdd);
        } else {
            let Some(home) = &g.home else {
                return Err(format!(
                    "task group `{}` of robot `{}` has no `home` to rest at while `{}` moves",
                    g.name, robot.name, scenario.part
                ));
            };
            out[0].extend_from_slice(home);
            out[1].extend(std::iter::repeat_n(0.0, g.dim()));
            out[2].extend(std::iter::repeat_n(0.0, g.dim()));
        }
    }
    Ok(out)
}

/// Runs `robot` along `scenario` (loaded for this robot): at each sample the whole IGM (from
/// the previous sample's configuration) with every other task group at its `home`, the hybrid
/// statics and the whole robot's inverse dynamics.
///
/// # Errors
/// A message naming the time and segment where the motion leaves the workspace, or the group
/// without a `home`.
pub fn along_scenario(
    robot: &Robot,
    scenario: &Scenario,
    stiffness: Stiffness,
) -> Result<PathFigures, String> {
    let groups = &robot.composition.task;
    let Some(moving) = groups.iter().position(|g| g.name == scenario.part) else {
        return Err(format!(
            "robot `{}` has no task group `{}` for scenario `{}`",
            robot.name, scenario.part, scenario.name
        ));
    };
    for g in groups.iter().filter(|g| g.name != scenario.part) {
        if g.home.is_none() {
            return Err(format!(
                "task group `{}` of robot `{}` has no `home` to rest at while `{}` moves",
                g.name, robot.name, scenario.part
            ));
        }
    }
    let actuators = robot.actuated_names();
    let (rows, columns) = block(robot, moving);
    let mut ws = Workspace::new(robot);
    let mut seed: Option<Configuration> = None;
    let mut series = Vec::new();
    let mut conditions = Vec::new();
    let mut stiffnesses = Vec::new();
    let mut singular: Vec<(String, f64, f64)> = robot
        .parallel
        .iter()
        .map(|p| (p.name.clone(), f64::INFINITY, 0.0))
        .collect();
    let mut carrier_frames = Vec::new();
    let mut carrier_names = Vec::new();
    let mut parallel_condition = vec![0.0_f64; robot.parallel.len()];
    let mut stretch: Vec<Option<f64>> = robot
        .parallel
        .iter()
        .map(|p| {
            p.chains
                .iter()
                .all(|c| {
                    c.serial
                        .joints
                        .iter()
                        .all(|j| j.kind == JointKind::Revolute)
                })
                .then_some(f64::INFINITY)
        })
        .collect();
    for (k, sample) in scenario.path.samples(scenario.sample_rate).enumerate() {
        let at = |e: String| {
            format!(
                "robot `{}`, scenario `{}`: at t = {:.3} s (segment {} -> {}) no configuration reaches {:?}: {e}",
                robot.name,
                scenario.name,
                sample.t,
                scenario
                    .point_names
                    .get(sample.segment)
                    .map_or("?", String::as_str),
                scenario
                    .point_names
                    .get(sample.segment + 1)
                    .map_or("?", String::as_str),
                sample.x
            )
        };
        let [x, xd, xdd] = whole_task_motion(robot, scenario, &sample).map_err(at)?;
        let (total, _, config) = inverse_dynamics(robot, &mut ws, [&x, &xd, &xdd], seed.as_ref())
            .map_err(|e| at(e.to_string()))?;
        series.push(SeriesPoint {
            t: sample.t,
            static_forces: gravity(robot, &mut ws),
            total_forces: total,
        });
        for (i, margin) in stretch.iter_mut().enumerate() {
            let Some(m) = margin else { continue };
            for (c, chain) in robot.parallel[i].chains.iter().enumerate() {
                let n = chain.serial.joints.len();
                let span = (ws.chain_frame(i, c, n).pos - ws.chain_frame(i, c, 0).pos).norm();
                *m = m.min(chain.serial.reach() - span);
            }
        }
        if k % QUALITY_STRIDE == 0 {
            for (i, s) in singular.iter_mut().enumerate() {
                let sv = ws.jacobian_inverse(i).clone().singular_values();
                s.1 = s.1.min(sv.min());
                s.2 = s.2.max(sv.max());
                parallel_condition[i] = parallel_condition[i].max(sv.max() / sv.min());
            }
            let frames = super::carriers::carrier_frames(robot, &ws);
            carrier_names = frames
                .iter()
                .map(|(a, b, _)| (a.clone(), b.clone()))
                .collect();
            carrier_frames.push(frames.into_iter().map(|(_, _, f)| f).collect());
            let j = task_jacobian(robot, &mut ws, &config).map_err(|e| {
                format!(
                    "robot `{}`, scenario `{}`: at t = {:.3} s: {e}",
                    robot.name, scenario.name, sample.t
                )
            })?;
            let b = j.select_rows(&rows).select_columns(&columns);
            if b.is_square() {
                conditions.push(condition_number(&b));
            }
            if let Some(k) =
                translational_stiffness(robot, &groups[moving], &b, &columns, stiffness)
            {
                stiffnesses.push(k);
            }
        }
        seed = Some(config);
    }
    let n = actuators.len();
    let (mut peak, mut sum_sq) = (vec![0.0_f64; n], vec![0.0_f64; n]);
    let (mut peak_t, mut sum_sq_t, mut dynamic) =
        (vec![0.0_f64; n], vec![0.0_f64; n], vec![0.0_f64; n]);
    for p in &series {
        for k in 0..n {
            let (s, t) = (p.static_forces[k], p.total_forces[k]);
            peak[k] = peak[k].max(s.abs());
            sum_sq[k] += s * s;
            peak_t[k] = peak_t[k].max(t.abs());
            sum_sq_t[k] += t * t;
            dynamic[k] = dynamic[k].max((t - s).abs());
        }
    }
    #[allow(
        clippy::cast_precision_loss,
        reason = "sample counts are far below 2^52"
    )]
    let count = series.len().max(1) as f64;
    let condition = (!conditions.is_empty()).then(|| {
        let max = conditions.iter().copied().fold(0.0, f64::max);
        #[allow(
            clippy::cast_precision_loss,
            reason = "sample counts are far below 2^52"
        )]
        let mean = conditions.iter().sum::<f64>() / conditions.len() as f64;
        (max, mean)
    });
    Ok(PathFigures {
        scenario: scenario.name.clone(),
        group: scenario.part.clone(),
        actuators,
        peak_static: peak.clone(),
        rms_static: sum_sq.iter().map(|s| (s / count).sqrt()).collect(),
        peak_total: peak_t,
        rms_total: sum_sq_t.iter().map(|s| (s / count).sqrt()).collect(),
        dynamic_share: dynamic
            .iter()
            .zip(&peak)
            .map(|(d, p)| (*p > 1e-9).then(|| d / p))
            .collect(),
        series,
        condition,
        stiffness_min: stiffnesses.iter().copied().reduce(f64::min),
        stiffness_start: stiffnesses.first().copied(),
        parallel_singular_values: singular,
        parallel_condition_max: parallel_condition,
        stretch_margin_min: stretch,
        carrier_frames,
        carrier_names,
    })
}

/// The rows of group `g` in the whole task, and the actuators of the parts it determines (the
/// group's part, or for a `frame` group the parts the `frame` groups solve together).
fn block(robot: &Robot, g: usize) -> (Vec<usize>, Vec<usize>) {
    let groups = &robot.composition.task;
    let start: usize = groups[..g].iter().map(TaskGroup::dim).sum();
    let rows: Vec<usize> = (start..start + groups[g].dim()).collect();
    let parts: Vec<PartId> = match groups[g].source {
        crate::model::TaskSource::Part(p) => vec![p],
        crate::model::TaskSource::Frame { .. } => robot.composition.solved_by_frames(groups),
    };
    let mut columns = Vec::new();
    let mut k = 0;
    for &id in &robot.composition.order {
        let n = match id {
            PartId::Serial(i) => robot.serial[i].nq(),
            PartId::Parallel(i) => robot.parallel[i].dim(),
        };
        if parts.contains(&id) {
            columns.extend(k..k + n);
        }
        k += n;
    }
    (rows, columns)
}

/// The smallest eigenvalue of the translational stiffness of the group's frame: the inverse of
/// the position block of the compliance `C_x = J C_q J^T`, `C_q` the actuators' compliances.
fn translational_stiffness(
    robot: &Robot,
    group: &TaskGroup,
    block: &DMatrix<f64>,
    columns: &[usize],
    stiffness: Stiffness,
) -> Option<f64> {
    let kinds = robot.actuated_kinds();
    let compliance = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        columns.len(),
        columns.iter().map(|&c| match kinds[c] {
            JointKind::Revolute => 1.0 / stiffness.revolute,
            JointKind::Prismatic => 1.0 / stiffness.prismatic,
        }),
    ));
    let cx = block * compliance * block.transpose();
    let positions: Vec<usize> = position_rows(robot, group);
    if positions.is_empty() {
        return None;
    }
    let ct = cx.select_rows(&positions).select_columns(&positions);
    let kt = ct.try_inverse()?;
    Some(kt.symmetric_eigenvalues().min())
}

/// The group's position coordinates (x, y, z), as rows of its block.
fn position_rows(robot: &Robot, group: &TaskGroup) -> Vec<usize> {
    let axes: Vec<bool> = match &group.source {
        crate::model::TaskSource::Part(PartId::Serial(i)) => robot.serial[*i]
            .task
            .iter()
            .map(|t| !t.axis.is_rotation())
            .collect(),
        crate::model::TaskSource::Part(PartId::Parallel(i)) => {
            let motion = &robot.parallel[*i].motion;
            match motion {
                // x, y are positions, phi is not.
                crate::model::PlatformMotion::PlanarRotating => {
                    (0..group.dim()).map(|k| !motion.is_angle(k)).collect()
                }
                _ => {
                    let planar = matches!(motion, crate::model::PlatformMotion::Planar);
                    vec![planar; group.dim()]
                }
            }
        }
        crate::model::TaskSource::Frame { coordinates, .. } => {
            coordinates.iter().map(|t| !t.axis.is_rotation()).collect()
        }
    };
    axes.iter()
        .enumerate()
        .filter(|(_, p)| **p)
        .map(|(k, _)| k)
        .collect()
}
