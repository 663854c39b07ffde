//! Generated code against the interpreter for parallel parts, for every generated function, on
//! 10,000 random poses and motions per part: the AGEBOT wrist of `robots/agebot.yaml`, the
//! same wrist with off-centre centres of gravity and tilted gravity (so its statics vary with
//! the pose), the planar five-bar of `robots/five-bar.yaml`, the 2SCARA's five-bar of
//! `robots/agebot-2scara.yaml`, the spatial hexaglide of `robots/hexaglide.yaml` (2,000: its
//! code is large) and the translational Deltas of `robots/delta.yaml` and
//! `robots/linear-delta.yaml`, and the rotating planar 3-RRR of `robots/3rrr.yaml`. The DGM (solve from a seed,
//! from the previous solution, single steps) must return the pose the IGM came from. The
//! traced graphs are also checked without compiling anything (`graph_eval`).
//!
//! Tolerance: both backends run the same algorithm; the generated expressions are reassociated
//! by folding and sharing, so they differ by a few ulps of the largest intermediate, amplified
//! by the conditioning of the chain and platform Jacobians for the IIGM and statics. On these
//! pose boxes (condition numbers below 1e3) 1e-12 relative to the output's scale bounds that.
//! Set `AGEBOT_AGREEMENT=1` to print the largest differences seen.

mod common;
#[path = "backends_agree_parallel/graph_eval.rs"]
mod graph_eval;
#[path = "backends_agree_parallel/horizontal_rods.rs"]
mod horizontal_rods;
#[path = "backends_agree_parallel/three_spheres.rs"]
mod three_spheres;

use agebot::generated::{
    AgebotWrist, Delta, FiveBar, Hexaglide, LinearDelta, ScaraFiveBar, ThreeRrr,
};
use agebot_model::backend::{InterpretedParallel, ParallelBackend};
use agebot_model::model::{ParallelModel, Robot};
use agebot_model::runtime::KinematicsError;
use agebot_model::runtime::parallel::{
    self as rt, ParallelData, compute_chain_jacobians, compute_closure_inverses, compute_igm,
    compute_jacobian_inverse,
};
use common::{angle_diff, repo_path};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use std::collections::BTreeMap;
use std::sync::{LazyLock, Mutex};

/// The AGEBOT wrist with off-centre centres of gravity and tilted gravity.
#[derive(agebot_derive::Robot)]
#[robot(path = "tests/fixtures/agebot-wrist-offcentre.yaml", part = "wrist")]
struct OffcentreWrist;

/// A parallel part under test and the box of its random poses, `home + span * u`.
pub struct Mechanism {
    pub file: &'static str,
    pub part: &'static str,
    pub span: &'static [f64],
}

pub const WRIST: Mechanism = Mechanism {
    file: "robots/agebot.yaml",
    part: "wrist",
    span: &[0.35, 0.35, 0.5],
};
pub const OFFCENTRE: Mechanism = Mechanism {
    file: "tests/fixtures/agebot-wrist-offcentre.yaml",
    part: "wrist",
    span: &[0.35, 0.35, 0.5],
};
pub const FIVE_BAR: Mechanism = Mechanism {
    file: "robots/five-bar.yaml",
    part: "five_bar",
    span: &[0.08, 0.06],
};

/// The 2SCARA's five-bar around its home (P within 0.15 m: the arm scenario's P stays in this
/// box's neighbourhood, away from the legs' stretch).
pub const SCARA: Mechanism = Mechanism {
    file: "robots/agebot-2scara.yaml",
    part: "scara",
    span: &[0.15, 0.15],
};

pub const HEXAGLIDE: Mechanism = Mechanism {
    file: "robots/hexaglide.yaml",
    part: "platform",
    span: &[0.06, 0.06, 0.05, 0.15, 0.15, 0.25],
};

/// The rotary Delta over most of its working cylinder (robots/delta.yaml).
pub const DELTA: Mechanism = Mechanism {
    file: "robots/delta.yaml",
    part: "delta",
    span: &[0.30, 0.30, 0.10],
};

/// The linear Delta about its home.
pub const LINEAR_DELTA: Mechanism = Mechanism {
    file: "robots/linear-delta.yaml",
    part: "delta",
    span: &[0.15, 0.15, 0.10],
};

/// The 3-RRR about its home, turned by up to ±0.5 rad (robots/3rrr.yaml).
pub const THREE_RRR: Mechanism = Mechanism {
    file: "robots/3rrr.yaml",
    part: "platform",
    span: &[0.03, 0.03, 0.5],
};

pub fn load(m: &Mechanism) -> ParallelModel {
    Robot::from_path(repo_path(m.file))
        .unwrap_or_else(|e| panic!("{e}"))
        .parallel_part(m.part)
        .expect("the part")
        .clone()
}

static MODELS: LazyLock<[ParallelModel; 8]> = LazyLock::new(|| {
    [
        load(&WRIST),
        load(&OFFCENTRE),
        load(&FIVE_BAR),
        load(&SCARA),
        load(&HEXAGLIDE),
        load(&DELTA),
        load(&LINEAR_DELTA),
        load(&THREE_RRR),
    ]
});

static WORST: Mutex<BTreeMap<String, f64>> = Mutex::new(BTreeMap::new());

