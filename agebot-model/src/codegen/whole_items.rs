//! The generated items of the whole robot (`part = "all"`): its exact hybrid statics, traced
//! from [`crate::runtime::whole::hybrid_gravity`] on one graph, and its dynamics
//! (`super::whole_dynamics_items`).

use super::emit::{Body, emit};
use super::items::generated_lints;
use super::sym::{Sym, trace};
use crate::model::{PartId, Robot};
use crate::runtime::whole::{Coordinates, PartModels, hybrid_gravity};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// The names of the configuration's entries, in the order of the generated `config` input:
/// every part's own coordinates (serial joints, platform coordinates) in tree order, then every
/// parallel part's chain joints, chain by chain.
#[must_use]
pub fn config_names(robot: &Robot) -> Vec<String> {
    let mut names = Vec::new();
    for &id in &robot.composition.order {
        match id {
            PartId::Serial(i) => {
                let p = &robot.serial[i];
                names.extend(p.joints.iter().map(|j| format!("{}.{}", p.name, j.name)));
            }
            PartId::Parallel(i) => {
                let p = &robot.parallel[i];
                let coordinates = p.motion.coordinate_names();
                names.extend(coordinates.iter().map(|c| format!("{}.{c}", p.name)));
            }
        }
    }
    for &id in &robot.composition.order {
        if let PartId::Parallel(i) = id {
            let p = &robot.parallel[i];
            for c in &p.chains {
                names.extend(
                    c.serial
                        .joints
                        .iter()
                        .map(|j| format!("{}.{}.{}", p.name, c.name, j.name)),
                );
            }
        }
    }
    names
}

/// The whole robot's coordinates as symbols, in the order of [`config_names`].
pub(super) fn symbolic(robot: &Robot) -> Coordinates<Sym> {
    let mut next = 0u32;
    let mut take = |n: usize| {
        let v = Sym::inputs(next, n);
        next += u32::try_from(n).unwrap_or(u32::MAX);
        v
    };
    let mut c = Coordinates {
        serial: vec![Vec::new(); robot.serial.len()],
        parallel: vec![Vec::new(); robot.parallel.len()],
        chains: vec![Vec::new(); robot.parallel.len()],
    };
    for &id in &robot.composition.order {
        match id {
            PartId::Serial(i) => c.serial[i] = take(robot.serial[i].nq()),
            PartId::Parallel(i) => c.parallel[i] = take(robot.parallel[i].dim()),
        }
    }
    for &id in &robot.composition.order {
        if let PartId::Parallel(i) = id {
            c.chains[i] = robot.parallel[i]
                .chains
                .iter()
                .map(|ch| take(ch.nq()))
                .collect();
        }
    }
    c
}

/// The `impl` block of the whole robot on `ident`.
#[must_use]
pub fn whole_items(robot: &Robot, ident: &Ident, source_name: &str, hash: u64) -> TokenStream {
    let names = config_names(robot);
    let actuated = robot.actuated_names();
    let models = PartModels::new(robot);
    let (graph, outputs) = trace(|| hybrid_gravity(robot, &models, &symbolic(robot)));
    let outputs: Vec<_> = outputs.into_iter().map(|s| s.0).collect();
    let config = Ident::new("config", Span::call_site());
    let input = |k: u32| {
        let k = Literal::u32_unsuffixed(k);
        quote! { #config[#k] }
    };
    // `arm.theta1` reads `s_arm_theta1`; the schedule makes any name a distinct identifier.
    let hint = |k: u32| names.get(k as usize).cloned();
    let Body {
        statements,
        outputs,
    } = emit(&graph, &outputs, &input, &hint);
    let (nc, na) = (
        Literal::usize_unsuffixed(names.len()),
        Literal::usize_unsuffixed(actuated.len()),
    );
    let from = format!(
        "Generated from the whole robot `{}` of `{source_name}` (every part mounted on its parent).",
        robot.name
    );
    let hash = Literal::u64_unsuffixed(hash);
    let lints = generated_lints();
    let dynamics = super::whole_dynamics_items::whole_dynamics_fns(robot);
    quote! {
        #lints
        impl #ident {
            #[doc = "The whole robot's reserved part name."]
            pub const PART: &'static str = "all";
            #[doc = "Entries of the configuration: every part's own coordinates (serial joints, platform coordinates) in tree order, then every parallel part's chain joints."]
            pub const NC: usize = #nc;
            #[doc = "Number of actuators."]
            pub const NA: usize = #na;
            #[doc = "The configuration's entries, in order."]
            pub const CONFIG_NAMES: [&'static str; #nc] = [#(#names),*];
            #[doc = "The actuators as `part.joint` / `part.chain.joint`, in the order of the statics."]
            pub const ACTUATED_NAMES: [&'static str; #na] = [#(#actuated),*];
            #[doc = "FNV-1a hash of the description's text this code was generated from."]
            pub const SOURCE_HASH: u64 = #hash;
            #[doc = "The whole robot's exact hybrid statics (what the actuators apply to hold it still, `tau = dV/dq`, N or N m): every part's own weight in its real pose and the weight of everything mounted on it. `config` as [`Self::CONFIG_NAMES`], the chain joints from each parallel part's IGM; `None` when a result is not finite (a singular platform or chain)."]
            #[doc = ""]
            #[doc = #from]
            #[inline]
            #[must_use]
            pub fn gravity(#config: &[f64; #nc]) -> ::core::option::Option<[f64; #na]> {
                #(#statements)*
                let tau = [#(#outputs),*];
                if tau.iter().all(|v| v.is_finite()) { ::core::option::Option::Some(tau) } else { ::core::option::Option::None }
            }

            #dynamics
        }
    }
}
