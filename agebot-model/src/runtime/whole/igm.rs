//! The whole robot's IGM: task groups to a configuration.

use super::{Configuration, WholeError, Workspace};
use crate::model::{PartId, Robot, TaskGroup, TaskSource};
use crate::runtime::parallel::wrap_angle;
use crate::runtime::{frame_coordinates, igm as serial_igm, task_coordinates};
use nalgebra::{DMatrix, DVector};

/// The Newton iteration over the parts measured by `frame` groups stops when the residual's
/// norm (m and rad together) is below this.
pub const IGM_TOLERANCE: f64 = 1e-12;
/// Most Newton steps of that iteration.
pub const IGM_MAX_ITERATIONS: usize = 60;

/// The whole task at the last [`Workspace::place`]: every group's coordinates, concatenated in
/// the order of [`crate::model::Composition::task`]. A `part` group is the part's own task
/// (serial) or platform coordinates (parallel); a `frame` group measures its frame's pose in
/// the world frame.
#[must_use]
pub fn task_values(robot: &Robot, ws: &Workspace) -> Vec<f64> {
    let mut out = Vec::new();
    for g in &robot.composition.task {
        out.extend(group_values(g, ws));
    }
    out
}

fn group_values(g: &TaskGroup, ws: &Workspace) -> Vec<f64> {
    let mut v = vec![0.0; g.dim()];
    match &g.source {
        TaskSource::Part(PartId::Serial(i)) => {
            let s = &ws.serial[*i];
            task_coordinates(&s.model, s.data.flange(), &mut v);
        }
        TaskSource::Part(PartId::Parallel(i)) => v.clone_from(&ws.parallel[*i].x),
        TaskSource::Frame {
            part,
            site,
            coordinates,
        } => frame_coordinates(coordinates, &ws.site_frame(*part, *site), &mut v),
    }
    v
}

/// Solves the whole robot's IGM for the task `x` (every group's coordinates, concatenated),
/// from `seed` (default [`Configuration::reference`]; a previous solution keeps the branch).
///
/// A `part` group fixes its part by the part's own IGM (closed form or numeric, default
/// branch) or, for a parallel part, directly. The parts at and above the frames of `frame`
/// groups that no `part` group fixes are solved together by Newton on those groups, with a
/// central-difference Jacobian (the configuration is then exact to [`IGM_TOLERANCE`]; the
/// Jacobian only steers the iteration) and step halving; each placement runs the parallel
/// parts' closed-form IGMs, so an unreachable trial step is halved rather than failed. The
/// result is placed in `ws`.
///
/// # Errors
/// [`WholeError::Input`] for a task of the wrong length, non-finite values, or a task that
/// does not determine every part; [`WholeError::Part`] when a part's own IGM fails;
/// [`WholeError::NoConvergence`] when the Newton iteration does not converge.
pub fn igm(
    robot: &Robot,
    ws: &mut Workspace,
    x: &[f64],
    seed: Option<&Configuration>,
) -> Result<Configuration, WholeError> {
    let groups = &robot.composition.task;
    let total: usize = groups.iter().map(TaskGroup::dim).sum();
    if x.len() != total {
        return Err(WholeError::Input {
            reason: format!(
                "the whole robot's task has {total} coordinates, {} were given",
                x.len()
            ),
        });
    }
    if x.iter().any(|v| !v.is_finite()) {
        return Err(WholeError::Input {
            reason: "a task coordinate is not a finite number".into(),
        });
    }
    let mut config = seed
        .cloned()
        .unwrap_or_else(|| Configuration::reference(robot));
    let mut fixed = Vec::new();
    let mut frame_targets = Vec::new();
    let mut offset = 0;
    for g in groups {
        let target = &x[offset..offset + g.dim()];
        offset += g.dim();
        match g.source {
            TaskSource::Part(id @ PartId::Serial(i)) => {
                let slot = &mut ws.serial[i];
                let q = serial_igm(
                    &slot.model,
                    &mut slot.data,
                    target,
                    None,
                    Some(&config.serial[i]),
                )
                .map_err(|source| WholeError::Part {
                    part: slot.model.name.clone(),
                    source,
                })?;
                config.serial[i] = q;
                fixed.push(id);
            }
            TaskSource::Part(id @ PartId::Parallel(i)) => {
                config.parallel[i] = target.to_vec();
                fixed.push(id);
            }
            TaskSource::Frame { .. } => frame_targets.push((g, target)),
        }
    }
    let unknowns = robot.composition.solved_by_frames(groups);
    if let Some(&p) = robot
        .composition
        .order
        .iter()
        .find(|p| !fixed.contains(p) && !unknowns.contains(p))
    {
        return Err(WholeError::Input {
            reason: format!("no task group determines part `{}`", robot.part_name(p)),
        });
    }
    if !frame_targets.is_empty() {
        solve_frames(robot, ws, &mut config, &unknowns, &frame_targets)?;
    }
    ws.place(robot, &config)?;
    Ok(config)
}

