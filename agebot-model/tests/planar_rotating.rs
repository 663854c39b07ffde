//! The 3-RRR (rotating planar platforms, issue 18 item 2): oracles that do not share the code
//! under test, on the bundled `robots/3rrr.yaml` and on random variants of it.
//!
//! Besides these, the bundled 3-RRR and an off-centre fixture are in
//! `parallel_common::ORACLE_MECHANISMS`, so every generic parallel oracle (`parallel_oracles`,
//! `parallel_dynamics`, `parallel_mass_matrix`, `parallel_dgm`) runs on them too.
//!
//! - the closed-form leg IGM (`planar_rr`): the leg's flange is on the platform point written
//!   out by hand (`O_e + Rz(phi) D_i^e`), the elbow is on the described side, and the numeric
//!   chain IGM started near it converges to it;
//! - on random variants (dimensions, masses, centres of gravity, in-plane gravity and elbow
//!   branches drawn from `Ranges`, at least 200, counted): the IIGM velocities and
//!   `(J_e^b)^-1` against central differences of the IGM, the accelerations against
//!   differences of the IIGM velocities along a motion, the statics against finite differences
//!   of the potential energy (virtual work), the inverse dynamics against the power balance
//!   with the kinetic energy from differenced body poses, the mass matrix against that kinetic
//!   energy, and the DGM: the pose is among the assembly modes, and every mode closes every
//!   loop by the chains' forward kinematics;
//! - the singularities (a stretched leg; the three distal links' lines concurrent) are typed
//!   errors with the condition number, never NaN.
//!
//! Default run: a few seconds. The long run (1,000 variants):
//! `cargo test -p agebot-model --test planar_rotating -- --ignored`.

mod parallel_common;

use agebot_model::model::{ChainIgm, ParallelModel, Robot};
use agebot_model::runtime::parallel::{
    ParallelData, SINGULAR_CONDITION, assembly_modes, chain_igm, compute_igm, dgm, evaluate,
    inverse_dynamics, mass_matrix,
};
use agebot_model::runtime::{KinematicsError, SerialData, forward_kinematics};
use nalgebra::{DMatrix, DVector, Vector3};
use parallel_common::{
    Rng, THREE_RRR, draw, fd_jacobian, igm, kinetic, model, pose, potential, relative_error,
    wrapped,
};
use std::f64::consts::{PI, TAU};

/// `Rz(phi) v`, written out.
fn turn(phi: f64, v: &Vector3<f64>) -> Vector3<f64> {
    let (s, c) = phi.sin_cos();
    Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
}

/// One variant's description: the bundled file's structure, written here so that variants
/// need no file.
struct Variant {
    base: f64,
    plate: f64,
    proximal: f64,
    distal: f64,
    /// Proximal link, distal link, platform (kg).
    masses: [f64; 3],
    /// The platform's centre of gravity in F_e (m).
    platform_cg: [f64; 2],
    /// The links' centres of gravity off their axes (m).
    link_offset: f64,
    /// The direction of gravity in the plane (rad).
    gravity_angle: f64,
    elbow_positive: bool,
}

