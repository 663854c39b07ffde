//! The generated numeric IGM of a serial part without a closed form: `igm` (the interpreter's
//! multi-start search from a seed) and `igm_from` (one warm-started solve, a controller's
//! tick), both on `agebot_rt`'s fixed-size damped least squares ([`agebot_rt::solve_igm`]).
//!
//! The interpreter's numeric IGM (`crate::runtime::igm_numeric`) iterates on the task error
//! `e(q)` (positions as differences, planar angles as wrapped differences, the orientation as
//! `log(R_target R^T)`) with the task rows of the geometric Jacobian (paper eq. 16). Here both
//! are traced on one graph, so the forward kinematics that the error and the Jacobian share is
//! computed once per evaluation (the Jacobian's recursion reuses the frames of the pose); the
//! solver, the starts and the stopping rules are `agebot_rt`'s, which restate the
//! interpreter's step for step.

use super::emit::{Body, emit};
use super::sym::{Sym, trace};
use crate::math::Real;
use crate::model::{JointKind, SerialModel, TaskAxis};
use crate::runtime::{
    SerialData, compute_jacobian, forward_kinematics, task_coordinates, tool_frame,
};
use proc_macro2::{Literal, TokenStream};
use quote::quote;

fn lit(k: usize) -> Literal {
    Literal::usize_unsuffixed(k)
}

/// The task rows of the orientation (`roll`, `pitch`, `yaw`, in the order of the task), when
/// the task has the orientation (validation gives all three or none).
fn orientation_rows(model: &SerialModel) -> Option<[usize; 3]> {
    let at = |axis: TaskAxis| model.task.iter().position(|t| t.axis == axis);
    Some([
        at(TaskAxis::Roll)?,
        at(TaskAxis::Pitch)?,
        at(TaskAxis::Yaw)?,
    ])
}

/// One graph for the error's terms at `q`: the task coordinates of the rows that are not the
/// orientation (in task order), then the flange rotation (the tool's, with a tool) by rows (9, only for an
/// orientation task), then the task rows of the Jacobian (m x n, row-major).
fn traced_terms(model: &SerialModel) -> (super::graph::Graph, Vec<super::graph::NodeId>) {
    let (graph, outputs) = trace(|| {
        let q = Sym::inputs(0, model.nq());
        let mut data = SerialData::<Sym>::new(model);
        let flange = *forward_kinematics(model, &mut data, &q);
        let mut x = vec![Sym::from_f64(0.0); model.task.len()];
        task_coordinates(model, &flange, &mut x);
        let mut out: Vec<Sym> = model
            .task
            .iter()
            .zip(x)
            .filter(|(t, _)| !t.axis.is_orientation())
            .map(|(_, v)| v)
            .collect();
        if orientation_rows(model).is_some() {
            // The task's orientation is the tool frame's (the flange's without a tool).
            let end = tool_frame(model, &flange);
            for r in 0..3 {
                for c in 0..3 {
                    out.push(end.rot[(r, c)]);
                }
            }
        }
        let j = compute_jacobian(model, &mut data, &q);
        for r in model.task_rows() {
            for c in 0..model.nq() {
                out.push(j[(r, c)]);
            }
        }
        out
    });
    (graph, outputs.into_iter().map(|s| s.0).collect())
}

