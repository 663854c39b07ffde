//! The Delta robots (translational platforms, issue 18): oracles that do not share the code
//! under test, on the bundled rotary and linear Deltas and on random variants of both.
//!
//! Besides these, both bundled Deltas are in `parallel_common::ORACLE_MECHANISMS`, so every
//! generic parallel oracle (`parallel_oracles`, `parallel_dynamics`, `parallel_mass_matrix`,
//! `parallel_dgm`) runs on them too.
//!
//! - the closed-form arm IGM (`revolute_distance`): the chain's forward kinematics puts its
//!   flange on the target, the knee and passive branches are the described ones (written out
//!   by hand), and the numeric chain IGM started near it converges to it;
//! - the closed-form DGM (three spheres) against the numeric assembly-mode search: the same
//!   modes, every one;
//! - on random variants (dimensions drawn from the ranges of `RotaryRanges` and
//!   `LinearRanges`, at least 200 each, counted): the IGM's closure, the DGM round trip, the
//!   IIGM against finite differences of the IGM, the statics against finite differences of the
//!   potential energy (virtual work), the inverse dynamics against the power balance with the
//!   kinetic energy from differenced body poses;
//! - the singularities (a stretched arm; rods parallel to the platform plane) are typed errors
//!   with the condition number, never NaN.
//!
//! Default run: a few seconds. The long run (1,000 variants each, and the mode comparison on
//! 200 actuator positions): `cargo test -p agebot-model --test delta -- --ignored`.

mod parallel_common;

use agebot_model::model::{ChainIgm, ParallelModel, Robot};
use agebot_model::runtime::parallel::{
    ParallelData, SINGULAR_CONDITION, assembly_modes, chain_igm, compute_igm, dgm,
    dgm_three_spheres, evaluate, inverse_dynamics,
};
use agebot_model::runtime::{KinematicsError, SerialData, forward_kinematics};
use nalgebra::{DMatrix, DVector, Vector3};
use parallel_common::{
    DELTA, LINEAR_DELTA, Rng, draw, fd_jacobian, igm, kinetic, model, pose, potential,
    relative_error, wrapped,
};
use std::f64::consts::TAU;

/// The rotary Delta's YAML with the given dimensions (m) and masses (kg): the bundled file's
/// structure, written here so that variants need no file.
fn rotary_yaml(base: f64, plate: f64, upper: f64, rod: f64, masses: [f64; 3], home: f64) -> String {
    let [arm, pair, platform] = masses;
    format!(
        "name: delta-variant
parallel:
  - name: delta
    gravity: [0, 0, -9.81]
    platform:
      motion: translational
      home: [0, 0, {home}]
      body: {{mass: {platform}, inertia: [[1e-3, 0, 0], [0, 1e-3, 0], [0, 0, 2e-3]]}}
    chains:
      - name: arm
        repeat: {{count: 3, frames: rotated}}
        base: [{base}, 0, 0]
        rotation: [-90deg, 0, 0]
        attach: [{plate}, 0, 0]
        actuated: [motor]
        joints:
          - {{name: motor, type: revolute, a: {upper}, link: {{mass: {arm}, cg: [{half_upper}, 0, 0], inertia: [[1e-4, 0, 0], [0, {i_upper}, 0], [0, 0, {i_upper}]]}}}}
          - {{name: elbow1, type: revolute, alpha: 90deg}}
          - {{name: elbow2, type: revolute, a: {rod}, link: {{mass: {pair}, cg: [{half_rod}, 0, 0], inertia: [[1e-6, 0, 0], [0, {i_rod}, 0], [0, 0, {i_rod}]]}}}}
        igm: {{method: revolute_distance, branch: positive}}
",
        half_upper = -upper / 2.0,
        half_rod = -rod / 2.0,
        i_upper = arm * upper * upper / 12.0,
        i_rod = pair * rod * rod / 12.0,
    )
}

