//! Criterion benchmarks of the AGEBOT arm, reported as ratios within one run.
//!
//! `sin_cos_x3` is the trigonometric floor of the arm (three revolute joints): every figure is
//! read against it, measured in the same run, not assumed. The peer is the `k` crate (openrr),
//! the Rust kinematics library users would pick, with the same arm built from the paper's
//! table; its Jacobian is checked equal to ours before timing.
//!
//! Run: `cargo bench --bench kinematics`. Figures and the machine: docs/benchmarks.md.

use agebot::generated::{AgebotArm, AgebotWrist};
use agebot_model::model::{Robot, SerialModel};
use agebot_model::runtime::parallel::{self as parallel, ParallelData};
use agebot_model::runtime::{
    SerialData, compute_gravity, compute_jacobian, compute_jacobian_dot, forward_kinematics,
};
use criterion::{Criterion, criterion_group, criterion_main};
use k::nalgebra as kna;
use std::hint::black_box;

const Q: [f64; 4] = [0.1, 0.4, -0.7, 1.1];
const QD: [f64; 4] = [0.2, -0.3, 0.5, 0.1];

fn arm() -> SerialModel {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/agebot.yaml");
    Robot::from_path(path)
        .expect("robots/agebot.yaml is valid")
        .serial[0]
        .clone()
}

/// The AGEBOT arm in `k`: each node is the fixed part of the previous DH row, then its joint
/// moves about (or along) its local z, so `T = prod(origin_i * motion_i(q_i))` equals the DH
/// product `Rz(theta) Tz(d) Tx(a) Rx(alpha)` row by row.
fn k_arm() -> k::SerialChain<f64> {
    let z = kna::Vector3::z_axis();
    let node = |name: &str, origin: kna::Isometry3<f64>, joint: k::JointType<f64>| {
        k::NodeBuilder::new()
            .name(name)
            .origin(origin)
            .joint_type(joint)
            .into_node()
    };
    let tx = |a: f64| kna::Isometry3::translation(a, 0.0, 0.0);
    let carriage =
        kna::Isometry3::rotation(kna::Vector3::z() * std::f64::consts::FRAC_PI_2) * tx(0.26);
    let d1 = node(
        "d1",
        kna::Isometry3::identity(),
        k::JointType::Linear { axis: z },
    );
    let t1 = node("theta1", carriage, k::JointType::Rotational { axis: z });
    let t2 = node("theta2", tx(0.67), k::JointType::Rotational { axis: z });
    let t3 = node("theta3", tx(0.44), k::JointType::Rotational { axis: z });
    let flange = node("flange", tx(0.84), k::JointType::Fixed);
    k::connect![d1 => t1 => t2 => t3 => flange];
    k::SerialChain::new_unchecked(k::Chain::from_root(d1))
}

fn k_jacobian(chain: &k::SerialChain<f64>, q: &[f64; 4]) -> kna::DMatrix<f64> {
    chain.set_joint_positions_unchecked(q);
    chain.update_transforms();
    k::jacobian(chain)
}

fn bench_arm(c: &mut Criterion) {
    let model = arm();
    let mut data = SerialData::new(&model);
    let chain = k_arm();
    let ours = AgebotArm::jacobian(&Q);
    let theirs = k_jacobian(&chain, &Q);
    for r in 0..6 {
        for col in 0..4 {
            assert!(
                (ours[r][col] - theirs[(r, col)]).abs() < 1e-12,
                "k and agebot disagree on J[{r}][{col}]"
            );
        }
    }

    let mut group = c.benchmark_group("arm");
    group.bench_function("sin_cos_x3", |b| {
        b.iter(|| {
            let q = black_box(&Q);
            (q[1].sin_cos(), q[2].sin_cos(), q[3].sin_cos())
        });
    });
    group.bench_function("generated/pose", |b| {
        b.iter(|| AgebotArm::pose(black_box(&Q)))
    });
    group.bench_function("generated/jacobian", |b| {
        b.iter(|| AgebotArm::jacobian(black_box(&Q)))
    });
    group.bench_function("generated/jacobian_dot", |b| {
        b.iter(|| AgebotArm::jacobian_dot(black_box(&Q), black_box(&QD)))
    });
    group.bench_function("generated/gravity", |b| {
        b.iter(|| AgebotArm::gravity(black_box(&Q)))
    });
    // A controller tick: pose + Jacobian + its derivative + gravity.
    group.bench_function("generated/tick", |b| {
        b.iter(|| AgebotArm::tick(black_box(&Q), black_box(&QD)))
    });
    group.bench_function("interpreted/pose", |b| {
        b.iter(|| forward_kinematics(&model, &mut data, black_box(&Q)).pos.x)
    });
    group.bench_function("interpreted/jacobian", |b| {
        b.iter(|| compute_jacobian(&model, &mut data, black_box(&Q))[(0, 1)])
    });
    group.bench_function("interpreted/tick", |b| {
        b.iter(|| {
            let q = black_box(&Q);
            let j = compute_jacobian(&model, &mut data, q)[(0, 1)];
            let jd = compute_jacobian_dot(&model, &mut data, q, black_box(&QD))[(0, 1)];
            let g = compute_gravity(&model, &mut data, q)[1];
            j + jd + g
        });
    });
    // The facade's tick (issue 19: at most 1.2 x the interpreter's tick it wraps): the same
    // three calls, plus its length and finiteness checks and the tool frame's pose.
    let facade = agebot_model::facade::Robot::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robots/agebot.yaml"
    ))
    .expect("robots/agebot.yaml is valid");
    let mut handle = facade.part("arm").expect("the AGEBOT has an arm");
    let facade_arm = handle.as_serial_mut().expect("the arm is serial");
    group.bench_function("facade/tick", |b| {
        b.iter(|| {
            let t = facade_arm
                .tick(black_box(&Q), black_box(&QD))
                .expect("a valid state");
            t.jacobian[(0, 1)] + t.jacobian_dot[(0, 1)] + t.gravity[1]
        });
    });
    group.bench_function("k/fk_jacobian", |b| {
        b.iter(|| k_jacobian(&chain, black_box(&Q))[(0, 1)])
    });
    group.finish();
}

