//! The generated closed-form DGM of a Delta robot, `dgm_closed_form`: every assembly mode as
//! the intersection of three spheres, fixed-size and allocation-free. The algorithm and why
//! each root is an assembly: [`crate::runtime::parallel::dgm_three_spheres`]; the
//! trilateration is [`agebot_rt::three_sphere_roots`], shared with the interpreter; the sphere
//! centres and the passive joints are traced ([`pt::three_sphere_dgm`]).

use super::emit::Body;
use super::parallel_emit::{Sizes, docs, lit, phased_bodies, private, rows_of, wrapped};
use super::parallel_trace::{self as pt};
use crate::model::{ParallelModel, PlatformMotion};
use crate::runtime::parallel::{has_three_sphere_dgm, sphere_radii};
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// `dgm_closed_form`; `None` for a part without the three-sphere DGM
/// ([`has_three_sphere_dgm`]).
///
/// # Errors
/// When the part's constants make a traced expression infinite.
pub(super) fn three_sphere_dgm_fn(model: &ParallelModel) -> Result<Option<TokenStream>, String> {
    if !has_three_sphere_dgm(model) {
        return Ok(None);
    }
    let s = Sizes::of(model);
    let (ml, g) = (lit(s.m), s.generics());
    let p = private();
    let traced = pt::three_sphere_dgm(model);
    let mut phases = phased_bodies(&traced, &[9, 2 * s.k * s.c])?;
    let Body {
        statements: joint_statements,
        outputs: joints,
    } = phases.pop().ok_or("no phases")?;
    let Body {
        statements: centre_statements,
        outputs: centres,
    } = phases.pop().ok_or("no phases")?;
    let centres = rows_of(&centres, 3);
    let (per_mode, _) = joints.split_at(s.k * s.c);
    let (first, second) = (rows_of(per_mode, s.c), rows_of(&joints[s.k * s.c..], s.c));
    let radii = sphere_radii(model).map(Literal::f64_unsuffixed);
    let rotation = match &model.motion {
        PlatformMotion::Translational { rotation } => *rotation,
        _ => return Ok(None),
    };
    let rotation_rows = (0..3).map(|r| {
        let row = (0..3).map(|c| {
            let v = rotation[(r, c)];
            let l = Literal::f64_unsuffixed(v.abs());
            if v.is_sign_negative() && v != 0.0 {
                quote! { -#l }
            } else {
                quote! { #l }
            }
        });
        quote! { [#(#row),*] }
    });
    let chain_q = wrapped(model, &quote! { chain_q });
    let doc = docs(&[
        "The DGM in closed form (a Delta: the platform origin at the intersection of three spheres, one per arm, centred at its elbow shifted by `-R_e^b D_i^e`, of the rod's radius): every assembly mode for the actuated coordinates `q`, as the interpreter's `dgm_three_spheres`, sorted by `x`. Two modes (mirror images through the centres' plane), one when the spheres touch (every rod in that plane: a parallel singularity), none when they do not meet.",
        "",
        "Each mode's passive joints are the universal joints' angles along its rods (the description's passive branch), its `state` a start for `dgm_from`, its `residual` the rods' length error from rounding (m), `iterations` 0. No Newton iteration and no seed: the tick's cost is a few `sin_cos`, three square roots and the trilateration.",
        "",
        "# Errors",
        "`NonFinite`; `Singular` (infinite condition) when two sphere centres coincide or the three are collinear (the roots are not isolated).",
    ]);
    Ok(Some(quote! {
        #doc
        pub fn dgm_closed_form(q: &[f64; #ml]) -> Result<#p::AssemblyModes<#g, 2>, #p::KinematicsError> {
            #p::check_finite("q", q)?;
            #(#centre_statements)*
            let roots = #p::three_sphere_roots(&#centres, &[#(#radii),*])?;
            let rotation = [#(#rotation_rows),*];
            let modes = roots.points;
            if roots.count == 0 {
                let none = #p::ParallelDgm {
                    x: [0.0; #ml],
                    chain_q: Default::default(),
                    state: #p::DgmState { rotation, position: [0.0; 3], chain_q: Default::default(), reduced: None },
                    iterations: 0,
                    residual: 0.0,
                };
                return Ok(#p::AssemblyModes { modes: [none; 2], count: 0 });
            }
            #(#joint_statements)*
            let joints = [#first, #second];
            let mode = |k: usize| {
                let chain_q = joints[k];
                #p::ParallelDgm {
                    x: modes[k],
                    chain_q: #chain_q,
                    state: #p::DgmState { rotation, position: modes[k], chain_q, reduced: None },
                    iterations: 0,
                    residual: roots.residuals[k],
                }
            };
            Ok(#p::AssemblyModes { modes: [mode(0), mode(1)], count: roots.count })
        }
    }))
}