/// The plate height with every upper arm 40° below horizontal, knee out (by hand: the elbow
/// `base + upper cos 40°` out and `upper sin 40°` down, the rod spanning the rest).
fn rotary_home(base: f64, plate: f64, upper: f64, rod: f64) -> f64 {
    let t = 40f64.to_radians();
    let gap = base + upper * t.cos() - plate;
    -(upper * t.sin() + (rod * rod - gap * gap).sqrt())
}

/// The linear Delta's YAML: rails on a circle of radius `base`, plate points on `plate`, rods
/// `rod` (m), masses of carriage, rod pair and effector (kg); home with the effector 0.1 m up.
fn linear_yaml(base: f64, plate: f64, rod: f64, masses: [f64; 3]) -> String {
    let [carriage, pair, effector] = masses;
    format!(
        "name: linear-delta-variant
parallel:
  - name: delta
    gravity: [0, 0, -9.81]
    platform:
      motion: translational
      home: [0, 0, 0.1]
      body: {{mass: {effector}, inertia: [[1e-4, 0, 0], [0, 1e-4, 0], [0, 0, 1.5e-4]]}}
    chains:
      - name: rail
        repeat: {{count: 3, frames: rotated}}
        base: [{base}, 0, 0]
        attach: [{plate}, 0, 0]
        actuated: [carriage]
        joints:
          - {{name: carriage, type: prismatic, alpha: 90deg, link: {{mass: {carriage}, inertia: [[5e-5, 0, 0], [0, 5e-5, 0], [0, 0, 5e-5]]}}}}
          - {{name: rod1, type: revolute, alpha: 90deg}}
          - {{name: rod2, type: revolute, a: {rod}, link: {{mass: {pair}, cg: [{half_rod}, 0, 0], inertia: [[1e-8, 0, 0], [0, {i_rod}, 0], [0, 0, {i_rod}]]}}}}
        igm: {{method: prismatic_distance, branch: above}}
",
        half_rod = -rod / 2.0,
        i_rod = pair * rod * rod / 12.0,
    )
}

fn part(yaml: &str) -> ParallelModel {
    let robot = Robot::from_str("variant.yaml", yaml).unwrap_or_else(|e| panic!("{e}\n{yaml}"));
    robot.parallel_part("delta").expect("part `delta`").clone()
}

/// The ranges the rotary variants are drawn from (m, kg): base circle, plate circle, upper
/// arm, rod, and the masses of an upper arm, a rod pair and the plate.
struct RotaryRanges;
impl RotaryRanges {
    const BASE: (f64, f64) = (0.10, 0.30);
    const PLATE: (f64, f64) = (0.02, 0.08);
    const UPPER: (f64, f64) = (0.20, 0.50);
    /// The rod over the horizontal gap from elbow to plate point with the arms 40° down.
    const ROD_OVER_GAP: (f64, f64) = (1.2, 3.0);
    const MASS: (f64, f64) = (0.1, 3.0);
}

/// The ranges of the linear variants (m, kg): rail circle, plate circle, rod, masses.
struct LinearRanges;
impl LinearRanges {
    const BASE: (f64, f64) = (0.12, 0.30);
    const PLATE: (f64, f64) = (0.02, 0.06);
    const ROD_OVER_REACH: (f64, f64) = (1.3, 2.5);
    const MASS: (f64, f64) = (0.01, 0.5);
}

fn rotary_variant(rng: &mut Rng) -> ParallelModel {
    let r = RotaryRanges::MASS;
    let (base, plate) = (
        draw(rng, RotaryRanges::BASE),
        draw(rng, RotaryRanges::PLATE),
    );
    let upper = draw(rng, RotaryRanges::UPPER);
    let gap = base + upper * 40f64.to_radians().cos() - plate;
    let rod = gap * draw(rng, RotaryRanges::ROD_OVER_GAP);
    part(&rotary_yaml(
        base,
        plate,
        upper,
        rod,
        [draw(rng, r), draw(rng, r), draw(rng, r)],
        rotary_home(base, plate, upper, rod),
    ))
}

