//! The DGM returns an assembly of the working mode the robot file states: at the platform
//! pose it returns, the chains' own IGMs (on their stated branches) give back the actuator
//! positions it was asked for. Before this held, the five-bar's `q = (-0.3, 0.2)` came back
//! from `agebot eval` as `(-0.3, -1.638)`: Newton had closed the loops with the right chain on
//! its other branch, and every quantity printed was that of another configuration.
//!
//! Oracle: actuator positions made by the IGM from random platform poses of every bundled
//! parallel part (so an assembly of the stated working mode exists: the pose they came from),
//! then the DGM from the part's home, far from most of them; the IGM is tested on its own
//! (parallel_oracles.rs).

mod parallel_common;

use agebot_model::runtime::KinematicsError;
use agebot_model::runtime::parallel::{
    ParallelData, assembly_modes, chains_off_working_mode, compute_igm, dgm,
};
use parallel_common::{Rng, robot, wrapped};
use std::f64::consts::{PI, TAU};

/// (file, part, half-width of the sampled box per platform coordinate, m or rad).
const PARTS: [(&str, &str, &[f64]); 7] = [
    ("robots/five-bar.yaml", "five_bar", &[0.2, 0.2]),
    ("robots/agebot-2scara.yaml", "scara", &[0.35, 0.35]),
    ("robots/agebot.yaml", "wrist", &[0.6, 0.6, 0.6]),
    ("robots/rus-wrist.yaml", "wrist", &[0.5, 0.5, 0.5]),
    ("robots/delta.yaml", "delta", &[0.25, 0.25, 0.15]),
    ("robots/linear-delta.yaml", "delta", &[0.12, 0.12, 0.15]),
    (
        "robots/hexaglide.yaml",
        "platform",
        &[0.05, 0.05, 0.05, 0.2, 0.2, 0.2],
    ),
];

const SAMPLES: usize = 60;

#[test]
fn the_dgm_gives_back_the_actuator_positions_it_was_asked_for() {
    let (mut consistent, mut refused) = (0, 0);
    let mut failures = Vec::new();
    for (file, name, span) in PARTS {
        let robot = robot(file);
        let model = robot
            .parallel_part(name)
            .unwrap_or_else(|| panic!("{file}: no part `{name}`"));
        assert_eq!(span.len(), model.dim(), "{file}");
        let mut data = ParallelData::new(model);
        let mut rng = Rng::new(0x5eed ^ file.len() as u64);
        let (mut part_ok, mut reachable) = (0, 0);
        for _ in 0..SAMPLES {
            let x0: Vec<f64> = model
                .home
                .iter()
                .zip(span)
                .map(|(h, s)| h + s * rng.unit())
                .collect();
            let Ok(q) = compute_igm(model, &mut data, &x0).map(|q| q.as_slice().to_vec()) else {
                continue;
            };
            reachable += 1;
            match dgm(model, &mut data, &q, None) {
                Ok(solution) => {
                    let back = compute_igm(model, &mut data, &solution.x)
                        .map(|b| b.as_slice().to_vec())
                        .unwrap_or_else(|e| panic!("{file}: IGM at the DGM's pose: {e}"));
                    let worst = back
                        .iter()
                        .zip(&q)
                        .map(|(a, b)| wrapped(a - b).abs().min((a - b).abs()))
                        .fold(0.0, f64::max);
                    if worst < 1e-9 {
                        consistent += 1;
                        part_ok += 1;
                    } else {
                        failures.push(format!(
                            "{file} {name}: q = {q:?}: the DGM's pose {:?} gives back {back:?}",
                            solution.x
                        ));
                    }
                }
                // Honest refusals: no assembly near home that Newton reaches, none of the
                // stated working mode found, or a singular one.
                Err(
                    KinematicsError::NoConvergence { .. }
                    | KinematicsError::OtherWorkingMode { .. }
                    | KinematicsError::Singular { .. },
                ) => refused += 1,
                Err(e) => failures.push(format!("{file} {name}: q = {q:?}: {e}")),
            }
        }
        assert!(
            reachable >= SAMPLES / 2 && part_ok >= reachable / 2,
            "{file} {name}: {part_ok} consistent of {reachable} reachable samples"
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    println!("{consistent} consistent, {refused} refused");
    assert!(consistent >= 250, "{consistent} consistent DGMs");
}

/// Actuator positions on a grid over every turn of the planar parts' motors: many have no
/// assembly in the stated working mode (only in another), and the DGM must say so rather than
/// return a pose whose IGM gives other actuator positions.
#[test]
fn actuator_positions_without_an_assembly_of_the_working_mode_are_refused() {
    let (mut consistent, mut refused_other_mode, mut no_assembly) = (0, 0, 0);
    let mut failures = Vec::new();
    for (file, name) in [
        ("robots/five-bar.yaml", "five_bar"),
        ("robots/agebot-2scara.yaml", "scara"),
    ] {
        let robot = robot(file);
        let model = robot.parallel_part(name).unwrap();
        let mut data = ParallelData::new(model);
        let steps = 13;
        let at = |k: i32| -PI + TAU * (f64::from(k) + 0.5) / f64::from(steps);
        for i in 0..steps {
            for j in 0..steps {
                let q = [at(i), at(j)];
                match dgm(model, &mut data, &q, None) {
                    Ok(solution) => {
                        let off = chains_off_working_mode(model, &mut data, &q, &solution.x);
                        if off.is_empty() {
                            consistent += 1;
                        } else {
                            failures.push(format!(
                                "{file}: q = {q:?}: the DGM's pose {:?} has {off:?} off their branch",
                                solution.x
                            ));
                        }
                    }
                    Err(KinematicsError::OtherWorkingMode { chains }) => {
                        assert!(chains.contains('`'), "{chains}");
                        // No mode the search finds is of the stated working mode.
                        let modes = assembly_modes(model, &q).unwrap();
                        assert!(!modes.is_empty(), "{file}: q = {q:?}: no mode at all");
                        for m in &modes {
                            assert!(
                                !chains_off_working_mode(model, &mut data, &q, &m.x).is_empty(),
                                "{file}: q = {q:?}: mode {:?} is of the working mode",
                                m.x
                            );
                        }
                        refused_other_mode += 1;
                    }
                    Err(
                        KinematicsError::NoConvergence { .. } | KinematicsError::Singular { .. },
                    ) => {
                        no_assembly += 1;
                    }
                    Err(e) => failures.push(format!("{file}: q = {q:?}: {e}")),
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    println!(
        "{consistent} consistent, {refused_other_mode} only in another working mode, {no_assembly} without assembly"
    );
    assert!(
        consistent >= 10 && refused_other_mode >= 10,
        "{consistent} consistent, {refused_other_mode} refused"
    );
}
