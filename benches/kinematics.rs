//! Criterion benchmarks of the serial models, reported as ratios within one run.
//!
//! `sin_cos_x3` is the trigonometric floor of the AGEBOT arm (three revolute joints): every
//! other figure is read against it, measured in the same run, not assumed.
//!
//! Run: `cargo bench --bench kinematics`.

use agebot_model::model::Robot;
use agebot_model::runtime::{SerialData, compute_gravity, compute_jacobian, compute_jacobian_dot};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn arm() -> agebot_model::model::SerialModel {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/agebot.yaml");
    Robot::from_path(path)
        .expect("robots/agebot.yaml is valid")
        .serial[0]
        .clone()
}

fn bench_arm(c: &mut Criterion) {
    let arm = arm();
    let mut data = SerialData::new(&arm);
    let q: [f64; 4] = [0.1, 0.4, -0.7, 1.1];
    let qd = [0.2, -0.3, 0.5, 0.1];
    let mut group = c.benchmark_group("arm");
    group.bench_function("sin_cos_x3", |b| {
        b.iter(|| {
            let q = black_box(&q);
            (q[1].sin_cos(), q[2].sin_cos(), q[3].sin_cos())
        });
    });
    group.bench_function("interpreted/jacobian", |b| {
        b.iter(|| compute_jacobian(&arm, &mut data, black_box(&q))[(0, 1)]);
    });
    group.bench_function("interpreted/tick", |b| {
        // A controller tick: pose + Jacobian + its derivative + gravity.
        b.iter(|| {
            let q = black_box(&q);
            let j = compute_jacobian(&arm, &mut data, q)[(0, 1)];
            let jd = compute_jacobian_dot(&arm, &mut data, q, black_box(&qd))[(0, 1)];
            let g = compute_gravity(&arm, &mut data, q)[1];
            j + jd + g
        });
    });
    group.finish();
}

criterion_group!(benches, bench_arm);
criterion_main!(benches);
