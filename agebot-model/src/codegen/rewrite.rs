//! Graph rewrites applied to the parallel traces before emission.

use super::graph::{Graph, Node, NodeId};

/// The graph rebuilt with two rewrites that the compiler may not do itself (they change the
/// rounding, so they need fast-math), each saving what the tick spends most on:
/// - `sin(atan2(y, x)) = y / r`, `cos(atan2(y, x)) = x / r`, `r = sqrt(x² + y²)`: a chain's
///   passive angles come from `atan2` (eq. 22) and its Jacobians need their sines and
///   cosines, which the closed form has as ratios: one `sin_cos` less per passive joint. (At
///   `x = y = 0` the ratio is undefined; the chain is singular there and generated code
///   refuses the configuration, as the interpreter does.)
/// - `a / d` for a divisor `d` shared by several quotients becomes `a * (1 / d)`: the
///   adjugate inverses of eqs. 24–26 divide nine cofactors by one determinant.
///
/// The rounding differs from the interpreter's by a few ulps (the agreement tests bound it).
pub(super) fn rewritten(graph: &Graph, outputs: &[NodeId]) -> (Graph, Vec<NodeId>) {
    let mut divisions = vec![0_u32; graph.len()];
    for id in 0..graph.len() {
        if let Node::Div(_, d) = graph.node(NodeId::try_from(id).unwrap_or(NodeId::MAX)) {
            divisions[d as usize] += 1;
        }
    }
    let mut g = Graph::default();
    let mut map: Vec<NodeId> = Vec::with_capacity(graph.len());
    for id in 0..graph.len() {
        let node = graph.node(NodeId::try_from(id).unwrap_or(NodeId::MAX));
        let m = |a: NodeId| map[a as usize];
        let new = match node {
            Node::Sin(a) | Node::Cos(a) => match graph.node(a) {
                Node::Atan2(y, x) => {
                    let (y, x) = (m(y), m(x));
                    let (xx, yy) = (g.insert(Node::Mul(x, x)), g.insert(Node::Mul(y, y)));
                    let sum = g.insert(Node::Add(xx, yy));
                    let r = g.insert(Node::Sqrt(sum));
                    let one = g.constant_node(1.0);
                    let inverse = g.insert(Node::Div(one, r));
                    let num = if matches!(node, Node::Sin(_)) { y } else { x };
                    g.insert(Node::Mul(num, inverse))
                }
                _ => g.insert(relabel(node, &m)),
            },
            Node::Div(a, d) if divisions[d as usize] > 1 && graph.constant(d).is_none() => {
                let one = g.constant_node(1.0);
                let inverse = g.insert(Node::Div(one, m(d)));
                g.insert(Node::Mul(m(a), inverse))
            }
            Node::Const(bits) => g.constant_node(f64::from_bits(bits)),
            _ => g.insert(relabel(node, &m)),
        };
        map.push(new);
    }
    let outputs = outputs.iter().map(|&o| map[o as usize]).collect();
    (g, outputs)
}

/// `node` with its operands renamed by `m`.
fn relabel(node: Node, m: &impl Fn(NodeId) -> NodeId) -> Node {
    match node {
        Node::Const(_) | Node::Input(_) => node,
        Node::Add(a, b) => Node::Add(m(a), m(b)),
        Node::Sub(a, b) => Node::Sub(m(a), m(b)),
        Node::Mul(a, b) => Node::Mul(m(a), m(b)),
        Node::Div(a, b) => Node::Div(m(a), m(b)),
        Node::Atan2(a, b) => Node::Atan2(m(a), m(b)),
        Node::Neg(a) => Node::Neg(m(a)),
        Node::Sin(a) => Node::Sin(m(a)),
        Node::Cos(a) => Node::Cos(m(a)),
        Node::Sqrt(a) => Node::Sqrt(m(a)),
    }
}
