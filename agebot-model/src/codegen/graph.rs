//! The expression graph that tracing builds: hash-consed, constant-folded at insertion.
//!
//! Every node is created through [`Graph::insert`], which first folds (`x * 0 -> 0`,
//! `x * 1 -> x`, `x + 0 -> x`, `-(-x) -> x`, operations on constants, `sin`/`cos` of a
//! constant) and then looks the node up, so equal subexpressions get one id: common
//! subexpression elimination comes for free, and a DH `alpha` of pi/2 collapses by itself.

use std::collections::HashMap;

/// Index of a node in its [`Graph`].
pub type NodeId = u32;

/// One operation of the graph. Constants are stored by their bits so nodes can be hashed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant (`f64::to_bits`).
    Const(u64),
    /// The `index`-th input of the traced function.
    Input(u32),
    /// `a + b` (operands sorted: the graph treats addition as commutative).
    Add(NodeId, NodeId),
    /// `a - b`.
    Sub(NodeId, NodeId),
    /// `a * b` (operands sorted).
    Mul(NodeId, NodeId),
    /// `a / b`.
    Div(NodeId, NodeId),
    /// `-a`.
    Neg(NodeId),
    /// `sin a`.
    Sin(NodeId),
    /// `cos a`.
    Cos(NodeId),
    /// `sqrt a`.
    Sqrt(NodeId),
    /// `atan2(a, b)`.
    Atan2(NodeId, NodeId),
    /// `atan2(a, b)` of a point `(b, a)` on the unit circle ([`crate::math::Real::atan2_unit`]):
    /// its sine is `a` and its cosine `b` (see `super::rewrite`).
    UnitAtan2(NodeId, NodeId),
}

/// A hash-consed arena of [`Node`]s.
#[derive(Debug, Default, Clone)]
pub struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Node, NodeId>,
}

impl Graph {
    /// The node behind an id.
    #[must_use]
    pub fn node(&self, id: NodeId) -> Node {
        self.nodes[id as usize]
    }

    /// Number of distinct nodes.
    #[must_use]
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when the graph has no node.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The value of a constant node.
    #[must_use]
    pub fn constant(&self, id: NodeId) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    /// A constant node (`-0.0` is stored as `0.0`: they behave alike in the algorithms).
    pub fn constant_node(&mut self, value: f64) -> NodeId {
        let value = if value == 0.0 { 0.0 } else { value };
        self.intern(Node::Const(value.to_bits()))
    }

