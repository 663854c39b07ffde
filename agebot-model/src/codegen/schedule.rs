//! Ordering a traced graph into straight-line code: what to compute, in which order, under
//! which name, and which `sin`/`cos` pairs become one `sin_cos`.

use super::graph::{Graph, Node, NodeId};
use std::collections::{HashMap, HashSet};

/// How a node appears in the emitted code.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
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
///
/// The hint may be any text (a YAML name): the locals are valid identifiers and distinct by
/// construction (a table of the stems taken), whatever the names, so two joints never share one sine.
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
    let stems = Stems::of_inputs(graph, &order, &sin_of, &cos_of, input_hint);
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
                        let stem = &stems.0[&k];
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

/// The stems of the inputs' sine/cosine locals (`s_{stem}`, `c_{stem}`), one per input whose
/// sine and cosine are both used, distinct from each other.
///
/// A YAML name becomes an identifier by [`ident_stem`], which maps many names to one (`A` and
/// `a`, `q-1` and `q_1`, `θ` and `é`): inputs take their stems in input order, and a stem already
/// taken gets the input's number (`a_in1`), then a counter, until it is free. Ordinary names
/// (`theta1`, `leg2_d1`) keep their readable stem. The other locals (`s1`, `c1`, `t1`) have no
/// underscore after their letter, so they never meet these.
struct Stems(HashMap<u32, String>);

impl Stems {
    fn of_inputs(
        graph: &Graph,
        order: &[NodeId],
        sin_of: &HashMap<NodeId, NodeId>,
        cos_of: &HashMap<NodeId, NodeId>,
        input_hint: &dyn Fn(u32) -> Option<String>,
    ) -> Self {
        let mut inputs: Vec<u32> = order
            .iter()
            .filter(|id| sin_of.contains_key(id) && cos_of.contains_key(id))
            .filter_map(|&id| match graph.node(id) {
                Node::Input(k) => Some(k),
                _ => None,
            })
            .collect();
        inputs.sort_unstable();
        inputs.dedup();
        let mut taken: HashSet<String> = HashSet::new();
        let mut stems = HashMap::new();
        for k in inputs {
            let base = input_hint(k).map_or_else(|| format!("in{k}"), |h| ident_stem(&h));
            let mut stem = base.clone();
            let mut extra = 1;
            while taken.contains(&stem) {
                stem = if extra == 1 {
                    format!("{base}_in{k}")
                } else {
                    format!("{base}_in{k}_{extra}")
                };
                extra += 1;
            }
            taken.insert(stem.clone());
            stems.insert(k, stem);
        }
        Self(stems)
    }
}

/// The longest stem taken from a name: past it the locals stop reading as names (the stem is
/// then made distinct like any other).
const MAX_STEM: usize = 40;

/// An identifier-safe, readable stem of a YAML name (`theta1` stays `theta1`; `Theta-1` gives
/// `theta_1`, `1` gives `q1`): ASCII letters and digits lower-cased, anything else `_`, a
/// leading digit or an empty name prefixed with `q`, cut at 40 characters. Several
/// names can give one stem: the schedule makes them distinct.
#[must_use]
pub fn ident_stem(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .take(MAX_STEM)
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'q');
    }
    s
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
