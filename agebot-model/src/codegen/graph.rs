//! The expression graph that tracing builds: hash-consed, constant-folded at insertion.
//!
//! Every node is created through [`Graph::insert`], which first folds (`x * 0 -> 0`,
//! `x * 1 -> x`, `x + 0 -> x`, `-(-x) -> x`, operations on constants, `sin`/`cos` of a
//! constant, and the cancellations below) and then looks the node up, so equal
//! subexpressions get one id: common subexpression elimination comes for free, and a DH
//! `alpha` of pi/2 collapses by itself.
//!
//! Cancellations that the traced algorithms produce and a compiler may not remove (they
//! change the rounding, so they need fast-math): `a - (a - b) -> b` and `a + (b - a) -> b`
//! (a slider's offset taken from the slider again), `c1 * (c2 * x) -> (c1 c2) * x`, and in a
//! product of up to four factors `r * (1 / r) -> 1` (a unit vector `x / r` scaled by a length
//! `l r`). At `r = 0` the product was `0 * inf`; the generated code refuses such a
//! configuration by its singularity checks, whose determinants vanish there.

use std::collections::HashMap;

/// Index of a node in its [`Graph`].
pub type NodeId = u32;

/// One operation of the graph. Constants are stored by their bits so nodes can be hashed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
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
                    (Node::Sub(x, y), _) if y == b => Some(x),
                    (_, Node::Sub(x, y)) if y == a => Some(x),
                    _ => self.collect_like_terms(a, b, 1.0),
                },
            },
            Node::Sub(a, b) => match (c(self, a), c(self, b)) {
                (Some(x), Some(y)) => Some(self.constant_node(x - y)),
                (Some(x), _) if x == 0.0 => Some(self.insert(Node::Neg(b))),
                (_, Some(y)) if y == 0.0 => Some(a),
                _ if a == b => Some(self.constant_node(0.0)),
                _ => match (self.node(a), self.node(b)) {
                    (_, Node::Sub(x, y)) if x == a => Some(y),
                    // `a - (a + y) = -y`, `(a + y) - a = y`, and one level deeper.
                    (_, Node::Add(x, y)) | (_, Node::Add(y, x)) if x == a => {
                        Some(self.insert(Node::Neg(y)))
                    }
                    (Node::Add(x, y), _) | (Node::Add(y, x), _) if x == b => Some(y),
                    (_, Node::Add(s, z)) | (_, Node::Add(z, s))
                        if let Some(y) = self.other_term(s, a) =>
                    {
                        let rest = self.insert(Node::Add(y, z));
                        Some(self.insert(Node::Neg(rest)))
                    }
                    _ if let Some(like) = self.collect_like_terms(a, b, -1.0) => Some(like),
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
                _ if let Some(gathered) = self.gather_constants(a, b) => Some(gathered),
                _ if let Some(cancelled) = self.cancel_reciprocal(a, b) => Some(cancelled),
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

    /// `y` when `sum` is `x + y` or `y + x`.
    fn other_term(&self, sum: NodeId, x: NodeId) -> Option<NodeId> {
        match self.node(sum) {
            Node::Add(p, q) if p == x => Some(q),
            Node::Add(p, q) if q == x => Some(p),
            _ => None,
        }
    }

    /// `c1 x ± c2 x` as `(c1 ± c2) x` (`sign` is `±1`), a bare `x` counting as `1 x`; `None`
    /// unless both terms are multiples of one node.
    fn collect_like_terms(&mut self, a: NodeId, b: NodeId, sign: f64) -> Option<NodeId> {
        let scaled = |g: &Self, id: NodeId| match g.node(id) {
            Node::Mul(p, q) => match (g.constant(p), g.constant(q)) {
                (Some(k), _) => (k, q),
                (_, Some(k)) => (k, p),
                _ => (1.0, id),
            },
            _ => (1.0, id),
        };
        let ((ka, xa), (kb, xb)) = (scaled(self, a), scaled(self, b));
        if xa != xb || self.constant(xa).is_some() {
            return None;
        }
        let k = self.constant_node(ka + sign * kb);
        Some(self.insert(Node::Mul(k, xa)))
    }

    /// `c1 * (c2 * x)` as `(c1 c2) * x`; `None` unless one operand is a constant and the other
    /// a product with one.
    fn gather_constants(&mut self, a: NodeId, b: NodeId) -> Option<NodeId> {
        let (k, other) = match (self.constant(a), self.constant(b)) {
            (Some(k), None) => (k, b),
            (None, Some(k)) => (k, a),
            _ => return None,
        };
        let Node::Mul(p, q) = self.node(other) else {
            return None;
        };
        let (kp, rest) = match (self.constant(p), self.constant(q)) {
            (Some(kp), _) => (kp, q),
            (_, Some(kq)) => (kq, p),
            _ => return None,
        };
        let product = self.constant_node(k * kp);
        Some(self.insert(Node::Mul(product, rest)))
    }

    /// `a * b` with a factor `r` and a factor `1 / r` among the operands and their own
    /// factors (one level deep) removed; `None` when there is no such pair.
    fn cancel_reciprocal(&mut self, a: NodeId, b: NodeId) -> Option<NodeId> {
        let split = |g: &Self, id: NodeId| match g.node(id) {
            Node::Mul(p, q) => vec![p, q],
            _ => vec![id],
        };
        let mut factors = split(self, a);
        factors.extend(split(self, b));
        let (i, j) = factors
            .iter()
            .enumerate()
            .find_map(|(i, &f)| match self.node(f) {
                Node::Div(one, r) if self.constant(one) == Some(1.0) => {
                    factors.iter().position(|&g| g == r).map(|j| (i, j))
                }
                _ => None,
            })?;
        let rest = factors
            .iter()
            .enumerate()
            .filter(|&(k, _)| k != i && k != j)
            .map(|(_, &f)| f)
            .collect::<Vec<_>>();
        let one = self.constant_node(1.0);
        Some(
            rest.into_iter()
                .fold(one, |product, f| self.insert(Node::Mul(product, f))),
        )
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

    /// Each cancellation gives the node it promises, and evaluates as the expression it
    /// replaces (to rounding) at inputs away from zero.
    #[test]
    fn cancellations_leave_the_remaining_terms() {
        let mut g = Graph::default();
        let [a, b, z] = [0, 1, 2].map(|k| g.insert(Node::Input(k)));
        let inputs = [0.7, -1.3, 2.9];
        let value = |g: &Graph, id: NodeId| g.eval(&inputs, &[id])[0];
        let (a_minus_b, a_plus_b) = (g.insert(Node::Sub(a, b)), g.insert(Node::Add(a, b)));
        let b_minus_a = g.insert(Node::Sub(b, a));
        assert_eq!(g.insert(Node::Sub(a, a_minus_b)), b, "a - (a - b)");
        assert_eq!(g.insert(Node::Add(a, b_minus_a)), b, "a + (b - a)");
        assert_eq!(g.insert(Node::Sub(a_plus_b, a)), b, "(a + b) - a");
        let minus_b = g.insert(Node::Neg(b));
        assert_eq!(g.insert(Node::Sub(a, a_plus_b)), minus_b, "a - (a + b)");
        let nested = g.insert(Node::Add(a_plus_b, z));
        let deeper = g.insert(Node::Sub(a, nested));
        let b_plus_z = g.insert(Node::Add(b, z));
        assert_eq!(g.node(deeper), Node::Neg(b_plus_z), "a - ((a + b) + z)");

        let (two, half) = (g.constant_node(2.0), g.constant_node(0.5));
        let two_a = g.insert(Node::Mul(two, a));
        let gathered = g.insert(Node::Mul(half, two_a));
        assert_eq!(gathered, a, "0.5 (2 a)");
        let half_a = g.insert(Node::Mul(half, a));
        let like = g.insert(Node::Add(a, half_a));
        let one_and_half = g.constant_node(1.5);
        assert_eq!(like, g.insert(Node::Mul(one_and_half, a)), "a + 0.5 a");
        let unlike = g.insert(Node::Sub(two_a, half_a));
        assert!(
            (value(&g, unlike) - 1.5 * inputs[0]).abs() < 1e-15,
            "2 a - 0.5 a"
        );
        assert_eq!(g.insert(Node::Sub(half_a, half_a)), g.constant_node(0.0));

        // A unit vector's component `b / r` times a length `3 r`: `3 b`, without `r`.
        let r = g.insert(Node::Sqrt(a_plus_b));
        let one = g.constant_node(1.0);
        let inverse = g.insert(Node::Div(one, r));
        let unit = g.insert(Node::Mul(b, inverse));
        let three = g.constant_node(3.0);
        let length = g.insert(Node::Mul(three, r));
        let scaled = g.insert(Node::Mul(unit, length));
        assert_eq!(scaled, g.insert(Node::Mul(three, b)), "(b / r) (3 r)");
        let with_z = g.insert(Node::Mul(unit, z));
        let inputs = [1.7, 0.4, 2.9];
        let expected = 0.4 / (1.7f64 + 0.4).sqrt() * 2.9;
        assert!((g.eval(&inputs, &[with_z])[0] - expected).abs() < 1e-15);
        assert_eq!(g.insert(Node::Mul(inverse, r)), one, "r (1 / r)");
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
