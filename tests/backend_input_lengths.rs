//! A slice of the wrong length through the backend traits is the same typed error from both
//! backends: `KinematicsError::InputLength` naming the first input of the wrong length, with
//! the length the part takes and the one given. Generated adapters once zero-padded a short
//! slice into a plausible answer (a pose for `q = [0.1]` on a 4-joint arm) while the
//! interpreter panicked on an assertion. Every compiled-in part, every method, every slice
//! argument, one value short, one too many and empty.

mod common;

use agebot::generated::{COMPILED, Constructor};
use agebot_model::backend::{
    InterpretedParallel, InterpretedSerial, ParallelBackend, SerialBackend,
};
use agebot_model::runtime::KinematicsError;

type SerialCall = fn(&mut dyn SerialBackend, &[&[f64]]) -> Option<KinematicsError>;
type ParallelCall = fn(&mut dyn ParallelBackend, &[&[f64]]) -> Option<KinematicsError>;

/// Each method with the names of its slice arguments, in order (`x`, `xd`, `xdd` take one
/// value per task or platform coordinate, `chain_q` every chain's joints, the others nq or m).
const SERIAL: &[(&str, &[&str], SerialCall)] = &[
    ("pose", &["q"], |b, a| b.pose(a[0]).err()),
    ("task_coordinates", &["q"], |b, a| {
        b.task_coordinates(a[0]).err()
    }),
    ("jacobian", &["q"], |b, a| b.jacobian(a[0]).err()),
    ("jacobian_dot", &["q", "qd"], |b, a| {
        b.jacobian_dot(a[0], a[1]).err()
    }),
    ("gravity", &["q"], |b, a| b.gravity(a[0]).err()),
    ("potential_energy", &["q"], |b, a| {
        b.potential_energy(a[0]).err()
    }),
    ("joint_forces", &["q"], |b, a| {
        b.joint_forces(a[0], &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]).err()
    }),
    ("inverse_dynamics", &["q", "qd", "qdd"], |b, a| {
        b.inverse_dynamics(a[0], a[1], a[2]).err()
    }),
    ("mass_matrix", &["q"], |b, a| b.mass_matrix(a[0]).err()),
    ("nonlinear_effects", &["q", "qd"], |b, a| {
        b.nonlinear_effects(a[0], a[1]).err()
    }),
    ("forward_dynamics", &["q", "qd", "tau"], |b, a| {
        b.forward_dynamics(a[0], a[1], a[2]).err()
    }),
    ("igm", &["x", "seed"], |b, a| {
        b.igm(a[0], None, Some(a[1])).err()
    }),
    ("task_velocities", &["q", "xd"], |b, a| {
        b.task_velocities(a[0], a[1]).err()
    }),
    ("task_accelerations", &["q", "qd", "xdd"], |b, a| {
        b.task_accelerations(a[0], a[1], a[2]).err()
    }),
];

const PARALLEL: &[(&str, &[&str], ParallelCall)] = &[
    ("igm", &["x"], |b, a| b.igm(a[0]).err()),
    ("velocities", &["x", "chain_q", "xd"], |b, a| {
        b.velocities(a[0], a[1], a[2]).err()
    }),
    ("accelerations", &["x", "chain_q", "xd", "xdd"], |b, a| {
        b.accelerations(a[0], a[1], a[2], a[3]).err()
    }),
    ("jacobian_inverse", &["x", "chain_q"], |b, a| {
        b.jacobian_inverse(a[0], a[1]).err()
    }),
    ("gravity", &["x", "chain_q"], |b, a| {
        b.gravity(a[0], a[1]).err()
    }),
    (
        "inverse_dynamics",
        &["x", "chain_q", "xd", "xdd"],
        |b, a| b.inverse_dynamics(a[0], a[1], a[2], a[3]).err(),
    ),
    ("potential_energy", &["x", "chain_q"], |b, a| {
        b.potential_energy(a[0], a[1]).err()
    }),
    ("evaluate", &["x", "xd", "xdd"], |b, a| {
        b.evaluate(a[0], a[1], a[2]).err()
    }),
    ("dgm", &["q", "seed"], |b, a| b.dgm(a[0], Some(a[1])).err()),
];

