//! The generated functions of a parallel part for a pose or a configuration: IGM, IIGM,
//! `(J_e^b)^-1`, statics, energy, inverse dynamics and the tick (the DGM, the `impl` block and
//! the [`crate::backend::ParallelBackend`] adapter are in `parallel_dgm`).
//!
//! Sizes: `M` platform coordinates (= actuated joints), `K` chains of `C` joints each (`C` the
//! closure rows, 3 spherical, 2 planar). A configuration is `(x, chain_q)`: `chain_q[i]` holds
//! chain i's joint coordinates, actuated first.

use super::emit::Body;
use super::parallel_emit::{
    CheckOutputs, Sizes, actuated_of, body, chain_checks, docs, lit, platform_check, private,
    rows_of, staged_body, wrapped,
};
use super::parallel_trace::{self as pt, ParallelTraced};
use crate::model::{ChainIgm, JointKind, ParallelModel};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// Stage 1 of a staged trace and the reach checks: its statements, then
/// `let roots = [root of chain 1, ...];` (each `?` returns the chain's reach error).
fn roots_block(model: &ParallelModel, stage1: &Body) -> Result<TokenStream, String> {
    let Body {
        statements,
        outputs,
    } = stage1;
    let p = private();
    let mut next = 0;
    let mut roots = Vec::new();
    for chain in &model.chains {
        let n = pt::radicand_outputs(&chain.igm);
        let o = &outputs[next..next + n];
        next += n;
        let name = &chain.name;
        roots.push(match chain.igm {
            ChainIgm::PrismaticDistance { .. } => {
                let rod = Literal::f64_unsuffixed(chain.serial.joints[2].dh.a.abs());
                let r = &o[0];
                quote! { #p::prismatic_distance_root(#name, #rod, #r)? }
            }
            ChainIgm::RevoluteDistance { .. } => {
                let a1 = Literal::f64_unsuffixed(chain.serial.joints[0].dh.a);
                let rod = Literal::f64_unsuffixed(chain.serial.joints[2].dh.a);
                let (r, wx, wy, wz) = (&o[0], &o[1], &o[2], &o[3]);
                quote! { #p::revolute_distance_root(#name, #a1, #rod, #r, [#wx, #wy, #wz])? }
            }
            ChainIgm::PlanarRr { .. } => {
                let a1 = Literal::f64_unsuffixed(chain.serial.joints[0].dh.a);
                let a2 = Literal::f64_unsuffixed(chain.serial.joints[1].dh.a);
                let (r, tx, ty) = (&o[0], &o[1], &o[2]);
                quote! { #p::planar_rr_root(#name, #a1, #a2, #r, [#tx, #ty])? }
            }
            ChainIgm::Numeric { .. } => return Err("no closed-form IGM".into()),
        });
    }
    Ok(quote! { #(#statements)* let roots = [#(#roots),*]; })
}

fn unsupported_igm() -> TokenStream {
    let p = private();
    quote! {
        Err(#p::KinematicsError::Unsupported {
            reason: "generated code has no numeric chain IGM; use the interpreted backend, or the DGM",
        })
    }
}

/// `igm(x)`: eqs. 11 and 22, stage 1 / reach check / stage 2, angles wrapped.
pub(super) fn igm_fn(model: &ParallelModel) -> Result<TokenStream, String> {
    let s = Sizes::of(model);
    let (ml, g) = (lit(s.m), s.generics());
    let p = private();
    let doc = docs(&[
        "The IGM (paper eqs. 11 and 22): the actuated coordinates `q` (m; m or rad) and every chain's joint coordinates for the platform coordinates `x` (`X_NAMES`; spherical: XYZ Euler angles in rad, `R_e^b = Rx Ry Rz`), on the branches of the description; revolute angles in (-pi, pi].",
        "",
        "# Errors",
        "`NonFinite` for a NaN/inf `x`; `ChainUnreachable` naming the first chain that cannot reach its attachment point, with the margin in m (the interpreter's message). A part with a numeric chain IGM returns `Unsupported`: generated code has no iterative chain IGM.",
    ]);
    let body = if pt::has_closed_form_igm(model) {
        let (stage1, stage2) = staged_body(&pt::igm(model))?;
        let roots = roots_block(model, &stage1)?;
        let Body {
            statements,
            outputs,
        } = stage2;
        let joints = rows_of(&outputs, s.c);
        let chain_q = wrapped(model, &quote! { joints });
        let q = actuated_of(model, &quote! { chain_q });
        quote! {
            #p::check_finite("x", x)?;
            #roots
            #(#statements)*
            let joints = #joints;
            let chain_q = #chain_q;
            Ok(#p::ParallelIgm { q: #q, chain_q })
        }
    } else {
        unsupported_igm()
    };
    Ok(quote! {
        #doc
        #[inline]
        pub fn igm(x: &[f64; #ml]) -> Result<#p::ParallelIgm<#g>, #p::KinematicsError> { #body }
    })
}

/// A function at a configuration `(x, chain_q, extra...)` returning its first `n` outputs
/// (`result` wraps them), after the chain checks and, with `platform`, the platform check.
struct AtConfiguration<'a> {
    name: &'static str,
    doc: TokenStream,
    extra: &'a [&'static str],
    traced: ParallelTraced,
    outputs: usize,
    platform: bool,
    result: &'a dyn Fn(&[TokenStream]) -> TokenStream,
    result_type: TokenStream,
}

fn at_configuration(model: &ParallelModel, f: AtConfiguration<'_>) -> Result<TokenStream, String> {
    let s = Sizes::of(model);
    let (ml, chains) = (lit(s.m), s.chains_type());
    let p = private();
    let Body {
        statements,
        outputs,
    } = body(&f.traced)?;
    let (result, checks) = outputs.split_at(f.outputs);
    let checks = CheckOutputs::split(s, checks, f.platform);
    let chain_checks = chain_checks(model, &checks);
    let platform = f.platform.then(|| platform_check(s.m, s.k, &checks));
    let (name, doc, ty) = (Ident::new(f.name, Span::call_site()), f.doc, f.result_type);
    let extra = f.extra.iter().map(|e| {
        let e = Ident::new(e, Span::call_site());
        quote! { #e: &[f64; #ml] }
    });
    let value = (f.result)(result);
    Ok(quote! {
        #doc
        #[inline]
        pub fn #name(x: &[f64; #ml], chain_q: &#chains, #(#extra),*) -> Result<#ty, #p::KinematicsError> {
            #(#statements)*
            #chain_checks
            #platform
            Ok(#value)
        }
    })
}

const CONFIGURATION: &str = "At the configuration `(x, chain_q)` from `igm` or the DGM (`chain_q[i]`: chain i's joint coordinates, actuated first).";
const CHAIN_ERRORS: &str = "`ChainSingular` naming the first chain whose closure Jacobian has a condition number above 1e8 (the interpreter's check).";
const PLATFORM_ERRORS: &str = "`ChainSingular` as `velocities`; `Singular` when `(J_e^b)^-1` has a condition number above 1e8 (the actuators do not hold the platform).";

/// `velocities`, `accelerations`, `jacobian_inverse`, `gravity`.
pub(super) fn configuration_fns(model: &ParallelModel) -> Result<TokenStream, String> {
    let s = Sizes::of(model);
    let (ml, m) = (lit(s.m), s.m);
    let vector = |o: &[TokenStream]| quote! { [#(#o),*] };
    let matrix = move |o: &[TokenStream]| rows_of(o, m);
    let vec_ty = quote! { [f64; #ml] };
    let velocities = at_configuration(
        model,
        AtConfiguration {
            name: "velocities",
            doc: docs(&[
                "IIGM velocities (paper eqs. 23–24): the actuated velocities `qd` for the platform rates `xd` (spherical: Euler angle rates, rad/s, `omega_e^b = E(X) xd`; planar: m/s).",
                CONFIGURATION,
                "",
                "# Errors",
                CHAIN_ERRORS,
            ]),
            extra: &["xd"],
            traced: pt::velocities(model),
            outputs: s.m,
            platform: false,
            result: &vector,
            result_type: vec_ty.clone(),
        },
    )?;
    let accelerations = at_configuration(
        model,
        AtConfiguration {
            name: "accelerations",
            doc: docs(&[
                "IIGM accelerations (paper eqs. 23, 25): the actuated accelerations `qdd` for the platform rates `xd` and accelerations `xdd`, `Θdd_i = J_i^-1 (Ẍ_i - Jd_i Θd_i)` per chain.",
                CONFIGURATION,
                "",
                "# Errors",
                CHAIN_ERRORS,
            ]),
            extra: &["xd", "xdd"],
            traced: pt::accelerations(model),
            outputs: s.m,
            platform: false,
            result: &vector,
            result_type: vec_ty.clone(),
        },
    )?;
    let jacobian_inverse = at_configuration(
        model,
        AtConfiguration {
            name: "jacobian_inverse",
            doc: docs(&[
                "The inverse platform Jacobian `(J_e^b)^-1` (paper eq. 26), M x M: row k gives actuated velocity k per unit of the platform's velocity coordinates (spherical: `omega_e^b` in F_b, rad/s; planar: the point's velocity, m/s).",
                CONFIGURATION,
                "",
                "# Errors",
                PLATFORM_ERRORS,
            ]),
            extra: &[],
            traced: pt::jacobian_inverse(model),
            outputs: s.m * s.m,
            platform: true,
            result: &matrix,
            result_type: quote! { [[f64; #ml]; #ml] },
        },
    )?;
    let gravity = at_configuration(
        model,
        AtConfiguration {
            name: "gravity",
            doc: docs(&[
                "Gravity compensation (paper eqs. 27–34, five steps): the actuator forces (N) or torques (N m) that hold the part still, `tau = dV/dq`.",
                CONFIGURATION,
                "",
                "# Errors",
                PLATFORM_ERRORS,
            ]),
            extra: &[],
            traced: pt::gravity(model),
            outputs: s.m,
            platform: true,
            result: &vector,
            result_type: vec_ty,
        },
    )?;
    let energy = energy_fn(model)?;
    let inverse_dynamics = inverse_dynamics_fn(model)?;
    Ok(quote! {
        #velocities
        #accelerations
        #jacobian_inverse
        #gravity
        #energy
        #inverse_dynamics
    })
}

/// `inverse_dynamics(x, chain_q, xd, xdd)`.
fn inverse_dynamics_fn(model: &ParallelModel) -> Result<TokenStream, String> {
    let ml = lit(model.dim());
    at_configuration(
        model,
        AtConfiguration {
            name: "inverse_dynamics",
            doc: docs(&[
                "Inverse dynamics: the actuator forces (N) or torques (N m) that move the part along the platform motion `xd`, `xdd` (as `accelerations`), gravity included; every chain's recursive Newton–Euler and the platform's Newton–Euler load closed through the statics' Jacobians (as eqs. 30–34). Equals `gravity` when `xd = xdd = 0`.",
                CONFIGURATION,
                "",
                "# Errors",
                PLATFORM_ERRORS,
            ]),
            extra: &["xd", "xdd"],
            traced: pt::inverse_dynamics(model),
            outputs: model.dim(),
            platform: true,
            result: &|o: &[TokenStream]| quote! { [#(#o),*] },
            result_type: quote! { [f64; #ml] },
        },
    )
}

/// `potential_energy(x, chain_q)`.
fn energy_fn(model: &ParallelModel) -> Result<TokenStream, String> {
    let s = Sizes::of(model);
    let Body {
        statements,
        outputs,
    } = body(&pt::energy(model))?;
    let (ml, energy, chains) = (lit(s.m), &outputs[0], s.chains_type());
    let doc = docs(&[
        "The potential energy `V = -sum m g . p_cg` of every chain link and the platform, in J, positions in F_b.",
        CONFIGURATION,
    ]);
    Ok(quote! {
        #doc
        #[inline]
        #[must_use]
        pub fn potential_energy(x: &[f64; #ml], chain_q: &#chains) -> f64 { #(#statements)* #energy }
    })
}

/// `tick(x, xd, xdd)`: IGM, IIGM, `(J_e^b)^-1` and gravity on one graph, with every check.
pub(super) fn tick_fn(model: &ParallelModel) -> Result<TokenStream, String> {
    let s = Sizes::of(model);
    let ml = lit(s.m);
    let p = private();
    let doc = docs(&[
        "One controller tick at the platform pose `x` moving with rates `xd` and accelerations `xdd`: the actuated coordinates of the IGM (eq. 11), the IIGM velocities and accelerations (eqs. 23–25), `(J_e^b)^-1` (eq. 26) and gravity compensation (eqs. 27–34), computed together so they share their subexpressions. The passive joint angles are not computed (only their sines and cosines): `igm` gives them.",
        "",
        "# Errors",
        "The interpreter's, in its order: `NonFinite`; `ChainUnreachable`; `ChainSingular`; `Singular`. `Unsupported` for a part with a numeric chain IGM.",
    ]);
    if !pt::has_closed_form_igm(model) {
        let body = unsupported_igm();
        return Ok(quote! {
            #doc
            pub fn tick(x: &[f64; #ml], xd: &[f64; #ml], xdd: &[f64; #ml]) -> Result<#p::ParallelTick<#ml>, #p::KinematicsError> { #body }
        });
    }
    let (stage1, stage2) = staged_body(&pt::tick(model))?;
    let roots = roots_block(model, &stage1)?;
    let Body {
        statements,
        outputs,
    } = stage2;
    let (q, rest) = outputs.split_at(s.m);
    let (qd, rest) = rest.split_at(s.m);
    let (qdd, rest) = rest.split_at(s.m);
    let (jinv, rest) = rest.split_at(s.m * s.m);
    let (gravity, rest) = rest.split_at(s.m);
    let outs = CheckOutputs::split(s, rest, true);
    let checks = chain_checks(model, &outs);
    let platform = platform_check(s.m, s.k, &outs);
    let jinv = rows_of(jinv, s.m);
    let kinds = model
        .chains
        .iter()
        .flat_map(|c| c.serial.joints[..c.actuated].iter().map(|j| j.kind));
    let q = q.iter().zip(kinds).map(|(q, kind)| match kind {
        JointKind::Revolute => quote! { #p::wrap_chain_angle(#q) },
        JointKind::Prismatic => q.clone(),
    });
    Ok(quote! {
        #doc
        #[inline]
        pub fn tick(x: &[f64; #ml], xd: &[f64; #ml], xdd: &[f64; #ml]) -> Result<#p::ParallelTick<#ml>, #p::KinematicsError> {
            #p::check_finite("xd", xd)?;
            #p::check_finite("xdd", xdd)?;
            #p::check_finite("x", x)?;
            #roots
            #(#statements)*
            #checks
            #platform
            Ok(#p::ParallelTick {
                q: [#(#q),*],
                qd: [#(#qd),*],
                qdd: [#(#qdd),*],
                jacobian_inverse: #jinv,
                gravity: [#(#gravity),*],
            })
        }
    })
}
