//! The generated dynamics of the whole robot (`part = "all"`) over every actuator:
//! `inverse_dynamics`, `mass_matrix`, `nonlinear_effects` and `forward_dynamics`.
//!
//! Three straight-line functions are traced, each on its own graph, from the algorithms the
//! interpreter's construction rests on ([`crate::runtime::whole::actuator_map`],
//! [`crate::runtime::whole::configuration_mass_matrix`],
//! [`crate::runtime::whole::configuration_forces`]: the bodies' motion propagated through the
//! mounts, virtual power over every body), and composed with `agebot_rt`'s fixed-size matrices
//! as [`crate::runtime::whole::actuator_dynamics`] composes them: `ud = A^-1 qd`,
//! `udd = A^-1 (qdd - c(ud))`, `tau = A^-T f_u(ud, udd)`, `M_a = A^-T M_u A^-1`,
//! `h_a = tau(qd, 0)`, and the forward dynamics by the `L D L^T` of `M_a`. `A` is inverted
//! numerically (its parallel blocks `(J_e^b)^-1 E(X)` have no closed-form inverse), after the
//! interpreter's condition-number check. Fixed-size arrays only: allocation-free, `no_std`.

use super::emit::{Body, emit};
use super::parallel_emit::{lit, private};
use super::sym::{Sym, trace};
use super::whole_items::{config_names, symbolic};
use crate::model::Robot;
use crate::runtime::whole::{
    PartModels, actuator_map, configuration_forces, configuration_mass_matrix,
};
use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;