/// The wrist: a controller tick (IGM + IIGM velocities and accelerations + gravity) and the
/// DGM from the previous tick's solution along a 1 kHz motion.
fn bench_wrist(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/agebot.yaml");
    let robot = Robot::from_path(path).expect("robots/agebot.yaml is valid");
    let model = robot.parallel_part("wrist").expect("the wrist").clone();
    let mut data = ParallelData::new(&model);
    let (x, xd, xdd): ([f64; 3], [f64; 3], [f64; 3]) =
        ([0.1, -0.2, 0.3], [0.5, 0.2, -0.1], [1.0, 2.0, 3.0]);
    // A 1 kHz motion at 1 rad/s: consecutive poses 1 mrad apart.
    let pose = |k: usize| {
        let t = k as f64 * 1e-3;
        [
            0.1 + 0.2 * t.sin(),
            -0.2 + 0.1 * t.cos(),
            0.3 * (2.0 * t).sin(),
        ]
    };
    let qs: Vec<[f64; 3]> = (0..1024)
        .map(|k| AgebotWrist::igm(&pose(k)).expect("reachable").q)
        .collect();
    // Each state is the previous tick's solution, as a controller keeps it (from the second
    // on, with the reduced DGM's linearisation).
    let mut states = vec![AgebotWrist::dgm(&qs[0], &pose(0)).expect("converges").state];
    for k in 1..1024 {
        let previous = states[k - 1];
        let next = AgebotWrist::dgm_from(&qs[k], &previous, 10).expect("converges");
        states.push(next.state);
    }

    let mut group = c.benchmark_group("wrist");
    group.bench_function("sin_cos_x3", |b| {
        b.iter(|| {
            let x = black_box(&x);
            (x[0].sin_cos(), x[1].sin_cos(), x[2].sin_cos())
        });
    });
    group.bench_function("generated/tick", |b| {
        b.iter(|| AgebotWrist::tick(black_box(&x), black_box(&xd), black_box(&xdd)))
    });
    group.bench_function("interpreted/tick", |b| {
        b.iter(|| {
            parallel::compute_configuration(&model, &mut data, black_box(&x)).expect("regular");
            let qdd = parallel::compute_accelerations(
                &model,
                &mut data,
                &x,
                black_box(&xd),
                black_box(&xdd),
            )[0];
            qdd + parallel::compute_gravity(&model, &mut data)[0]
        });
    });
    let mut k = 0;
    group.bench_function("generated/dgm_from_previous_tick", |b| {
        b.iter(|| {
            k = (k + 1) % 1023;
            AgebotWrist::dgm_from(black_box(&qs[k + 1]), &states[k], 10).map(|s| s.x[0])
        });
    });
    // The same ticks by the 9 x 9 loop closure: from the other passive representation of the
    // same rods (`theta_i1 + pi`, `pi - theta_i2`) the reduced solve declines at once.
    let flipped: Vec<_> = states
        .iter()
        .map(|s| {
            let mut f = *s;
            for c in &mut f.chain_q {
                (c[1], c[2]) = (c[1] + std::f64::consts::PI, std::f64::consts::PI - c[2]);
            }
            f
        })
        .collect();
    group.bench_function("generated/dgm_from_previous_tick_loop_closure", |b| {
        b.iter(|| {
            k = (k + 1) % 1023;
            AgebotWrist::dgm_from(black_box(&qs[k + 1]), &flipped[k], 10).map(|s| s.x[0])
        });
    });
    group.finish();
}

/// The build-time cost of the generator itself: trace, fold, schedule and emit one part
/// (what `#[derive(Robot)]` spends per part, before rustc compiles the output).
fn bench_codegen(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/agebot.yaml");
    let text = std::fs::read_to_string(path).expect("robots/agebot.yaml");
    let robot = Robot::from_str("robots/agebot.yaml", &text).expect("valid");
    let ident = proc_macro2::Ident::new("AgebotArm", proc_macro2::Span::call_site());
    let source = agebot_model::codegen::Source {
        display_name: "robots/agebot.yaml",
        absolute_path: None,
        text: &text,
    };
    let mut group = c.benchmark_group("codegen");
    group.sample_size(20);
    group.bench_function("load_and_validate", |b| {
        b.iter(|| Robot::from_str("robots/agebot.yaml", black_box(&text)).is_ok())
    });
    group.bench_function("expand_arm", |b| {
        b.iter(|| {
            agebot_model::codegen::expand(&robot, "arm", &ident, &source)
                .map(|t| t.into_iter().count())
        })
    });
    group.finish();
}

criterion_group!(benches, bench_arm, bench_wrist, bench_codegen);
criterion_main!(benches);
