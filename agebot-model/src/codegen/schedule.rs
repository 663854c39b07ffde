//! Ordering a traced graph into straight-line code: what to compute, in which order, under
//! which name, and which `sin`/`cos` pairs become one `sin_cos`.

use super::graph::{Graph, Node, NodeId};
use std::collections::HashMap;

/// How a node appears in the emitted code.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Binding {
    /// Written in place inside its single consumer (constants, inputs, single-use nodes).
    Inline,
    /// Bound to a local `let name = ...;`.
    Local(String),
    /// One half of `let (s, c) = arg.sin_cos();`: (sine name, cosine name, is this the sine).
    SinCos {
        /// The sine's local.
        sin: String,
        /// The cosine's local.
        cos: String,
        /// True for the sine node, false for the cosine node.
        is_sin: bool,
    },
}

/// The nodes to emit, in order, with their bindings.
#[derive(Debug)]
pub struct Schedule {
    /// Reachable nodes in topological (creation) order.
    pub order: Vec<NodeId>,
    /// How each reachable node is written.
    pub bindings: HashMap<NodeId, Binding>,
}

/// Schedules the nodes needed for `outputs`. `input_hint(k)` names input `k` for the sine and
/// cosine locals (`theta1` gives `s_theta1`, `c_theta1`), so generated code reads like the paper.
pub fn schedule(
    graph: &Graph,
    outputs: &[NodeId],
    input_hint: &dyn Fn(u32) -> Option<String>,
) -> Schedule {
    let mut reachable = vec![false; graph.len()];
    let mut stack: Vec<NodeId> = outputs.to_vec();
    let mut uses: HashMap<NodeId, usize> = HashMap::new();
    for &o in outputs {
        *uses.entry(o).or_default() += 2; // outputs are always bound
    }
    while let Some(id) = stack.pop() {
        if std::mem::replace(&mut reachable[id as usize], true) {
            continue;
        }
        for child in children(graph.node(id)) {
            *uses.entry(child).or_default() += 1;
            stack.push(child);
        }
    }
    let order: Vec<NodeId> = (0..graph.len())
        .filter(|&i| reachable[i])
        .map(|i| NodeId::try_from(i).unwrap_or(NodeId::MAX))
        .collect();
    let mut bindings = HashMap::new();
    let mut sin_of: HashMap<NodeId, NodeId> = HashMap::new();
    let mut cos_of: HashMap<NodeId, NodeId> = HashMap::new();
    for &id in &order {
        match graph.node(id) {
            Node::Sin(a) => {
                sin_of.insert(a, id);
            }
            Node::Cos(a) => {
                cos_of.insert(a, id);
            }
            _ => {}
        }
    }
    let mut temporaries = 0;
    let mut trig = 0;
    for &id in &order {
        let node = graph.node(id);
        let binding = match node {
            Node::Const(_) | Node::Input(_) => Binding::Inline,
            Node::Sin(a) | Node::Cos(a) if sin_of.contains_key(&a) && cos_of.contains_key(&a) => {
                // `s_theta1` for an input's angle (the paper's s1 with the YAML's name),
                // `s1, s2, ...` for sums of angles and other arguments: the two never collide.
                let (sin, cos) = match graph.node(a) {
                    Node::Input(k) => {
                        let stem = input_hint(k).unwrap_or_else(|| format!("in{k}"));
                        (format!("s_{stem}"), format!("c_{stem}"))
                    }
                    _ => {
                        trig += 1;
                        (format!("s{trig}"), format!("c{trig}"))
                    }
                };
                Binding::SinCos {
                    sin,
                    cos,
                    is_sin: matches!(node, Node::Sin(_)),
                }
            }
            _ if uses.get(&id).copied().unwrap_or(0) <= 1 => Binding::Inline,
            _ => {
                temporaries += 1;
                Binding::Local(format!("t{temporaries}"))
            }
        };
        bindings.insert(id, binding);
    }
    // Sine and cosine of one angle share their names: make the pair consistent.
    for (&a, &s) in &sin_of {
        if let (Some(&c), Some(Binding::SinCos { sin, cos, .. })) =
            (cos_of.get(&a), bindings.get(&s).cloned())
        {
            bindings.insert(
                c,
                Binding::SinCos {
                    sin,
                    cos,
                    is_sin: false,
                },
            );
        }
    }
    Schedule { order, bindings }
}

/// The operands of a node.
#[must_use]
pub fn children(node: Node) -> Vec<NodeId> {
    match node {
        Node::Const(_) | Node::Input(_) => Vec::new(),
        Node::Neg(a) | Node::Sin(a) | Node::Cos(a) | Node::Sqrt(a) => vec![a],
        Node::Add(a, b)
        | Node::Sub(a, b)
        | Node::Mul(a, b)
        | Node::Div(a, b)
        | Node::Atan2(a, b)
        | Node::UnitAtan2(a, b) => vec![a, b],
    }
}