/// How many cases reached each stage, per mechanism (`AgebotWrist configuration`): a case
/// whose pose both backends refuse alike stops early, so each test asserts a minimum of every
/// stage ([`at_least`]) rather than trusting that its cases were checked.
static CHECKED: Mutex<BTreeMap<String, u32>> = Mutex::new(BTreeMap::new());

/// Counts one case of the running mechanism at `stage`.
fn reached(stage: &str) {
    let mut checked = CHECKED
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    *checked
        .entry(format!("{} {stage}", MECHANISM.get()))
        .or_default() += 1;
}

/// Asserts that `mechanism`'s cases reached each `(stage, minimum)`.
fn at_least(mechanism: &str, stages: &[(&str, u32)]) {
    let checked = CHECKED
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    for (stage, minimum) in stages {
        let n = checked
            .get(&format!("{mechanism} {stage}"))
            .copied()
            .unwrap_or(0);
        eprintln!("{mechanism}: {n} cases checked at {stage}");
        assert!(
            n >= *minimum,
            "{mechanism}: only {n} cases reached {stage} (at least {minimum} expected)"
        );
    }
}

thread_local! {
    /// The mechanism whose cases this thread runs, for the printed figures.
    static MECHANISM: std::cell::Cell<&'static str> = const { std::cell::Cell::new("") };
}

/// `max |a - b| / max(1, |b|_inf)`, angles compared modulo 2 pi when `angles`.
fn relative(a: &[f64], b: &[f64], angles: bool) -> f64 {
    let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    let diff = a
        .iter()
        .zip(b)
        .map(|(x, y)| if angles { angle_diff(*x, *y) } else { x - y }.abs())
        .fold(0.0, f64::max);
    diff / scale
}

/// Records the difference of `what` and checks it against `tolerance`.
pub fn agree(what: &str, err: f64, tolerance: f64) -> Result<(), TestCaseError> {
    let mut worst = WORST
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let what = format!("{} {what}", MECHANISM.get());
    let w = worst.entry(what.clone()).or_insert(0.0);
    if err > *w {
        *w = err;
        if std::env::var_os("AGEBOT_AGREEMENT").is_some() {
            eprintln!("{what}: {err:.3e}");
        }
    }
    prop_assert!(
        err <= tolerance,
        "{what}: backends differ by {err:e} (relative)"
    );
    Ok(())
}

pub fn close(what: &str, a: &[f64], b: &[f64]) -> Result<(), TestCaseError> {
    agree(what, relative(a, b, false), 1e-12)
}

/// The same error: same variant, same chain.
fn same_error(a: &KinematicsError, b: &KinematicsError) -> bool {
    use KinematicsError as E;
    match (a, b) {
        (E::ChainUnreachable { chain: x, .. }, E::ChainUnreachable { chain: y, .. })
        | (E::ChainSingular { chain: x, .. }, E::ChainSingular { chain: y, .. }) => x == y,
        _ => std::mem::discriminant(a) == std::mem::discriminant(b),
    }
}

fn flat<const R: usize, const C: usize>(rows: &[[f64; C]; R]) -> Vec<f64> {
    rows.iter().flatten().copied().collect()
}

/// Both backends' results for one request: equal when both answer, the same error if not.
fn both<A, B, E: Clone + Into<KinematicsError>>(
    what: &str,
    interpreted: &Result<A, KinematicsError>,
    generated: &Result<B, E>,
    compare: impl FnOnce(&A, &B) -> Result<(), TestCaseError>,
) -> Result<(), TestCaseError> {
    // Generated functions return `agebot_rt`'s `Copy` error; compared as the interpreter's.
    let generated_error = generated.as_ref().err().map(|e| e.clone().into());
    match (interpreted, generated, &generated_error) {
        (Ok(a), Ok(b), _) => compare(a, b),
        (Err(a), Err(_), Some(b)) => {
            prop_assert!(same_error(a, b), "{what}: {a} vs {b}");
            Ok(())
        }
        (a, _, b) => Err(TestCaseError::fail(format!(
            "{what}: one backend answers, the other not: {:?} vs {:?}",
            a.as_ref().err(),
            b
        ))),
    }
}

