//! The `agebot` command line's library part: the robots of `robots/` compiled in by
//! `#[derive(Robot)]`, shared by the binary, the tests and the benchmarks.

pub mod generated;