/// For argument `wrong` of a call, the lengths to try instead of its own: one short, one too
/// many, none.
fn wrong_lengths(right: usize) -> Vec<usize> {
    let mut v = vec![right + 1];
    if right > 0 {
        v.push(0);
    }
    if right > 1 {
        v.push(right - 1);
    }
    v
}

/// Runs `call` on both backends with every argument at its length except `wrong`, which has
/// `found` values; both must answer `InputLength` for it, equal. Returns the checks made.
fn check_call(
    what: &str,
    names: &[&str],
    lengths: &[usize],
    mut call: impl FnMut(bool, &[&[f64]]) -> Option<KinematicsError>,
) -> usize {
    let mut checked = 0;
    for wrong in 0..names.len() {
        for found in wrong_lengths(lengths[wrong]) {
            let args: Vec<Vec<f64>> = lengths
                .iter()
                .enumerate()
                .map(|(k, &n)| vec![0.1; if k == wrong { found } else { n }])
                .collect();
            let slices: Vec<&[f64]> = args.iter().map(Vec::as_slice).collect();
            let expected = KinematicsError::InputLength {
                name: names[wrong].into(),
                expected: lengths[wrong],
                found,
            };
            let interpreted = call(false, &slices);
            let generated = call(true, &slices);
            assert_eq!(interpreted.as_ref(), Some(&expected), "{what}, interpreted");
            assert_eq!(generated.as_ref(), Some(&expected), "{what}, generated");
            checked += 1;
        }
    }
    checked
}

#[test]
fn a_wrong_length_is_the_same_typed_error_from_both_backends() {
    let (mut serial_parts, mut parallel_parts, mut checked) = (0, 0, 0);
    for c in COMPILED {
        let robot = common::load_bundled(c.file);
        match c.backend {
            Constructor::Serial(make) => {
                let model = robot.serial_part(c.part).expect("the part");
                let (n, m) = (model.nq(), model.task.len());
                let length = |name: &str| match name {
                    "x" | "xd" | "xdd" => m,
                    _ => n,
                };
                for (method, names, call) in SERIAL {
                    let lengths: Vec<usize> = names.iter().map(|a| length(a)).collect();
                    let what = format!("{} {} {method}", c.file, c.part);
                    checked += check_call(&what, names, &lengths, |generated, a| {
                        if generated {
                            call(&mut *make(), a)
                        } else {
                            call(&mut InterpretedSerial::new(model), a)
                        }
                    });
                }
                serial_parts += 1;
            }
            Constructor::Parallel(make) => {
                let model = robot.parallel_part(c.part).expect("the part");
                let joints = model.chains.iter().map(|ch| ch.nq()).sum();
                let length = |name: &str| match name {
                    "chain_q" => joints,
                    _ => model.dim(),
                };
                for (method, names, call) in PARALLEL {
                    let lengths: Vec<usize> = names.iter().map(|a| length(a)).collect();
                    let what = format!("{} {} {method}", c.file, c.part);
                    checked += check_call(&what, names, &lengths, |generated, a| {
                        if generated {
                            call(&mut *make(), a)
                        } else {
                            call(&mut InterpretedParallel::new(model), a)
                        }
                    });
                }
                parallel_parts += 1;
            }
        }
    }
    assert!(
        serial_parts >= 4 && parallel_parts >= 5,
        "{serial_parts} serial, {parallel_parts} parallel parts"
    );
    assert!(checked >= 400, "only {checked} calls checked");
}

#[test]
fn the_error_says_which_input_and_both_lengths() {
    let robot = common::agebot();
    let arm = robot.serial_part("arm").unwrap();
    let e = InterpretedSerial::new(arm).pose(&[0.1]).unwrap_err();
    assert_eq!(e.to_string(), "input `q` has 1 values; this part takes 4");
}
