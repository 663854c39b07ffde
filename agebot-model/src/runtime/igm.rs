//! Inverse geometric model (IGM) of a serial part: closed form (paper eqs. 5–8) or numeric.

use super::igm_closed_form::{igm_planar_prrr, wrap};
use super::{KinematicsError, SerialData, task_coordinates};
use crate::model::{IgmMethod, SerialModel, TaskAxis};
use nalgebra::{DMatrix, DVector};

/// Solves the IGM with the part's method.
///
/// `x`: the task coordinates (in the part's order). `elbow_positive` overrides the model's
/// default branch of the closed form; `seed` is the start of the numeric solver (default
/// q = 0). Returns nq joint coordinates; angles wrapped to `(-pi, pi]`.
///
/// # Errors
/// [`KinematicsError::Unreachable`] with the distance out of reach (closed form),
/// [`KinematicsError::NoConvergence`] (numeric: with the smallest residual reached and why the
/// search stopped), [`KinematicsError::NonFinite`].
pub fn igm(
    model: &SerialModel,
    data: &mut SerialData<f64>,
    x: &[f64],
    elbow_positive: Option<bool>,
    seed: Option<&[f64]>,
) -> Result<Vec<f64>, KinematicsError> {
    check_target(model, x)?;
    match model.igm {
        IgmMethod::PlanarPrrr {
            elbow_positive: default,
        } => igm_planar_prrr(model, x, elbow_positive.unwrap_or(default)).map(|q| q.to_vec()),
        IgmMethod::Numeric => igm_numeric(model, data, x, seed),
    }
}

/// Most iterations of the numeric IGM from one start.
pub const NUMERIC_IGM_MAX_ITERATIONS: usize = 200;
/// The numeric IGM stops when the task residual is below this (m and rad mixed, as the task).
pub const NUMERIC_IGM_TOLERANCE: f64 = 1e-12;
/// The starts of the multi-start search: the seed (or q = 0), q = 0, and this many more,
/// spread deterministically over the joint space.
pub const NUMERIC_IGM_STARTS: usize = 96;

/// The target of the numeric IGM: the task coordinates and, for an orientation task, the
/// rotation they chart.
struct Target<'x> {
    x: &'x [f64],
    rotation: Option<nalgebra::Matrix3<f64>>,
}

impl<'x> Target<'x> {
    fn new(model: &SerialModel, x: &'x [f64]) -> Self {
        let chart = |axis: TaskAxis| model.task.iter().position(|t| t.axis == axis).map(|k| x[k]);
        let rotation = match (
            chart(TaskAxis::Roll),
            chart(TaskAxis::Pitch),
            chart(TaskAxis::Yaw),
        ) {
            (Some(r), Some(p), Some(y)) => Some(super::rpy_to_rotation([r, p, y])),
            _ => None,
        };
        Self { x, rotation }
    }

    /// The error `target - current` on the task rows, its norm returned: positions as
    /// differences; a planar angle as the wrapped difference (exact: the flange turns about that
    /// axis alone); the orientation as `log(R_target R^T)`, the rotation that carries the flange
    /// onto the target, as an angle-axis vector in F_0 whose components sit on the rows of the
    /// angular velocity. Its derivative along the joints is then the geometric Jacobian's rows
    /// (exactly at the solution, and the Newton direction everywhere: `J_r(e) e = e`).
    fn residual(
        &self,
        model: &SerialModel,
        data: &mut SerialData<f64>,
        q: &[f64],
        out: &mut [f64],
    ) -> f64 {
        let flange = *super::forward_kinematics(model, data, q);
        task_coordinates(model, &flange, out);
        // The task's orientation is the tool frame's (the flange's without a tool).
        let end = super::tool_frame(model, &flange);
        let rotation_error = self
            .rotation
            .map(|rt| super::so3_log(&(rt * end.rot.transpose())));
        for (k, (o, target)) in out.iter_mut().zip(self.x).enumerate() {
            let axis = model.task[k].axis;
            *o = if axis.is_orientation() {
                rotation_error.map_or(0.0, |e| e[axis.jacobian_row() - 3])
            } else if axis.is_rotation() {
                wrap(target - *o)
            } else {
                target - *o
            };
        }
        crate::math::residual_norm(out)
    }
}

/// Why one start of the numeric IGM stopped short.
struct Stop {
    reason: String,
    iterations: usize,
    residual: f64,
}