/// Every generated function of `$ty` against the interpreter at one random pose and motion.
macro_rules! agreement {
    ($name:ident, $ty:ident, $model:expr, $mech:expr) => {
        fn $name(u: &[f64], v: &[f64], w: &[f64], e: &[f64]) -> Result<(), TestCaseError> {
            const M: usize = $ty::M;
            MECHANISM.set(stringify!($ty));
            let (model, mech): (&ParallelModel, &Mechanism) = ($model, $mech);
            let x: [f64; M] = std::array::from_fn(|k| model.home[k] + mech.span[k] * u[k]);
            let (xd, xdd): ([f64; M], [f64; M]) = (
                std::array::from_fn(|k| v[k]),
                std::array::from_fn(|k| 3.0 * w[k]),
            );
            let mut interpreted = InterpretedParallel::new(model);
            let reference = interpreted.evaluate(&x, &xd, &xdd);
            let tick = $ty::tick(&x, &xd, &xdd);
            both("tick", &reference, &tick, |r, t| {
                close("tick q", &t.q, &r.q)?;
                close("tick qd", &t.qd, &r.qd)?;
                close("tick qdd", &t.qdd, &r.qdd)?;
                close(
                    "tick jacobian_inverse",
                    &flat(&t.jacobian_inverse),
                    &r.jacobian_inverse.concat(),
                )?;
                close("tick gravity", &t.gravity, &r.gravity)?;
                let ik = $ty::igm(&x).map_err(|e| TestCaseError::fail(e.to_string()))?;
                let passive: Vec<f64> = r.passive.concat();
                let generated: Vec<f64> = ik
                    .chain_q
                    .iter()
                    .zip($ty::ACTUATED)
                    .flat_map(|(c, a)| c[a..].to_vec())
                    .collect();
                agree("igm passive", relative(&generated, &passive, true), 1e-12)?;
                close("igm q", &ik.q, &r.q)?;
                let v = $ty::potential_energy(&x, &ik.chain_q);
                close("potential_energy", &[v], &[r.potential_energy])
            })?;
            // The backend trait's evaluation (tick + IGM + inverse dynamics + energy) is the
            // interpreter's too.
            both(
                "evaluate",
                &reference,
                &$ty.evaluate(&x, &xd, &xdd),
                |r, g| {
                    prop_assert_eq!(r.passive.len(), g.passive.len());
                    close(
                        "evaluate",
                        &g.q.iter()
                            .chain(&g.qd)
                            .chain(&g.qdd)
                            .chain(&g.gravity)
                            .chain(&g.inverse_dynamics)
                            .copied()
                            .collect::<Vec<_>>(),
                        &r.q.iter()
                            .chain(&r.qd)
                            .chain(&r.qdd)
                            .chain(&r.gravity)
                            .chain(&r.inverse_dynamics)
                            .copied()
                            .collect::<Vec<_>>(),
                    )
                },
            )?;
            let igm = interpreted.igm(&x);
            both("igm", &igm, &$ty::igm(&x), |a, b| {
                agree("igm", relative(&flat(&b.chain_q), a, true), 1e-12)
            })?;
            // Out of reach both refused alike (`both`): nothing further to compare.
            let Ok(stacked) = igm else { return Ok(()) };
            reached("configuration");
            let chain_q =
                agebot_model::__private::chains::<{ $ty::CHAINS }, { $ty::CLOSURE }>(&stacked);
            let g = &mut $ty;
            let i = &mut interpreted;
            both(
                "velocities",
                &i.velocities(&x, &stacked, &xd),
                &g.velocities(&x, &stacked, &xd),
                |a, b| close("velocities", b.as_slice(), a.as_slice()),
            )?;
            both(
                "accelerations",
                &i.accelerations(&x, &stacked, &xd, &xdd),
                &$ty::accelerations(&x, &chain_q, &xd, &xdd),
                |a, b| close("accelerations", b, a.as_slice()),
            )?;
            both(
                "jacobian_inverse",
                &i.jacobian_inverse(&x, &stacked),
                &$ty::jacobian_inverse(&x, &chain_q),
                |a, b| {
                    close(
                        "jacobian_inverse",
                        &flat(b),
                        &a.transpose().as_slice().to_vec(),
                    )
                },
            )?;
            both(
                "gravity",
                &i.gravity(&x, &stacked),
                &$ty::gravity(&x, &chain_q),
                |a, b| close("gravity", b, a.as_slice()),
            )?;
            both(
                "inverse_dynamics",
                &i.inverse_dynamics(&x, &stacked, &xd, &xdd),
                &$ty::inverse_dynamics(&x, &chain_q, &xd, &xdd),
                |a, b| close("inverse_dynamics", b, a.as_slice()),
            )?;
            // The actuator-space dynamics (issue 17 item 4): M_a, h_a and qdd against
            // `runtime::parallel`'s. Tolerances: both build M_a from m + 1 inverse dynamics
            // through A^-1, so the generated expressions' few ulps are amplified by cond(A)
            // and by the cancellation of the rest torques (gravity) in each column: 1e-10 of
            // the scale, and 1e-9 for qdd (one more solve, as the serial forward dynamics).
            {
                let mut data = ParallelData::new(model);
                let tau: [f64; M] = std::array::from_fn(|k| 20.0 * e[k]);
                let interpreted_m = rt::mass_matrix(model, &mut data, &x);
                both(
                    "mass_matrix",
                    &interpreted_m,
                    &$ty::mass_matrix(&x),
                    |a, b| {
                        let a: Vec<f64> = a.transpose().as_slice().to_vec();
                        agree("mass_matrix", relative(&flat(b), &a, false), 1e-10)
                    },
                )?;
                both(
                    "nonlinear_effects",
                    &rt::nonlinear_effects(model, &mut data, &x, &xd),
                    &$ty::nonlinear_effects(&x, &xd),
                    |a, b| agree("nonlinear_effects", relative(b, a.as_slice(), false), 1e-10),
                )?;
                let reference = rt::forward_dynamics(model, &mut data, &x, &xd, &tau);
                both(
                    "forward_dynamics",
                    &reference,
                    &$ty::forward_dynamics(&x, &xd, &tau),
                    |a, b| {
                        agree(
                            "forward_dynamics",
                            relative(b, a.qdd.as_slice(), false),
                            1e-9,
                        )
                    },
                )?;
                if interpreted_m.is_ok() && reference.is_ok() {
                    reached("dynamics");
                }
            }
            close(
                "energy at a configuration",
                &[$ty::potential_energy(&x, &chain_q)],
                &[i.potential_energy(&x, &stacked)
                    .map_err(|e| TestCaseError::fail(e.to_string()))?],
            )?;
            // DGM from a seed near the pose: the interpreter's steps, and the pose back.
            let q: [f64; M] = agebot_model::__private::array(
                &$ty::igm(&x)
                    .map_err(|e| TestCaseError::fail(e.to_string()))?
                    .q,
            );
            let seed: [f64; M] = std::array::from_fn(|k| x[k] + 0.02 * e[k]);
            let reference = i.dgm(&q, Some(&seed));
            let solution = $ty::dgm(&q, &seed);
            both("dgm", &reference, &solution, |a, b| {
                prop_assert_eq!(a.iterations, b.iterations, "dgm iterations");
                agree("dgm x", relative(&b.x, &a.x, false), 1e-11)?;
                agree("dgm pose", relative(&b.x, &x, false), 1e-9)
            })?;
            if let Ok(solution) = solution {
                reached("dgm");
                // A controller's next tick: the pose moved by 1 ms of motion, solved from the
                // previous state in at most 4 steps.
                let next: [f64; M] = std::array::from_fn(|k| x[k] + 1e-3 * xd[k]);
                if let Ok(ik) = $ty::igm(&next) {
                    reached("next tick");
                    let after = $ty::dgm_from(&ik.q, &solution.state, 4)
                        .map_err(|e| TestCaseError::fail(format!("dgm_from: {e}")))?;
                    agree("dgm_from pose", relative(&after.x, &next, false), 1e-9)?;
                    prop_assert!(
                        after.iterations <= 3,
                        "dgm_from took {} steps",
                        after.iterations
                    );
                }
                // Plain Newton steps from the seed close the loops too.
                let mut state = $ty::dgm_start(&q, &seed);
                for _ in 0..8 {
                    state = $ty::dgm_step(&q, &state)
                        .map_err(|e| TestCaseError::fail(format!("dgm_step: {e}")))?;
                }
                let (r, _) = $ty::loop_closure(&q, &state);
                agree(
                    "dgm_step residual",
                    r.iter().map(|v| v.abs()).fold(0.0, f64::max),
                    1e-12,
                )?;
            }
            Ok(())
        }
    };
}

