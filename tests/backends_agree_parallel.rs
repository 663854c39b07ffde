//! Generated code against the interpreter for parallel parts, for every generated function, on
//! 10,000 random poses and motions per part: the AGEBOT wrist of `robots/agebot.yaml`, the
//! same wrist with off-centre centres of gravity and tilted gravity (so its statics vary with
//! the pose), and the planar five-bar of `robots/five-bar.yaml`. The DGM (solve from a seed,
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

use agebot::generated::{AgebotWrist, FiveBar};
use agebot_model::backend::{InterpretedParallel, ParallelBackend};
use agebot_model::model::{ParallelModel, Robot};
use agebot_model::runtime::KinematicsError;
use agebot_model::runtime::parallel::{
    ParallelData, compute_chain_jacobians, compute_closure_inverses, compute_igm,
    compute_jacobian_inverse,
};
use common::{angle_diff, repo_path};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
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

pub fn load(m: &Mechanism) -> ParallelModel {
    Robot::from_path(repo_path(m.file))
        .unwrap_or_else(|e| panic!("{e}"))
        .parallel_part(m.part)
        .expect("the part")
        .clone()
}

static MODELS: LazyLock<[ParallelModel; 3]> =
    LazyLock::new(|| [load(&WRIST), load(&OFFCENTRE), load(&FIVE_BAR)]);

static WORST: Mutex<BTreeMap<String, f64>> = Mutex::new(BTreeMap::new());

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
fn both<A, B>(
    what: &str,
    interpreted: &Result<A, KinematicsError>,
    generated: &Result<B, KinematicsError>,
    compare: impl FnOnce(&A, &B) -> Result<(), TestCaseError>,
) -> Result<(), TestCaseError> {
    match (interpreted, generated) {
        (Ok(a), Ok(b)) => compare(a, b),
        (Err(a), Err(b)) => {
            prop_assert!(same_error(a, b), "{what}: {a} vs {b}");
            Ok(())
        }
        (a, b) => Err(TestCaseError::fail(format!(
            "{what}: one backend answers, the other not: {:?} vs {:?}",
            a.as_ref().err(),
            b.as_ref().err()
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
            let Ok(stacked) = igm else { return Ok(()) };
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
            close(
                "energy at a configuration",
                &[$ty::potential_energy(&x, &chain_q)],
                &[i.potential_energy(&x, &stacked)],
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
                // A controller's next tick: the pose moved by 1 ms of motion, solved from the
                // previous state in at most 4 steps.
                let next: [f64; M] = std::array::from_fn(|k| x[k] + 1e-3 * xd[k]);
                if let Ok(ik) = $ty::igm(&next) {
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

agreement!(wrist_agrees, AgebotWrist, &MODELS[0], &WRIST);
agreement!(offcentre_agrees, OffcentreWrist, &MODELS[1], &OFFCENTRE);
agreement!(five_bar_agrees, FiveBar, &MODELS[2], &FIVE_BAR);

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

proptest! {
    #![proptest_config(config())]

    #[test]
    fn agebot_wrist_generated_equals_interpreted(u in unit3(), v in unit3(), w in unit3(), e in unit3()) {
        wrist_agrees(&u, &v, &w, &e)?;
    }

    #[test]
    fn offcentre_wrist_generated_equals_interpreted(u in unit3(), v in unit3(), w in unit3(), e in unit3()) {
        offcentre_agrees(&u, &v, &w, &e)?;
    }

    #[test]
    fn five_bar_generated_equals_interpreted(u in unit3(), v in unit3(), w in unit3(), e in unit3()) {
        five_bar_agrees(&u, &v, &w, &e)?;
    }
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
    // A platform singularity of the wrist: where det (J_e^b)^-1 changes sign along a path
    // (bisected to rounding, far past the threshold of both backends' checks).
    let wrist = &MODELS[0];
    let mut data = ParallelData::new(wrist);
    let path = |t: f64| [0.4, 2.5 * t - 1.25, 0.9];
    let mut det = |t: f64| {
        compute_igm(wrist, &mut data, &path(t)).expect("the wrist reaches every pose");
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
    assert_eq!(refusal(wrist, &mut AgebotWrist, &path(lo)), "Singular");
    let err = AgebotWrist::tick(&[f64::NAN, 0.0, 0.0], &[0.0; 3], &[0.0; 3]).unwrap_err();
    assert_eq!(err, KinematicsError::NonFinite { name: "x".into() });
}
