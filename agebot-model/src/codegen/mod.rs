//! The code generator: a robot description in, straight-line Rust for that robot out.
//!
//! The generator does not restate the mathematics. It runs the interpreter's own algorithms
//! (generic over [`crate::math::Real`]) on [`sym::Sym`], a scalar that records operations into
//! a [`graph::Graph`] with hash-consing and constant folding; the graph is then scheduled
//! (dead nodes dropped, `sin`/`cos` of one angle paired into `sin_cos`) and emitted with
//! `quote`. Loops over joints unroll themselves (the trace records each iteration), and the
//! DH constants fold in: a fixed `alpha` of 0 or pi/2 leaves exact zeros and ones that vanish.
//!
//! Pipeline: [`crate::model::Robot`] -> [`trace`] (serial parts) or [`parallel_trace`]
//! (parallel parts; one graph per function) -> [`emit`] -> [`items`] (the `impl` block with
//! documented functions; `igm_numeric` for a serial part without a closed-form IGM; `parallel_items` and `parallel_dgm` for parallel parts) -> `TokenStream`.

mod dynamics_items;
pub mod emit;
pub mod graph;
mod igm_numeric;
pub mod items;
pub mod no_std;
mod parallel_dgm;
mod parallel_dgm_reduced;
mod parallel_dgm_spheres;
mod parallel_dynamics_items;
mod parallel_emit;
mod parallel_items;
pub mod parallel_trace;
mod rewrite;
pub mod schedule;
pub mod sym;
pub mod trace;
mod whole_dynamics_items;
pub mod whole_items;

pub use items::{Options, Source, expand, expand_with};

/// FNV-1a 64-bit hash of a description's text: how the command line recognises a file that
/// was compiled in (it is not a cryptographic hash: it detects edits, not attacks).
#[must_use]
pub fn source_hash(text: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}