/// The reduced DGM (`dgm_from_reduced`) against the interpreter's loop-closure DGM from the
/// previous pose: a controller's next tick (1 ms of motion) and a 20 ms jump, from the
/// previous solution's state. The reduced solve must answer (these poses are regular), with
/// the interpreter's pose and passive joints, and its residual must be the loop closure's.
macro_rules! reduced_agreement {
    ($name:ident, $ty:ident, $model:expr, $mech:expr) => {
        fn $name(u: &[f64], v: &[f64]) -> Result<(), TestCaseError> {
            MECHANISM.set(stringify!($ty));
            let (model, mech): (&ParallelModel, &Mechanism) = ($model, $mech);
            let x: [f64; 3] = std::array::from_fn(|k| model.home[k] + mech.span[k] * u[k]);
            let Ok(ik) = $ty::igm(&x) else {
                return Ok(());
            };
            let Ok(previous) = $ty::dgm(&ik.q, &x) else {
                return Ok(());
            };
            reached("reduced start");
            // At its own solution the reduced solve takes no step and keeps the equations
            // linearised there: `q_IGM(R) = q` to the tolerance, and the step's matrix is
            // `-J_e^b`, which the tick computes through the chain Jacobians (eqs. 24–26).
            let settled = $ty::dgm_from_reduced(&ik.q, &previous.state, 10)
                .ok_or_else(|| TestCaseError::fail("the reduced DGM declined at a solution"))?;
            prop_assert_eq!(settled.iterations, 0);
            let linear = settled
                .state
                .reduced
                .ok_or_else(|| TestCaseError::fail("a reduced solution without linearisation"))?;
            agree("linearised q", relative(&linear.q, &ik.q, false), 2e-12)?;
            let at_x = $ty::tick(&x, &[0.0; 3], &[0.0; 3])
                .map_err(|e| TestCaseError::fail(e.to_string()))?;
            let je = nalgebra::Matrix3::from_fn(|r, c| at_x.jacobian_inverse[r][c])
                .try_inverse()
                .ok_or_else(|| TestCaseError::fail("singular"))?;
            let step = nalgebra::Matrix3::from_fn(|r, c| linear.step[r][c]);
            agree("linearised step", (step + je).norm() / je.norm(), 1e-10)?;
            let mut cold = settled.state;
            cold.reduced = None;
            let mut interpreted = InterpretedParallel::new(model);
            for dt in [1e-3, 2e-2] {
                let next: [f64; 3] = std::array::from_fn(|k| x[k] + dt * v[k]);
                let Ok(ik) = $ty::igm(&next) else { continue };
                let reference = interpreted.dgm(&ik.q, Some(&x));
                let Ok(reference) = reference else { continue };
                reached(if dt < 1e-2 {
                    "reduced 1 ms"
                } else {
                    "reduced 20 ms"
                });
                let reduced =
                    $ty::dgm_from_reduced(&ik.q, &previous.state, 10).ok_or_else(|| {
                        TestCaseError::fail(format!(
                            "the reduced DGM declined at {next:?} (dt {dt})"
                        ))
                    })?;
                // Two solves that each close the loops to 1e-12 m are apart by up to
                // |J_e^b| 2e-12 (|E^-1| < 1.1 on this box for the Euler angles): the bound.
                let tick = $ty::tick(&next, &[0.0; 3], &[0.0; 3])
                    .map_err(|e| TestCaseError::fail(e.to_string()))?;
                let je = nalgebra::Matrix3::from_fn(|r, c| tick.jacobian_inverse[r][c])
                    .try_inverse()
                    .ok_or_else(|| TestCaseError::fail("singular"))?;
                let tolerance = 1e-12 + 2.2 * 2e-12 * je.norm();
                agree(
                    "reduced dgm x",
                    relative(&reduced.x, &reference.x, false) / tolerance,
                    1.0,
                )?;
                agree("reduced dgm pose", relative(&reduced.x, &next, false), 1e-9)?;
                let passive: Vec<f64> = reduced
                    .chain_q
                    .iter()
                    .zip($ty::ACTUATED)
                    .flat_map(|(c, a)| c[a..].to_vec())
                    .collect();
                // The passive angles follow the attachment points (|D_i^e| / l < 0.5 rad/rad).
                agree(
                    "reduced dgm passive",
                    relative(&passive, &reference.passive.concat(), true) / tolerance,
                    1.0,
                )?;
                prop_assert!(reduced.iterations <= 3, "{} steps", reduced.iterations);
                prop_assert!(reduced.residual < 1e-12, "{}", reduced.residual);
                // The residual is the loop closure's at the returned state.
                let (r, _) = $ty::loop_closure(&ik.q, &reduced.state);
                let closure = r.iter().map(|v| v * v).sum::<f64>().sqrt();
                agree(
                    "reduced dgm residual",
                    (closure - reduced.residual).abs(),
                    1e-14,
                )?;
                // `dgm_from` returns it.
                let from = $ty::dgm_from(&ik.q, &previous.state, 10)
                    .map_err(|e| TestCaseError::fail(format!("dgm_from: {e}")))?;
                prop_assert_eq!(from, reduced);
                // From the linearised solution the first step needs no evaluation: the same
                // iterates as from the bare state, to rounding.
                let warm = $ty::dgm_from_reduced(&ik.q, &settled.state, 10);
                let fresh = $ty::dgm_from_reduced(&ik.q, &cold, 10);
                let (Some(warm), Some(fresh)) = (warm, fresh) else {
                    return Err(TestCaseError::fail("a reduced solve declined"));
                };
                prop_assert_eq!(warm.iterations, fresh.iterations);
                agree("warm start", relative(&warm.x, &fresh.x, false), 1e-14)?;
            }
            Ok(())
        }
    };
}

