//! The Delta's second singularity on generated code: every distal rod parallel to the platform
//! plane (a parallel singularity: `(J_e^b)^-1`, rows along the rods, cannot move the plate
//! vertically). The bundled Delta cannot reach it; `tests/fixtures/delta-horizontal-rods.yaml`
//! (rods of 0.40 m) can, at the plate on the axis at the elbows' height with every upper arm at
//! `t = acos((0.40 - 0.20 + 0.05) / 0.35)` below horizontal (by hand, in the fixture). Both
//! backends refuse there with `Singular` and a condition number above the threshold, never
//! NaN, as they refuse the stretched arm with `ChainSingular`; 1 mm below they answer alike,
//! finite, and the closed-form DGM at the singular actuators finds the one (double) mode.

use super::{agree, refusal, relative};
use agebot_model::backend::{InterpretedParallel, ParallelBackend};
use agebot_model::model::{ParallelModel, Robot};
use agebot_model::runtime::KinematicsError;
use agebot_model::runtime::parallel::{self as rt, ParallelData, SINGULAR_CONDITION};

/// The Delta with horizontal-rod reach.
#[derive(agebot_derive::Robot)]
#[robot(path = "tests/fixtures/delta-horizontal-rods.yaml", part = "delta")]
struct HorizontalRodDelta;

fn model() -> ParallelModel {
    Robot::from_path(super::repo_path(
        "tests/fixtures/delta-horizontal-rods.yaml",
    ))
    .unwrap_or_else(|e| panic!("{e}"))
    .parallel_part("delta")
    .expect("the part")
    .clone()
}

/// The singular pose: the plate on the axis at the elbows' height.
fn singular_pose() -> [f64; 3] {
    let t = ((0.40 - 0.20 + 0.05) / 0.35f64).acos();
    [0.0, 0.0, -0.35 * t.sin()]
}

#[test]
fn horizontal_rods_are_refused_alike_with_the_condition_number() {
    let model = model();
    let x = singular_pose();
    assert_eq!(refusal(&model, &mut HorizontalRodDelta, &x), "Singular");
    let motion = [0.1, -0.2, 0.3];
    let interpreted = InterpretedParallel::new(&model).evaluate(&x, &motion, &motion);
    let generated = HorizontalRodDelta::tick(&x, &motion, &motion).map_err(KinematicsError::from);
    for (who, result) in [
        ("interpreted", interpreted.err()),
        ("generated", generated.err()),
    ] {
        match result {
            Some(KinematicsError::Singular { condition }) => {
                assert!(
                    !condition.is_nan() && condition > SINGULAR_CONDITION,
                    "{who}: condition {condition:e}"
                );
                println!("{who}: Singular, condition {condition:.3e}");
            }
            other => panic!("{who}: {other:?}"),
        }
    }
    // 1 mm below the singular pose both answer, finite and alike, ill-conditioned.
    let below = [x[0], x[1], x[2] - 1e-3];
    let r = InterpretedParallel::new(&model)
        .evaluate(&below, &motion, &motion)
        .expect("1 mm from the singularity");
    let g = HorizontalRodDelta::tick(&below, &motion, &motion).expect("1 mm from it");
    assert!(
        g.q.iter()
            .chain(&g.qd)
            .chain(&g.qdd)
            .chain(&g.gravity)
            .chain(g.jacobian_inverse.iter().flatten())
            .all(|v| v.is_finite())
    );
    // Near the singularity the platform forces are ill-conditioned (about 1e2 here): the
    // agreement is that of the regular boxes times it.
    assert!(relative(&g.q, &r.q, false) < 1e-12);
    assert!(
        relative(&g.gravity, &r.gravity, false) < 1e-10,
        "{:?} vs {:?}",
        g.gravity,
        r.gravity
    );
    let j = nalgebra::Matrix3::from_fn(|a, b| g.jacobian_inverse[a][b]);
    let s = j.singular_values();
    println!("1 mm below: cond (J_e^b)^-1 = {:.1e}", s.max() / s.min());
    assert!(s.max() / s.min() > 50.0);
}

/// At the singular actuators the spheres touch: both closed forms give one mode (or two
/// within rounding of each other), the singular pose, finite.
#[test]
fn closed_form_dgm_at_horizontal_rods_finds_the_double_mode() {
    let model = model();
    let x = singular_pose();
    let mut data = ParallelData::new(&model);
    // The IGM alone (the evaluation refuses at the singularity; the chains are regular).
    rt::compute_igm(&model, &mut data, &x).expect("the chains reach it");
    let q = HorizontalRodDelta::igm(&x).expect("the chains reach it").q;
    let generated = HorizontalRodDelta::dgm_closed_form(&q).expect("no error");
    let interpreted = rt::dgm_three_spheres(&model, &mut data, &q).expect("no error");
    assert_eq!(generated.count, interpreted.len());
    assert!((1..=2).contains(&generated.count), "{generated:?}");
    for (g, r) in generated.as_slice().iter().zip(&interpreted) {
        assert!(
            g.x.iter()
                .chain(g.chain_q.iter().flatten())
                .all(|v| v.is_finite())
        );
        agree(
            "horizontal rods closed form",
            relative(&g.x, &r.x, false),
            1e-12,
        )
        .unwrap_or_else(|e| panic!("{e}"));
        // Near a tangency the root moves as the square root of rounding: 1e-7 m of 0.4 m.
        assert!(relative(&g.x, &x, false) < 1e-7, "{:?} vs {x:?}", g.x);
    }
}
