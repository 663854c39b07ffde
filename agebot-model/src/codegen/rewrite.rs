//! Graph rewrites applied to the parallel traces before emission.

use super::graph::{Graph, Node, NodeId};

/// The graph rebuilt with two rewrites that the compiler may not do itself (they change the
/// rounding, so they need fast-math), each saving what the tick spends most on:
/// - `sin(atan2(y, x)) = y / r`, `cos(atan2(y, x)) = x / r`, `r = sqrt(x² + y²)`: a chain's
///   passive angles come from `atan2` (eq. 22) and its Jacobians need their sines and
///   cosines, which the closed form has as ratios: one `sin_cos` less per passive joint. (At
///   `x = y = 0` the ratio is undefined; the chain is singular there and generated code
///   refuses the configuration, as the interpreter does.)
/// - `sin(atan2_unit(y, x)) = y`, `cos(atan2_unit(y, x)) = x`: the point is on the unit
///   circle by construction ([`crate::math::Real::atan2_unit`]; the rod direction of eq. 22,
///   the elbow of a planar R R chain), so its ratios need no normalisation: a `sqrt` and a
///   division less per such joint.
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
                Node::UnitAtan2(y, x) => {
                    if matches!(node, Node::Sin(_)) {
                        m(y)
                    } else {
                        m(x)
                    }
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
        Node::UnitAtan2(a, b) => Node::UnitAtan2(m(a), m(b)),
        Node::Neg(a) => Node::Neg(m(a)),
        Node::Sin(a) => Node::Sin(m(a)),
        Node::Cos(a) => Node::Cos(m(a)),
        Node::Sqrt(a) => Node::Sqrt(m(a)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `sin`/`cos` of an `atan2` need the normalisation, of a unit `atan2` they are its
    /// operands; evaluated, both equal the trigonometric functions of the angle.
    #[test]
    fn sines_of_arc_tangents_become_ratios_and_of_unit_ones_their_operands() {
        let mut g = Graph::default();
        let (y, x) = (g.insert(Node::Input(0)), g.insert(Node::Input(1)));
        let angle = g.insert(Node::Atan2(y, x));
        let unit = g.insert(Node::UnitAtan2(y, x));
        let outputs: Vec<NodeId> = [angle, unit]
            .iter()
            .flat_map(|&a| [g.insert(Node::Sin(a)), g.insert(Node::Cos(a))])
            .collect();
        let (mut r, out) = rewritten(&g, &outputs);
        // Inputs are interned: inserting one again finds its node.
        let (ry, rx) = (r.insert(Node::Input(0)), r.insert(Node::Input(1)));
        assert_eq!(&out[2..], &[ry, rx]);
        assert!(matches!(r.node(out[0]), Node::Mul(..)));
        let (s, c) = (0.6_f64, 0.8_f64);
        let v = r.eval(&[3.0 * s, 3.0 * c], &out[..2]);
        assert!(
            (v[0] - s).abs() < 1e-15 && (v[1] - c).abs() < 1e-15,
            "{v:?}"
        );
        let v = r.eval(&[s, c], &out[2..]);
        assert_eq!(v, [s, c]);
    }
}
