//! Helpers shared by the emitters of parallel parts (`parallel_items`, `parallel_dgm`): sizes,
//! literals, docs, the straight-line body of a traced function with its inputs written as
//! array places, and the calls of the singularity checks.

use super::emit::{Body, emit_phases};
use super::graph::Node;
use super::parallel_trace::ParallelTraced;
use super::schedule::children;
use crate::model::{JointKind, ParallelModel};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

pub(super) fn lit(k: usize) -> Literal {
    Literal::usize_unsuffixed(k)
}

pub(super) fn private() -> TokenStream {
    quote! { ::agebot_model::__private }
}

/// `#[doc = ...]` attributes, one per line.
pub(super) fn docs(lines: &[&str]) -> TokenStream {
    quote! { #(#[doc = #lines])* }
}

/// The sizes of a part's generated arrays.
#[derive(Clone, Copy)]
pub(super) struct Sizes {
    pub m: usize,
    pub k: usize,
    pub c: usize,
}

impl Sizes {
    pub fn of(model: &ParallelModel) -> Self {
        Self {
            m: model.dim(),
            k: model.chains.len(),
            c: model.motion.closure_dim(),
        }
    }

    /// `M, K, C` as literals, for the result types' generic arguments.
    pub fn generics(self) -> TokenStream {
        let (m, k, c) = (lit(self.m), lit(self.k), lit(self.c));
        quote! { #m, #k, #c }
    }

    /// The type of a configuration's chain coordinates, `[[f64; C]; K]`.
    pub fn chains_type(self) -> TokenStream {
        let (k, c) = (lit(self.k), lit(self.c));
        quote! { [[f64; #c]; #k] }
    }
}

/// The expression of the `index`-th entry of a traced function's inputs.
fn input_expr(t: &ParallelTraced, index: u32) -> TokenStream {
    for g in &t.inputs {
        let n = g.rows * g.cols.unwrap_or(1);
        let Some(j) = index.checked_sub(g.first).map(|j| j as usize) else {
            continue;
        };
        if j >= n {
            continue;
        }
        let place = g.name.split('.').map(|s| Ident::new(s, Span::call_site()));
        return match g.cols {
            None => {
                let j = lit(j);
                quote! { #(#place).*[#j] }
            }
            Some(cols) => {
                let (r, c) = (lit(j / cols), lit(j % cols));
                quote! { #(#place).*[#r][#c] }
            }
        };
    }
    quote! { 0.0 }
}

/// The straight-line body of a traced function.
///
/// # Errors
/// When the trace left a non-finite constant (a division by an exact zero of the model):
/// reported, never emitted (`Literal::f64_unsuffixed` would panic).
pub(super) fn body(t: &ParallelTraced) -> Result<Body, String> {
    let mut bodies = phased_bodies(t, &[t.outputs.len()])?;
    Ok(bodies.remove(0))
}

/// A staged trace's body ([`ParallelTraced::stage1`]): its radicands' statements and
/// expressions, then the rest, which may use stage 1's locals and reads `roots`.
///
/// # Errors
/// As [`body`].
pub(super) fn staged_body(t: &ParallelTraced) -> Result<(Body, Body), String> {
    let mut bodies = phased_bodies(t, &[t.stage1, t.outputs.len() - t.stage1])?;
    let stage2 = bodies.pop().ok_or("no stage 2")?;
    let stage1 = bodies.pop().ok_or("no stage 1")?;
    Ok((stage1, stage2))
}

/// [`body`] in phases ([`super::emit::emit_phases`]): phase k computes the next `sizes[k]`
/// outputs.
///
/// # Errors
/// As [`body`].
pub(super) fn phased_bodies(t: &ParallelTraced, sizes: &[usize]) -> Result<Vec<Body>, String> {
    let mut seen = vec![false; t.graph.len()];
    let mut stack = t.outputs.clone();
    while let Some(id) = stack.pop() {
        if std::mem::replace(&mut seen[id as usize], true) {
            continue;
        }
        if t.graph.constant(id).is_some_and(|v| !v.is_finite()) {
            return Err(
                "the part's geometry makes a generated expression infinite (a zero division in its constants)"
                    .into(),
            );
        }
        if !matches!(t.graph.node(id), Node::Const(_)) {
            stack.extend(children(t.graph.node(id)));
        }
    }
    let hint = |k: u32| {
        t.inputs.iter().find_map(|g| {
            let j = k.checked_sub(g.first)? as usize;
            g.hints.get(j).cloned().flatten()
        })
    };
    let mut phases = Vec::new();
    let mut rest = &t.outputs[..];
    for &n in sizes {
        let (phase, after) = rest.split_at(n.min(rest.len()));
        phases.push(phase);
        rest = after;
    }
    Ok(emit_phases(&t.graph, &phases, &|k| input_expr(t, k), &hint))
}

/// `[[a, b], [c, d]]` from row-major values.
pub(super) fn rows_of(values: &[TokenStream], ncols: usize) -> TokenStream {
    let rows = values.chunks(ncols.max(1)).map(|r| quote! { [#(#r),*] });
    quote! { [#(#rows),*] }
}

/// The check outputs of a trace after its results, split: the chains' matrices and inverses
/// (`2 K C²`), the platform's (`2 M²` with `platform`), then the bounds (K, plus 1).
pub(super) struct CheckOutputs<'a> {
    pub chains: &'a [TokenStream],
    pub platform: &'a [TokenStream],
    pub bounds: &'a [TokenStream],
}

impl<'a> CheckOutputs<'a> {
    pub fn split(s: Sizes, outs: &'a [TokenStream], platform: bool) -> Self {
        let (chains, rest) = outs.split_at((2 * s.k * s.c * s.c).min(outs.len()));
        let n = if platform { 2 * s.m * s.m } else { 0 };
        let (platform, bounds) = rest.split_at(n.min(rest.len()));
        Self {
            chains,
            platform,
            bounds,
        }
    }
}

/// The chain singularity checks: per chain, the interpreter's check (`check_chain`) runs only
/// when the traced upper bound of `cond(J)²` (`super::parallel_trace`'s
/// `condition_bound_squared`) does not already prove the matrix regular, that is at most half
/// the threshold, where the interpreter's check passes too. So every decision is the
/// interpreter's, and a regular configuration pays a comparison, not a call on matrices
/// written to memory.
pub(super) fn chain_checks(model: &ParallelModel, checks: &CheckOutputs<'_>) -> TokenStream {
    let c = model.motion.closure_dim();
    let p = private();
    let calls = model
        .chains
        .iter()
        .zip(checks.chains.chunks(2 * c * c))
        .zip(checks.bounds)
        .map(|((chain, o), bound)| {
            let (j, inv) = o.split_at(c * c);
            let (j, inv, name) = (rows_of(j, c), rows_of(inv, c), &chain.name);
            quote! {
                if #p::needs_check(#bound) {
                    #p::check_chain(#name, &#p::matrix(&#j), &#p::matrix(&#inv))?;
                }
            }
        });
    quote! { #(#calls)* }
}

/// The platform singularity check, as [`chain_checks`] with the bound of `(J_e^b)^-1`.
pub(super) fn platform_check(m: usize, k: usize, checks: &CheckOutputs<'_>) -> TokenStream {
    let p = private();
    let (a, inv) = checks.platform.split_at(m * m);
    let (a, inv) = (rows_of(a, m), rows_of(inv, m));
    let bound = &checks.bounds[k];
    quote! {
        if #p::needs_check(#bound) {
            #p::check_platform(&#p::matrix(&#a), &#p::matrix(&#inv))?;
        }
    }
}

/// Rows `joints[i][k]` with the revolute angles wrapped to `(-pi, pi]`, as the interpreter.
pub(super) fn wrapped(model: &ParallelModel, place: &TokenStream) -> TokenStream {
    let p = private();
    let rows = model.chains.iter().enumerate().map(|(i, chain)| {
        let i = lit(i);
        let entries = chain.serial.joints.iter().enumerate().map(|(k, j)| {
            let k = lit(k);
            match j.kind {
                JointKind::Revolute => quote! { #p::wrap_chain_angle(#place[#i][#k]) },
                JointKind::Prismatic => quote! { #place[#i][#k] },
            }
        });
        quote! { [#(#entries),*] }
    });
    quote! { [#(#rows),*] }
}

/// `[chain_q[0][0], chain_q[1][0], ...]`: the actuated coordinates, chain by chain.
pub(super) fn actuated_of(model: &ParallelModel, place: &TokenStream) -> TokenStream {
    let entries = model.chains.iter().enumerate().flat_map(|(i, chain)| {
        let i = lit(i);
        (0..chain.actuated).map(move |k| {
            let k = lit(k);
            quote! { #place[#i][#k] }
        })
    });
    quote! { [#(#entries),*] }
}
