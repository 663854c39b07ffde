//! The generated DGM of a parallel part (the traced loop closure, one Newton step, the solve
//! from a pose seed or from the previous solution), the [`crate::backend::ParallelBackend`]
//! adapter, and the `impl` block that holds every parallel item.

use super::emit::Body;
use super::parallel_emit::{Sizes, body, docs, lit, private, rows_of, wrapped};
use super::parallel_items::{configuration_fns, igm_fn, tick_fn};
use super::parallel_trace::{self as pt};
use crate::model::{ChainIgm, ParallelModel, PlatformMotion};
use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

/// The generated items of parallel part `model` on the type `ident`.
///
/// # Errors
/// When the part's constants make a traced expression infinite.
pub(super) fn parallel_items(
    model: &ParallelModel,
    ident: &Ident,
    source_name: &str,
    hash: u64,
) -> Result<TokenStream, String> {
    let s = Sizes::of(model);
    let (ml, kl, cl) = (lit(s.m), lit(s.k), lit(s.c));
    let part = &model.name;
    let from = format!("Generated from part `{part}` of `{source_name}`.");
    let x_names = model.motion.coordinate_names();
    let actuated_names = model.actuated_names();
    let chain_names = model.chains.iter().map(|c| c.name.as_str());
    let actuated = model.chains.iter().map(|c| lit(c.actuated));
    let home = model.home.iter().map(|v| Literal::f64_unsuffixed(*v));
    let hash = Literal::u64_unsuffixed(hash);
    let igm = igm_fn(model)?;
    let configuration = configuration_fns(model)?;
    let dynamics = super::parallel_dynamics_items::parallel_dynamics_fns(model);
    let tick = tick_fn(model)?;
    let dgm = dgm_fns(model)?;
    let lints = super::items::generated_lints();
    Ok(quote! {
        #[doc = #from]
        #lints
        impl #ident {
            #[doc = "The platform's degrees of freedom: platform coordinates and actuated joints."]
            pub const M: usize = #ml;
            #[doc = "The number of chains."]
            pub const CHAINS: usize = #kl;
            #[doc = "Joints per chain (the closure rows: 3 for a spherical platform, 2 planar)."]
            pub const CLOSURE: usize = #cl;
            #[doc = "The part's name in the description."]
            pub const PART: &'static str = #part;
            #[doc = "The platform coordinates' names, in order."]
            pub const X_NAMES: [&'static str; #ml] = [#(#x_names),*];
            #[doc = "The actuated joints as `chain.joint`, in the order of q."]
            pub const ACTUATED_NAMES: [&'static str; #ml] = [#(#actuated_names),*];
            #[doc = "The chains' names."]
            pub const CHAIN_NAMES: [&'static str; #kl] = [#(#chain_names),*];
            #[doc = "Per chain its number of actuated joints (its first joints)."]
            pub const ACTUATED: [usize; #kl] = [#(#actuated),*];
            #[doc = "The reference pose X of the description (the DGM's default seed)."]
            pub const HOME: [f64; #ml] = [#(#home),*];
            #[doc = "FNV-1a hash of the description's text this code was generated from."]
            pub const SOURCE_HASH: u64 = #hash;
            #igm
            #configuration
            #dynamics
            #tick
            #dgm
        }
    })
}

/// The state update of the DGM: the platform (rotation on the left, or the point), then every
/// passive joint, in the columns of the loop-closure Jacobian.
fn retract_body(model: &ParallelModel) -> TokenStream {
    let p = private();
    let platform = match model.motion {
        PlatformMotion::Spherical { .. } => quote! {
            next.rotation = #p::retract_rotation(&state.rotation, [delta[0], delta[1], delta[2]]);
        },
        PlatformMotion::Planar => quote! {
            next.position[0] += delta[0];
            next.position[1] += delta[1];
        },
        PlatformMotion::Translational { .. } => quote! {
            next.position[0] += delta[0];
            next.position[1] += delta[1];
            next.position[2] += delta[2];
        },
        PlatformMotion::PlanarRotating => quote! {
            next.position[0] += delta[0];
            next.position[1] += delta[1];
            next.rotation = #p::retract_rotation(&state.rotation, [0.0, 0.0, delta[2]]);
        },
        PlatformMotion::Spatial => quote! {
            next.position[0] += delta[0];
            next.position[1] += delta[1];
            next.position[2] += delta[2];
            next.rotation = #p::retract_rotation(&state.rotation, [delta[3], delta[4], delta[5]]);
        },
    };
    let mut col = model.dim();
    let mut passive = Vec::new();
    for (i, chain) in model.chains.iter().enumerate() {
        for k in chain.actuated..chain.nq() {
            let (i, k, d) = (lit(i), lit(k), lit(col));
            passive.push(quote! { next.chain_q[#i][#k] += delta[#d]; });
            col += 1;
        }
    }
    quote! { let mut next = *state; #platform #(#passive)* next }
}

/// The chain coordinates a DGM starts from when the IGM at the seed has no answer: the
/// chain's numeric seed, or zeros (the interpreter's `initial_state`).
fn fallback_chains(model: &ParallelModel) -> TokenStream {
    let c = model.motion.closure_dim();
    let rows = model.chains.iter().map(|chain| {
        let v: Vec<f64> = match &chain.igm {
            ChainIgm::Numeric { seed } => seed.clone(),
            _ => vec![0.0; c],
        };
        let v = v.iter().map(|x| Literal::f64_unsuffixed(*x));
        quote! { [#(#v),*] }
    });
    quote! { [#(#rows),*] }
}

/// `chain_q[i][k] = q[row];` for every actuated joint.
pub(super) fn set_actuated(model: &ParallelModel, place: &TokenStream) -> TokenStream {
    let mut row = 0;
    let mut sets = Vec::new();
    for (i, chain) in model.chains.iter().enumerate() {
        for k in 0..chain.actuated {
            let (i, k, r) = (lit(i), lit(k), lit(row));
            sets.push(quote! { #place[#i][#k] = q[#r]; });
            row += 1;
        }
    }
    quote! { #(#sets)* }
}

fn dgm_fns(model: &ParallelModel) -> Result<TokenStream, String> {
    let step = dgm_step_fns(model)?;
    let reduced = super::parallel_dgm_reduced::reduced_dgm_fns(model)?;
    let solve = dgm_solve_fns(model, reduced.is_some())?;
    let closed_form = super::parallel_dgm_spheres::three_sphere_dgm_fn(model)?;
    Ok(quote! { #step #solve #reduced #closed_form })
}

/// `loop_closure`, `dgm_retract`, `dgm_step`.
fn dgm_step_fns(model: &ParallelModel) -> Result<TokenStream, String> {
    let s = Sizes::of(model);
    let n = s.k * s.c;
    let (ml, kl, cl, nl) = (lit(s.m), lit(s.k), lit(s.c), lit(n));
    let p = private();
    let state_ty = quote! { #p::DgmState<#kl, #cl> };
    let Body {
        statements,
        outputs,
    } = body(&pt::loop_closure(model))?;
    let (r, j) = outputs.split_at(n);
    let j = rows_of(j, n);
    let retract = retract_body(model);
    let closure_doc = docs(&[
        "The DGM's loop closure (paper §I-B) at `state` for the actuated coordinates `q`: the residual `e_i = FK_i(q_i) - R_i^T (O_e + R_e^b D_i^e - B_i)` on the closure rows, stacked chain by chain (N = K C, m), and its Jacobian (N x N) with respect to the platform's velocity coordinates (spherical: a rotation `exp(S(w)) R` on the left) and the passive joints, chain by chain. The actuated entries of `state.chain_q` are not read.",
    ]);
    Ok(quote! {
        #closure_doc
        #[inline]
        #[must_use]
        pub fn loop_closure(q: &[f64; #ml], state: &#state_ty) -> ([f64; #nl], [[f64; #nl]; #nl]) {
            #(#statements)*
            ([#(#r),*], #j)
        }

        #[doc = "The DGM state moved by `delta` (the columns of `loop_closure`'s Jacobian): the platform, then the passive joints chain by chain."]
        #[inline]
        #[must_use]
        pub fn dgm_retract(state: &#state_ty, delta: &[f64; #nl]) -> #state_ty { #retract }

        #[doc = "One full Newton step of the DGM from `state` (no line search): `state ⊕ delta` with `J delta = -r`."]
        #[doc = ""]
        #[doc = "# Errors"]
        #[doc = "`Singular` (infinite condition) when the loop-closure Jacobian cannot be factored."]
        #[inline]
        pub fn dgm_step(q: &[f64; #ml], state: &#state_ty) -> Result<#state_ty, #p::KinematicsError> {
            let (r, j) = Self::loop_closure(q, state);
            match #p::newton_direction(&r, &j, #ml) {
                Some(delta) => Ok(Self::dgm_retract(state, &delta)),
                None => Err(#p::KinematicsError::Singular { condition: f64::INFINITY }),
            }
        }
    })
}

/// `dgm_start`, `dgm`, `dgm_from` (trying `dgm_from_reduced` first when `reduced`) and the
/// private solve they share.
fn dgm_solve_fns(model: &ParallelModel, reduced: bool) -> Result<TokenStream, String> {
    let s = Sizes::of(model);
    let (ml, kl, cl, g) = (lit(s.m), lit(s.k), lit(s.c), s.generics());
    let p = private();
    let state_ty = quote! { #p::DgmState<#kl, #cl> };
    let Body {
        statements: seed_statements,
        outputs: seed,
    } = body(&pt::seed_pose(model))?;
    let (rotation, position) = seed.split_at(9);
    let rotation = rows_of(rotation, 3);
    let fallback = fallback_chains(model);
    let start_chains = if pt::has_closed_form_igm(model) {
        quote! { match Self::igm(seed) { Ok(ik) => ik.chain_q, Err(_) => #fallback } }
    } else {
        fallback
    };
    let set_start = set_actuated(model, &quote! { chain_q });
    let set_solve = set_actuated(model, &quote! { start.chain_q });
    let x = match model.motion {
        PlatformMotion::Spherical { .. } => quote! { #p::euler_coordinates(&state.rotation) },
        PlatformMotion::Planar => quote! { [state.position[0], state.position[1]] },
        PlatformMotion::Translational { .. } => {
            quote! { [state.position[0], state.position[1], state.position[2]] }
        }
        PlatformMotion::Spatial => {
            quote! { #p::spatial_coordinates(&state.position, &state.rotation) }
        }
        PlatformMotion::PlanarRotating => {
            quote! { #p::planar_coordinates(&state.position, &state.rotation) }
        }
    };
    let chain_q = wrapped(model, &quote! { state.chain_q });
    let (from_doc, try_reduced) = if reduced {
        (
            "The DGM from a previous solution's `state` (a controller's last tick) with at most `max_iterations` Newton steps: first the reduced solve (`dgm_from_reduced`, one or two steps of an M x M system near the solution), else the loop-closure solve from the same start (at most `max_iterations` steps again).",
            quote! {
                if let Some(solution) = Self::dgm_from_reduced(q, start, max_iterations) {
                    return Ok(solution);
                }
            },
        )
    } else {
        (
            "The DGM from a previous solution's `state` (a controller's last tick) with at most `max_iterations` Newton steps: near the solution one or two steps.",
            quote! {},
        )
    };
    Ok(quote! {
        #[doc = "The start of the DGM from the pose `seed`, as the interpreter: the pose, the actuated coordinates `q`, the passive ones of the IGM at the seed (the chains' numeric seeds, or zeros, when it has none)."]
        #[doc = ""]
        #[doc = "The warm-start protocol of a control loop: `dgm_start` once (`q` the measured actuators, `seed` a pose near the platform's: the home pose, the last one logged), then every tick `dgm_from(&q, &last.state, cap)` with the previous solution's `state`; on an error keep the last good `state` (docs/controller.md)."]
        #[must_use]
        pub fn dgm_start(q: &[f64; #ml], seed: &[f64; #ml]) -> #state_ty {
            let x = seed;
            let (rotation, position) = { #(#seed_statements)* (#rotation, [#(#position),*]) };
            let mut chain_q = #start_chains;
            #set_start
            #p::DgmState { rotation, position, chain_q, reduced: None }
        }

        #[doc = "The DGM (no closed form, paper §I-B): Newton from the pose `seed` (see `dgm_start`) with at most 50 steps, as the interpreter (same tolerance, 1e-12 m, same step halving and stall rule, no damped fallback)."]
        #[doc = ""]
        #[doc = "# Errors"]
        #[doc = "`NonFinite`; `NoConvergence` (no assembly near the seed); `Singular` when the solution's loop-closure Jacobian has a condition number above 1e8."]
        pub fn dgm(q: &[f64; #ml], seed: &[f64; #ml]) -> Result<#p::ParallelDgm<#g>, #p::KinematicsError> {
            Self::dgm_observed(q, seed, |_| {})
        }

        #[doc = #from_doc]
        #[doc = ""]
        #[doc = "`q`: the actuated coordinates (m, rad); the solution's `x` is the platform pose in F_b (`X_NAMES`), its `state` the start of the next tick's call."]
        #[doc = ""]
        #[doc = "# Errors"]
        #[doc = "As `dgm` (the loop-closure solve's)."]
        pub fn dgm_from(q: &[f64; #ml], start: &#state_ty, max_iterations: usize) -> Result<#p::ParallelDgm<#g>, #p::KinematicsError> {
            #p::check_finite("q", q)?;
            #try_reduced
            Self::dgm_solve(q, start, max_iterations, |_| {})
        }

        fn dgm_observed(q: &[f64; #ml], seed: &[f64; #ml], observe: impl FnMut(f64)) -> Result<#p::ParallelDgm<#g>, #p::KinematicsError> {
            #p::check_finite("q", q)?;
            #p::check_finite("seed", seed)?;
            Self::dgm_solve(q, &Self::dgm_start(q, seed), #p::DGM_MAX_ITERATIONS, observe)
        }

        fn dgm_solve(q: &[f64; #ml], start: &#state_ty, max_iterations: usize, observe: impl FnMut(f64)) -> Result<#p::ParallelDgm<#g>, #p::KinematicsError> {
            let mut start = *start;
            #set_solve
            let solution = #p::solve_fixed(
                start,
                |s| Self::loop_closure(q, s),
                Self::dgm_retract,
                (#ml, |j| #p::condition_of(&#p::matrix(j))),
                max_iterations,
                observe,
            )?;
            let state = solution.state;
            Ok(#p::ParallelDgm {
                x: #x,
                chain_q: #chain_q,
                state,
                iterations: solution.iterations,
                residual: solution.residual,
            })
        }
    })
}

/// The [`crate::backend::ParallelBackend`] adapter (slices and `Vec`s, for tools: not in
/// `no_std` code).
pub(super) fn backend_impl(model: &ParallelModel, ident: &Ident) -> TokenStream {
    let s = Sizes::of(model);
    let (ml, kl, cl) = (lit(s.m), lit(s.k), lit(s.c));
    let p = private();
    // Every slice is checked as the interpreter checks it, in the order of the arguments
    // (`__private::input`): a wrong length is the same `InputLength` error from both.
    let v = |name: &str| {
        let id = Ident::new(name, proc_macro2::Span::call_site());
        quote! { &#p::input::<#ml>(#name, #id)? }
    };
    let (x, xd, xdd) = (v("x"), v("xd"), v("xdd"));
    let chains = quote! { &#p::input_chains::<#kl, #cl>(chain_q)? };
    let vector = quote! { |v| #p::nalgebra::DVector::from_column_slice(&v) };
    quote! {
        impl #p::ParallelBackend for #ident {
            fn backend_name(&self) -> &'static str { "generated" }
            fn dim(&self) -> usize { #ml }
            fn igm(&mut self, x: &[f64]) -> Result<Vec<f64>, #p::RuntimeError> {
                Self::igm(#x).map(|ik| ik.chain_q.iter().flatten().copied().collect()).map_err(Into::into)
            }
            fn velocities(&mut self, x: &[f64], chain_q: &[f64], xd: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                let (x, chain_q, xd) = (#x, #chains, #xd);
                Self::velocities(x, chain_q, xd).map(#vector).map_err(Into::into)
            }
            fn accelerations(&mut self, x: &[f64], chain_q: &[f64], xd: &[f64], xdd: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                let (x, chain_q, xd, xdd) = (#x, #chains, #xd, #xdd);
                Self::accelerations(x, chain_q, xd, xdd).map(#vector).map_err(Into::into)
            }
            fn jacobian_inverse(&mut self, x: &[f64], chain_q: &[f64]) -> Result<#p::nalgebra::DMatrix<f64>, #p::RuntimeError> {
                let (x, chain_q) = (#x, #chains);
                Self::jacobian_inverse(x, chain_q).map(|j| #p::nalgebra::DMatrix::from_fn(#ml, #ml, |r, c| j[r][c])).map_err(Into::into)
            }
            fn gravity(&mut self, x: &[f64], chain_q: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                let (x, chain_q) = (#x, #chains);
                Self::gravity(x, chain_q).map(#vector).map_err(Into::into)
            }
            fn inverse_dynamics(&mut self, x: &[f64], chain_q: &[f64], xd: &[f64], xdd: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
                let (x, chain_q, xd, xdd) = (#x, #chains, #xd, #xdd);
                Self::inverse_dynamics(x, chain_q, xd, xdd).map(#vector).map_err(Into::into)
            }
            fn potential_energy(&mut self, x: &[f64], chain_q: &[f64]) -> Result<f64, #p::RuntimeError> {
                let (x, chain_q) = (#x, #chains);
                Ok(Self::potential_energy(x, chain_q))
            }
            fn evaluate(&mut self, x: &[f64], xd: &[f64], xdd: &[f64]) -> Result<#p::ParallelEvaluation, #p::RuntimeError> {
                let (x, xd, xdd) = (#x, #xd, #xdd);
                let tick = Self::tick(x, xd, xdd)?;
                // The passive angles and the energy from the IGM (the tick has no passive angles).
                let igm = Self::igm(x)?;
                let inverse_dynamics = Self::inverse_dynamics(x, &igm.chain_q, xd, xdd)?;
                Ok(#p::parallel_evaluation(&igm, &tick, &inverse_dynamics, &Self::ACTUATED, Self::potential_energy(x, &igm.chain_q)))
            }
            fn dgm(&mut self, q: &[f64], seed: Option<&[f64]>) -> Result<#p::DgmSolution, #p::RuntimeError> {
                let q = #p::input::<#ml>("q", q)?;
                let seed = match seed {
                    Some(seed) => #p::input::<#ml>("seed", seed)?,
                    None => Self::HOME,
                };
                let mut residuals = Vec::new();
                let solution = Self::dgm_observed(&q, &seed, |r| residuals.push(r))?;
                Ok(#p::dgm_solution(&solution, &Self::ACTUATED, residuals))
            }
            fn actuator_dynamics(&mut self, x: &[f64], xd: &[f64]) -> Result<(#p::nalgebra::DMatrix<f64>, #p::nalgebra::DVector<f64>), #p::RuntimeError> {
                let (x, xd) = (#x, #xd);
                #p::check_finite("xd", xd)?;
                let (m, h) = Self::actuator_dynamics(x, xd)?;
                Ok((#p::nalgebra::DMatrix::from_fn(#ml, #ml, |r, c| m[r][c]), #p::nalgebra::DVector::from_column_slice(&h)))
            }
        }
    }
}
