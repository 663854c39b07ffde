//! `Sym`: a scalar whose arithmetic records nodes into a graph instead of computing.
//!
//! Running a reference algorithm generic over [`Real`] on `Sym` inputs *is* the code
//! generator: the graph it leaves behind is the algorithm specialised to one model, with the
//! model's constants folded in. The graph lives in a thread-local for the duration of
//! [`trace`]; `Sym` is a plain `Copy` handle, as nalgebra's `Scalar` requires.

use super::graph::{Graph, Node, NodeId};
use crate::math::Real;
use std::cell::RefCell;
use std::fmt;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

thread_local! {
    static GRAPH: RefCell<Option<Graph>> = const { RefCell::new(None) };
}

/// A traced scalar: a node of the graph being built by [`trace`].
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Sym(pub NodeId);

impl fmt::Debug for Sym {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Sym({})", self.0)
    }
}

fn with_graph<R>(f: impl FnOnce(&mut Graph) -> R) -> R {
    GRAPH.with(|g| {
        f(g.borrow_mut()
            .as_mut()
            .expect("Sym arithmetic outside codegen::trace"))
    })
}

impl Sym {
    /// The `index`-th input of the traced function.
    #[must_use]
    pub fn input(index: u32) -> Self {
        Self(with_graph(|g| g.insert(Node::Input(index))))
    }

    /// `n` consecutive inputs starting at `first`.
    #[must_use]
    pub fn inputs(first: u32, n: usize) -> Vec<Self> {
        (0..n)
            .map(|k| Self::input(first + u32::try_from(k).expect("few inputs")))
            .collect()
    }

    fn op(node: Node) -> Self {
        Self(with_graph(|g| g.insert(node)))
    }

    /// The constant value of this node, if it is one.
    #[must_use]
    pub fn as_constant(self) -> Option<f64> {
        with_graph(|g| g.constant(self.0))
    }
}

/// Runs `f` with a fresh graph for [`Sym`] arithmetic and returns the graph with `f`'s result.
///
/// # Panics
/// If called inside another `trace` (traces do not nest).
pub fn trace<R>(f: impl FnOnce() -> R) -> (Graph, R) {
    GRAPH.with(|g| {
        let mut slot = g.borrow_mut();
        assert!(slot.is_none(), "codegen::trace does not nest");
        *slot = Some(Graph::default());
    });
    // Take the graph back even if `f` panics, so the thread-local is never left in use.
    struct Reset;
    impl Drop for Reset {
        fn drop(&mut self) {
            GRAPH.with(|g| g.borrow_mut().take());
        }
    }
    let reset = Reset;
    let result = f();
    let graph = GRAPH.with(|g| g.borrow_mut().take()).unwrap_or_default();
    drop(reset);
    (graph, result)
}

macro_rules! binary {
    ($trait:ident, $method:ident, $assign:ident, $assign_method:ident, $node:ident) => {
        impl $trait for Sym {
            type Output = Sym;
            fn $method(self, rhs: Sym) -> Sym {
                Sym::op(Node::$node(self.0, rhs.0))
            }
        }
        impl $assign for Sym {
            fn $assign_method(&mut self, rhs: Sym) {
                *self = Sym::op(Node::$node(self.0, rhs.0));
            }
        }
    };
}
binary!(Add, add, AddAssign, add_assign, Add);
binary!(Sub, sub, SubAssign, sub_assign, Sub);
binary!(Mul, mul, MulAssign, mul_assign, Mul);

impl Div for Sym {
    type Output = Sym;
    fn div(self, rhs: Sym) -> Sym {
        Sym::op(Node::Div(self.0, rhs.0))
    }
}

impl Neg for Sym {
    type Output = Sym;
    fn neg(self) -> Sym {
        Sym::op(Node::Neg(self.0))
    }
}

impl num_traits::Zero for Sym {
    fn zero() -> Self {
        Self(with_graph(|g| g.constant_node(0.0)))
    }
    fn is_zero(&self) -> bool {
        self.as_constant() == Some(0.0)
    }
}

impl num_traits::One for Sym {
    fn one() -> Self {
        Self(with_graph(|g| g.constant_node(1.0)))
    }
}

impl Real for Sym {
    fn from_f64(value: f64) -> Self {
        Self(with_graph(|g| g.constant_node(value)))
    }
    fn sin_cos(self) -> (Self, Self) {
        (Sym::op(Node::Sin(self.0)), Sym::op(Node::Cos(self.0)))
    }
    fn sqrt(self) -> Self {
        Sym::op(Node::Sqrt(self.0))
    }
    fn atan2(self, x: Self) -> Self {
        Sym::op(Node::Atan2(self.0, x.0))
    }
    fn atan2_unit(self, x: Self) -> Self {
        Sym::op(Node::UnitAtan2(self.0, x.0))
    }
}
