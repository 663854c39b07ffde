//! The library's facade against what it wraps: one serial evaluation of the PUMA 560 at a
//! moving state through `Part::evaluate` (the typed result, limits, names, DIGM rows), against
//! the same interpreter calls made by hand on an `InterpretedSerial` (issue 19: at most 1.2x).
//!
//! `cargo bench -p agebot-bench --bench facade -- --warm-up-time 1 --measurement-time 3`

use agebot_model::backend::{InterpretedSerial, SerialBackend};
use agebot_model::runtime::{self, SerialData};
use agebot_model::{Robot, State};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn facade_vs_interpreter(c: &mut Criterion) {
    let robot = Robot::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robots/puma560.yaml"
    ))
    .expect("the bundled PUMA");
    let q = [0.1, -0.2, 0.3, -0.4, 0.5, -0.6];
    let qd = [0.2, 0.15, 0.1, 0.05, 0.0, -0.05];
    let qdd = [0.3, -0.29, 0.32, -0.27, 0.34, -0.25];
    let mut group = c.benchmark_group("facade_serial_evaluate");

    let mut part = robot.part("arm").expect("the arm");
    let state = State::joints(&q).with_qd(&qd).with_qdd(&qdd);
    group.bench_function("facade", |b| {
        b.iter(|| part.evaluate(black_box(&state)).expect("evaluates"));
    });

    let model = robot.model().serial_part("arm").expect("the arm");
    let mut backend = InterpretedSerial::new(model);
    let mut coriolis = SerialData::new(model);
    group.bench_function("interpreter_calls", |b| {
        b.iter(|| {
            let (q, qd, qdd) = (black_box(&q[..]), black_box(&qd[..]), black_box(&qdd[..]));
            let pose = backend.pose(q).unwrap();
            let x = backend.task_coordinates(q).unwrap();
            let jacobian = backend.jacobian(q).unwrap();
            let jacobian_dot = backend.jacobian_dot(q, qd).unwrap();
            let gravity = backend.gravity(q).unwrap();
            let energy = backend.potential_energy(q).unwrap();
            let tau = backend.inverse_dynamics(q, qd, qdd).unwrap();
            let condition = runtime::condition_number(&runtime::task_jacobian(model, &jacobian));
            let mass = backend.mass_matrix(q).unwrap();
            let h = backend.nonlinear_effects(q, qd).unwrap();
            let c = runtime::compute_coriolis_matrix(model, &mut coriolis, q, qd).clone();
            black_box((
                pose,
                x,
                jacobian_dot,
                gravity,
                energy,
                tau,
                condition,
                mass,
                h,
                c,
            ));
        });
    });
    group.finish();
}

criterion_group!(benches, facade_vs_interpreter);
criterion_main!(benches);
