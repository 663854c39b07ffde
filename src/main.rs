//! `agebot`: check robot descriptions and evaluate their kineto-static models.
//!
//! Exit status: 0 on success; 1 when the description is invalid or a request has no answer
//! (unreachable, singular); 2 for usage errors (clap's convention) and internal errors.

mod backends;
mod check;
mod cli;
mod codegen;
mod compare;
mod eval;
mod figure;
mod import;
mod input;
mod optimise;
mod plot_line;
mod report;
mod simulate;
mod sweep;
mod urdf;
mod vector_arg;

use clap::Parser as _;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    let result = match &cli.command {
        cli::Command::Check(args) => check::run(args),
        cli::Command::Eval(args) => eval::run(args),
        cli::Command::Codegen(args) => codegen::run(args),
        cli::Command::Simulate(args) => simulate::run(args),
        cli::Command::Urdf(args) => urdf::run(args),
        cli::Command::Compare(args) => compare::run(args),
        cli::Command::Import(args) => import::run(args),
        cli::Command::Sweep(args) => sweep::run(args),
        cli::Command::Optimise(args) => optimise::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("{failure}");
            failure.exit_code()
        }
    }
}