reduced_agreement!(wrist_reduced_agrees, AgebotWrist, &MODELS[0], &WRIST);
reduced_agreement!(
    offcentre_reduced_agrees,
    OffcentreWrist,
    &MODELS[1],
    &OFFCENTRE
);

agreement!(wrist_agrees, AgebotWrist, &MODELS[0], &WRIST);
agreement!(offcentre_agrees, OffcentreWrist, &MODELS[1], &OFFCENTRE);
agreement!(five_bar_agrees, FiveBar, &MODELS[2], &FIVE_BAR);
agreement!(scara_five_bar_agrees, ScaraFiveBar, &MODELS[3], &SCARA);
agreement!(hexaglide_agrees, Hexaglide, &MODELS[4], &HEXAGLIDE);
agreement!(delta_agrees, Delta, &MODELS[5], &DELTA);
agreement!(linear_delta_agrees, LinearDelta, &MODELS[6], &LINEAR_DELTA);
agreement!(three_rrr_agrees, ThreeRrr, &MODELS[7], &THREE_RRR);

fn config() -> Config {
    Config {
        cases: 10_000,
        rng_seed: RngSeed::Fixed(0x00A6_EB07),
        failure_persistence: None,
        ..Config::default()
    }
}

fn unit3() -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-1.0..1.0f64)
}

fn unit6() -> impl Strategy<Value = [f64; 6]> {
    prop::array::uniform6(-1.0..1.0f64)
}

/// Runs `test` on `cases` seeded cases of `strategy` (the fixed seed of [`config`]).
fn run<S: Strategy>(cases: u32, strategy: S, test: impl Fn(S::Value) -> Result<(), TestCaseError>) {
    let mut runner = TestRunner::new(Config { cases, ..config() });
    runner
        .run(&strategy, test)
        .unwrap_or_else(|e| panic!("{e}"));
}

// The minima: the pose boxes lie inside the workspaces, so every case reaches the
// configuration (counted on the fixed seed: every case reaches every stage, the DGM, the
// next tick and the reduced solves too; the bounds on those leave 1 % for changes of the
// solvers).

