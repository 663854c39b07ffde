//! Tracing the reference algorithms of a serial part into graphs, one per generated function.
//!
//! Each function is traced on its own graph, so it computes only what its outputs need (the
//! Jacobian never touches the centres of gravity). The tick is traced on one graph so pose,
//! Jacobian, its derivative and gravity share their subexpressions.

use super::graph::{Graph, NodeId};
use super::sym::{Sym, trace};
use crate::math::Real;
use crate::model::SerialModel;
use crate::runtime::{
    SerialData, compute_gravity, compute_jacobian, compute_jacobian_dot, compute_joint_forces,
    forward_kinematics, ldlt_factor_solve, local_inverse_dynamics, local_mass_matrix,
    planar_prrr_joints, planar_prrr_wrist, potential_energy, task_coordinates, tool_frame,
};

/// A traced function: its graph and the nodes of its outputs, in the order of the result.
pub struct Traced {
    /// The expression graph.
    pub graph: Graph,
    /// Output nodes.
    pub outputs: Vec<NodeId>,
}

fn traced(f: impl FnOnce() -> Vec<Sym>) -> Traced {
    let (graph, outputs) = trace(f);
    Traced {
        graph,
        outputs: outputs.into_iter().map(|s| s.0).collect(),
    }
}

/// Inputs are numbered: `q` first (0..n), then `qd` (n..2n), then the function's extras.
fn q_inputs(model: &SerialModel) -> Vec<Sym> {
    Sym::inputs(0, model.nq())
}

fn qd_inputs(model: &SerialModel) -> Vec<Sym> {
    Sym::inputs(u32::try_from(model.nq()).unwrap_or(u32::MAX), model.nq())
}

fn extra_inputs(model: &SerialModel, n: usize) -> Vec<Sym> {
    Sym::inputs(u32::try_from(2 * model.nq()).unwrap_or(u32::MAX), n)
}

fn pose_outputs(frame: &crate::math::Frame<Sym>) -> Vec<Sym> {
    let mut out = Vec::with_capacity(12);
    for r in 0..3 {
        for c in 0..3 {
            out.push(frame.rot[(r, c)]);
        }
        out.push(frame.pos[r]);
    }
    out
}

fn matrix_rows(m: &nalgebra::Matrix6xX<Sym>) -> Vec<Sym> {
    (0..6)
        .flat_map(|r| (0..m.ncols()).map(move |c| m[(r, c)]))
        .collect()
}

/// The flange pose (the tool frame's, when the part has one): 12 outputs, the rows of `[R | p]`.
#[must_use]
pub fn pose(model: &SerialModel) -> Traced {
    traced(|| {
        let q = q_inputs(model);
        let mut data = SerialData::<Sym>::new(model);
        let flange = *forward_kinematics(model, &mut data, &q);
        pose_outputs(&tool_frame(model, &flange))
    })
}

/// The task coordinates: m outputs.
#[must_use]
pub fn task(model: &SerialModel) -> Traced {
    traced(|| {
        let q = q_inputs(model);
        let mut data = SerialData::<Sym>::new(model);
        let flange = *forward_kinematics(model, &mut data, &q);
        let mut x = vec![Sym::from_f64(0.0); model.task.len()];
        task_coordinates(model, &flange, &mut x);
        x
    })
}

/// The Jacobian: 6 n outputs, row-major.
#[must_use]
pub fn jacobian(model: &SerialModel) -> Traced {
    traced(|| {
        let q = q_inputs(model);
        let mut data = SerialData::<Sym>::new(model);
        matrix_rows(compute_jacobian(model, &mut data, &q))
    })
}

/// The Jacobian derivative: 6 n outputs, row-major; inputs q, qd.
#[must_use]
pub fn jacobian_dot(model: &SerialModel) -> Traced {
    traced(|| {
        let (q, qd) = (q_inputs(model), qd_inputs(model));
        let mut data = SerialData::<Sym>::new(model);
        matrix_rows(compute_jacobian_dot(model, &mut data, &q, &qd))
    })
}

/// The task rows of `Jd qd` (the velocity-product term of eq. 15): m outputs; inputs q, qd.
#[must_use]
pub fn task_bias(model: &SerialModel) -> Traced {
    traced(|| {
        let (q, qd) = (q_inputs(model), qd_inputs(model));
        let mut data = SerialData::<Sym>::new(model);
        let jd = compute_jacobian_dot(model, &mut data, &q, &qd);
        model
            .task_rows()
            .into_iter()
            .map(|r| {
                let mut acc = Sym::from_f64(0.0);
                for (c, v) in qd.iter().enumerate() {
                    acc += jd[(r, c)] * *v;
                }
                acc
            })
            .collect()
    })
}

/// Gravity compensation: n outputs.
#[must_use]
pub fn gravity(model: &SerialModel) -> Traced {
    traced(|| {
        let q = q_inputs(model);
        let mut data = SerialData::<Sym>::new(model);
        compute_gravity(model, &mut data, &q)
            .iter()
            .copied()
            .collect()
    })
}

/// Inverse dynamics: n outputs; inputs q, qd, then qdd at 2n. Traced from the link-frame
/// recursive Newton–Euler algorithm ([`local_inverse_dynamics`]), whose constants fold.
#[must_use]
pub fn inverse_dynamics(model: &SerialModel) -> Traced {
    traced(|| {
        let (q, qd, qdd) = (
            q_inputs(model),
            qd_inputs(model),
            extra_inputs(model, model.nq()),
        );
        local_inverse_dynamics(model, &q, &qd, &qdd)
            .iter()
            .copied()
            .collect()
    })
}