/// Wraps the revolute joints' angles to `(-pi, pi]`.
fn wrap_revolute(model: &SerialModel, q: &[f64]) -> Vec<f64> {
    q.iter()
        .zip(&model.joints)
        .map(|(v, j)| {
            if j.kind == crate::model::JointKind::Revolute {
                wrap(*v)
            } else {
                *v
            }
        })
        .collect()
}

/// The numeric IGM: damped least squares (Levenberg–Marquardt) on the task error with a
/// backtracking line search, from `seed` (default q = 0); should that start stall, from the
/// deterministic starts of [`igm_all_solutions`], and the solution nearest the seed is taken.
///
/// The error is the pose error on the task rows (`Target::residual`): for an orientation
/// task the log of the rotation error, defined and smooth for every target rotation, so the
/// solver does not depend on the chart (it converges at pitch = ±90° like anywhere else). Each
/// step solves `(J J^T + lambda² I) y = r`, `dq = J^T y` with `J` the task rows of the
/// geometric Jacobian (eq. 16), halves the step until the error decreases, and adapts
/// `lambda`: small near a solution (quadratic convergence of Gauss–Newton), large near
/// singularities (bounded steps).
///
/// # Errors
/// [`KinematicsError::NoConvergence`] when no start brings the error below
/// [`NUMERIC_IGM_TOLERANCE`]: with the smallest error reached, the iterations of that start and
/// why it stopped (the target is unreachable, or the search found no start that leads to it).
pub fn igm_numeric(
    model: &SerialModel,
    data: &mut SerialData<f64>,
    x: &[f64],
    seed: Option<&[f64]>,
) -> Result<Vec<f64>, KinematicsError> {
    let start = checked_seed(model, seed)?;
    let target = Target::new(model, x);
    let first = match solve_from(model, data, &target, start.clone()) {
        Ok(q) => return Ok(q),
        Err(stop) => stop,
    };
    let (solutions, best) = multi_start(model, data, &target, &start, NUMERIC_IGM_STARTS);
    match solutions.into_iter().next() {
        Some(q) => Ok(q),
        None => {
            let stop = match best {
                Some(b) if b.residual < first.residual => b,
                _ => first,
            };
            Err(KinematicsError::NoConvergence {
                reason: format!(
                    "from the seed and {} other starts, {}; the smallest residual reached is above the tolerance {NUMERIC_IGM_TOLERANCE:e} (target out of reach, or at a singular pose)",
                    NUMERIC_IGM_STARTS + 1,
                    stop.reason
                ),
                iterations: stop.iterations,
                residual: stop.residual,
            })
        }
    }
}

/// Every distinct IGM solution of `x`, sorted by distance from `seed` (default q = 0, the home):
/// for the closed form both elbow branches; for a numeric IGM the solutions of a seeded,
/// deterministic multi-start (the seed, q = 0 and [`NUMERIC_IGM_STARTS`] more), deduplicated
/// modulo 2 pi on revolute joints. Each solution's DGM reproduces the target within
/// [`NUMERIC_IGM_TOLERANCE`]. Empty when none is found (at a singular pose the solutions form a
/// continuum, of which this is a sample).
///
/// # Errors
/// As [`igm`] for the inputs; an unreachable closed-form target gives an empty list.
pub fn igm_all_solutions(
    model: &SerialModel,
    data: &mut SerialData<f64>,
    x: &[f64],
    seed: Option<&[f64]>,
) -> Result<Vec<Vec<f64>>, KinematicsError> {
    igm_all_solutions_from(model, data, x, seed, NUMERIC_IGM_STARTS)
}

/// [`igm_all_solutions`] with `extra_starts` starts beyond the seed and q = 0 for a numeric
/// IGM (a denser search, to check that the default one misses nothing).
///
/// # Errors
/// As [`igm_all_solutions`].
pub fn igm_all_solutions_from(
    model: &SerialModel,
    data: &mut SerialData<f64>,
    x: &[f64],
    seed: Option<&[f64]>,
    extra_starts: usize,
) -> Result<Vec<Vec<f64>>, KinematicsError> {
    check_target(model, x)?;
    let start = checked_seed(model, seed)?;
    let mut found = match model.igm {
        IgmMethod::PlanarPrrr { .. } => {
            let mut out: Vec<Vec<f64>> = Vec::new();
            for elbow in [true, false] {
                match igm_planar_prrr(model, x, elbow) {
                    Ok(q) => push_distinct(model, &mut out, q.to_vec()),
                    Err(KinematicsError::Unreachable { .. }) => {}
                    Err(e) => return Err(e),
                }
            }
            out
        }
        IgmMethod::Numeric => {
            let target = Target::new(model, x);
            multi_start(model, data, &target, &start, extra_starts).0
        }
    };
    sort_by_distance(model, &mut found, &start);
    Ok(found)
}