/// A traced function's body over `config` (inputs `0..nc`), `ud` (`nc..nc + n`) and `udd`
/// (`nc + n..nc + 2n`).
fn body(names: &[String], n: usize, f: impl FnOnce() -> Vec<Sym>) -> Body {
    let (graph, outputs) = trace(f);
    let outputs: Vec<_> = outputs.into_iter().map(|s| s.0).collect();
    let nc = u32::try_from(names.len()).unwrap_or(u32::MAX);
    let n32 = u32::try_from(n).unwrap_or(u32::MAX);
    let input = |k: u32| {
        let (array, index) = if k < nc {
            ("config", k)
        } else if k < nc + n32 {
            ("ud", k - nc)
        } else {
            ("udd", k - nc - n32)
        };
        let array = Ident::new(array, Span::call_site());
        let index = proc_macro2::Literal::u32_unsuffixed(index);
        quote! { #array[#index] }
    };
    let hint = |k: u32| names.get(k as usize).cloned();
    emit(&graph, &outputs, &input, &hint)
}

/// `[[o_0, ..., o_{n-1}], ...]`: row-major outputs as rows.
fn rows(outputs: &[TokenStream], n: usize) -> Vec<TokenStream> {
    outputs
        .chunks(n)
        .map(|row| quote! { [#(#row),*] })
        .collect()
}

/// The traced helpers and the four public functions, for the `impl` block of the whole robot.
#[must_use]
pub(super) fn whole_dynamics_fns(robot: &Robot) -> TokenStream {
    let names = config_names(robot);
    let models = PartModels::new(robot);
    let n = robot.actuated_names().len();
    let nc = names.len();
    let (nl, ncl) = (lit(n), lit(nc));
    let p = private();
    let symbols = |first: usize| Sym::inputs(u32::try_from(first).unwrap_or(u32::MAX), n);
    let map = body(&names, n, || {
        actuator_map(robot, &models, &symbolic(robot))
            .into_iter()
            .flatten()
            .collect()
    });
    let mass = body(&names, n, || {
        configuration_mass_matrix(robot, &models, &symbolic(robot))
            .into_iter()
            .flatten()
            .collect()
    });
    let forces = body(&names, n, || {
        let (f, qdd) = configuration_forces(
            robot,
            &models,
            &symbolic(robot),
            &symbols(nc),
            &symbols(nc + n),
        );
        f.into_iter().chain(qdd).collect()
    });
    let (map_statements, map_rows) = (&map.statements, rows(&map.outputs, n));
    let (mass_statements, mass_rows) = (&mass.statements, rows(&mass.outputs, n));
    let forces_statements = &forces.statements;
    let (f_out, qdd_out) = forces.outputs.split_at(n);
    let finite = quote! { .iter().all(|v| v.is_finite()) };
    // Straight-line code, index by index (generated code has no loops).
    let ks: Vec<_> = (0..n).map(lit).collect();
    quote! {
        #[doc = "`A = dq/du` over the configuration's coordinates (traced from `runtime::whole::actuator_map`)."]
        #[inline]
        #[must_use]
        fn actuator_map(config: &[f64; #ncl]) -> [[f64; #nl]; #nl] {
            #(#map_statements)*
            [#(#map_rows),*]
        }

        #[doc = "`M_u` over the configuration's coordinates (traced from `runtime::whole::configuration_mass_matrix`)."]
        #[inline]
        #[must_use]
        fn configuration_mass_matrix(config: &[f64; #ncl]) -> [[f64; #nl]; #nl] {
            #(#mass_statements)*
            [#(#mass_rows),*]
        }

        #[doc = "`(f_u, qdd)` of the motion `(ud, udd)` (traced from `runtime::whole::configuration_forces`)."]
        #[inline]
        #[must_use]
        fn configuration_forces(config: &[f64; #ncl], ud: &[f64; #nl], udd: &[f64; #nl]) -> ([f64; #nl], [f64; #nl]) {
            #(#forces_statements)*
            ([#(#f_out),*], [#(#qdd_out),*])
        }

        #[doc = "`A^-1`, refusing an actuator singularity as the interpreter does (condition number above 1e8, or not finite)."]
        #[inline]
        fn actuator_map_inverse(config: &[f64; #ncl]) -> ::core::option::Option<#p::nalgebra::SMatrix<f64, #nl, #nl>> {
            let a = #p::matrix(&Self::actuator_map(config));
            let condition = #p::condition_of(&a);
            if condition.is_nan() || condition > #p::SINGULAR_CONDITION {
                return ::core::option::Option::None;
            }
            a.try_inverse()
        }

        #[doc = "The whole robot's exact inverse dynamics over every actuator: the forces (N or N m, the order of [`Self::ACTUATED_NAMES`]) that move it with the actuator velocities `qd` and accelerations `qdd`, gravity included, every body moved through the mounts (the interpreter's `runtime::whole::inverse_dynamics` in actuator coordinates). `config` as [`Self::gravity`]'s. `None` at an actuator singularity or when a result is not finite."]
        #[inline]
        #[must_use]
        pub fn inverse_dynamics(config: &[f64; #ncl], qd: &[f64; #nl], qdd: &[f64; #nl]) -> ::core::option::Option<[f64; #nl]> {
            let a_inv = Self::actuator_map_inverse(config)?;
            let ud = #p::rows(&(a_inv * #p::matrix(&qd.map(|v| [v])))).map(|[v]| v);
            // c(ud): the actuator accelerations of the motion at udd = 0.
            let (_, bias) = Self::configuration_forces(config, &ud, &[0.0; #nl]);
            let rest = [#([qdd[#ks] - bias[#ks]]),*];
            let udd = #p::rows(&(a_inv * #p::matrix(&rest))).map(|[v]| v);
            let (forces, _) = Self::configuration_forces(config, &ud, &udd);
            let tau = #p::rows(&(a_inv.transpose() * #p::matrix(&forces.map(|v| [v])))).map(|[v]| v);
            if tau #finite { ::core::option::Option::Some(tau) } else { ::core::option::Option::None }
        }

        #[doc = "The whole robot's mass matrix over every actuator, `M_a = A^-T M_u A^-1` (rows, the order of [`Self::ACTUATED_NAMES`]; kg, kg m or kg m²), symmetric: the kinetic energy of every body is `½ qd^T M_a qd` (the interpreter's `runtime::whole::actuator_dynamics`). `None` as `inverse_dynamics`."]
        #[inline]
        #[must_use]
        pub fn mass_matrix(config: &[f64; #ncl]) -> ::core::option::Option<[[f64; #nl]; #nl]> {
            let a_inv = Self::actuator_map_inverse(config)?;
            let m_u = #p::matrix(&Self::configuration_mass_matrix(config));
            let m = #p::rows(&(a_inv.transpose() * m_u * a_inv));
            if m.iter().flatten().all(|v| v.is_finite()) { ::core::option::Option::Some(m) } else { ::core::option::Option::None }
        }

        #[doc = "The whole robot's nonlinear effects over every actuator, `h_a(qd)` (N or N m): the forces at zero actuator acceleration, gravity, centrifugal and Coriolis effects of every body and the mounts' motion included (`inverse_dynamics(config, qd, 0)`). `None` as `inverse_dynamics`."]
        #[inline]
        #[must_use]
        pub fn nonlinear_effects(config: &[f64; #ncl], qd: &[f64; #nl]) -> ::core::option::Option<[f64; #nl]> {
            Self::inverse_dynamics(config, qd, &[0.0; #nl])
        }

        #[doc = "The whole robot's forward dynamics: the actuator accelerations `qdd = M_a^-1 (tau - h_a)` (m/s² or rad/s²) that the forces `tau` produce at `config` moving with `qd`, by the `L D L^T` of `M_a` (the interpreter's `runtime::whole::forward_dynamics`). `None` as `inverse_dynamics`, or when `M_a` is not positive definite."]
        #[inline]
        #[must_use]
        pub fn forward_dynamics(config: &[f64; #ncl], qd: &[f64; #nl], tau: &[f64; #nl]) -> ::core::option::Option<[f64; #nl]> {
            let m = Self::mass_matrix(config)?;
            let h = Self::nonlinear_effects(config, qd)?;
            let rhs = [#(tau[#ks] - h[#ks]),*];
            #p::solve_mass_matrix(&m, &rhs).ok()
        }
    }
}