fn linear_variant(rng: &mut Rng) -> ParallelModel {
    let base = draw(rng, LinearRanges::BASE);
    let plate = draw(rng, LinearRanges::PLATE);
    let rod = (base - plate) * draw(rng, LinearRanges::ROD_OVER_REACH);
    let m = LinearRanges::MASS;
    part(&linear_yaml(
        base,
        plate,
        rod,
        [draw(rng, m), draw(rng, m), draw(rng, m)],
    ))
}

/// A pose about home: `home + scale * u` with u in [-1, 1]^3 (scale: 10 % of the rod across,
/// 5 % along z).
fn pose_near_home(model: &ParallelModel, rng: &mut Rng) -> Vec<f64> {
    let rod = model.chains[0].serial.joints[2].dh.a;
    let u = rng.units(3);
    vec![
        model.home[0] + 0.1 * rod * u[0],
        model.home[1] + 0.1 * rod * u[1],
        model.home[2] + 0.05 * rod * u[2],
    ]
}

/// Every chain's flange (forward kinematics of the IGM's joint coordinates, moved to F_b) minus
/// its platform point `O_e + D_i^e` written out: the largest distance (m).
fn closure_error(model: &ParallelModel, data: &mut ParallelData<f64>, x: &[f64]) -> f64 {
    compute_igm(model, data, x).unwrap_or_else(|e| panic!("IGM at {x:?}: {e}"));
    let o = Vector3::new(x[0], x[1], x[2]);
    model
        .chains
        .iter()
        .enumerate()
        .map(|(i, chain)| {
            let mut serial = SerialData::new(&chain.serial);
            let flange = forward_kinematics(&chain.serial, &mut serial, data.chain_q(i)).pos;
            let d = chain.base.pos + chain.base.rot * flange;
            (d - (o + chain.attach)).norm()
        })
        .fold(0.0, f64::max)
}

/// The oracles on one mechanism at one pose (the errors, each relative): IIGM velocities vs
/// differences of the IGM, statics vs the energy gradient, the power balance on a motion
/// through `x`, and the DGM round trip (both DGMs). Returns the worst of each.
fn oracles(model: &ParallelModel, x: &[f64], rng: &mut Rng) -> [f64; 4] {
    let mut data = ParallelData::new(model);
    let xd = rng.units(3);
    let xdd = rng.units(3);
    let e = evaluate(model, &mut data, x, &xd, &xdd).unwrap_or_else(|e| panic!("{x:?}: {e}"));
    // IIGM: qd = dq/dX xd by central differences of the IGM.
    let dq_dx = fd_jacobian(x, 1e-6, |x| igm(model, &mut data, x));
    let velocity = relative_error(
        &DVector::from_vec(e.qd.clone()),
        &(&dq_dx * DVector::from_row_slice(&xd)),
        1e-9,
    );
    // Statics by virtual work: tau = (dq/dX)^-T dV/dX.
    let dv = fd_jacobian(x, 1e-5, |x| {
        DVector::from_element(1, potential(model, &mut data, x))
    });
    let expected = dq_dx
        .transpose()
        .lu()
        .solve(&dv.transpose().column(0).into_owned())
        .expect("dq/dX regular");
    let statics = relative_error(&DVector::from_vec(e.gravity.clone()), &expected, 1e-9);
    // Power balance along x(t) = x + t xd + t² / 2 xdd at t = 0.
    let at = |t: f64| -> (Vec<f64>, Vec<f64>) {
        (
            (0..3)
                .map(|k| x[k] + t * xd[k] + 0.5 * t * t * xdd[k])
                .collect(),
            (0..3).map(|k| xd[k] + t * xdd[k]).collect(),
        )
    };
    let tau = DVector::from_vec(
        inverse_dynamics(model, &mut data, x, &xd, &xdd).unwrap_or_else(|e| panic!("{e}")),
    );
    let qd = &dq_dx * DVector::from_row_slice(&xd);
    // The five-point stencil (error O(d⁴)): the small variants turn fast.
    let d = 2e-4;
    let mut energy = |t: f64| {
        let (x, xd) = at(t);
        kinetic(model, &mut data, &x, &xd) + potential(model, &mut data, &x)
    };
    let de = (energy(-2.0 * d) - 8.0 * energy(-d) + 8.0 * energy(d) - energy(2.0 * d)) / (12.0 * d);
    let scale = tau.iter().zip(&qd).map(|(a, v)| (a * v).abs()).sum::<f64>();
    let power = (tau.dot(&qd) - de).abs() / scale.max(1e-9);
    // DGM round trip: the closed form has x among its modes, the numeric DGM from a seed 1 %
    // of the rod away returns it.
    let q = DVector::from_vec(e.q.clone());
    let closed = dgm_three_spheres(model, &mut data, q.as_slice()).expect("closed-form DGM");
    let closed_error = closed
        .iter()
        .map(|m| (0..3).map(|k| (m.x[k] - x[k]).abs()).fold(0.0, f64::max))
        .fold(f64::INFINITY, f64::min);
    let rod = model.chains[0].serial.joints[2].dh.a.abs();
    let seed: Vec<f64> = x.iter().map(|v| v + 0.01 * rod).collect();
    let numeric = dgm(model, &mut data, q.as_slice(), Some(&seed)).expect("numeric DGM");
    let numeric_error = (0..3)
        .map(|k| (numeric.x[k] - x[k]).abs())
        .fold(0.0, f64::max);
    [velocity, statics, power, closed_error.max(numeric_error)]
}