/// The mass matrix (composite rigid body algorithm in link frames, [`local_mass_matrix`]):
/// n² outputs, row-major.
#[must_use]
pub fn mass_matrix(model: &SerialModel) -> Traced {
    traced(|| {
        let q = q_inputs(model);
        square_rows(&local_mass_matrix(model, &q))
    })
}

/// The nonlinear effects `h = C qd + g` (the link-frame RNEA with `qdd = 0`, whose zeros
/// fold): n outputs; inputs q, qd.
#[must_use]
pub fn nonlinear_effects(model: &SerialModel) -> Traced {
    traced(|| {
        let (q, qd) = (q_inputs(model), qd_inputs(model));
        let zeros = vec![Sym::from_f64(0.0); model.nq()];
        local_inverse_dynamics(model, &q, &qd, &zeros)
            .iter()
            .copied()
            .collect()
    })
}

/// Forward dynamics on one graph: `M` and `h` in link frames, then `M qdd = tau - h` by the
/// unrolled `L D L^T` ([`ldlt_factor_solve`]). Inputs q, qd, then tau at 2n; 3n outputs: `qdd`,
/// the pivots `d_j`, the diagonal `M_jj` (the generated function tests the pivots before it
/// returns `qdd`).
#[must_use]
pub fn forward_dynamics(model: &SerialModel) -> Traced {
    traced(|| {
        let n = model.nq();
        let (q, qd, tau) = (q_inputs(model), qd_inputs(model), extra_inputs(model, n));
        let m = local_mass_matrix(model, &q);
        let zeros = vec![Sym::from_f64(0.0); n];
        let h = local_inverse_dynamics(model, &q, &qd, &zeros);
        let rhs: Vec<Sym> = tau.iter().zip(h.iter()).map(|(t, h)| *t - *h).collect();
        let mut solve = ldlt_factor_solve(&m, &rhs);
        // A chain that moves no inertia at some joint for every q (a massless link) has a
        // pivot that folds to the constant 0: its inverse, and everything after it, would be
        // infinite constants, which have no literal. The generated check refuses such a `M`
        // at that joint or before, so the later pivots and `qdd` are never read: zeros.
        let always_singular = solve
            .pivots
            .iter()
            .position(|d| d.as_constant().is_some_and(|v| !(v > 0.0 && v.is_finite())));
        if let Some(j) = always_singular {
            let zero = Sym::from_f64(0.0);
            solve.x.fill(zero);
            solve.pivots[j + 1..].fill(zero);
        }
        let mut out = solve.x;
        out.extend(solve.pivots);
        out.extend(solve.diagonal);
        out
    })
}

fn square_rows(m: &nalgebra::DMatrix<Sym>) -> Vec<Sym> {
    (0..m.nrows())
        .flat_map(|r| (0..m.ncols()).map(move |c| m[(r, c)]))
        .collect()
}

/// Potential energy: 1 output.
#[must_use]
pub fn energy(model: &SerialModel) -> Traced {
    traced(|| {
        let q = q_inputs(model);
        let mut data = SerialData::<Sym>::new(model);
        vec![potential_energy(model, &mut data, &q)]
    })
}

/// Joint forces for a wrench: n outputs; inputs q, then the 6 wrench components at 2n.
#[must_use]
pub fn joint_forces(model: &SerialModel) -> Traced {
    traced(|| {
        let q = q_inputs(model);
        let w = extra_inputs(model, 6);
        let wrench = [w[0], w[1], w[2], w[3], w[4], w[5]];
        let mut data = SerialData::<Sym>::new(model);
        compute_joint_forces(model, &mut data, &q, &wrench)
            .iter()
            .copied()
            .collect()
    })
}

/// The controller tick on one graph: pose (12), Jacobian (6n), its derivative (6n), gravity (n).
#[must_use]
pub fn tick(model: &SerialModel) -> Traced {
    traced(|| {
        let (q, qd) = (q_inputs(model), qd_inputs(model));
        let mut data = SerialData::<Sym>::new(model);
        let flange = *forward_kinematics(model, &mut data, &q);
        let mut out = pose_outputs(&tool_frame(model, &flange));
        out.extend(matrix_rows(compute_jacobian(model, &mut data, &q)));
        out.extend(matrix_rows(compute_jacobian_dot(model, &mut data, &q, &qd)));
        out.extend(compute_gravity(model, &mut data, &q).iter().copied());
        out
    })
}

/// Stage 1 of the closed-form IGM: outputs `[wx, wy, psi, c2]`; inputs x (at 2n).
#[must_use]
pub fn igm_wrist(model: &SerialModel) -> Traced {
    traced(|| {
        let x = extra_inputs(model, model.task.len());
        let w = planar_prrr_wrist(model, &x);
        vec![w.wx, w.wy, w.psi, w.c2]
    })
}

/// Stage 2 of the closed-form IGM: 4 joint outputs; inputs x (at 2n), then wx, wy, psi, c2, s2.
#[must_use]
pub fn igm_joints(model: &SerialModel) -> Traced {
    traced(|| {
        let m = model.task.len();
        let x = extra_inputs(model, m);
        let rest = extra_inputs(model, m + 5);
        let wrist = crate::runtime::PrrrWrist {
            wx: rest[m],
            wy: rest[m + 1],
            psi: rest[m + 2],
            c2: rest[m + 3],
        };
        planar_prrr_joints(model, &x, &wrist, rest[m + 3], rest[m + 4]).to_vec()
    })
}
