//! The generated dynamics of a parallel part in its actuator coordinates: `mass_matrix(x)`,
//! `nonlinear_effects(x, xd)` and `forward_dynamics(x, xd, tau)`.
//!
//! Composed of the generated functions already traced for the part (`igm`, `accelerations`,
//! `inverse_dynamics`), in the construction of the interpreter's
//! [`crate::runtime::parallel::actuator_dynamics`]: `A = d qdd / d xdd` column by column at
//! rest, its inverse, then `M_a`'s columns as `inverse_dynamics(x, 0, A^-1 e_i)` less the rest
//! torques, and `h_a = inverse_dynamics(x, xd, -A^-1 qdd_0)`. Not traced into one graph: each
//! of the `m + 2` inverse dynamics is the closure's statics at another platform acceleration,
//! so one graph would hold the same code `m + 2` times over, and the calls share everything
//! that depends only on `x` through the compiler's inlining anyway. Fixed-size arrays and
//! `agebot_rt`'s static-matrix condition number and `L D L^T`: allocation-free, `no_std`.
//!
//! The match on the platform motion is left to the functions composed: nothing here depends on
//! it beyond the sizes.

use super::parallel_emit::{Sizes, docs, lit, private};
use crate::model::ParallelModel;
use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;

/// The three inherent functions and their shared helper, for the `impl` block of the part.
pub(super) fn parallel_dynamics_fns(model: &ParallelModel) -> TokenStream {
    let s = Sizes::of(model);
    let ml = lit(s.m);
    let p = private();
    let mass_doc = docs(&[
        "The actuator-space mass matrix `M_a(x)` (m x m, rows; kg, kg m or kg m² by actuator kinds), so that `tau = M_a qdd + h_a` equals `inverse_dynamics` and the kinetic energy is `½ qd^T M_a qd` (virtual power through the closure): the interpreter's `runtime::parallel::mass_matrix`, as computed (symmetric to rounding).",
        "",
        "# Errors",
        "As `igm` and `inverse_dynamics`; `Singular` with the condition number of `A = d qdd / d xdd` when it exceeds 1e8 (the Euler angles cannot represent every angular acceleration).",
    ]);
    let h_doc = docs(&[
        "The actuator-space nonlinear effects `h_a(x, xd)` (N or N m): the actuator forces at zero actuator acceleration, gravity, centrifugal and Coriolis terms of chains and platform, the `Jdot qd` terms of the closure included. The interpreter's `runtime::parallel::nonlinear_effects`.",
        "",
        "# Errors",
        "`NonFinite` for a NaN or infinite `xd`; then as `mass_matrix`.",
    ]);
    let fd_doc = docs(&[
        "Forward dynamics: the actuator accelerations `qdd = M_a^-1 (tau - h_a)` (m/s² or rad/s²) for the actuator forces `tau` (N or N m), by the `L D L^T` of the symmetric part of `M_a` (the interpreter's `runtime::parallel::forward_dynamics`). The platform accelerations that go with them are `accelerations`' inverse; `inverse_dynamics` of them gives `tau` back.",
        "",
        "# Errors",
        "`NonFinite` for a NaN or infinite `tau` or `xd`; as `nonlinear_effects`; `MassMatrixSingular` naming the first actuator (1-based, order of q) whose pivot fails.",
    ]);
    let m = s.m;
    let ident = |prefix: &str, k: usize| Ident::new(&format!("{prefix}{k}"), Span::call_site());
    // Straight-line code, index by index (generated code has no loops).
    let a_columns = (0..m).map(|j| {
        let column = ident("a_column_", j);
        let unit = (0..m).map(|k| {
            if k == j {
                quote! { 1.0 }
            } else {
                quote! { 0.0 }
            }
        });
        quote! { let #column = Self::accelerations(x, &chain_q, &zero, &[#(#unit),*])?; }
    });
    let a_rows = (0..m).map(|i| {
        let i = lit(i);
        let entries = (0..m).map(|j| {
            let column = ident("a_column_", j);
            quote! { #column[#i] }
        });
        quote! { [#(#entries),*] }
    });
    let mass_columns = (0..m).map(|i| {
        let tau = ident("tau_", i);
        let il = lit(i);
        let xdd = (0..m).map(|k| {
            let k = lit(k);
            quote! { a_inv[(#k, #il)] }
        });
        quote! { let #tau = Self::inverse_dynamics(x, &chain_q, &zero, &[#(#xdd),*])?; }
    });
    let mass_rows = (0..m).map(|r| {
        let r = lit(r);
        let entries = (0..m).map(|i| {
            let tau = ident("tau_", i);
            quote! { #tau[#r] - rest[#r] }
        });
        quote! { [#(#entries),*] }
    });
    let offset = (0..m).map(|k| {
        let k = lit(k);
        let terms = (0..m).map(|j| {
            let j = lit(j);
            quote! { a_inv[(#k, #j)] * qdd_0[#j] }
        });
        quote! { -(#(#terms)+*) }
    });
    let symmetric_rows = (0..m).map(|r| {
        let entries = (0..m).map(|c| {
            let (rl, cl) = (lit(r), lit(c));
            if r == c {
                quote! { mass[#rl][#cl] }
            } else {
                quote! { (mass[#rl][#cl] + mass[#cl][#rl]) * 0.5 }
            }
        });
        quote! { [#(#entries),*] }
    });
    let rhs = (0..m).map(|k| {
        let k = lit(k);
        quote! { tau[#k] - h[#k] }
    });
    quote! {
        #[doc = "`(M_a, h_a)` at `(x, xd)`: the construction of the interpreter's `actuator_dynamics` (see `mass_matrix`)."]
        #[inline]
        fn actuator_dynamics(x: &[f64; #ml], xd: &[f64; #ml]) -> Result<([[f64; #ml]; #ml], [f64; #ml]), #p::KinematicsError> {
            let chain_q = Self::igm(x)?.chain_q;
            let zero = [0.0; #ml];
            // At rest qdd is linear in xdd, so these columns are A exactly.
            #(#a_columns)*
            let a = #p::matrix(&[#(#a_rows),*]);
            let condition = #p::condition_of(&a);
            // NaN (a non-finite A) is refused too.
            if condition.is_nan() || condition > #p::SINGULAR_CONDITION {
                return Err(#p::KinematicsError::Singular { condition });
            }
            let a_inv = a.try_inverse().ok_or(#p::KinematicsError::Singular { condition })?;
            let rest = Self::inverse_dynamics(x, &chain_q, &zero, &zero)?;
            #(#mass_columns)*
            let mass = [#(#mass_rows),*];
            let qdd_0 = Self::accelerations(x, &chain_q, xd, &zero)?;
            // The platform acceleration at which the actuators do not accelerate.
            let offset = [#(#offset),*];
            let h = Self::inverse_dynamics(x, &chain_q, xd, &offset)?;
            Ok((mass, h))
        }

        #mass_doc
        #[inline]
        pub fn mass_matrix(x: &[f64; #ml]) -> Result<[[f64; #ml]; #ml], #p::KinematicsError> {
            Ok(Self::actuator_dynamics(x, &[0.0; #ml])?.0)
        }

        #h_doc
        #[inline]
        pub fn nonlinear_effects(x: &[f64; #ml], xd: &[f64; #ml]) -> Result<[f64; #ml], #p::KinematicsError> {
            #p::check_finite("xd", xd)?;
            Ok(Self::actuator_dynamics(x, xd)?.1)
        }

        #fd_doc
        pub fn forward_dynamics(x: &[f64; #ml], xd: &[f64; #ml], tau: &[f64; #ml]) -> Result<[f64; #ml], #p::KinematicsError> {
            #p::check_finite("tau", tau)?;
            #p::check_finite("xd", xd)?;
            let (mass, h) = Self::actuator_dynamics(x, xd)?;
            // The symmetric part: the matrix the kinetic energy defines.
            let symmetric = [#(#symmetric_rows),*];
            #p::solve_mass_matrix(&symmetric, &[#(#rhs),*])
        }
    }
}