#[test]
fn agebot_wrist_generated_equals_interpreted() {
    run(
        10_000,
        (unit3(), unit3(), unit3(), unit3()),
        |(u, v, w, e)| wrist_agrees(&u, &v, &w, &e),
    );
    at_least(
        "AgebotWrist",
        &[
            ("configuration", 10_000),
            ("dynamics", 9_900),
            ("dgm", 9_900),
            ("next tick", 9_900),
        ],
    );
}

#[test]
fn offcentre_wrist_generated_equals_interpreted() {
    run(
        10_000,
        (unit3(), unit3(), unit3(), unit3()),
        |(u, v, w, e)| offcentre_agrees(&u, &v, &w, &e),
    );
    at_least(
        "OffcentreWrist",
        &[
            ("configuration", 10_000),
            ("dynamics", 9_900),
            ("dgm", 9_900),
            ("next tick", 9_900),
        ],
    );
}

#[test]
fn agebot_wrist_reduced_dgm_equals_the_loop_closure_dgm() {
    run(10_000, (unit3(), unit3()), |(u, v)| {
        wrist_reduced_agrees(&u, &v)
    });
    at_least(
        "AgebotWrist",
        &[
            ("reduced start", 9_900),
            ("reduced 1 ms", 9_900),
            ("reduced 20 ms", 9_800),
        ],
    );
}

#[test]
fn offcentre_wrist_reduced_dgm_equals_the_loop_closure_dgm() {
    run(10_000, (unit3(), unit3()), |(u, v)| {
        offcentre_reduced_agrees(&u, &v)
    });
    at_least(
        "OffcentreWrist",
        &[
            ("reduced start", 9_900),
            ("reduced 1 ms", 9_900),
            ("reduced 20 ms", 9_800),
        ],
    );
}

#[test]
fn five_bar_generated_equals_interpreted() {
    run(
        10_000,
        (unit3(), unit3(), unit3(), unit3()),
        |(u, v, w, e)| five_bar_agrees(&u, &v, &w, &e),
    );
    at_least(
        "FiveBar",
        &[
            ("configuration", 10_000),
            ("dynamics", 9_900),
            ("dgm", 9_900),
            ("next tick", 9_900),
        ],
    );
}

#[test]
fn scara_five_bar_generated_equals_interpreted() {
    run(
        10_000,
        (unit3(), unit3(), unit3(), unit3()),
        |(u, v, w, e)| scara_five_bar_agrees(&u, &v, &w, &e),
    );
    at_least(
        "ScaraFiveBar",
        &[
            ("configuration", 10_000),
            ("dynamics", 9_900),
            ("dgm", 9_900),
            ("next tick", 9_900),
        ],
    );
}

#[test]
fn hexaglide_generated_equals_interpreted() {
    run(
        2_000,
        (unit6(), unit6(), unit6(), unit6()),
        |(u, v, w, e)| hexaglide_agrees(&u, &v, &w, &e),
    );
    at_least(
        "Hexaglide",
        &[
            ("configuration", 2_000),
            ("dynamics", 1_980),
            ("dgm", 1_980),
            ("next tick", 1_980),
        ],
    );
}

#[test]
fn delta_generated_equals_interpreted() {
    run(
        10_000,
        (unit3(), unit3(), unit3(), unit3()),
        |(u, v, w, e)| delta_agrees(&u, &v, &w, &e),
    );
    at_least(
        "Delta",
        &[
            ("configuration", 10_000),
            ("dynamics", 9_900),
            ("dgm", 9_900),
            ("next tick", 9_900),
        ],
    );
}

#[test]
fn linear_delta_generated_equals_interpreted() {
    run(
        10_000,
        (unit3(), unit3(), unit3(), unit3()),
        |(u, v, w, e)| linear_delta_agrees(&u, &v, &w, &e),
    );
    at_least(
        "LinearDelta",
        &[
            ("configuration", 10_000),
            ("dynamics", 9_900),
            ("dgm", 9_900),
            ("next tick", 9_900),
        ],
    );
}

#[test]
fn three_rrr_generated_equals_interpreted() {
    run(
        10_000,
        (unit3(), unit3(), unit3(), unit3()),
        |(u, v, w, e)| three_rrr_agrees(&u, &v, &w, &e),
    );
    at_least(
        "ThreeRrr",
        &[
            ("configuration", 10_000),
            ("dgm", 9_900),
            ("next tick", 9_900),
        ],
    );
}