    fn intern(&mut self, node: Node) -> NodeId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = NodeId::try_from(self.nodes.len()).expect("fewer than 2^32 nodes");
        self.nodes.push(node);
        self.index.insert(node, id);
        id
    }

    /// Inserts `node` after folding it; returns the id of the (possibly simpler) result.
    pub fn insert(&mut self, node: Node) -> NodeId {
        if let Some(folded) = self.fold(node) {
            return folded;
        }
        let node = match node {
            Node::Add(a, b) if b < a => Node::Add(b, a),
            Node::Mul(a, b) if b < a => Node::Mul(b, a),
            other => other,
        };
        self.intern(node)
    }

    /// The folding rules; `None` when the node stays as it is.
    #[allow(
        clippy::redundant_guards,
        reason = "`x if x == 0.0` reads as the rule it states"
    )]
    fn fold(&mut self, node: Node) -> Option<NodeId> {
        let c = |g: &Self, id| g.constant(id);
        match node {
            Node::Add(a, b) => match (c(self, a), c(self, b)) {
                (Some(x), Some(y)) => Some(self.constant_node(x + y)),
                (Some(x), _) if x == 0.0 => Some(b),
                (_, Some(y)) if y == 0.0 => Some(a),
                _ => match (self.node(a), self.node(b)) {
                    (_, Node::Neg(nb)) => Some(self.insert(Node::Sub(a, nb))),
                    (Node::Neg(na), _) => Some(self.insert(Node::Sub(b, na))),
                    _ => None,
                },
            },
            Node::Sub(a, b) => match (c(self, a), c(self, b)) {
                (Some(x), Some(y)) => Some(self.constant_node(x - y)),
                (Some(x), _) if x == 0.0 => Some(self.insert(Node::Neg(b))),
                (_, Some(y)) if y == 0.0 => Some(a),
                _ if a == b => Some(self.constant_node(0.0)),
                _ => match (self.node(a), self.node(b)) {
                    (_, Node::Neg(nb)) => Some(self.insert(Node::Add(a, nb))),
                    // `-a - b = -(a + b)`, so it shares `a + b` with `-b - a`.
                    (Node::Neg(na), _) => {
                        let sum = self.insert(Node::Add(na, b));
                        Some(self.insert(Node::Neg(sum)))
                    }
                    // One orientation per pair: `b - a` is stored as `-(a - b)`, so the
                    // two share their node.
                    _ if b < a => {
                        let d = self.intern(Node::Sub(b, a));
                        Some(self.insert(Node::Neg(d)))
                    }
                    _ => None,
                },
            },
            Node::Mul(a, b) => match (c(self, a), c(self, b)) {
                (Some(x), Some(y)) => Some(self.constant_node(x * y)),
                (Some(x), _) | (_, Some(x)) if x == 0.0 => Some(self.constant_node(0.0)),
                (Some(x), _) if x == 1.0 => Some(b),
                (_, Some(y)) if y == 1.0 => Some(a),
                (Some(x), _) if x == -1.0 => Some(self.insert(Node::Neg(b))),
                (_, Some(y)) if y == -1.0 => Some(self.insert(Node::Neg(a))),
                _ => match (self.node(a), self.node(b)) {
                    // Signs move outwards, so `(-a) * b` and `a * (-b)` share `a * b`.
                    (Node::Neg(na), _) => {
                        let m = self.insert(Node::Mul(na, b));
                        Some(self.insert(Node::Neg(m)))
                    }
                    (_, Node::Neg(nb)) => {
                        let m = self.insert(Node::Mul(a, nb));
                        Some(self.insert(Node::Neg(m)))
                    }
                    _ => None,
                },
            },
            Node::Div(a, b) => match (c(self, a), c(self, b)) {
                (Some(x), Some(y)) => Some(self.constant_node(x / y)),
                (Some(x), _) if x == 0.0 => Some(self.constant_node(0.0)),
                (_, Some(y)) if y == 1.0 => Some(a),
                _ => None,
            },
            Node::Neg(a) => match (c(self, a), self.node(a)) {
                (Some(x), _) => Some(self.constant_node(-x)),
                (_, Node::Neg(inner)) => Some(inner),
                _ => None,
            },
            Node::Sin(a) => {
                c(self, a).map(|x| self.constant_node(crate::model::exact_sin_cos(x).0))
            }
            Node::Cos(a) => {
                c(self, a).map(|x| self.constant_node(crate::model::exact_sin_cos(x).1))
            }
            Node::Sqrt(a) => c(self, a).map(|x| self.constant_node(x.sqrt())),
            Node::Atan2(a, b) | Node::UnitAtan2(a, b) => match (c(self, a), c(self, b)) {
                (Some(y), Some(x)) => Some(self.constant_node(y.atan2(x))),
                _ => None,
            },
            Node::Const(_) | Node::Input(_) => None,
        }
    }

    /// Evaluates the nodes `outputs` for the given inputs (a small numeric interpreter of the
    /// graph, for tests of the tracer and the folding without compiling anything).
    #[must_use]
    pub fn eval(&self, inputs: &[f64], outputs: &[NodeId]) -> Vec<f64> {
        let mut values = vec![0.0; self.nodes.len()];
        for (i, node) in self.nodes.iter().enumerate() {
            let v = |id: NodeId| values[id as usize];
            values[i] = match *node {
                Node::Const(bits) => f64::from_bits(bits),
                Node::Input(k) => inputs[k as usize],
                Node::Add(a, b) => v(a) + v(b),
                Node::Sub(a, b) => v(a) - v(b),
                Node::Mul(a, b) => v(a) * v(b),
                Node::Div(a, b) => v(a) / v(b),
                Node::Neg(a) => -v(a),
                Node::Sin(a) => v(a).sin(),
                Node::Cos(a) => v(a).cos(),
                Node::Sqrt(a) => v(a).sqrt(),
                Node::Atan2(a, b) | Node::UnitAtan2(a, b) => v(a).atan2(v(b)),
            };
        }
        outputs.iter().map(|&o| values[o as usize]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folding_removes_zeros_ones_and_double_negations() {
        let mut g = Graph::default();
        let x = g.insert(Node::Input(0));
        let zero = g.constant_node(0.0);
        let one = g.constant_node(1.0);
        assert_eq!(g.insert(Node::Mul(x, zero)), zero);
        assert_eq!(g.insert(Node::Mul(one, x)), x);
        assert_eq!(g.insert(Node::Add(zero, x)), x);
        let n = g.insert(Node::Neg(x));
        assert_eq!(g.insert(Node::Neg(n)), x);
        let half_pi = g.constant_node(std::f64::consts::FRAC_PI_2);
        assert_eq!(g.insert(Node::Cos(half_pi)), zero);
    }

    #[test]
    fn equal_subexpressions_share_one_node() {
        let mut g = Graph::default();
        let x = g.insert(Node::Input(0));
        let y = g.insert(Node::Input(1));
        let a = g.insert(Node::Mul(x, y));
        let b = g.insert(Node::Mul(y, x));
        assert_eq!(a, b);
        let nx = g.insert(Node::Neg(x));
        let c = g.insert(Node::Mul(nx, y));
        assert_eq!(g.node(c), Node::Neg(a));
    }
}
