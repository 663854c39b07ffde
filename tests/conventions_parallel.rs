//! A parallel part's chains in the three joint conventions: the AGEBOT wrist of
//! `robots/agebot.yaml` (standard DH rows) written again in modified DH, as URDF-style joints
//! with the DH frames' axes, and as URDF-style joints in turned frames (no joint about or
//! along its frame's z axis, every body in other axes, the chain's `end` off the last frame's
//! origin). Each is the same mechanism, so every quantity must agree with the DH file's, on
//! both backends (the turned file is compiled by the derive here). The oracle is the bundled
//! file, which shares none of the new files' numbers; the lowering's own test
//! (`model::lowering::tests`) checks random chains against Rodrigues' formula.

mod common;

use agebot_model::backend::{InterpretedParallel, ParallelBackend};
use agebot_model::model::{ParallelModel, Robot};
use agebot_model::runtime::parallel::{ParallelData, mass_matrix};
use common::repo_path;

/// The wrist with URDF-style joints in turned frames, compiled.
#[derive(agebot_derive::Robot)]
#[robot(path = "tests/fixtures/agebot-wrist-urdf-turned.yaml", part = "wrist")]
struct TurnedWrist;

fn wrist(file: &str) -> ParallelModel {
    Robot::from_path(repo_path(file))
        .unwrap_or_else(|e| panic!("{e}"))
        .parallel_part("wrist")
        .expect("the wrist")
        .clone()
}

/// Every quantity of the backend at one state, named.
fn quantities(
    b: &mut dyn ParallelBackend,
    x: &[f64],
    xd: &[f64],
    xdd: &[f64],
) -> Vec<(&'static str, Vec<f64>)> {
    let q = b.igm(x).expect("the pose is reachable");
    let dgm = b
        .dgm(&[q[0], q[3], q[6]], Some(x))
        .expect("the DGM converges");
    vec![
        ("igm", q.clone()),
        (
            "velocities",
            b.velocities(x, &q, xd).unwrap().as_slice().to_vec(),
        ),
        (
            "accelerations",
            b.accelerations(x, &q, xd, xdd).unwrap().as_slice().to_vec(),
        ),
        (
            "jacobian_inverse",
            b.jacobian_inverse(x, &q).unwrap().as_slice().to_vec(),
        ),
        ("gravity", b.gravity(x, &q).unwrap().as_slice().to_vec()),
        (
            "inverse_dynamics",
            b.inverse_dynamics(x, &q, xd, xdd)
                .unwrap()
                .as_slice()
                .to_vec(),
        ),
        ("potential_energy", vec![b.potential_energy(x, &q).unwrap()]),
        ("dgm", dgm.x),
    ]
}

fn assert_close(what: &str, expected: &[f64], got: &[f64], who: &str) {
    assert_eq!(expected.len(), got.len(), "{who}: {what} length");
    let scale = expected.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    for (e, g) in expected.iter().zip(got) {
        assert!(
            (e - g).abs() <= 1e-12 * scale,
            "{who}: {what} is {got:?}, the DH file's {expected:?}"
        );
    }
}

#[test]
fn the_wrist_with_chains_in_every_convention_agrees_with_its_dh_rows() {
    let reference = wrist("robots/agebot.yaml");
    let files = [
        "tests/fixtures/agebot-wrist-modified-dh.yaml",
        "tests/fixtures/agebot-wrist-urdf-style.yaml",
        "tests/fixtures/agebot-wrist-urdf-turned.yaml",
    ];
    let models: Vec<ParallelModel> = files.iter().map(|f| wrist(f)).collect();
    let mut backends: Vec<(String, Box<dyn ParallelBackend + '_>)> = models
        .iter()
        .zip(files)
        .map(|(m, f)| {
            let b: Box<dyn ParallelBackend> = Box::new(InterpretedParallel::new(m));
            (format!("interpreted {f}"), b)
        })
        .collect();
    backends.push(("generated urdf-turned".into(), Box::new(TurnedWrist)));
    let mut expected_backend = InterpretedParallel::new(&reference);
    let (mut data, mut reference_data) =
        (ParallelData::new(&models[2]), ParallelData::new(&reference));
    let mut cases = 0;
    for case in 0..200 {
        let v = |k: usize, span: f64| -> Vec<f64> {
            (0..3)
                .map(|i| ((case * 31 + k * 7 + i * 3) as f64 * 0.377).sin() * span)
                .collect()
        };
        let (x, xd, xdd) = (v(0, 0.35), v(1, 1.0), v(2, 3.0));
        let expected = quantities(&mut expected_backend, &x, &xd, &xdd);
        for (who, b) in &mut backends {
            for ((what, e), (_, got)) in expected.iter().zip(quantities(b.as_mut(), &x, &xd, &xdd))
            {
                assert_close(what, e, &got, who);
            }
        }
        let m_expected = mass_matrix(&reference, &mut reference_data, &x).unwrap();
        let m_got = mass_matrix(&models[2], &mut data, &x).unwrap();
        assert_close(
            "mass_matrix",
            m_expected.as_slice(),
            m_got.as_slice(),
            "interpreted urdf-turned",
        );
        cases += 1;
    }
    assert_eq!(cases, 200);
}

/// The chain's `end` is read: the turned file with D_i moved 1 mm along the rod no longer
/// agrees (so the test above could fail on a lowering that ignored it).
#[test]
fn a_chain_end_one_millimetre_off_is_seen() {
    let text = std::fs::read_to_string(repo_path("tests/fixtures/agebot-wrist-urdf-turned.yaml"))
        .unwrap()
        .replace("end: [0, 0, -0.1465]", "end: [0, 0, -0.1475]");
    let moved = Robot::from_str("turned, end moved", &text)
        .unwrap_or_else(|e| panic!("{e}"))
        .parallel_part("wrist")
        .unwrap()
        .clone();
    let reference = wrist("robots/agebot.yaml");
    let x = [0.1, -0.2, 0.15];
    let q = InterpretedParallel::new(&moved).igm(&x).unwrap();
    let q_ref = InterpretedParallel::new(&reference).igm(&x).unwrap();
    let slider_shift = (q[0] - q_ref[0]).abs();
    assert!(
        slider_shift > 1e-4,
        "a 1 mm longer rod moved the slider by {slider_shift:e} m"
    );
}