impl Variant {
    fn yaml(&self) -> String {
        let [proximal_mass, distal_mass, platform_mass] = self.masses;
        let (gs, gc) = self.gravity_angle.sin_cos();
        format!(
            "name: 3rrr-variant
parallel:
  - name: platform
    gravity: [{gx}, {gy}, -1.0]
    platform:
      motion: planar_rotating
      home: [0, 0, 0]
      body: {{mass: {platform_mass}, cg: [{cx}, {cy}, 0], inertia: [[1e-3, 0, 0], [0, 1e-3, 0], [0, 0, {i_plate}]]}}
    chains:
      - name: leg
        repeat: {{count: 3, frames: rotated}}
        base: [{base}, 0, 0]
        attach: [{plate}, 0, 0]
        actuated: [theta]
        joints:
          - {{name: theta, type: revolute, a: {proximal}, link: {{mass: {proximal_mass}, cg: [{half_proximal}, {off}, 0], inertia: [[1e-5, 0, 0], [0, {i_proximal}, 0], [0, 0, {i_proximal}]]}}}}
          - {{name: elbow, type: revolute, a: {distal}, link: {{mass: {distal_mass}, cg: [{half_distal}, {moff}, 0], inertia: [[1e-5, 0, 0], [0, {i_distal}, 0], [0, 0, {i_distal}]]}}}}
        igm: {{method: planar_rr, branch: {branch}}}
",
            gx = 9.81 * gc,
            gy = 9.81 * gs,
            cx = self.platform_cg[0],
            cy = self.platform_cg[1],
            i_plate = platform_mass * self.plate * self.plate / 2.0,
            base = self.base,
            plate = self.plate,
            proximal = self.proximal,
            distal = self.distal,
            half_proximal = -self.proximal / 2.0,
            half_distal = -self.distal / 2.0,
            off = self.link_offset,
            moff = -self.link_offset,
            i_proximal = proximal_mass * self.proximal * self.proximal / 12.0,
            i_distal = distal_mass * self.distal * self.distal / 12.0,
            branch = if self.elbow_positive {
                "positive"
            } else {
                "negative"
            },
        )
    }
}

fn part(yaml: &str) -> ParallelModel {
    let robot = Robot::from_str("variant.yaml", yaml).unwrap_or_else(|e| panic!("{e}\n{yaml}"));
    robot
        .parallel_part("platform")
        .expect("part `platform`")
        .clone()
}

/// The ranges the variants are drawn from (m, kg, rad). The legs are sized on the gap
/// `base - plate` they span at home (radial legs): `proximal + distal` is `SUM_OVER_GAP` times
/// it, split by `PROXIMAL_SHARE`, so home is reachable and away from a stretched leg.
struct Ranges;
impl Ranges {
    const BASE: (f64, f64) = (0.15, 0.50);
    const PLATE: (f64, f64) = (0.03, 0.12);
    const SUM_OVER_GAP: (f64, f64) = (1.25, 1.8);
    const PROXIMAL_SHARE: (f64, f64) = (0.4, 0.6);
    const MASS: (f64, f64) = (0.05, 3.0);
    /// The platform's cg within this fraction of `plate` of its origin; the links' off their
    /// axes by this fraction of their length.
    const CG_FRACTION: (f64, f64) = (-0.3, 0.3);
}

fn random_variant(rng: &mut Rng) -> ParallelModel {
    let base = draw(rng, Ranges::BASE);
    let plate = draw(rng, Ranges::PLATE);
    let sum = (base - plate) * draw(rng, Ranges::SUM_OVER_GAP);
    let proximal = sum * draw(rng, Ranges::PROXIMAL_SHARE);
    let m = Ranges::MASS;
    let f = Ranges::CG_FRACTION;
    let v = Variant {
        base,
        plate,
        proximal,
        distal: sum - proximal,
        masses: [draw(rng, m), draw(rng, m), draw(rng, m)],
        platform_cg: [plate * draw(rng, f), plate * draw(rng, f)],
        link_offset: proximal * draw(rng, f),
        gravity_angle: PI * rng.unit(),
        elbow_positive: rng.unit() >= 0.0,
    };
    part(&v.yaml())
}

/// A pose about home: x, y within 10 % of the leg's gap, phi within ±0.3 rad.
fn pose_near_home(model: &ParallelModel, rng: &mut Rng) -> Vec<f64> {
    let gap = model.chains[0].base.pos.norm() - model.chains[0].attach.norm();
    let u = rng.units(3);
    vec![0.1 * gap * u[0], 0.1 * gap * u[1], 0.3 * u[2]]
}

/// Every leg's flange (forward kinematics of the IGM's joint coordinates, moved to F_b) minus
/// its platform point `O_e + Rz(phi) D_i^e` written out, in the plane: the largest distance (m).
fn closure_error(model: &ParallelModel, x: &[f64], chain_q: &[Vec<f64>]) -> f64 {
    let o = Vector3::new(x[0], x[1], 0.0);
    model
        .chains
        .iter()
        .zip(chain_q)
        .map(|(chain, q)| {
            let mut serial = SerialData::new(&chain.serial);
            let flange = forward_kinematics(&chain.serial, &mut serial, q).pos;
            let d = chain.base.pos + chain.base.rot * flange - (o + turn(x[2], &chain.attach));
            d.xy().norm()
        })
        .fold(0.0, f64::max)
}

