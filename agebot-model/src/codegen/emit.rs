//! Emitting a scheduled graph as Rust tokens: `let` statements and output expressions.

use super::graph::{Graph, Node, NodeId};
use super::schedule::{Binding, Schedule, schedule};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;
use std::collections::{HashMap, HashSet};

/// Binding strength of an emitted expression, to parenthesise only where Rust needs it.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Product,
    Unary,
    Atom,
}

/// The straight-line body computing `outputs`: the statements, then one expression per output.
pub struct Body {
    /// `let` statements in dependency order.
    pub statements: Vec<TokenStream>,
    /// The expression of each output, in the order asked.
    pub outputs: Vec<TokenStream>,
}

/// Emits the code for `outputs`. `input(k)` is the expression of input `k` (`q[1]`), and
/// `input_hint(k)` its name for the sine/cosine locals.
pub fn emit(
    graph: &Graph,
    outputs: &[NodeId],
    input: &dyn Fn(u32) -> TokenStream,
    input_hint: &dyn Fn(u32) -> Option<String>,
) -> Body {
    let mut bodies = emit_phases(graph, &[outputs], input, input_hint);
    bodies.pop().unwrap_or(Body {
        statements: Vec::new(),
        outputs: Vec::new(),
    })
}

/// Phase of every node: the first phase whose outputs need it (`usize::MAX`: none).
fn phase_of(graph: &Graph, phases: &[&[NodeId]]) -> Vec<usize> {
    let mut phase = vec![usize::MAX; graph.len()];
    for (k, outputs) in phases.iter().enumerate() {
        let mut stack = outputs.to_vec();
        while let Some(id) = stack.pop() {
            if phase[id as usize] != usize::MAX {
                continue;
            }
            phase[id as usize] = k;
            stack.extend(super::schedule::children(graph.node(id)));
        }
    }
    phase
}

/// Emits the outputs of one graph in phases that run one after the other in one scope: phase
/// k's statements compute only what no earlier phase did, and may use the earlier phases'
/// locals. Generated code can then stop after a phase (a Newton loop needs its check only
/// at the solution) without recomputing what the phases share.
pub fn emit_phases(
    graph: &Graph,
    phases: &[&[NodeId]],
    input: &dyn Fn(u32) -> TokenStream,
    input_hint: &dyn Fn(u32) -> Option<String>,
) -> Vec<Body> {
    let all: Vec<NodeId> = phases.concat();
    let plan = schedule(graph, &all, input_hint);
    let phase = phase_of(graph, phases);
    let mut exprs: HashMap<NodeId, (TokenStream, Prec)> = HashMap::new();
    let mut statements = vec![Vec::new(); phases.len()];
    let mut bound_pairs: HashSet<String> = HashSet::new();
    let mut sin_cos_phase: HashMap<NodeId, usize> = HashMap::new();
    for &id in &plan.order {
        if let Node::Sin(a) | Node::Cos(a) = graph.node(id) {
            let p = sin_cos_phase.entry(a).or_insert(usize::MAX);
            *p = (*p).min(phase[id as usize]);
        }
    }
    for &id in &plan.order {
        let (expr, prec) = expression(graph, &plan, &exprs, id, input);
        match &plan.bindings[&id] {
            Binding::Inline => {
                exprs.insert(id, (expr, prec));
            }
            Binding::Local(name) => {
                let ident = Ident::new(name, Span::call_site());
                statements[phase[id as usize]].push(quote! { let #ident = #expr; });
                exprs.insert(id, (quote! { #ident }, Prec::Atom));
            }
            Binding::SinCos { sin, cos, is_sin } => {
                let (s, c) = (
                    Ident::new(sin, Span::call_site()),
                    Ident::new(cos, Span::call_site()),
                );
                if bound_pairs.insert(sin.clone()) {
                    let (Node::Sin(arg) | Node::Cos(arg)) = graph.node(id) else {
                        unreachable!("a sin_cos binding is a Sin or Cos node")
                    };
                    let a = wrap(&exprs[&arg], Prec::Atom);
                    // The pair is bound in the first phase that needs either half.
                    statements[sin_cos_phase[&arg]].push(quote! { let (#s, #c) = #a.sin_cos(); });
                }
                exprs.insert(
                    id,
                    (
                        if *is_sin {
                            quote! { #s }
                        } else {
                            quote! { #c }
                        },
                        Prec::Atom,
                    ),
                );
            }
        }
    }
    phases
        .iter()
        .zip(statements)
        .map(|(outputs, statements)| Body {
            statements,
            outputs: outputs.iter().map(|o| exprs[o].0.clone()).collect(),
        })
        .collect()
}

fn wrap(e: &(TokenStream, Prec), at_least: Prec) -> TokenStream {
    let (tokens, prec) = e;
    if *prec >= at_least {
        tokens.clone()
    } else {
        quote! { (#tokens) }
    }
}

fn literal(value: f64) -> (TokenStream, Prec) {
    let lit = Literal::f64_unsuffixed(value.abs());
    if value.is_sign_negative() && value != 0.0 {
        (quote! { -#lit }, Prec::Unary)
    } else {
        (quote! { #lit }, Prec::Atom)
    }
}

fn expression(
    graph: &Graph,
    _plan: &Schedule,
    exprs: &HashMap<NodeId, (TokenStream, Prec)>,
    id: NodeId,
    input: &dyn Fn(u32) -> TokenStream,
) -> (TokenStream, Prec) {
    let e = |n: NodeId| &exprs[&n];
    match graph.node(id) {
        Node::Const(bits) => literal(f64::from_bits(bits)),
        Node::Input(k) => (input(k), Prec::Atom),
        Node::Add(a, b) => {
            let (a, b) = (wrap(e(a), Prec::Sum), wrap(e(b), Prec::Sum));
            (quote! { #a + #b }, Prec::Sum)
        }
        Node::Sub(a, b) => {
            let (a, b) = (wrap(e(a), Prec::Sum), wrap(e(b), Prec::Product));
            (quote! { #a - #b }, Prec::Sum)
        }
        Node::Mul(a, b) => {
            let (a, b) = (wrap(e(a), Prec::Product), wrap(e(b), Prec::Product));
            (quote! { #a * #b }, Prec::Product)
        }
        Node::Div(a, b) => {
            let (a, b) = (wrap(e(a), Prec::Product), wrap(e(b), Prec::Unary));
            (quote! { #a / #b }, Prec::Product)
        }
        Node::Neg(a) => {
            let a = wrap(e(a), Prec::Unary);
            (quote! { -#a }, Prec::Unary)
        }
        Node::Sin(a) => {
            let a = wrap(e(a), Prec::Atom);
            (quote! { #a.sin() }, Prec::Atom)
        }
        Node::Cos(a) => {
            let a = wrap(e(a), Prec::Atom);
            (quote! { #a.cos() }, Prec::Atom)
        }
        Node::Sqrt(a) => {
            let a = wrap(e(a), Prec::Atom);
            (quote! { #a.sqrt() }, Prec::Atom)
        }
        // `agebot_rt`'s, not the inherent method: the same function in std and `no_std` code.
        Node::Atan2(a, b) | Node::UnitAtan2(a, b) => {
            let (a, b) = (&e(a).0, &e(b).0);
            (
                quote! { ::agebot_model::__private::atan2(#a, #b) },
                Prec::Atom,
            )
        }
    }
}
