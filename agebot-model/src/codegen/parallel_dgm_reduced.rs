//! The generated reduced DGM of a spherical part whose chains all have the closed-form IGM of
//! eq. 11 (the AGEBOT wrist): its equations on the platform orientation alone, the branch
//! test of the start, and `dgm_from_reduced`, which `dgm_from` tries before the loop closure.
//! The algorithm and why it answers as the loop-closure DGM: [`crate::runtime::parallel::solve_reduced`].

use super::emit::Body;
use super::parallel_emit::{Sizes, body, docs, lit, phased_bodies, private, rows_of, wrapped};
use super::parallel_trace::{self as pt};
use crate::model::{ChainIgm, ParallelModel};
use crate::runtime::parallel::prismatic_distance_branch;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// A float literal, with its sign as a separate token (a literal token cannot carry it).
fn signed(v: f64) -> TokenStream {
    let l = Literal::f64_unsuffixed(v.abs());
    if v.is_sign_negative() && v != 0.0 {
        quote! { -#l }
    } else {
        quote! { #l }
    }
}

/// The branch constants of every chain, as `PrismaticDistanceBranch` literals.
fn branches(model: &ParallelModel) -> Vec<TokenStream> {
    let p = private();
    model
        .chains
        .iter()
        .filter_map(|chain| match chain.igm {
            ChainIgm::PrismaticDistance {
                slider_below,
                passive_positive,
            } => Some(prismatic_distance_branch(
                &chain.serial,
                slider_below,
                passive_positive,
            )),
            _ => None,
        })
        .map(|b| {
            let [t2, t3] = b.theta_offsets.map(signed);
            let (sa, ca) = (signed(b.sin_cos_alpha1.0), signed(b.sin_cos_alpha1.1));
            let (sigma, rod) = (signed(b.sigma), signed(b.rod));
            let (below, positive) = (b.slider_below, b.passive_positive);
            quote! {
                #p::PrismaticDistanceBranch {
                    theta_offsets: [#t2, #t3],
                    sin_cos_alpha1: (#sa, #ca),
                    sigma: #sigma,
                    rod: #rod,
                    slider_below: #below,
                    passive_positive: #positive,
                }
            }
        })
        .collect()
}

/// `DGM_BRANCHES`, `dgm_reduced_equations` and `dgm_from_reduced`; `None` for a part without
/// the reduced DGM ([`pt::has_reduced_dgm`]).
///
/// # Errors
/// When the part's constants make a traced expression infinite.
pub(super) fn reduced_dgm_fns(model: &ParallelModel) -> Result<Option<TokenStream>, String> {
    if !pt::has_reduced_dgm(model) {
        return Ok(None);
    }
    let s = Sizes::of(model);
    let (ml, kl, cl, g) = (lit(s.m), lit(s.k), lit(s.c), s.generics());
    let p = private();
    // Stage 1 (the radicands), the equations, and in a last phase what only the solution
    // needs (the condition bound, the linearisation for the next solve): computed once.
    let equations = pt::reduced_equations(model);
    let last = 1 + s.m + s.m * s.m;
    let mut phases = phased_bodies(&equations, &[equations.stage1, 2 * s.m, last])?;
    let Body {
        statements: check,
        outputs: at_solution,
    } = phases.pop().ok_or("no phases")?;
    let Body {
        statements: stage2,
        outputs,
    } = phases.pop().ok_or("no phases")?;
    let Body {
        statements: stage1,
        outputs: radicands,
    } = phases.pop().ok_or("no phases")?;
    let roots = model.chains.iter().zip(&radicands).map(|(chain, r)| {
        let scale = Literal::f64_unsuffixed(chain.serial.joints[2].dh.a.powi(2));
        quote! { #p::boundary_root(#r, #scale)? }
    });
    let (residual, step) = outputs.split_at(s.m);
    let (bound, linear) = at_solution.split_first().ok_or("no condition bound")?;
    let (linear_q, linear_step) = linear.split_at(s.m);
    let linear_step = rows_of(linear_step, s.m);
    let Body {
        statements: stage3,
        outputs: joints,
    } = body(&pt::reduced_joints(model))?;
    let joints = rows_of(&joints, s.c);
    let chain_q = wrapped(model, &quote! { joints });
    let set = super::parallel_dgm::set_actuated(model, &quote! { chain_q });
    let branches = branches(model);
    let equations_doc = docs(&[
        "The reduced DGM's equations at the platform orientation `rotation` (rows of `R_e^b`) for the actuated coordinates `q`: the residual `q_IGM(R) - q` (eq. 11, m), the Newton step `w = -J_e^b (q_IGM(R) - q)` (eq. 26; `R <- cay(w) R`, rad in F_b), and (computed when called, at the solution) the square of an upper bound of the loop-closure Jacobian's condition number with the linearisation `q_IGM(R)`, `-J_e^b` that the next solve from this orientation starts from. `None` when a chain cannot reach its attachment point.",
    ]);
    let solve_doc = docs(&[
        "The DGM from a previous solution's `state` by the reduced solve (paper eqs. 11 and 26): Newton on `q_IGM(R) = q` alone, an M x M step from the IGM and `(J_e^b)^-1`, instead of the loop closure with the passive joints. It returns what `dgm_from` does, or `None` when it cannot tell: a start off the description's IGM branch, a step that does not halve the residual (no longer near the solution), a chain out of reach, the iteration limit, or a solution whose loop-closure Jacobian may be near singular. `dgm_from` then runs the loop-closure DGM from the same start.",
        "",
        "The passive joints of the solution are the IGM's at its pose (angles in (-pi, pi]); the residual, as the loop closure's, is in m (the sliders translate their chains).",
    ]);
    Ok(Some(quote! {
        #[doc = "Per chain the IGM branch (eqs. 11, 22) of the description, for `dgm_from_reduced`."]
        const DGM_BRANCHES: [#p::PrismaticDistanceBranch; #kl] = [#(#branches),*];

        #equations_doc
        #[inline]
        fn dgm_reduced_equations(q: &[f64; #ml], rotation: &[[f64; 3]; 3]) -> Option<#p::ReducedEquations<#ml, [f64; #kl], impl FnOnce() -> (f64, #p::ReducedStart<#ml>) + use<>>> {
            #(#stage1)*
            let roots = [#(#roots),*];
            #(#stage2)*
            Some(#p::ReducedEquations {
                residual: [#(#residual),*],
                step: [#(#step),*],
                at_solution: move || {
                    #(#check)*
                    (#bound, #p::ReducedStart { q: [#(#linear_q),*], step: #linear_step })
                },
                at: roots,
            })
        }

        #solve_doc
        #[must_use]
        pub fn dgm_from_reduced(q: &[f64; #ml], start: &#p::DgmState<#kl, #cl>, max_iterations: usize) -> Option<#p::ParallelDgm<#g>> {
            if !Self::DGM_BRANCHES.iter().zip(&start.chain_q).all(|(b, c)| b.contains(c)) {
                return None;
            }
            let (solution, roots, linear) = #p::solve_reduced(
                start.rotation,
                start.reduced.map(|l| l.equations_at(q)),
                |r| Self::dgm_reduced_equations(q, r),
                #p::cayley_retraction,
                max_iterations,
            )?;
            let rotation = solution.state;
            let joints = { #(#stage3)* #joints };
            let mut chain_q = #chain_q;
            #set
            Some(#p::ParallelDgm {
                x: #p::euler_coordinates(&rotation),
                chain_q,
                state: #p::DgmState { rotation, position: start.position, chain_q, reduced: Some(linear) },
                iterations: solution.iterations,
                residual: solution.residual,
            })
        }
    }))
}