/// The 3-RRR's refusals are the interpreter's: out of reach, a stretched leg (leg 1 along -x
/// from its motor at (0.30, 0), 0.40 m long, phi = 0) and the three distal links concurrent
/// (O_e = 0 turned by `phi` with `cos phi = (0.30² + 0.28² - 0.20²) / (2 0.30 0.28)`, by hand:
/// every elbow on the ray through its platform point).
#[test]
fn three_rrr_refuses_where_the_interpreter_does() {
    let model = &MODELS[7];
    let mut outcomes = BTreeMap::<String, usize>::new();
    for a in -6..=6 {
        for b in -6..=6 {
            let x = [f64::from(a) * 0.05, f64::from(b) * 0.05, 0.2];
            *outcomes
                .entry(refusal(model, &mut ThreeRrr, &x))
                .or_default() += 1;
        }
    }
    let count = |k: &str| outcomes.get(k).copied().unwrap_or(0);
    assert!(
        count("ok") > 20 && count("ChainUnreachable") > 50,
        "{outcomes:?}"
    );
    let stretched = [0.30 - 0.40 - 0.08, 0.0, 0.0];
    assert_eq!(refusal(model, &mut ThreeRrr, &stretched), "ChainSingular");
    let phi = ((0.30f64 * 0.30 + 0.28 * 0.28 - 0.20 * 0.20) / (2.0 * 0.30 * 0.28)).acos();
    let refusals: Vec<String> = [phi, -phi]
        .iter()
        .map(|p| refusal(model, &mut ThreeRrr, &[0.0, 0.0, *p]))
        .collect();
    assert!(
        refusals.iter().any(|r| r == "Singular"),
        "concurrent links: {refusals:?}"
    );
}

/// The error of `evaluate` / `tick` at `x`, checked to be the same for both backends.
fn refusal<T: ParallelBackend>(model: &ParallelModel, generated: &mut T, x: &[f64]) -> String {
    let motion = [0.1, -0.2, 0.3][..x.len()].to_vec();
    let r = InterpretedParallel::new(model).evaluate(x, &motion, &motion);
    let g = generated.evaluate(x, &motion, &motion);
    match (&r, &g) {
        (Ok(_), Ok(_)) => "ok".into(),
        (Err(a), Err(b)) => {
            assert!(same_error(a, b), "at {x:?}: {a} vs {b}");
            if matches!(a, KinematicsError::ChainUnreachable { .. }) {
                assert_eq!(a.to_string(), b.to_string());
            }
            format!("{a:?}")
                .split([' ', '{'])
                .next()
                .unwrap_or_default()
                .to_owned()
        }
        _ => panic!("at {x:?}: {r:?} vs {g:?}"),
    }
}

fn det3(m: &nalgebra::DMatrix<f64>) -> f64 {
    nalgebra::Matrix3::from_fn(|r, c| m[(r, c)]).determinant()
}

/// A path of wrist poses through a platform singularity.
fn singular_path(t: f64) -> [f64; 3] {
    [0.4, 2.5 * t - 1.25, 0.9]
}