fn check_target(model: &SerialModel, x: &[f64]) -> Result<(), KinematicsError> {
    if x.len() != model.task.len() || model.task.is_empty() {
        return Err(KinematicsError::Unsupported {
            reason: format!(
                "part `{}` has {} task coordinates, {} values were given",
                model.name,
                model.task.len(),
                x.len()
            ),
        });
    }
    if x.iter().any(|v| !v.is_finite()) {
        return Err(KinematicsError::NonFinite { name: "x".into() });
    }
    Ok(())
}

/// The seed (default q = 0), checked, its angles wrapped to (-pi, pi]: the solution's angles
/// are wrapped at the end, and wrapping a huge angle (a seed of 1e12 rad) by the rounded 2 pi
/// would move it by 1e-5 rad, off the solution. The start moves instead, which is harmless.
fn checked_seed(model: &SerialModel, seed: Option<&[f64]>) -> Result<Vec<f64>, KinematicsError> {
    let n = model.nq();
    let q = seed.map_or_else(|| vec![0.0; n], <[f64]>::to_vec);
    if q.len() != n {
        return Err(KinematicsError::Unsupported {
            reason: format!(
                "part `{}` has {n} joints, the seed has {} values",
                model.name,
                q.len()
            ),
        });
    }
    if q.iter().any(|v| !v.is_finite()) {
        return Err(KinematicsError::NonFinite {
            name: "seed".into(),
        });
    }
    Ok(wrap_revolute(model, &q))
}

/// The distance between two joint vectors, angles modulo 2 pi.
fn distance(model: &SerialModel, a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .zip(&model.joints)
        .map(|((x, y), j)| {
            let d = if j.kind == crate::model::JointKind::Revolute {
                wrap(x - y)
            } else {
                x - y
            };
            d * d
        })
        .sum::<f64>()
        .sqrt()
}

/// Two solutions closer than this (rad and m) are one.
const SAME_SOLUTION: f64 = 1e-6;

fn push_distinct(model: &SerialModel, out: &mut Vec<Vec<f64>>, q: Vec<f64>) {
    if out.iter().all(|o| distance(model, o, &q) > SAME_SOLUTION) {
        out.push(q);
    }
}

fn sort_by_distance(model: &SerialModel, solutions: &mut [Vec<f64>], from: &[f64]) {
    solutions.sort_by(|a, b| distance(model, a, from).total_cmp(&distance(model, b, from)));
}

/// The deterministic starts beyond the seed: q = 0, then a xorshift sequence, angles uniform in
/// (-pi, pi] and prismatic joints within the chain's size either way.
fn starts(model: &SerialModel, extra: usize) -> impl Iterator<Item = Vec<f64>> + '_ {
    let size = model.reach().max(1.0);
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    std::iter::once(vec![0.0; model.nq()]).chain((0..extra).map(move |_| {
        model
            .joints
            .iter()
            .map(|j| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                #[allow(clippy::cast_precision_loss, reason = "a uniform sample in [-1, 1)")]
                let u = (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                match j.kind {
                    crate::model::JointKind::Revolute => std::f64::consts::PI * u,
                    crate::model::JointKind::Prismatic => size * u,
                }
            })
            .collect()
    }))
}

/// Runs every start: the distinct solutions sorted by distance from `seed`, and the stop with
/// the smallest residual when a start failed.
fn multi_start(
    model: &SerialModel,
    data: &mut SerialData<f64>,
    target: &Target<'_>,
    seed: &[f64],
    extra: usize,
) -> (Vec<Vec<f64>>, Option<Stop>) {
    let mut solutions = Vec::new();
    let mut best: Option<Stop> = None;
    for start in std::iter::once(seed.to_vec()).chain(starts(model, extra)) {
        match solve_from(model, data, target, start) {
            Ok(q) => push_distinct(model, &mut solutions, q),
            Err(stop) => {
                if best.as_ref().is_none_or(|b| stop.residual < b.residual) {
                    best = Some(stop);
                }
            }
        }
    }
    sort_by_distance(model, &mut solutions, seed);
    (solutions, best)
}