/// Newton on the `frame` groups over the coordinates of `unknowns`.
fn solve_frames(
    robot: &Robot,
    ws: &mut Workspace,
    config: &mut Configuration,
    unknowns: &[PartId],
    targets: &[(&TaskGroup, &[f64])],
) -> Result<(), WholeError> {
    let n: usize = unknowns.iter().map(|&p| config.part(p).len()).sum();
    let m: usize = targets.iter().map(|(g, _)| g.dim()).sum();
    let names = || {
        targets
            .iter()
            .map(|(g, _)| format!("`{}`", g.name))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if n != m {
        return Err(WholeError::Input {
            reason: format!(
                "task group(s) {} have {m} coordinates for {n} unknowns",
                names()
            ),
        });
    }
    let residual = |ws: &mut Workspace, c: &Configuration| -> Option<DVector<f64>> {
        ws.place(robot, c).ok()?;
        let mut r = Vec::with_capacity(m);
        for (g, target) in targets {
            let v = group_values(g, ws);
            let TaskSource::Frame { coordinates, .. } = &g.source else {
                continue;
            };
            for ((value, t), coord) in v.iter().zip(target.iter()).zip(coordinates) {
                let d = value - t;
                r.push(if coord.axis.is_rotation() {
                    wrap_angle(d)
                } else {
                    d
                });
            }
        }
        Some(DVector::from_vec(r))
    };
    let no_convergence = |reason: &str, iterations, residual| WholeError::NoConvergence {
        groups: names(),
        reason: reason.into(),
        iterations,
        residual,
    };
    let Some(mut r) = residual(ws, config) else {
        return Err(no_convergence(
            "the seed is not a valid configuration",
            0,
            f64::INFINITY,
        ));
    };
    for iteration in 0..IGM_MAX_ITERATIONS {
        if r.norm() < IGM_TOLERANCE {
            return Ok(());
        }
        let jacobian = central_jacobian(ws, config, unknowns, m, &residual);
        let Some(step) = jacobian.and_then(|j| j.lu().solve(&r)) else {
            return Err(no_convergence(
                "the task Jacobian is singular",
                iteration,
                r.norm(),
            ));
        };
        let mut scale = 1.0;
        loop {
            let trial = stepped(config, unknowns, &step, -scale);
            if let Some(rt) = residual(ws, &trial)
                && rt.norm() < r.norm()
            {
                *config = trial;
                r = rt;
                break;
            }
            scale *= 0.5;
            if scale < 1e-6 {
                return Err(no_convergence(
                    "the residual stopped decreasing (the target is out of reach, or no configuration near the seed reaches it)",
                    iteration,
                    r.norm(),
                ));
            }
        }
    }
    if r.norm() < IGM_TOLERANCE {
        return Ok(());
    }
    Err(no_convergence(
        "the iteration limit was reached",
        IGM_MAX_ITERATIONS,
        r.norm(),
    ))
}

/// `config` with `scale * step` added to the coordinates of `unknowns`, in order.
fn stepped(
    config: &Configuration,
    unknowns: &[PartId],
    step: &DVector<f64>,
    scale: f64,
) -> Configuration {
    let mut c = config.clone();
    let mut k = 0;
    for &p in unknowns {
        for v in c.part_mut(p) {
            *v += scale * step[k];
            k += 1;
        }
    }
    c
}

/// The residual's Jacobian over the unknowns by central differences, `None` when a probe
/// leaves the valid configurations.
fn central_jacobian(
    ws: &mut Workspace,
    config: &Configuration,
    unknowns: &[PartId],
    m: usize,
    residual: &impl Fn(&mut Workspace, &Configuration) -> Option<DVector<f64>>,
) -> Option<DMatrix<f64>> {
    let n: usize = unknowns.iter().map(|&p| config.part(p).len()).sum();
    let mut j = DMatrix::zeros(m, n);
    for k in 0..n {
        let mut unit = DVector::zeros(n);
        let value = nth(config, unknowns, k);
        let h = 1e-6 * (1.0 + value.abs());
        unit[k] = 1.0;
        let plus = residual(ws, &stepped(config, unknowns, &unit, h))?;
        let minus = residual(ws, &stepped(config, unknowns, &unit, -h))?;
        let column = (plus - minus).map(wrap_angle_small) / (2.0 * h);
        j.set_column(k, &column);
    }
    Some(j)
}

/// Differences of wrapped residuals stay small; one that jumps by a turn crossed the wrap.
pub(super) fn wrap_angle_small(d: f64) -> f64 {
    if d.abs() > std::f64::consts::PI {
        wrap_angle(d)
    } else {
        d
    }
}

fn nth(config: &Configuration, unknowns: &[PartId], mut k: usize) -> f64 {
    for &p in unknowns {
        let v = config.part(p);
        if k < v.len() {
            return v[k];
        }
        k -= v.len();
    }
    0.0
}