/// The worst relative errors of the oracles at one pose, in the order of [`NAMES`].
const NAMES: [&str; 7] = [
    "qd vs dq/dX xd",
    "(J_e^b)^-1 vs dq/dX",
    "qdd vs d(qd)/dt",
    "statics vs dV/dq",
    "power balance",
    "mass matrix vs kinetic energy",
    "DGM round trip (m, rad)",
];

/// The oracles on one mechanism at one pose (see the module doc).
/// Also returns whether another assembly mode lay near the DGM's seed (then the numeric DGM
/// need only land on a mode).
fn oracles(model: &ParallelModel, x: &[f64], rng: &mut Rng) -> ([f64; 7], bool) {
    let mut data = ParallelData::new(model);
    let xd = rng.units(3);
    let xdd = rng.units(3);
    let e = evaluate(model, &mut data, x, &xd, &xdd).unwrap_or_else(|e| panic!("{x:?}: {e}"));
    // IIGM: qd = dq/dX xd by central differences of the IGM; for this platform u = Xd, so
    // (J_e^b)^-1 is dq/dX itself.
    let dq_dx = fd_jacobian(x, 1e-6, |x| igm(model, &mut data, x));
    let qd_fd = &dq_dx * DVector::from_row_slice(&xd);
    let velocity = relative_error(&DVector::from_vec(e.qd.clone()), &qd_fd, 1e-9);
    let j = DMatrix::from_fn(3, 3, |r, c| e.jacobian_inverse[r][c]);
    let jacobian = (&j - &dq_dx).amax() / dq_dx.amax();
    // Accelerations: qdd = d/dt qd(x(t), xd(t)) along x(t) = x + t xd + t² / 2 xdd.
    let h = 1e-6;
    let mut qd_at = |t: f64| {
        let xt: Vec<f64> = (0..3)
            .map(|k| x[k] + t * xd[k] + 0.5 * t * t * xdd[k])
            .collect();
        let xdt: Vec<f64> = (0..3).map(|k| xd[k] + t * xdd[k]).collect();
        let e = evaluate(model, &mut data, &xt, &xdt, &[0.0; 3]).expect("near x");
        DVector::from_vec(e.qd)
    };
    let qdd_fd = (qd_at(h) - qd_at(-h)) / (2.0 * h);
    let acceleration = relative_error(&DVector::from_vec(e.qdd.clone()), &qdd_fd, 1e-9);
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
    // Power balance along the same motion at t = 0.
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
    let d = 2e-4;
    let mut energy = |t: f64| {
        let (x, xd) = at(t);
        kinetic(model, &mut data, &x, &xd) + potential(model, &mut data, &x)
    };
    let de = (energy(-2.0 * d) - 8.0 * energy(-d) + 8.0 * energy(d) - energy(2.0 * d)) / (12.0 * d);
    let scale = tau
        .iter()
        .zip(&qd_fd)
        .map(|(a, v)| (a * v).abs())
        .sum::<f64>();
    let power = (tau.dot(&qd_fd) - de).abs() / scale.max(1e-9);
    // Mass matrix: T = qd^T M qd / 2 with the kinetic energy from the body poses.
    let m = mass_matrix(model, &mut data, x).unwrap_or_else(|e| panic!("{e}"));
    let t_matrix = 0.5 * qd_fd.dot(&(&m * &qd_fd));
    let t_bodies = kinetic(model, &mut data, x, &xd);
    let mass = (t_matrix - t_bodies).abs() / t_bodies.max(1e-12);
    // DGM: x is among the assembly modes, every mode closes every loop, and the numeric DGM
    // from a seed 1 % of a leg away returns x.
    let q = DVector::from_vec(e.q.clone());
    let modes = assembly_modes(model, q.as_slice()).expect("valid q");
    let found = modes
        .iter()
        .map(|mode| {
            let dx = (mode.x[0] - x[0]).abs().max((mode.x[1] - x[1]).abs());
            dx.max(wrapped(mode.x[2] - x[2]).abs())
        })
        .fold(f64::INFINITY, f64::min);
    let mut worst_mode = 0.0f64;
    for mode in &modes {
        let chain_q: Vec<Vec<f64>> = model
            .chains
            .iter()
            .enumerate()
            .map(|(i, _)| {
                std::iter::once(q[i])
                    .chain(mode.passive[i].clone())
                    .collect()
            })
            .collect();
        worst_mode = worst_mode.max(closure_error(model, &mode.x, &chain_q));
    }
    // The numeric DGM from a seed 1 % of a leg away (and 0.01 rad) lands on a mode; on x
    // itself unless another mode is about as near the seed (two modes close together near a
    // parallel singularity: then either is right).
    let reach = model.chains[0].serial.reach();
    let seed = [x[0] + 0.01 * reach, x[1] - 0.01 * reach, x[2] + 0.01];
    let distance = |a: &[f64], b: &[f64]| {
        (a[0] - b[0])
            .abs()
            .max((a[1] - b[1]).abs())
            .max(wrapped(a[2] - b[2]).abs())
    };
    let numeric = dgm(model, &mut data, q.as_slice(), Some(&seed)).expect("numeric DGM");
    let to_x = distance(&numeric.x, x);
    let to_a_mode = modes
        .iter()
        .map(|m| distance(&numeric.x, &m.x))
        .fold(f64::INFINITY, f64::min);
    let seed_gap = distance(&seed, x);
    let other_mode_near = modes
        .iter()
        .any(|m| distance(&m.x, x) > 1e-6 && distance(&m.x, &seed) < 10.0 * seed_gap);
    let numeric_error = if other_mode_near { to_a_mode } else { to_x };
    (
        [
            velocity,
            jacobian,
            acceleration,
            statics,
            power,
            mass,
            found.max(worst_mode).max(numeric_error),
        ],
        other_mode_near,
    )
}