/// Runs the oracles on `cases` variants from `make`, skipping (and counting) poses outside the
/// reach or near a singularity; asserts at least `min` were checked.
fn variants(label: &str, cases: usize, min: usize, seed: u64, make: fn(&mut Rng) -> ParallelModel) {
    let mut rng = Rng::new(seed);
    let (mut checked, mut skipped) = (0, 0);
    let mut worst = [0.0f64; 4];
    for _ in 0..cases {
        let model = make(&mut rng);
        let x = pose_near_home(&model, &mut rng);
        let mut data = ParallelData::new(&model);
        // A pose the arms cannot reach, or a near-singular one, has no oracle to meet.
        match evaluate(&model, &mut data, &x, &[0.0; 3], &[0.0; 3]) {
            Ok(e) if e.jacobian_inverse.iter().flatten().all(|v| v.is_finite()) => {}
            _ => {
                skipped += 1;
                continue;
            }
        }
        let closure = closure_error(&model, &mut data, &x);
        assert!(closure < 1e-12, "{label}: closure {closure:e} at {x:?}");
        let errors = oracles(&model, &x, &mut rng);
        for (w, e) in worst.iter_mut().zip(errors) {
            *w = w.max(e);
        }
        checked += 1;
    }
    println!(
        "{label}: {checked} variants checked, {skipped} skipped; worst relative errors: qd {:.1e}, statics {:.1e}, power {:.1e}; DGM round trip {:.1e} m",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(
        checked >= min,
        "{label}: only {checked} of {cases} variants checked"
    );
    assert!(worst[0] < 1e-6, "{label}: IIGM vs dq/dX: {:e}", worst[0]);
    assert!(worst[1] < 1e-6, "{label}: statics vs dV/dq: {:e}", worst[1]);
    assert!(worst[2] < 1e-6, "{label}: power balance: {:e}", worst[2]);
    assert!(worst[3] < 1e-9, "{label}: DGM round trip: {:e} m", worst[3]);
}

#[test]
fn random_rotary_deltas_meet_every_oracle() {
    variants(
        "rotary Delta variants",
        220,
        200,
        0xDE17_A001,
        rotary_variant,
    );
}

#[test]
fn random_linear_deltas_meet_every_oracle() {
    variants(
        "linear Delta variants",
        220,
        200,
        0xDE17_A002,
        linear_variant,
    );
}

#[test]
#[ignore = "long run: cargo test -p agebot-model --test delta -- --ignored"]
fn random_deltas_meet_every_oracle_long() {
    variants(
        "rotary Delta variants",
        1000,
        900,
        0xDE17_B001,
        rotary_variant,
    );
    variants(
        "linear Delta variants",
        1000,
        900,
        0xDE17_B002,
        linear_variant,
    );
}

/// The closed-form arm IGM by hand: its flange is on the target (the chain's forward
/// kinematics), the elbow E is knee out (`(E x w) . z_i0 >= 0` with w the target from the
/// motor axis, `positive`), the passive branch has `cos(elbow2) >= 0`, and the numeric chain
/// IGM seeded 0.05 rad away from it converges to the same joint coordinates.
#[test]
fn arm_igm_is_the_described_branch_and_the_numeric_solution() {
    let model = model(&DELTA);
    let mut data = ParallelData::new(&model);
    let mut rng = Rng::new(0xA5);
    let mut worst = 0.0f64;
    let mut checked = 0;
    for _ in 0..200 {
        let x = pose(&DELTA, &model, &rng.units(3));
        compute_igm(&model, &mut data, &x).expect("in the oracle box");
        for (i, chain) in model.chains.iter().enumerate() {
            let q = data.chain_q(i).to_vec();
            let o = Vector3::new(x[0], x[1], x[2]);
            let target = chain.base.rot.transpose() * (o + chain.attach - chain.base.pos);
            let (a1, t1) = (chain.serial.joints[0].dh.a, q[0]);
            let elbow = Vector3::new(a1 * t1.cos(), a1 * t1.sin(), 0.0);
            assert!(
                elbow.cross(&target).z >= 0.0,
                "{}: knee in at {x:?}",
                chain.name
            );
            assert!(q[2].cos() >= 0.0, "{}: passive branch", chain.name);
            let seed: Vec<f64> = q.iter().map(|v| v + 0.05).collect();
            let numeric = chain_igm(
                chain,
                &ChainIgm::Numeric { seed },
                &mut SerialData::new(&chain.serial),
                &target,
            )
            .expect("numeric chain IGM");
            for (a, b) in q.iter().zip(&numeric) {
                worst = worst.max(wrapped(a - b).abs());
            }
            checked += 1;
        }
    }
    println!("closed-form vs numeric arm IGM: {checked} chains, worst {worst:.1e} rad");
    assert_eq!(checked, 600);
    assert!(worst < 1e-9, "{worst:e}");
}

/// The closed-form DGM finds the same assembly modes as the numeric search (multi-start
/// Newton), every one, for the actuator positions of random poses.
fn modes_agree(cases: usize) {
    for m in [&DELTA, &LINEAR_DELTA] {
        let model = model(m);
        let mut data = ParallelData::new(&model);
        let mut rng = Rng::new(0xD6);
        let mut modes_seen = 0;
        for _ in 0..cases {
            let x = pose(m, &model, &rng.units(3));
            let q = igm(&model, &mut data, &x);
            let closed = dgm_three_spheres(&model, &mut data, q.as_slice()).expect("closed form");
            let numeric = assembly_modes(&model, q.as_slice()).expect("valid q");
            assert_eq!(
                closed.len(),
                numeric.len(),
                "{}: q = {q:?}: closed {closed:?} vs numeric {numeric:?}",
                m.label
            );
            for (a, b) in closed.iter().zip(&numeric) {
                let d = (0..3).map(|k| (a.x[k] - b.x[k]).abs()).fold(0.0, f64::max);
                assert!(d < 1e-9, "{}: {:?} vs {:?}", m.label, a.x, b.x);
                // The closed form's passive coordinates close every loop (forward kinematics).
                let o = Vector3::new(a.x[0], a.x[1], a.x[2]);
                for (i, chain) in model.chains.iter().enumerate() {
                    let joints: Vec<f64> =
                        std::iter::once(q[i]).chain(a.passive[i].clone()).collect();
                    let mut serial = SerialData::new(&chain.serial);
                    let flange = forward_kinematics(&chain.serial, &mut serial, &joints).pos;
                    let gap = (chain.base.pos + chain.base.rot * flange - o - chain.attach).norm();
                    assert!(gap < 1e-12, "{}: loop {i} open by {gap:e} m", m.label);
                }
            }
            modes_seen += closed.len();
        }
        println!(
            "{}: {cases} actuator positions, {modes_seen} modes, closed form = numeric",
            m.label
        );
        // The two mirror-image modes of a Delta exist for every regular q here.
        assert_eq!(modes_seen, 2 * cases, "{}", m.label);
    }
}

#[test]
fn closed_form_dgm_finds_every_numeric_assembly_mode() {
    modes_agree(12);
}

#[test]
#[ignore = "long run: cargo test -p agebot-model --test delta -- --ignored"]
fn closed_form_dgm_finds_every_numeric_assembly_mode_long() {
    modes_agree(200);
}

/// A stretched arm (the rod in line with the upper arm, the target on the boundary of the
/// reach): a chain singularity with its condition number, never NaN; a hair beyond, out of
/// reach by that much.
#[test]
fn stretched_arm_is_a_chain_singularity() {
    let model = model(&DELTA);
    let mut data = ParallelData::new(&model);
    let chain = &model.chains[0];
    let (l1, l2) = (chain.serial.joints[0].dh.a, chain.serial.joints[2].dh.a);
    // Arm 1 in the x-z plane of F_b, 100° below horizontal (pointing down, 0.20 m inwards
    // over its length), the rod in line with it: arms 2 and 3 still reach the plate there.
    let t = (-0.2 / (l1 + l2)).acos();
    let reach = |s: f64| {
        let d = chain.base.pos + s * (l1 + l2) * Vector3::new(t.cos(), 0.0, -t.sin());
        (d - chain.attach).as_slice().to_vec()
    };
    match evaluate(&model, &mut data, &reach(1.0), &[0.0; 3], &[0.0; 3]) {
        Err(KinematicsError::ChainSingular { chain, condition }) => {
            assert_eq!(chain, "arm1");
            assert!(condition > SINGULAR_CONDITION, "{condition:e}");
        }
        other => panic!("stretched arm: {other:?}"),
    }
    match evaluate(&model, &mut data, &reach(1.001), &[0.0; 3], &[0.0; 3]) {
        Err(KinematicsError::ChainUnreachable { chain, margin, .. }) => {
            assert_eq!(chain, "arm1");
            assert!((margin - 0.001 * (l1 + l2)).abs() < 1e-6, "{margin}");
        }
        other => panic!("beyond the reach: {other:?}"),
    }
}

/// Rods parallel to the platform plane: with rods of 0.40 m on the bundled geometry and every
/// upper arm at `acos(0.40 / 0.35 - 0.15 / 0.35)` below horizontal, the plate at the elbows'
/// height has all three rods horizontal and radial: `(J_e^b)^-1` (rows along the rods) loses
/// rank. A parallel singularity with its condition number, never NaN; the chains stay regular.
#[test]
fn horizontal_rods_are_a_platform_singularity() {
    let t = ((0.40 - 0.20 + 0.05) / 0.35f64).acos();
    let x = [0.0, 0.0, -0.35 * t.sin()];
    let model = part(&rotary_yaml(
        0.20,
        0.05,
        0.35,
        0.40,
        [1.2, 0.3, 1.6],
        x[2] - 0.05,
    ));
    let mut data = ParallelData::new(&model);
    match evaluate(&model, &mut data, &x, &[0.0; 3], &[0.0; 3]) {
        Err(KinematicsError::Singular { condition }) => {
            assert!(condition > SINGULAR_CONDITION, "{condition:e}");
        }
        other => panic!("horizontal rods: {other:?}"),
    }
    // 1 mm below, regular but ill-conditioned: finite numbers.
    let e = evaluate(
        &model,
        &mut data,
        &[0.0, 0.0, x[2] - 1e-3],
        &[0.0; 3],
        &[0.0; 3],
    )
    .expect("1 mm from the singularity");
    assert!(e.gravity.iter().all(|v| v.is_finite()));
    let j = DMatrix::from_fn(3, 3, |r, c| e.jacobian_inverse[r][c]);
    let s = j.singular_values();
    println!(
        "1 mm from horizontal rods: cond (J_e^b)^-1 = {:.1e}",
        s.max() / s.min()
    );
    assert!(s.max() / s.min() > 50.0);
}

/// The bundled Delta's working cylinder (1130 mm across, 250 mm high, z from -0.60 to -0.85 m,
/// robots/delta.yaml) is reachable knee out and regular everywhere on a grid of its surface
/// and axis.
#[test]
fn bundled_delta_reaches_its_working_cylinder() {
    let model = model(&DELTA);
    let mut data = ParallelData::new(&model);
    let mut checked = 0;
    for k in 0..=5 {
        let z = -0.60 - 0.05 * f64::from(k);
        for (r, n) in [(0.0, 1), (0.2825, 12), (0.565, 24)] {
            for a in 0..n {
                let phi = TAU * f64::from(a) / f64::from(n);
                let x = [r * phi.cos(), r * phi.sin(), z];
                let e = evaluate(&model, &mut data, &x, &[0.0; 3], &[0.0; 3])
                    .unwrap_or_else(|e| panic!("{x:?}: {e}"));
                assert!(e.gravity.iter().all(|v| v.is_finite()));
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 6 * 37);
}

/// A stated constant orientation: the bundled Delta's plate turned by 30° about z
/// (`rotation: [0, 0, 30deg]`) with its points turned back (`twist: -30deg`) is the same robot
/// (its inertia is symmetric about z), so every output equals the bundled one's at random
/// poses; the plate points' positions, and so the rotation's use, are checked by hand.
#[test]
fn a_constant_platform_rotation_is_applied() {
    let text = std::fs::read_to_string(parallel_common::workspace_path("robots/delta.yaml"))
        .expect("robots/delta.yaml");
    let turned = text
        .replace(
            "      motion: translational\n",
            "      motion: translational\n      rotation: [0, 0, 30deg]\n",
        )
        .replace(
            "        attach: [0.05, 0, 0]\n",
            "        attach: [0.05, 0, 0]\n        twist: -30deg\n",
        );
    assert_ne!(turned, text);
    let (plain, turned) = (model(&DELTA), part(&turned));
    let mut rng = Rng::new(0x30);
    let (mut a, mut b) = (ParallelData::new(&plain), ParallelData::new(&turned));
    let mut worst = 0.0f64;
    for _ in 0..50 {
        let x = pose(&DELTA, &plain, &rng.units(3));
        let (xd, xdd) = (rng.units(3), rng.units(3));
        let p = evaluate(&plain, &mut a, &x, &xd, &xdd).expect("plain");
        let t = evaluate(&turned, &mut b, &x, &xd, &xdd).expect("turned");
        for (u, v) in [
            (&p.q, &t.q),
            (&p.qdd, &t.qdd),
            (&p.gravity, &t.gravity),
            (&p.inverse_dynamics, &t.inverse_dynamics),
        ] {
            for (u, v) in u.iter().zip(v) {
                worst = worst.max((u - v).abs() / u.abs().max(1.0));
            }
        }
    }
    assert!(worst < 1e-12, "{worst:e}");
    // The plate point of chain 1 by hand: Rz(30°) (Rz(-30°) (0.05, 0, 0)) = (0.05, 0, 0).
    let d = turned.chains[0].attach;
    let r = match &turned.motion {
        agebot_model::model::PlatformMotion::Translational { rotation } => *rotation,
        other => panic!("{other:?}"),
    };
    assert!(((r * d) - Vector3::new(0.05, 0.0, 0.0)).norm() < 1e-15);
    assert!((d - Vector3::new(0.05, 0.0, 0.0)).norm() > 0.01);
}
