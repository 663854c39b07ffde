//! The generated items of a part: an `impl` block of documented, fixed-size functions and the
//! [`crate::backend::SerialBackend`] adapter the command line uses.

use super::emit::{Body, emit};
use super::trace::{self, Traced};
use crate::model::{IgmMethod, JointKind, Robot, SerialModel};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// Where a description came from, for the generated docs and the rebuild dependency.
#[derive(Clone, Copy, Debug)]
pub struct Source<'a> {
    /// The name shown in docs and messages (`robots/agebot.yaml`).
    pub display_name: &'a str,
    /// The absolute path, when the description is a file: `include_bytes!` of it makes Cargo
    /// rebuild when the file changes.
    pub absolute_path: Option<&'a str>,
    /// The text, whose hash the command line uses to recognise compiled-in files.
    pub text: &'a str,
}

/// The most joints of a serial part that the generator accepts. Straight-line code grows with
/// the square of the joints (the Jacobian's derivative pairs every joint with every other):
/// 200 joints take a third of a second and 50 MB, 1000 joints 4 s and 500 MB, 20,000 would
/// not finish. Real serial arms have fewer than 10.
pub const MAX_GENERATED_JOINTS: usize = 64;

/// How the generated code is built.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Code for a `#![no_std]` crate: it calls `agebot_rt` (no heap, `libm` maths) instead of
    /// `agebot_model::__private`, and leaves out the backend-trait adapters, which build
    /// `Vec`s for tools (see [`super::no_std`]).
    pub no_std: bool,
}

/// The generated items for part `part` of `robot`, on the type `ident`, for a crate with `std`
/// (with the backend-trait adapters the command line uses).
///
/// # Errors
/// A message when the robot has no such part, or the part cannot be generated (a numeric chain
/// IGM, more than [`MAX_GENERATED_JOINTS`] joints).
pub fn expand(
    robot: &Robot,
    part: &str,
    ident: &Ident,
    source: &Source<'_>,
) -> Result<TokenStream, String> {
    expand_with(robot, part, ident, source, Options::default())
}

