//! The generated closed-form DGM of the two Deltas (`dgm_closed_form`, three spheres) against
//! the interpreter's (`dgm_three_spheres`) and against the numeric DGM, which shares no code
//! with it, on 10,000 random poses each: the same modes from both closed forms, the pose the
//! actuators came from among them, each mode's loop closed (the generated `loop_closure` at
//! its state) and Newton on the loop closure from near each mode back on it; on every fifth
//! case (2,000) every mode the multi-start numeric search (`assembly_modes`) finds among them,
//! pose and passive joints (the search can miss one: those cases are counted). Tolerances: the roots are well conditioned on
//! these boxes (the rods far from the centres' plane), so 1e-12 relative between the two
//! closed forms (the same algorithm, reassociated) and 1e-9 m against the numeric DGM
//! (Newton's tolerance, 1e-12 m on the residual, times the conditioning).

use super::{
    DELTA, LINEAR_DELTA, MECHANISM, MODELS, Mechanism, agree, at_least, reached, relative, run,
    unit3,
};
use agebot::generated::{Delta, LinearDelta};
use agebot_model::model::ParallelModel;
use agebot_model::runtime::parallel::{self as rt, ParallelData};
use proptest::test_runner::TestCaseError;

thread_local! {
    /// The running test's case number (the numeric search runs on every fifth).
    static CASE: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

macro_rules! closed_form_agreement {
    ($name:ident, $ty:ident) => {
        fn $name(model: &ParallelModel, mech: &Mechanism, u: &[f64]) -> Result<(), TestCaseError> {
            const M: usize = $ty::M;
            MECHANISM.set(stringify!($ty));
            let x: [f64; M] = std::array::from_fn(|k| model.home[k] + mech.span[k] * u[k]);
            let q = $ty::igm(&x)
                .map_err(|e| TestCaseError::fail(format!("{x:?}: {e:?}")))?
                .q;
            let generated = $ty::dgm_closed_form(&q)
                .map_err(|e| TestCaseError::fail(format!("{q:?}: {e:?}")))?;
            let mut data = ParallelData::new(model);
            let interpreted = rt::dgm_three_spheres(model, &mut data, &q)
                .map_err(|e| TestCaseError::fail(e.to_string()))?;
            let modes = generated.as_slice();
            proptest::prop_assert_eq!(modes.len(), interpreted.len(), "at {:?}", q);
            reached("closed form");
            for (g, r) in modes.iter().zip(&interpreted) {
                agree("closed-form x", relative(&g.x, &r.x, false), 1e-12)?;
                let passive: Vec<f64> = g.chain_q.iter().flat_map(|c| c[1..].to_vec()).collect();
                agree(
                    "closed-form passive",
                    relative(&passive, &r.passive.concat(), true),
                    1e-12,
                )?;
                // The loop closes at the mode's state (the generated loop closure, eq. of
                // paper §I-B, not the closed form's code).
                let (residual, _) = $ty::loop_closure(&q, &g.state);
                let gap = residual.iter().map(|v| v.abs()).fold(0.0, f64::max);
                agree("closed-form loop closure", gap, 1e-12)?;
                agree("closed-form residual", g.residual, 1e-12)?;
                proptest::prop_assert_eq!(g.iterations, 0);
            }
            // The pose the actuators came from is a mode.
            let home = modes
                .iter()
                .map(|g| relative(&g.x, &x, false))
                .fold(f64::INFINITY, f64::min);
            agree("closed-form finds x", home, 1e-12)?;
            // Every mode the numeric search finds is one of the closed form's, with the same
            // passive joints up to the universal joint's other representation of the same rod
            // (`t2 + pi`, `pi - t3`), which Newton may converge to. The search can miss a mode
            // (a grid of seeds, not a proof): a closed-form mode it misses is counted (and
            // was confirmed by the Newton solve above).
            // Every mode: Newton on the loop closure (the generated `dgm_from`, not the closed
            // form's code) from its state moved 1 % of a rod comes back to it.
            let rod = model.chains[0].serial.joints[2].dh.a.abs();
            for g in modes {
                let mut start = g.state;
                start.position = start.position.map(|v| v + 0.01 * rod);
                let n = $ty::dgm_from(&q, &start, 50)
                    .map_err(|e| TestCaseError::fail(format!("q = {q:?}: {e:?}")))?;
                agree(
                    "closed-form vs Newton from near it",
                    relative(&g.x, &n.x, false),
                    1e-9,
                )?;
            }
            reached("newton from each mode");
            // The multi-start search (about 10 ms a case) on every fifth case.
            let case = CASE.get();
            CASE.set(case + 1);
            if case % 5 != 0 {
                return Ok(());
            }
            let numeric =
                rt::assembly_modes(model, &q).map_err(|e| TestCaseError::fail(e.to_string()))?;
            for n in &numeric {
                let g = modes
                    .iter()
                    .min_by(|a, b| {
                        relative(&a.x, &n.x, false).total_cmp(&relative(&b.x, &n.x, false))
                    })
                    .ok_or_else(|| {
                        TestCaseError::fail(format!("q = {q:?}: no closed-form mode"))
                    })?;
                agree(
                    "closed-form vs numeric x",
                    relative(&g.x, &n.x, false),
                    1e-9,
                )?;
                let passive: Vec<f64> = g.chain_q.iter().flat_map(|c| c[1..].to_vec()).collect();
                let other: Vec<f64> = g
                    .chain_q
                    .iter()
                    .flat_map(|c| [c[1] + std::f64::consts::PI, std::f64::consts::PI - c[2]])
                    .collect();
                let found = n.passive.concat();
                let difference: f64 = found
                    .chunks(2)
                    .zip(passive.chunks(2).zip(other.chunks(2)))
                    .map(|(f, (a, b))| relative(f, a, true).min(relative(f, b, true)))
                    .fold(0.0, f64::max);
                agree("closed-form vs numeric passive", difference, 1e-9)?;
            }
            if numeric.len() < modes.len() {
                reached("modes the numeric search missed");
            }
            proptest::prop_assert!(!numeric.is_empty() && numeric.len() <= modes.len());
            reached("numeric modes");
            Ok(())
        }
    };
}

closed_form_agreement!(delta_closed_form_agrees, Delta);
closed_form_agreement!(linear_delta_closed_form_agrees, LinearDelta);

#[test]
fn delta_closed_form_dgm_equals_interpreted_and_numeric() {
    run(10_000, unit3(), |u| {
        delta_closed_form_agrees(&MODELS[5], &DELTA, &u)
    });
    at_least(
        "Delta",
        &[
            ("closed form", 10_000),
            ("newton from each mode", 10_000),
            ("numeric modes", 2_000),
            ("modes the numeric search missed", 0),
        ],
    );
}

#[test]
fn linear_delta_closed_form_dgm_equals_interpreted_and_numeric() {
    run(10_000, unit3(), |u| {
        linear_delta_closed_form_agrees(&MODELS[6], &LINEAR_DELTA, &u)
    });
    at_least(
        "LinearDelta",
        &[
            ("closed form", 10_000),
            ("newton from each mode", 10_000),
            ("numeric modes", 2_000),
            ("modes the numeric search missed", 0),
        ],
    );
}

/// The generated closed form refuses as the interpreter's: a non-finite `q` (`NonFinite`), and
/// carriages whose spheres do not meet (no mode, not an error).
#[test]
fn closed_form_dgm_refusals_are_the_interpreters() {
    let model = &MODELS[5];
    let mut data = ParallelData::new(model);
    let err = Delta::dgm_closed_form(&[f64::NAN, 0.0, 0.0]).unwrap_err();
    let reference = rt::dgm_three_spheres(model, &mut data, &[f64::NAN, 0.0, 0.0]).unwrap_err();
    assert_eq!(agebot_model::runtime::KinematicsError::from(err), reference);
    // The linear Delta with carriage 3 five metres along its rail from the others: its sphere
    // is farther from theirs than any two rods reach.
    let linear = &MODELS[6];
    let mut data = ParallelData::new(linear);
    let apart = [0.0, 0.0, 5.0];
    let none = LinearDelta::dgm_closed_form(&apart).expect("no error");
    assert_eq!(none.count, 0);
    assert!(none.as_slice().is_empty());
    assert!(
        rt::dgm_three_spheres(linear, &mut data, &apart)
            .expect("no error")
            .is_empty()
    );
}
