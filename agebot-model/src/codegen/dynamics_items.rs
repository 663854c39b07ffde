//! The generated dynamics of a serial part: mass matrix, nonlinear effects and forward
//! dynamics, as fixed-size functions, and their backend-trait adapters.
//!
//! No Coriolis matrix: straight-line code of it grows with the cube of the joints (every body
//! pairs every two joints that move it): 32 s and 12 GB of generator (debug build, the fuzz
//! run) for the 64 joints that
//! [`super::items::MAX_GENERATED_JOINTS`] allows, against the square for everything else. A
//! controller gets `C qd` from `nonlinear_effects - gravity`; the matrix itself is the
//! interpreter's (`agebot eval` prints that one for either backend).

use super::emit::Body;
use super::items::{Inputs, indexed, lit, rows};
use super::trace;
use crate::model::SerialModel;
use proc_macro2::TokenStream;
use quote::quote;

/// The inherent functions: `mass_matrix`, `nonlinear_effects` and `forward_dynamics`, traced
/// from the link-frame formulation of the CRBA and the RNEA
/// ([`crate::runtime::local_mass_matrix`], [`crate::runtime::local_inverse_dynamics`], equal to
/// the interpreter's base-frame algorithms to rounding), so straight-line code without loops.
///
/// `forward_dynamics` is `M`, `h` and the `L D L^T` solve of `M qdd = tau - h` on one graph
/// ([`crate::runtime::ldlt_factor_solve`]: the interpreter's factorisation, unrolled), rather
/// than the articulated body algorithm: for nq <= 7 the factorisation is a few dozen
/// products of straight-line code that shares `M`'s subexpressions, and its pivots say when
/// `M` is singular and at which joint, which the ABA would meet as a division by zero. The
/// pivots are judged (`check_mass_pivots`, the interpreter's rule) before `qdd` is returned,
/// so a singular `M` is `MassMatrixSingular` naming the joint, never NaN.
pub(super) fn dynamics_items(model: &SerialModel) -> TokenStream {
    let n = model.nq();
    let nl = lit(n);
    let plain = Inputs {
        model,
        extras: Vec::new(),
    };
    let Body {
        statements: m_statements,
        outputs: m_outputs,
    } = plain.body(&trace::mass_matrix(model));
    let m_rows = rows(&m_outputs, n);
    let Body {
        statements: h_statements,
        outputs: h_outputs,
    } = plain.body(&trace::nonlinear_effects(model));
    let Body {
        statements: f_statements,
        outputs: f_outputs,
    } = Inputs {
        model,
        extras: indexed("tau", n),
    }
    .body(&trace::forward_dynamics(model));
    let (f_qdd, rest) = f_outputs.split_at(n);
    let (f_pivots, f_diagonal) = rest.split_at(n);
    quote! {
        #[doc = "The joint-space mass matrix `M(q)` (composite rigid body algorithm, Featherstone RBDA §6.2), rows: symmetric positive definite for a chain that moves mass at every joint; kg, kg m or kg m² by joint kinds. The interpreter's `compute_mass_matrix`."]
        #[inline]
        #[must_use]
        pub fn mass_matrix(q: &[f64; #nl]) -> [[f64; #nl]; #nl] { #(#m_statements)* #m_rows }

        #[doc = "The nonlinear effects `h(q, qd) = C(q, qd) qd + g(q)` (recursive Newton–Euler with `qdd = 0`): N or N m. `M qdd + h` is `inverse_dynamics`."]
        #[inline]
        #[must_use]
        pub fn nonlinear_effects(q: &[f64; #nl], qd: &[f64; #nl]) -> [f64; #nl] { #(#h_statements)* [#(#h_outputs),*] }

        #[doc = "Forward dynamics `qdd = M(q)^-1 (tau - h(q, qd))` (rad/s², m/s²) for joint forces `tau` (N, N m), by the `L D L^T` factorisation of `M`, unrolled."]
        #[doc = ""]
        #[doc = "# Errors"]
        #[doc = "`NonFinite` for a NaN or infinite input (`q`, `qd`, `tau` in that order); `MassMatrixSingular` naming the first joint that moves no inertia of its own."]
        pub fn forward_dynamics(q: &[f64; #nl], qd: &[f64; #nl], tau: &[f64; #nl]) -> Result<[f64; #nl], ::agebot_model::__private::KinematicsError> {
            ::agebot_model::__private::check_finite("q", q)?;
            ::agebot_model::__private::check_finite("qd", qd)?;
            ::agebot_model::__private::check_finite("tau", tau)?;
            #(#f_statements)*
            ::agebot_model::__private::check_mass_pivots(&[#(#f_diagonal),*], &[#(#f_pivots),*])?;
            Ok([#(#f_qdd),*])
        }
    }
}

/// The [`crate::backend::SerialBackend`] methods of the dynamics: `q`, `qd`, `tau` are the
/// adapter's checked conversions of the slices (`InputLength` as the interpreter's).
pub(super) fn dynamics_backend(
    model: &SerialModel,
    q: &TokenStream,
    qd: &TokenStream,
    tau: &TokenStream,
) -> TokenStream {
    let nl = lit(model.nq());
    let p = quote! { ::agebot_model::__private };
    quote! {
        fn mass_matrix(&mut self, q: &[f64]) -> Result<#p::nalgebra::DMatrix<f64>, #p::RuntimeError> {
            let m = Self::mass_matrix(#q);
            Ok(#p::nalgebra::DMatrix::from_fn(#nl, #nl, |r, c| m[r][c]))
        }
        fn nonlinear_effects(&mut self, q: &[f64], qd: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
            let (q, qd) = (#q, #qd);
            Ok(#p::nalgebra::DVector::from_column_slice(&Self::nonlinear_effects(q, qd)))
        }
        fn forward_dynamics(&mut self, q: &[f64], qd: &[f64], tau: &[f64]) -> Result<#p::nalgebra::DVector<f64>, #p::RuntimeError> {
            let (q, qd, tau) = (#q, #qd, #tau);
            Self::forward_dynamics(q, qd, tau).map(|v| #p::nalgebra::DVector::from_column_slice(&v)).map_err(Into::into)
        }
    }
}