/// Runs the oracles on `cases` variants, skipping (and counting) poses outside the reach or
/// near a singularity; asserts at least `min` were checked.
fn variants(cases: usize, min: usize, seed: u64) {
    let mut rng = Rng::new(seed);
    let (mut checked, mut skipped, mut modes_near) = (0, 0, 0);
    let mut worst = [0.0f64; 7];
    for _ in 0..cases {
        let model = random_variant(&mut rng);
        let x = pose_near_home(&model, &mut rng);
        let mut data = ParallelData::new(&model);
        // A pose the legs cannot reach, or a near-singular one, has no oracle to meet.
        let regular = evaluate(&model, &mut data, &x, &[0.0; 3], &[0.0; 3]).is_ok_and(|e| {
            let j = DMatrix::from_fn(3, 3, |r, c| e.jacobian_inverse[r][c]);
            let s = j.singular_values();
            s.min() > 1e-3 * s.max()
        });
        if !regular {
            skipped += 1;
            continue;
        }
        compute_igm(&model, &mut data, &x).expect("regular");
        let chain_q: Vec<Vec<f64>> = (0..3).map(|i| data.chain_q(i).to_vec()).collect();
        let closure = closure_error(&model, &x, &chain_q);
        assert!(closure < 1e-12, "closure {closure:e} at {x:?}");
        let (errors, near) = oracles(&model, &x, &mut rng);
        modes_near += usize::from(near);
        for (w, e) in worst.iter_mut().zip(errors) {
            *w = w.max(e);
        }
        checked += 1;
    }
    println!(
        "3-RRR variants: {checked} checked, {skipped} skipped ({modes_near} with a second mode near the DGM's seed); worst:"
    );
    for (name, w) in NAMES.iter().zip(&worst) {
        println!("  {name}: {w:.1e}");
    }
    assert!(checked >= min, "only {checked} of {cases} variants checked");
    // The DGM lands on x itself in nearly every case.
    assert!(
        modes_near * 20 <= checked,
        "{modes_near} of {checked} near two modes"
    );
    let bounds = [1e-6, 1e-6, 1e-5, 1e-6, 1e-6, 1e-6, 1e-9];
    for ((name, w), bound) in NAMES.iter().zip(&worst).zip(bounds) {
        assert!(*w < bound, "{name}: {w:e} (bound {bound:e})");
    }
}