/// [`expand`] with the build [`Options`] (`no_std`).
///
/// # Errors
/// As [`expand`].
pub fn expand_with(
    robot: &Robot,
    part: &str,
    ident: &Ident,
    source: &Source<'_>,
    options: Options,
) -> Result<TokenStream, String> {
    let names = robot
        .part_names()
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ");
    let hash = super::source_hash(source.text);
    let rebuild = source.absolute_path.map(|p| {
        let p = Literal::string(p);
        quote! { const _: &[u8] = ::core::include_bytes!(#p); }
    });
    let items = if part == "all" {
        super::whole_items::whole_items(robot, ident, source.display_name, hash)
    } else if let Some(model) = robot.serial_part(part) {
        if model.nq() > MAX_GENERATED_JOINTS {
            return Err(format!(
                "part `{part}` of robot `{}` has {} joints; generated code is limited to {MAX_GENERATED_JOINTS} (its size grows with the square of the joints): use the interpreter",
                robot.name,
                model.nq()
            ));
        }
        let items = serial_items(model, ident, source.display_name, hash);
        if options.no_std {
            items
        } else {
            let backend = backend_impl(model, ident);
            quote! { #items #backend }
        }
    } else if let Some(model) = robot.parallel_part(part) {
        let items = super::parallel_dgm::parallel_items(model, ident, source.display_name, hash)
            .map_err(|e| format!("part `{part}` of robot `{}`: {e}", robot.name))?;
        if options.no_std {
            items
        } else {
            let backend = super::parallel_dgm::backend_impl(model, ident);
            quote! { #items #backend }
        }
    } else {
        return Err(format!(
            "robot `{}` has no part `{part}` (its parts: {names})",
            robot.name
        ));
    };
    if options.no_std {
        return Ok(super::no_std::retarget(quote! { #items #rebuild }));
    }
    Ok(quote! { #items #rebuild })
}

pub(super) fn lit(k: usize) -> Literal {
    Literal::usize_unsuffixed(k)
}

/// The context of one generated function: how inputs are written.
pub(super) struct Inputs<'m> {
    pub(super) model: &'m SerialModel,
    /// Names of the inputs past `q` and `qd` (numbered from 2 nq): `wrench[0]`, `x[1]`, ...
    pub(super) extras: Vec<TokenStream>,
}

impl Inputs<'_> {
    pub(super) fn body(&self, traced: &Traced) -> Body {
        let n = self.model.nq();
        let hints: Vec<String> = self.model.joints.iter().map(|j| j.name.clone()).collect();
        let input = |k: u32| {
            let k = k as usize;
            if k < n {
                let k = lit(k);
                quote! { q[#k] }
            } else if k < 2 * n {
                let k = lit(k - n);
                quote! { qd[#k] }
            } else {
                self.extras[k - 2 * n].clone()
            }
        };
        let hint = |k: u32| hints.get(k as usize).cloned();
        emit(&traced.graph, &traced.outputs, &input, &hint)
    }
}

pub(super) fn indexed(name: &str, count: usize) -> Vec<TokenStream> {
    let ident = Ident::new(name, Span::call_site());
    (0..count)
        .map(|k| {
            let k = lit(k);
            quote! { #ident[#k] }
        })
        .collect()
}

pub(super) fn rows(values: &[TokenStream], ncols: usize) -> TokenStream {
    let rows = values.chunks(ncols.max(1)).map(|r| quote! { [#(#r),*] });
    quote! { [#(#rows),*] }
}

fn pose_expr(values: &[TokenStream]) -> TokenStream {
    let r = values.chunks(4).map(|r| quote! { [#(#r),*] });
    quote! { [#(#r,)* [0.0, 0.0, 0.0, 1.0]] }
}

fn serial_items(model: &SerialModel, ident: &Ident, source_name: &str, hash: u64) -> TokenStream {
    let n = model.nq();
    let m = model.task.len();
    let (nl, ml) = (lit(n), lit(m));
    let plain = Inputs {
        model,
        extras: Vec::new(),
    };
    let with = |extras: Vec<TokenStream>| Inputs { model, extras };
    let part = &model.name;
    let from = format!("Generated from part `{part}` of `{source_name}`.");
    let joint_names = model.joints.iter().map(|j| j.name.as_str());
    let task_names = model.task.iter().map(|t| t.name.as_str());
    let hash = Literal::u64_unsuffixed(hash);

    let Body {
        statements,
        outputs,
    } = plain.body(&trace::pose(model));
    let pose = pose_expr(&outputs);
    let pose_fn = quote! {
        #[doc = "The flange pose `t_0_n`: rows of the 4x4 homogeneous transform of the flange frame in the base frame F_0 (paper eq. 3)."]
        #[doc = ""]
        #[doc = #from]
        #[inline]
        #[must_use]
        pub fn pose(q: &[f64; #nl]) -> [[f64; 4]; 4] { #(#statements)* #pose }
    };
    let Body {
        statements,
        outputs,
    } = plain.body(&trace::task(model));
    let task_fn = quote! {
        #[doc = "The task coordinates of the flange (`TASK_NAMES`): m for positions, rad for rotations."]
        #[inline]
        #[must_use]
        pub fn task_coordinates(q: &[f64; #nl]) -> [f64; #ml] { #(#statements)* [#(#outputs),*] }
    };
    let Body {
        statements,
        outputs,
    } = plain.body(&trace::jacobian(model));
    let j = rows(&outputs, n);
    let jacobian_fn = quote! {
        #[doc = "The 6 x NQ geometric Jacobian in F_0 (paper eq. 16), rows `[v_x, v_y, v_z, w_x, w_y, w_z]`: velocity of the flange origin and angular velocity."]
        #[inline]
        #[must_use]
        pub fn jacobian(q: &[f64; #nl]) -> [[f64; #nl]; 6] { #(#statements)* #j }
    };
    let Body {
        statements,
        outputs,
    } = plain.body(&trace::jacobian_dot(model));
    let jd = rows(&outputs, n);
    let jacobian_dot_fn = quote! {
        #[doc = "The time derivative of the Jacobian for joint velocities `qd` (paper eq. 17), 6 x NQ in F_0."]
        #[inline]
        #[must_use]
        pub fn jacobian_dot(q: &[f64; #nl], qd: &[f64; #nl]) -> [[f64; #nl]; 6] { #(#statements)* #jd }
    };
    let Body {
        statements,
        outputs,
    } = plain.body(&trace::gravity(model));
    let gravity_fn = quote! {
        #[doc = "Gravity compensation `tau = dV/dq` (paper eqs. 19–21): the joint forces (N) and torques (N m) that hold the part still."]
        #[inline]
        #[must_use]
        pub fn gravity(q: &[f64; #nl]) -> [f64; #nl] { #(#statements)* [#(#outputs),*] }
    };
    let Body {
        statements,
        outputs,
    } = plain.body(&trace::energy(model));
    let energy = &outputs[0];
    let energy_fn = quote! {
        #[doc = "The potential energy `V = -sum m_i g . p_cg,i` in J, zero with every mass at the base origin."]
        #[inline]
        #[must_use]
        pub fn potential_energy(q: &[f64; #nl]) -> f64 { #(#statements)* #energy }
    };
    let Body {
        statements,
        outputs,
    } = with(indexed("wrench", 6)).body(&trace::joint_forces(model));
    let joint_forces_fn = quote! {
        #[doc = "The joint forces `J^T F` (paper eq. 18) for a wrench `F = [f, m]` (N, N m) exerted by the flange at its origin, in F_0."]
        #[inline]
        #[must_use]
        pub fn joint_forces(q: &[f64; #nl], wrench: &[f64; 6]) -> [f64; #nl] { #(#statements)* [#(#outputs),*] }
    };
    let Body {
        statements,
        outputs,
    } = with(indexed("qdd", n)).body(&trace::inverse_dynamics(model));
    let inverse_dynamics_fn = quote! {
        #[doc = "Inverse dynamics `tau = M(q) qdd + C(q, qd) qd + g(q)` (recursive Newton–Euler, links' masses, centres of gravity and inertias and the payload from the description): N or N m."]
        #[inline]
        #[must_use]
        pub fn inverse_dynamics(q: &[f64; #nl], qd: &[f64; #nl], qdd: &[f64; #nl]) -> [f64; #nl] { #(#statements)* [#(#outputs),*] }
    };
    let Body {
        statements,
        outputs,
    } = plain.body(&trace::tick(model));
    let (tp, rest) = outputs.split_at(12);
    let (tj, rest) = rest.split_at(6 * n);
    let (tjd, tg) = rest.split_at(6 * n);
    let (tp, tj, tjd) = (pose_expr(tp), rows(tj, n), rows(tjd, n));
    let tick_fn = quote! {
        #[doc = "One controller tick at joint positions `q` (rad, m) and velocities `qd` (rad/s, m/s): the flange pose in F_0 (as `pose`), the 6 x NQ Jacobian and its time derivative (as `jacobian` and `jacobian_dot`, rows `[v_x, v_y, v_z, w_x, w_y, w_z]`) and gravity compensation (N, N m), computed together so they share their subexpressions."]
        #[inline]
        #[must_use]
        pub fn tick(q: &[f64; #nl], qd: &[f64; #nl]) -> ::agebot_model::__private::SerialTick<#nl> {
            #(#statements)*
            ::agebot_model::__private::SerialTick { pose: #tp, jacobian: #tj, jacobian_dot: #tjd, gravity: [#(#tg),*] }
        }
    };
    let dynamics = super::dynamics_items::dynamics_items(model);
    let iigm = (m == n && m > 0).then(|| iigm_items(model));
    let igm = match model.igm {
        IgmMethod::PlanarPrrr { .. } => Some(igm_item(model)),
        // The interpreter refuses an IGM without task coordinates; so does the adapter.
        IgmMethod::Numeric => (m > 0).then(|| super::igm_numeric::igm_numeric_items(model)),
    };
    let lints = generated_lints();
    quote! {
        #lints
        impl #ident {
            #[doc = "Number of joints."]
            pub const NQ: usize = #nl;
            #[doc = "Number of task coordinates."]
            pub const NX: usize = #ml;
            #[doc = "The part's name in the description."]
            pub const PART: &'static str = #part;
            #[doc = "The joint variables' names, in order."]
            pub const JOINT_NAMES: [&'static str; #nl] = [#(#joint_names),*];
            #[doc = "The task coordinates' names, in order."]
            pub const TASK_NAMES: [&'static str; #ml] = [#(#task_names),*];
            #[doc = "FNV-1a hash of the description's text this code was generated from."]
            pub const SOURCE_HASH: u64 = #hash;
            #pose_fn
            #task_fn
            #jacobian_fn
            #jacobian_dot_fn
            #gravity_fn
            #energy_fn
            #joint_forces_fn
            #inverse_dynamics_fn
            #dynamics
            #tick_fn
            #iigm
            #igm
        }
    }
}

/// The lints generated code may trip, each with its reason; one list for serial and parallel
/// parts, as askama keeps one for its templates.
pub(super) fn generated_lints() -> TokenStream {
    quote! {
        #[allow(
            unused_variables, // a constant output does not read its input
            clippy::many_single_char_names, // locals are named after the paper (s1, c1, t1)
            clippy::unreadable_literal, // constants are printed with every digit
            clippy::excessive_precision,
            clippy::too_many_lines, // straight-line code is long by design
            clippy::suboptimal_flops, // the expression order is the reference algorithm's
            clippy::neg_multiply,
            clippy::double_parens,
            clippy::unnecessary_cast,
            clippy::approx_constant, // constants come from the description, e.g. 90deg folded to 1.5707963267948966
            clippy::similar_names, // s_leg1_theta1 and s_leg2_theta1 are meant to look alike
        )]
    }
}

fn iigm_items(model: &SerialModel) -> TokenStream {
    let n = model.nq();
    let nl = lit(n);
    let idx: Vec<Literal> = (0..n).map(lit).collect();
    let Body {
        statements: bias_statements,
        outputs: bias_outputs,
    } = Inputs {
        model,
        extras: Vec::new(),
    }
    .body(&trace::task_bias(model));
    let rows_of_task: Vec<Literal> = model.task_rows().into_iter().map(lit).collect();
    quote! {
        #[doc = "The square task Jacobian: the rows of the Jacobian selected by the task coordinates (paper footnote 3)."]
        #[inline]
        #[must_use]
        pub fn task_jacobian(q: &[f64; #nl]) -> [[f64; #nl]; #nl] {
            let j = Self::jacobian(q);
            [#(j[#rows_of_task]),*]
        }

        #[doc = "IIGM velocities `qd = J^-1 xd` on the task rows (paper eq. 14)."]
        #[doc = ""]
        #[doc = "# Errors"]
        #[doc = "`Singular` with the condition number when it exceeds 1e8; `NonFinite` for a NaN or infinite input."]
        pub fn task_velocities(q: &[f64; #nl], xd: &[f64; #nl]) -> Result<[f64; #nl], ::agebot_model::__private::KinematicsError> {
            ::agebot_model::__private::check_finite("q", q)?;
            ::agebot_model::__private::check_finite("xd", xd)?;
            Self::solve_task(&Self::task_jacobian(q), xd)
        }

        #[doc = "IIGM accelerations `qdd = J^-1 (xdd - Jd qd)` on the task rows (paper eq. 15)."]
        #[doc = ""]
        #[doc = "# Errors"]
        #[doc = "`Singular` with the condition number when it exceeds 1e8; `NonFinite` for a NaN or infinite input."]
        pub fn task_accelerations(q: &[f64; #nl], qd: &[f64; #nl], xdd: &[f64; #nl]) -> Result<[f64; #nl], ::agebot_model::__private::KinematicsError> {
            ::agebot_model::__private::check_finite("q", q)?;
            ::agebot_model::__private::check_finite("qd", qd)?;
            ::agebot_model::__private::check_finite("xdd", xdd)?;
            let bias = Self::task_bias(q, qd);
            Self::solve_task(&Self::task_jacobian(q), &[#(xdd[#idx] - bias[#idx]),*])
        }

        #[doc = "The task rows of `Jd qd`, the velocity-product term of the IIGM accelerations (paper eq. 15)."]
        #[inline]
        #[must_use]
        pub fn task_bias(q: &[f64; #nl], qd: &[f64; #nl]) -> [f64; #nl] {
            #(#bias_statements)*
            [#(#bias_outputs),*]
        }

        fn solve_task(j: &[[f64; #nl]; #nl], rhs: &[f64; #nl]) -> Result<[f64; #nl], ::agebot_model::__private::KinematicsError> {
            use ::agebot_model::__private::{nalgebra as na, KinematicsError, SINGULAR_CONDITION};
            let m = na::SMatrix::<f64, #nl, #nl>::from_fn(|r, c| j[r][c]);
            let sv = m.singular_values();
            let (max, min) = (sv.max(), sv.min());
            let condition = if min > 0.0 { max / min } else { f64::INFINITY };
            if condition.is_nan() || condition > SINGULAR_CONDITION {
                return Err(KinematicsError::Singular { condition });
            }
            match m.lu().solve(&na::SVector::<f64, #nl>::from_column_slice(rhs)) {
                Some(x) => Ok(::core::array::from_fn(|i| x[i])),
                None => Err(KinematicsError::Singular { condition: f64::INFINITY }),
            }
        }
    }
}

fn igm_item(model: &SerialModel) -> TokenStream {
    let n = model.nq();
    let m = model.task.len();
    let (nl, ml) = (lit(n), lit(m));
    let xs = indexed("x", m);
    let Body {
        statements: s1,
        outputs: o1,
    } = Inputs {
        model,
        extras: xs.clone(),
    }
    .body(&trace::igm_wrist(model));
    let mut extras = xs;
    extras.extend(["wx", "wy", "psi", "c2", "s2"].iter().map(|s| {
        let id = Ident::new(s, Span::call_site());
        quote! { #id }
    }));
    let Body {
        statements: s2,
        outputs: o2,
    } = Inputs { model, extras }.body(&trace::igm_joints(model));
    let joints = model.joints.iter().enumerate().map(|(k, j)| {
        let k = lit(k);
        match j.kind {
            JointKind::Revolute => quote! { ::agebot_model::__private::wrap_angle(q[#k]) },
            JointKind::Prismatic => quote! { q[#k] },
        }
    });
    let (l2, l3) = (
        Literal::f64_unsuffixed(model.joints[1].dh.a),
        Literal::f64_unsuffixed(model.joints[2].dh.a),
    );
    quote! {
        #[doc = "The closed-form IGM (paper eqs. 5–8): joint coordinates for task coordinates `x`, on the elbow branch `sin(theta2) >= 0` when `elbow_positive`; angles in (-pi, pi]."]
        #[doc = ""]
        #[doc = "# Errors"]
        #[doc = "`Unreachable` with the distance out of reach in m; `NonFinite` for a NaN or infinite `x`."]
        pub fn igm(x: &[f64; #ml], elbow_positive: bool) -> Result<[f64; #nl], ::agebot_model::__private::KinematicsError> {
            ::agebot_model::__private::check_finite("x", x)?;
            let [wx, wy, psi, c2] = { #(#s1)* [#(#o1),*] };
            let c2 = ::agebot_model::__private::planar_prrr_check_reach(#l2, #l3, wx, wy, c2)?;
            let s2 = if elbow_positive { 1.0 } else { -1.0 } * (1.0 - c2 * c2).sqrt();
            let q = { #(#s2)* [#(#o2),*] };
            Ok([#(#joints),*])
        }
    }
}

/// The [`crate::backend::SerialBackend`] adapter (slices and `Vec`s, for tools: not in `no_std`
/// code).
fn backend_impl(model: &SerialModel, ident: &Ident) -> TokenStream {
    let n = model.nq();
    let m = model.task.len();
    let nl = lit(n);
    let ml = lit(m);
    let p = quote! { ::agebot_model::__private };
    // Every slice is checked as the interpreter checks it, in the order of the arguments
    // (`__private::input`): a wrong length is the same `InputLength` error from both.
    let joints = |name: &str| {
        let id = Ident::new(name, Span::call_site());
        quote! { &#p::input::<#nl>(#name, #id)? }
    };
    let (q, qd, qdd) = (joints("q"), joints("qd"), joints("qdd"));
    let task = |name: &str| {
        let id = Ident::new(name, Span::call_site());
        quote! { &#p::input::<#ml>(#name, #id)? }
    };
    let (xd, xdd) = (task("xd"), task("xdd"));
    let dynamics_backend = super::dynamics_items::dynamics_backend(model, &q, &qd, &joints("tau"));
    let iigm = if m == n && m > 0 {
        quote! {
            fn task_velocities(&mut self, q: &[f64], xd: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                let (q, xd) = (#q, #xd);
                Self::task_velocities(q, xd).map(|v| #p::nalgebra::DVector::from_column_slice(&v)).map_err(Into::into)
            }
            fn task_accelerations(&mut self, q: &[f64], qd: &[f64], xdd: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                let (q, qd, xdd) = (#q, #qd, #xdd);
                Self::task_accelerations(q, qd, xdd).map(|v| #p::nalgebra::DVector::from_column_slice(&v)).map_err(Into::into)
            }
        }
    } else {
        quote! {
            fn task_velocities(&mut self, q: &[f64], xd: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                let _ = (#q, #xd);
                Err(#p::RuntimeError::Unsupported { reason: "the IIGM needs as many task coordinates as joints".into() })
            }
            fn task_accelerations(&mut self, q: &[f64], qd: &[f64], xdd: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                let _ = (#q, #qd, #xdd);
                Err(#p::RuntimeError::Unsupported { reason: "the IIGM needs as many task coordinates as joints".into() })
            }
        }
    };
    let igm = match model.igm {
        IgmMethod::PlanarPrrr { elbow_positive } => {
            let x = task("x");
            quote! {
                fn igm(&mut self, x: &[f64], elbow_positive: Option<bool>, seed: Option<&[f64]>) -> Result<Vec<f64>, #p::RuntimeError> {
                    let x = #x;
                    if let Some(seed) = seed {
                        #p::input::<#nl>("seed", seed)?;
                    }
                    Self::igm(x, elbow_positive.unwrap_or(#elbow_positive)).map(|q| q.to_vec()).map_err(Into::into)
                }
            }
        }
        IgmMethod::Numeric if m > 0 => {
            let x = task("x");
            // `igm_all_solutions` stays the interpreter's alone: generated code returns the
            // solution nearest the seed, not the multi-start's every solution (the trait's
            // default would list that one solution as if it were all).
            quote! {
                fn igm(&mut self, x: &[f64], _elbow_positive: Option<bool>, seed: Option<&[f64]>) -> Result<Vec<f64>, #p::RuntimeError> {
                    let x = #x;
                    let seed = match seed {
                        Some(seed) => #p::input::<#nl>("seed", seed)?,
                        None => [0.0; #nl],
                    };
                    Self::igm(x, &seed).map(|q| q.to_vec()).map_err(Into::into)
                }
                fn igm_all_solutions(&mut self, x: &[f64], seed: Option<&[f64]>) -> Result<Vec<Vec<f64>>, #p::RuntimeError> {
                    let _ = #x;
                    if let Some(seed) = seed {
                        #p::input::<#nl>("seed", seed)?;
                    }
                    Err(#p::RuntimeError::Unsupported { reason: "generated code's numeric IGM gives the solution nearest the seed (`igm`); every solution: use the interpreted backend".into() })
                }
            }
        }
        IgmMethod::Numeric => {
            let x = task("x");
            quote! {
                fn igm(&mut self, x: &[f64], _elbow_positive: Option<bool>, seed: Option<&[f64]>) -> Result<Vec<f64>, #p::RuntimeError> {
                    let _ = #x;
                    if let Some(seed) = seed {
                        #p::input::<#nl>("seed", seed)?;
                    }
                    // As the interpreter: without task coordinates there is no IGM.
                    Err(#p::RuntimeError::Unsupported { reason: format!("part `{}` has 0 task coordinates, 0 values were given", Self::PART) })
                }
            }
        }
    };
    quote! {
        impl #p::SerialBackend for #ident {
            fn backend_name(&self) -> &'static str { "generated" }
            fn nq(&self) -> usize { #nl }
            fn pose(&mut self, q: &[f64]) -> Result<#p::nalgebra::Matrix4<f64>, #p::RuntimeError> { Ok(#p::matrix4(&Self::pose(#q))) }
            fn task_coordinates(&mut self, q: &[f64]) -> Result<Vec<f64>, #p::RuntimeError> { Ok(Self::task_coordinates(#q).to_vec()) }
            fn jacobian(&mut self, q: &[f64]) -> Result<#p::nalgebra::Matrix6xX<f64>, #p::RuntimeError> { Ok(#p::matrix6(&Self::jacobian(#q))) }
            fn jacobian_dot(&mut self, q: &[f64], qd: &[f64]) -> Result<#p::nalgebra::Matrix6xX<f64>, #p::RuntimeError> {
                let (q, qd) = (#q, #qd);
                Ok(#p::matrix6(&Self::jacobian_dot(q, qd)))
            }
            fn gravity(&mut self, q: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                Ok(#p::nalgebra::DVector::from_column_slice(&Self::gravity(#q)))
            }
            fn potential_energy(&mut self, q: &[f64]) -> Result<f64, #p::RuntimeError> { Ok(Self::potential_energy(#q)) }
            fn inverse_dynamics(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                let (q, qd, qdd) = (#q, #qd, #qdd);
                Ok(#p::nalgebra::DVector::from_column_slice(&Self::inverse_dynamics(q, qd, qdd)))
            }
            fn joint_forces(&mut self, q: &[f64], wrench: &[f64; 6]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                Ok(#p::nalgebra::DVector::from_column_slice(&Self::joint_forces(#q, wrench)))
            }
            #dynamics_backend
            #igm
            #iigm
        }
    }
}