/// The generated `igm`, `igm_from` and their private error function, for a part whose IGM is
/// numeric and whose task is not empty.
pub(super) fn igm_numeric_items(model: &SerialModel) -> TokenStream {
    let n = model.nq();
    let m = model.task.len();
    let (nl, ml) = (lit(n), lit(m));
    let p = quote! { ::agebot_model::__private };
    let (graph, outputs) = traced_terms(model);
    let hints: Vec<String> = model.joints.iter().map(|j| j.name.clone()).collect();
    let input = |k: u32| {
        let k = lit(k as usize);
        quote! { q[#k] }
    };
    let hint = |k: u32| hints.get(k as usize).cloned();
    let Body {
        statements,
        outputs,
    } = emit(&graph, &outputs, &input, &hint);
    let orientation = orientation_rows(model);
    let plain = m - orientation.map_or(0, |_| 3);
    let (coordinates, rest) = outputs.split_at(plain);
    let (rotation, jacobian) = rest.split_at(if orientation.is_some() { 9 } else { 0 });

    // The error, row by row, as the interpreter's `Target::residual`.
    let mut coordinates = coordinates.iter();
    let error: Vec<TokenStream> = model
        .task
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let kl = lit(k);
            if t.axis.is_orientation() {
                let c = lit(t.axis.jacobian_row() - 3);
                quote! { orientation[#c] }
            } else {
                let v = coordinates
                    .next()
                    .cloned()
                    .unwrap_or_else(|| quote! { 0.0 });
                if t.axis.is_rotation() {
                    quote! { #p::wrap_angle(x[#kl] - (#v)) }
                } else {
                    quote! { x[#kl] - (#v) }
                }
            }
        })
        .collect();
    let jacobian_rows = jacobian.chunks(n.max(1)).map(|r| quote! { [#(#r),*] });
    let (target_param, target_arg, target_value, orientation_error) = match orientation {
        Some([r, pi, y]) => {
            let (r, pi, y) = (lit(r), lit(pi), lit(y));
            let rot = rotation.chunks(3).map(|r| quote! { [#(#r),*] });
            (
                quote! { target: &[[f64; 3]; 3], },
                quote! { &target, },
                quote! { let target = #p::rpy_rotation([x[#r], x[#pi], x[#y]]); },
                quote! { let orientation = #p::rotation_error(target, &[#(#rot),*]); },
            )
        }
        None => (quote! {}, quote! {}, quote! {}, quote! {}),
    };
    let revolute = model
        .joints
        .iter()
        .map(|j| matches!(j.kind, JointKind::Revolute));
    // The interpreter's span of the prismatic starts: the chain's size, at least 1 m.
    let size = model.reach().max(1.0);
    let size = Literal::f64_unsuffixed(size);
    quote! {
        #[doc = "Which joints are revolute (their angles are wrapped to (-pi, pi]), for the numeric IGM."]
        pub const REVOLUTE: [bool; #nl] = [#(#revolute),*];

        #[doc = "The numeric IGM (no closed form): joint coordinates `q` (rad, wrapped to (-pi, pi], or m) whose task coordinates are `x` (`TASK_NAMES`, m and rad; an orientation as roll-pitch-yaw in F_0), as the interpreter's: damped least squares on the task error (the orientation as `log(R_target R^T)`) with the task rows of the Jacobian (paper eq. 16), from `seed`, then, should that start not converge, from q = 0 and 96 deterministic starts, keeping the solution nearest the seed. Up to 98 x 200 iterations for a target nobody reaches: a planning call; a controller's tick calls `igm_from` with the previous tick's `q`."]
        #[doc = ""]
        #[doc = "# Errors"]
        #[doc = "`NonFinite` for a NaN or infinite `x` or `seed`; `NoConvergence` (with the smallest error reached) when no start brings the task error below 1e-12: the target is out of reach, or at a singular pose."]
        pub fn igm(x: &[f64; #ml], seed: &[f64; #nl]) -> Result<[f64; #nl], #p::KinematicsError> {
            #p::check_finite("x", x)?;
            #p::check_finite("seed", seed)?;
            #target_value
            #p::search_igm(seed, &Self::REVOLUTE, #size, |q| Self::igm_error(x, #target_arg q)).map(|s| s.q)
        }

        #[doc = "The numeric IGM warm-started from `seed` (the previous tick's solution in a controller), with at most `max_iterations` damped least-squares steps and no other start: near the solution one to three steps. The result holds `q` (as `igm`'s), the steps taken and the task error's norm (below 1e-12)."]
        #[doc = ""]
        #[doc = "# Errors"]
        #[doc = "`NonFinite` for a NaN or infinite `x` or `seed`; `NoConvergence` with the steps taken and the error's norm when the error stops decreasing (no solution near the seed, an unreachable target) or `max_iterations` is reached."]
        pub fn igm_from(x: &[f64; #ml], seed: &[f64; #nl], max_iterations: u32) -> Result<#p::IgmSolution<#nl>, #p::KinematicsError> {
            #p::check_finite("x", x)?;
            #p::check_finite("seed", seed)?;
            #target_value
            #p::solve_igm(seed, &Self::REVOLUTE, |q| Self::igm_error(x, #target_arg q), max_iterations)
        }

        #[inline]
        fn igm_error(x: &[f64; #ml], #target_param q: &[f64; #nl]) -> ([f64; #ml], [[f64; #nl]; #ml]) {
            #(#statements)*
            #orientation_error
            ([#(#error),*], [#(#jacobian_rows),*])
        }
    }
}