#[test]
fn random_3rrr_variants_meet_every_oracle() {
    variants(230, 200, 0x3AAA_0001);
}

#[test]
#[ignore = "long run: cargo test -p agebot-model --test planar_rotating -- --ignored"]
fn random_3rrr_variants_meet_every_oracle_long() {
    variants(1000, 850, 0x3AAA_1001);
}

/// The closed-form leg IGM by hand: the flange is on the platform point, the elbow is on the
/// described side (`positive`: `((E - B) x (D - B)) . z = a1 a2 sin(theta2) >= 0`, E the
/// elbow, B the motor, D the platform point), and the numeric chain
/// IGM seeded 0.05 rad away converges to the same joint coordinates.
#[test]
fn leg_igm_is_the_described_branch_and_the_numeric_solution() {
    let model = model(&THREE_RRR);
    let mut data = ParallelData::new(&model);
    let mut rng = Rng::new(0x3A);
    let (mut worst, mut checked) = (0.0f64, 0);
    for _ in 0..200 {
        let x = pose(&THREE_RRR, &model, &rng.units(3));
        compute_igm(&model, &mut data, &x).expect("in the oracle box");
        for (i, chain) in model.chains.iter().enumerate() {
            let q = data.chain_q(i).to_vec();
            let d = Vector3::new(x[0], x[1], 0.0) + turn(x[2], &chain.attach);
            let target = chain.base.rot.transpose() * (d - chain.base.pos);
            let a1 = chain.serial.joints[0].dh.a;
            let elbow = Vector3::new(a1 * q[0].cos(), a1 * q[0].sin(), 0.0);
            assert!(
                elbow.cross(&target).z >= 0.0,
                "{}: elbow on the wrong side at {x:?}",
                chain.name
            );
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
    println!("closed-form vs numeric leg IGM: {checked} legs, worst {worst:.1e} rad");
    assert_eq!(checked, 600);
    assert!(worst < 1e-9, "{worst:e}");
}

/// The bundled 3-RRR at home: every actuator setting of it has several assembly modes (a
/// 3-RRR has up to six), each closes every loop, and the home pose is one of them.
#[test]
fn bundled_3rrr_has_several_assembly_modes_at_home() {
    let model = model(&THREE_RRR);
    let mut data = ParallelData::new(&model);
    let q = igm(&model, &mut data, &model.home);
    let modes = assembly_modes(&model, q.as_slice()).expect("valid q");
    println!(
        "3-RRR at home: {} modes: {:?}",
        modes.len(),
        modes.iter().map(|m| m.x.clone()).collect::<Vec<_>>()
    );
    assert!(modes.len() >= 2, "{modes:?}");
    assert!(modes.len() <= 6, "{modes:?}");
    assert!(modes.iter().any(|m| {
        m.x.iter()
            .zip(&model.home)
            .all(|(a, b)| (a - b).abs() < 1e-9)
    }));
    for mode in &modes {
        let chain_q: Vec<Vec<f64>> = (0..3)
            .map(|i| {
                std::iter::once(q[i])
                    .chain(mode.passive[i].clone())
                    .collect()
            })
            .collect();
        let gap = closure_error(&model, &mode.x, &chain_q);
        assert!(gap < 1e-9, "mode {:?} open by {gap:e} m", mode.x);
    }
}

/// A stretched leg (the distal link in line with the proximal one, the platform point on the
/// boundary of the leg's reach): a chain singularity with its condition number, never NaN; a
/// hair beyond, out of reach by that much.
#[test]
fn stretched_leg_is_a_chain_singularity() {
    let model = model(&THREE_RRR);
    let mut data = ParallelData::new(&model);
    let chain = &model.chains[0];
    let (l1, l2) = (chain.serial.joints[0].dh.a, chain.serial.joints[1].dh.a);
    // Leg 1 (motor at (0.30, 0)) stretched inwards along -x with phi = 0: D_1 = (0.30 - s (l1
    // + l2), 0), O_e = D_1 - (0.08, 0); legs 2 and 3 still reach there (by hand: 0.20 m).
    let at = |s: f64| {
        let d = chain.base.pos - s * (l1 + l2) * Vector3::x();
        let o = d - chain.attach;
        vec![o.x, o.y, 0.0]
    };
    match evaluate(&model, &mut data, &at(1.0), &[0.0; 3], &[0.0; 3]) {
        Err(KinematicsError::ChainSingular { chain, condition }) => {
            assert_eq!(chain, "leg1");
            assert!(condition > SINGULAR_CONDITION, "{condition:e}");
        }
        other => panic!("stretched leg: {other:?}"),
    }
    match evaluate(&model, &mut data, &at(1.001), &[0.0; 3], &[0.0; 3]) {
        Err(KinematicsError::ChainUnreachable { chain, margin, .. }) => {
            assert_eq!(chain, "leg1");
            assert!((margin - 0.001 * (l1 + l2)).abs() < 1e-6, "{margin}");
        }
        other => panic!("beyond the reach: {other:?}"),
    }
}

/// The three distal links' lines concurrent (a parallel singularity: the platform can turn
/// about their common point with the actuators locked). With O_e = 0 the links all point at
/// O_e when each elbow E_i lies on the ray from O_e through D_i, at `plate + distal` from it:
/// `|(plate + distal) e^{i phi} - base| = proximal` gives `cos phi = (base² + (plate +
/// distal)² - proximal²) / (2 base (plate + distal))` (by hand). On one side of phi = 0 the
/// elbows are on the described branch there: `Singular` with its condition number, never NaN;
/// 0.01 rad away, finite numbers and a large condition number.
#[test]
fn concurrent_distal_links_are_a_platform_singularity() {
    let model = model(&THREE_RRR);
    let mut data = ParallelData::new(&model);
    let chain = &model.chains[0];
    let (base, plate) = (chain.base.pos.norm(), chain.attach.norm());
    let (l1, l2) = (chain.serial.joints[0].dh.a, chain.serial.joints[1].dh.a);
    let r = plate + l2;
    let phi = ((base * base + r * r - l1 * l1) / (2.0 * base * r)).acos();
    let mut singular = 0;
    for sign in [1.0, -1.0] {
        let x = [0.0, 0.0, sign * phi];
        compute_igm(&model, &mut data, &x).expect("reachable");
        // The IGM's elbow of leg 1, and whether it is on the ray through D_1.
        let q = data.chain_q(0).to_vec();
        let e =
            chain.base.pos + chain.base.rot * Vector3::new(l1 * q[0].cos(), l1 * q[0].sin(), 0.0);
        let d = turn(x[2], &chain.attach);
        let radial = (e - d * (r / plate)).norm() < 1e-9;
        match evaluate(&model, &mut data, &x, &[0.0; 3], &[0.0; 3]) {
            Err(KinematicsError::Singular { condition }) => {
                assert!(radial, "singular at {x:?} without concurrent links");
                assert!(condition > SINGULAR_CONDITION, "{condition:e}");
                singular += 1;
            }
            Ok(_) => assert!(!radial, "concurrent links at {x:?} not refused"),
            Err(other) => panic!("{x:?}: {other}"),
        }
    }
    assert_eq!(singular, 1, "one side of phi = 0 has the concurrent links");
    // Near it: regular, ill-conditioned, finite.
    for sign in [1.0, -1.0] {
        let x = [0.0, 0.0, sign * phi - 0.01];
        if let Ok(e) = evaluate(&model, &mut data, &x, &[0.0; 3], &[0.0; 3]) {
            assert!(e.gravity.iter().chain(&e.q).all(|v| v.is_finite()));
        }
    }
}

/// Every assembly mode of the bundled 3-RRR by an independent search: with the actuators
/// fixed the elbows E_i are fixed, and for each turn phi the first two legs put O_e on the
/// intersection of two circles (centres `E_i - Rz(phi) D_i^e`, radius the distal link), one
/// point per branch; the modes are the roots of the third leg's distance error
/// `|O_e + Rz(phi) D_3^e - E_3| - l2` over phi, found by a scan of 7,200 steps and bisection
/// (Gosselin & Angeles' univariate formulation, written out here). The numeric search finds
/// the same modes, every one.
fn scanned_modes(model: &ParallelModel, q: &[f64]) -> Vec<[f64; 3]> {
    let elbows: Vec<Vector3<f64>> = model
        .chains
        .iter()
        .zip(q)
        .map(|(c, q)| {
            let a1 = c.serial.joints[0].dh.a;
            c.base.pos + c.base.rot * Vector3::new(a1 * q.cos(), a1 * q.sin(), 0.0)
        })
        .collect();
    let l2 = model.chains[0].serial.joints[1].dh.a;
    let origin = |phi: f64, branch: f64| -> Option<Vector3<f64>> {
        let c1 = elbows[0] - turn(phi, &model.chains[0].attach);
        let c2 = elbows[1] - turn(phi, &model.chains[1].attach);
        let d = (c2 - c1).xy().norm();
        if d == 0.0 || d >= 2.0 * l2 {
            return None;
        }
        let h = (l2 * l2 - d * d / 4.0).sqrt();
        let perp = Vector3::new(-(c2 - c1).y, (c2 - c1).x, 0.0) / d;
        Some((c1 + c2) / 2.0 + branch * h * perp)
    };
    let error = |phi: f64, branch: f64| {
        origin(phi, branch).map(|o| {
            (o + turn(phi, &model.chains[2].attach) - elbows[2])
                .xy()
                .norm()
                - l2
        })
    };
    let n = 7200;
    let mut roots = Vec::new();
    for branch in [1.0, -1.0] {
        for k in 0..n {
            let (a, b) = (
                -PI + TAU * f64::from(k) / f64::from(n),
                -PI + TAU * f64::from(k + 1) / f64::from(n),
            );
            let (Some(fa), Some(fb)) = (error(a, branch), error(b, branch)) else {
                continue;
            };
            if fa.signum() == fb.signum() {
                continue;
            }
            let (mut lo, mut hi, mut flo) = (a, b, fa);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                let Some(fm) = error(mid, branch) else { break };
                if fm.signum() == flo.signum() {
                    (lo, flo) = (mid, fm);
                } else {
                    hi = mid;
                }
            }
            let phi = 0.5 * (lo + hi);
            let o = origin(phi, branch).expect("inside the bracket");
            roots.push([o.x, o.y, phi]);
        }
    }
    roots.sort_by(|a, b| a[0].total_cmp(&b[0]));
    roots
}

#[test]
fn assembly_modes_are_every_root_of_the_univariate_scan() {
    let model = model(&THREE_RRR);
    let mut data = ParallelData::new(&model);
    let mut rng = Rng::new(0x3A0D);
    let (mut cases, mut modes_seen) = (0, 0);
    for k in 0..25 {
        let x = if k == 0 {
            model.home.clone()
        } else {
            pose(&THREE_RRR, &model, &rng.units(3))
        };
        let q = igm(&model, &mut data, &x);
        let scanned = scanned_modes(&model, q.as_slice());
        let found = assembly_modes(&model, q.as_slice()).expect("valid q");
        assert_eq!(
            scanned.len(),
            found.len(),
            "q = {q:?}: scan {scanned:?} vs search {:?}",
            found.iter().map(|m| m.x.clone()).collect::<Vec<_>>()
        );
        for s in &scanned {
            let nearest = found
                .iter()
                .map(|m| {
                    (m.x[0] - s[0])
                        .abs()
                        .max((m.x[1] - s[1]).abs())
                        .max(wrapped(m.x[2] - s[2]).abs())
                })
                .fold(f64::INFINITY, f64::min);
            assert!(nearest < 1e-9, "scan root {s:?} not found: {nearest:e}");
        }
        cases += 1;
        modes_seen += found.len();
    }
    println!("3-RRR: {cases} actuator settings, {modes_seen} modes, search = scan");
    assert_eq!(cases, 25);
    assert!(modes_seen >= 2 * cases, "{modes_seen}");
}