/// One start of the damped least squares; the solution's angles wrapped to (-pi, pi].
fn solve_from(
    model: &SerialModel,
    data: &mut SerialData<f64>,
    target: &Target<'_>,
    mut q: Vec<f64>,
) -> Result<Vec<f64>, Stop> {
    let n = model.nq();
    let m = model.task.len();
    let rows = model.task_rows();
    let mut current = vec![0.0; m];
    let mut norm = target.residual(model, data, &q, &mut current);
    let mut lambda = 1e-3;
    let mut trial = vec![0.0; n];
    let mut trial_residual = vec![0.0; m];
    let mut iteration = 0;
    loop {
        if norm < NUMERIC_IGM_TOLERANCE {
            let wrapped = wrap_revolute(model, &q);
            // Wrapping moves an angle by a rounded multiple of 2 pi; behind a long prismatic
            // joint that can move the flange by more than the tolerance. Then iterate on from
            // the wrapped angles.
            let wrapped_norm = target.residual(model, data, &wrapped, &mut current);
            if wrapped_norm < NUMERIC_IGM_TOLERANCE {
                return Ok(wrapped);
            }
            q = wrapped;
            norm = wrapped_norm;
        }
        if iteration == NUMERIC_IGM_MAX_ITERATIONS {
            return Err(Stop {
                reason: format!("the best start used all {NUMERIC_IGM_MAX_ITERATIONS} iterations"),
                iterations: iteration,
                residual: norm,
            });
        }
        iteration += 1;
        let jac = super::compute_jacobian(model, data, &q);
        let jt = DMatrix::from_fn(m, n, |r, c| jac[(rows[r], c)]);
        let a = &jt * jt.transpose() + DMatrix::<f64>::identity(m, m) * (lambda * lambda);
        // `J J^T + lambda² I` is symmetric positive definite for lambda > 0; a failed solve
        // (non-finite entries) is a step that cannot improve, handled as one below.
        let y = a
            .lu()
            .solve(&DVector::from_column_slice(&current))
            .unwrap_or_else(|| DVector::from_element(m, f64::NAN));
        let dq = jt.transpose() * &y;
        let mut step = 1.0;
        let mut improved = false;
        while step > 1e-6 {
            for i in 0..n {
                trial[i] = q[i] + step * dq[i];
            }
            let t = target.residual(model, data, &trial, &mut trial_residual);
            if t.is_finite() && t < norm {
                q.copy_from_slice(&trial);
                current.copy_from_slice(&trial_residual);
                norm = t;
                improved = true;
                break;
            }
            step *= 0.5;
        }
        lambda = if improved && step == 1.0 {
            (lambda * 0.1).max(1e-12)
        } else {
            (lambda * 10.0).min(1e3)
        };
        if !improved && lambda >= 1e3 {
            return Err(Stop {
                reason: "the best start's residual stopped decreasing (a local minimum)".into(),
                iterations: iteration,
                residual: norm,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Robot;

    /// Generated code's numeric IGM (`agebot_rt::igm_numeric`) restates this one: the same
    /// constants and the same deterministic starts, or the two searches would pick different
    /// solutions for the same seed.
    #[test]
    fn agebot_rt_restates_the_constants_and_the_starts() {
        assert_eq!(
            u32::try_from(NUMERIC_IGM_MAX_ITERATIONS).ok(),
            Some(agebot_rt::NUMERIC_IGM_MAX_ITERATIONS)
        );
        assert_eq!(NUMERIC_IGM_STARTS, agebot_rt::NUMERIC_IGM_STARTS);
        assert!(NUMERIC_IGM_TOLERANCE.to_bits() == agebot_rt::NUMERIC_IGM_TOLERANCE.to_bits());
        let yaml = "name: rp\nserial:\n  - name: arm\n    gravity: [0, 0, -9.81]\n    joints:\n      - {name: q1, type: revolute, a: 0.7, d: 0.2}\n      - {name: q2, type: prismatic, a: 0.1}\n      - {name: q3, type: revolute, a: 0.3}\n    task: [{axis: x}, {axis: y}]\n    igm: {method: numeric}\n";
        let robot = Robot::from_str("rp.yaml", yaml).unwrap();
        let model = &robot.serial[0];
        let rt = agebot_rt::IgmStarts::new([true, false, true], 1.3);
        let mut count = 0;
        for (a, b) in starts(model, NUMERIC_IGM_STARTS).zip(rt) {
            // The size is 1.3 to rounding (the interpreter sums it joint by joint).
            for (x, y) in a.iter().zip(b) {
                assert!((x - y).abs() <= 1e-15, "{a:?} vs {b:?}");
            }
            count += 1;
        }
        assert_eq!(count, NUMERIC_IGM_STARTS + 1);
    }
}