/// The parameter of [`singular_path`] where det (J_e^b)^-1 changes sign, bisected to rounding.
fn wrist_platform_singularity() -> f64 {
    let wrist = &MODELS[0];
    let mut data = ParallelData::new(wrist);
    let mut det = |t: f64| {
        compute_igm(wrist, &mut data, &singular_path(t)).expect("the wrist reaches every pose");
        compute_chain_jacobians(wrist, &mut data);
        compute_closure_inverses(wrist, &mut data);
        det3(compute_jacobian_inverse(wrist, &mut data))
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    let d0 = det(lo);
    assert!(d0 * det(hi) < 0.0, "no sign change on the path");
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if det(mid) * d0 > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    lo
}

/// Out of reach and at singularities the generated code refuses exactly where the
/// interpreter does, with the same error (the same message when out of reach).
#[test]
fn generated_code_refuses_where_the_interpreter_does() {
    // The five-bar over a box larger than its workspace.
    let five_bar = &MODELS[2];
    let mut outcomes = BTreeMap::<String, usize>::new();
    for a in -14..=14 {
        for b in -14..=14 {
            let x = [f64::from(a) * 0.05, f64::from(b) * 0.05];
            *outcomes
                .entry(refusal(five_bar, &mut FiveBar, &x))
                .or_default() += 1;
        }
    }
    let count = |k: &str| outcomes.get(k).copied().unwrap_or(0);
    assert!(
        count("ok") > 50 && count("ChainUnreachable") > 50,
        "{outcomes:?}"
    );
    // The left leg stretched (0.25 + 0.3 from its motor): a chain singularity.
    let t = 70f64.to_radians();
    let stretched = [-0.1 + 0.55 * t.cos(), 0.55 * t.sin()];
    assert_eq!(refusal(five_bar, &mut FiveBar, &stretched), "ChainSingular");
    // A platform singularity of the wrist, far past the threshold of both backends' checks.
    let wrist = &MODELS[0];
    let lo = wrist_platform_singularity();
    assert_eq!(
        refusal(wrist, &mut AgebotWrist, &singular_path(lo)),
        "Singular"
    );
    // The rotary Delta: out of reach below and beside its working cylinder, a stretched arm
    // (arm 1 pointing 100° down with its rod in line, robots/delta.yaml's 0.35 + 0.80 m) and
    // a point on arm 1's motor axis.
    let delta = &MODELS[5];
    let mut outcomes = BTreeMap::<String, usize>::new();
    for a in -8..=8 {
        for b in -8..=8 {
            let x = [f64::from(a) * 0.1, f64::from(b) * 0.1, -0.9];
            *outcomes.entry(refusal(delta, &mut Delta, &x)).or_default() += 1;
        }
    }
    let count = |k: &str| outcomes.get(k).copied().unwrap_or(0);
    assert!(
        count("ok") > 50 && count("ChainUnreachable") > 50,
        "{outcomes:?}"
    );
    let t = (-0.2f64 / 1.15).acos();
    let stretched = [0.2 + 1.15 * t.cos() - 0.05, 0.0, -1.15 * t.sin()];
    assert_eq!(refusal(delta, &mut Delta, &stretched), "ChainSingular");
    let err = AgebotWrist::tick(&[f64::NAN, 0.0, 0.0], &[0.0; 3], &[0.0; 3]).unwrap_err();
    assert_eq!(
        KinematicsError::from(err),
        KinematicsError::NonFinite { name: "x".into() }
    );
}

/// Where the reduced DGM cannot answer for the loop-closure DGM it declines, and `dgm_from`
/// gives the loop-closure solve's answer: no assembly for the sliders, a far start, a start
/// on the other passive representation (kept by the loop closure), a singular platform.
#[test]
fn reduced_dgm_declines_and_dgm_from_falls_back() {
    let wrist = &MODELS[0];
    let home = AgebotWrist::dgm(
        &AgebotWrist::igm(&AgebotWrist::HOME).expect("reach").q,
        &AgebotWrist::HOME,
    )
    .expect("home");
    let mut interpreted = InterpretedParallel::new(wrist);
    // Sliders at 0.05 m: no assembly exists (agebot-model/tests/parallel_dgm.rs).
    let none = [0.05; 3];
    assert_eq!(AgebotWrist::dgm_from_reduced(&none, &home.state, 50), None);
    let err = KinematicsError::from(AgebotWrist::dgm_from(&none, &home.state, 50).unwrap_err());
    assert!(
        matches!(err, KinematicsError::NoConvergence { .. }),
        "{err}"
    );
    assert!(same_error(&err, &interpreted.dgm(&none, None).unwrap_err()));
    // A far start: wherever it ends, `dgm_from` answers as the loop-closure solve from it
    // (with it the reduced solve declines; without it, it solves the same assembly).
    let far = [0.6, -0.5, 0.8];
    let q = AgebotWrist::igm(&far).expect("reach").q;
    let reduced = AgebotWrist::dgm_from_reduced(&q, &home.state, 50);
    let from = AgebotWrist::dgm_from(&q, &home.state, 50);
    match &reduced {
        None => println!("far start: the reduced DGM declines"),
        Some(r) => {
            println!("far start: the reduced DGM converged to {:?}", r.x);
            assert!(relative(&r.x, &far, false) < 1e-9, "{:?}", r.x);
        }
    }
    if let (Some(r), Ok(f)) = (&reduced, &from) {
        assert_eq!(r, f);
    }
    // The other passive representation of the same rods: the loop closure keeps it.
    let x = [0.1, -0.2, 0.3];
    let at_x = AgebotWrist::dgm(&AgebotWrist::igm(&x).expect("reach").q, &x).expect("x");
    let mut flipped = at_x.state;
    for c in &mut flipped.chain_q {
        (c[1], c[2]) = (c[1] + std::f64::consts::PI, std::f64::consts::PI - c[2]);
    }
    let next = [0.1001, -0.2, 0.3];
    let q = AgebotWrist::igm(&next).expect("reach").q;
    assert_eq!(AgebotWrist::dgm_from_reduced(&q, &flipped, 10), None);
    let kept = AgebotWrist::dgm_from(&q, &flipped, 10).expect("converges");
    for (k, f) in kept.chain_q.iter().zip(&flipped.chain_q) {
        assert!(angle_diff(k[2], f[2]).abs() < 1e-3, "{k:?} vs {f:?}");
    }
    assert!(relative(&kept.x, &next, false) < 1e-9);
    // A singular platform (the path of `generated_code_refuses_where_the_interpreter_does`):
    // the condition bound is not small, so the loop closure decides.
    let (path, lo) = (singular_path, wrist_platform_singularity());
    let near = |t: f64| AgebotWrist::igm(&path(t)).expect("reach").q;
    let before = AgebotWrist::dgm(&near(lo - 1e-3), &path(lo - 1e-3)).expect("regular");
    let reduced = AgebotWrist::dgm_from_reduced(&near(lo), &before.state, 10);
    let reference = interpreted.dgm(&near(lo), Some(&path(lo - 1e-3)));
    let generated = AgebotWrist::dgm_from(&near(lo), &before.state, 10);
    // Near a singularity each solve stops where its residual is below the tolerance, which
    // can be up to sqrt(1e-12) away along the singular direction: the two can decide
    // differently there, but the reduced solve answers only where the loop-closure Jacobian at
    // its own solution passes the loop closure's check.
    if let Some(r) = &reduced {
        let (_, j) = AgebotWrist::loop_closure(&near(lo), &r.state);
        let j = nalgebra::DMatrix::from_fn(9, 9, |a, b| j[a][b]);
        let condition = agebot_model::runtime::parallel::condition_number(&j);
        assert!(
            condition <= 1e8,
            "the reduced DGM answered at condition {condition:e}"
        );
        println!("singular path: the reduced DGM answered at condition {condition:.3e}");
    }
    assert_eq!(
        reference.is_ok(),
        generated.is_ok(),
        "{reference:?} vs {generated:?}"
    );
    if let (Err(a), Err(b)) = (&reference, &generated) {
        assert!(same_error(a, &(*b).into()), "{a} vs {b}");
    }
}
