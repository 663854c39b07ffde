//! Criterion benchmarks of the dynamics (issue 17): the PUMA 560's and the Panda's generated
//! `mass_matrix`, `nonlinear_effects`, `inverse_dynamics` and `forward_dynamics` against the
//! interpreter doing the same work with a reused workspace (CRBA, RNEA with qdd = 0, RNEA,
//! LDL^T of M), and against the floor of one bare `f64::sin_cos` per joint; the AGEBOT
//! wrist's actuator-space `mass_matrix` and its inverse dynamics from the pose (IGM, IIGM,
//! closure statics) likewise, against three `sin_cos`; the whole AGEBOT's (the wrist mounted
//! on the arm) generated `inverse_dynamics` and `mass_matrix` over its seven actuators against
//! the interpreter's `configuration_inverse_dynamics` and `actuator_dynamics`, against seven
//! `sin_cos`. In one run, read as ratios.
//!
//! Run: `cargo bench --bench dynamics`. Figures and the machine: docs/benchmarks.md.

use agebot::generated::{AgebotWhole, AgebotWrist, PandaArm, Puma560Arm};
use agebot_model::model::PartId;
use agebot_model::model::Robot;
use agebot_model::runtime::parallel::{self as parallel, ParallelData};
use agebot_model::runtime::whole::{self, Workspace};
use agebot_model::runtime::{
    SerialData, compute_inverse_dynamics, compute_mass_matrix, compute_nonlinear_effects,
    forward_dynamics,
};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn robot(file: &str) -> Robot {
    let path = format!("{}/../{file}", env!("CARGO_MANIFEST_DIR"));
    Robot::from_path(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// Three joint vectors to one (`q, qd, qdd` or `q, qd, tau`).
type Three<const N: usize, R> = fn(&[f64; N], &[f64; N], &[f64; N]) -> R;

/// The generated functions of one arm, by their signatures.
struct Generated<const N: usize> {
    mass_matrix: fn(&[f64; N]) -> [[f64; N]; N],
    nonlinear_effects: fn(&[f64; N], &[f64; N]) -> [f64; N],
    inverse_dynamics: Three<N, [f64; N]>,
    forward_dynamics: Three<N, Result<[f64; N], agebot_model::__private::KinematicsError>>,
}

fn bench_arm<const N: usize>(c: &mut Criterion, name: &str, file: &str, g: &Generated<N>) {
    let model = robot(file).serial[0].clone();
    let mut data = SerialData::new(&model);
    let q: [f64; N] = std::array::from_fn(|k| 0.3 + 0.37 * k as f64 * (-1.0f64).powi(k as i32));
    let qd: [f64; N] = std::array::from_fn(|k| 0.2 - 0.11 * k as f64);
    let qdd: [f64; N] = std::array::from_fn(|k| 0.5 - 0.2 * k as f64);
    let tau = (g.inverse_dynamics)(&q, &qd, &qdd);
    let mut group = c.benchmark_group(format!("dynamics/{name}"));
    group.bench_function(format!("sin_cos_x{N}"), |b| {
        b.iter(|| black_box(&q).map(f64::sin_cos));
    });
    group.bench_function("generated/mass_matrix", |b| {
        b.iter(|| (g.mass_matrix)(black_box(&q)))
    });
    group.bench_function("interpreted/mass_matrix", |b| {
        b.iter(|| compute_mass_matrix(&model, &mut data, black_box(&q))[(0, 1)])
    });
    group.bench_function("generated/nonlinear_effects", |b| {
        b.iter(|| (g.nonlinear_effects)(black_box(&q), black_box(&qd)))
    });
    group.bench_function("interpreted/nonlinear_effects", |b| {
        b.iter(|| compute_nonlinear_effects(&model, &mut data, black_box(&q), black_box(&qd))[1])
    });
    group.bench_function("generated/inverse_dynamics", |b| {
        b.iter(|| (g.inverse_dynamics)(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    group.bench_function("interpreted/inverse_dynamics", |b| {
        b.iter(|| {
            compute_inverse_dynamics(
                &model,
                &mut data,
                black_box(&q),
                black_box(&qd),
                black_box(&qdd),
            )[1]
        })
    });
    group.bench_function("generated/forward_dynamics", |b| {
        b.iter(|| (g.forward_dynamics)(black_box(&q), black_box(&qd), black_box(&tau)))
    });
    group.bench_function("interpreted/forward_dynamics", |b| {
        b.iter(|| {
            forward_dynamics(
                &model,
                &mut data,
                black_box(&q),
                black_box(&qd),
                black_box(&tau),
            )
            .map(|qdd| qdd[1])
        })
    });
    group.finish();
}

fn bench_puma(c: &mut Criterion) {
    let g = Generated {
        mass_matrix: Puma560Arm::mass_matrix,
        nonlinear_effects: Puma560Arm::nonlinear_effects,
        inverse_dynamics: Puma560Arm::inverse_dynamics,
        forward_dynamics: Puma560Arm::forward_dynamics,
    };
    bench_arm(c, "puma560", "robots/puma560.yaml", &g);
}

fn bench_panda(c: &mut Criterion) {
    let g = Generated {
        mass_matrix: PandaArm::mass_matrix,
        nonlinear_effects: PandaArm::nonlinear_effects,
        inverse_dynamics: PandaArm::inverse_dynamics,
        forward_dynamics: PandaArm::forward_dynamics,
    };
    bench_arm(c, "panda", "robots/panda.yaml", &g);
}

/// The wrist: `M_a(x)` (m + 1 IIGMs and m + 1 inverse dynamics through the closure) and the
/// inverse dynamics from the pose (the generated `igm` then `inverse_dynamics`; the
/// interpreter computes its configuration inside).
fn bench_wrist(c: &mut Criterion) {
    let model = robot("robots/agebot.yaml")
        .parallel_part("wrist")
        .expect("the wrist")
        .clone();
    let mut data = ParallelData::new(&model);
    let (x, xd, xdd): ([f64; 3], [f64; 3], [f64; 3]) =
        ([0.1, -0.2, 0.3], [0.5, 0.2, -0.1], [1.0, 2.0, 3.0]);
    let mut group = c.benchmark_group("dynamics/wrist");
    group.bench_function("sin_cos_x3", |b| {
        b.iter(|| black_box(&x).map(f64::sin_cos));
    });
    group.bench_function("generated/mass_matrix", |b| {
        b.iter(|| AgebotWrist::mass_matrix(black_box(&x)).map(|m| m[0][1]))
    });
    group.bench_function("interpreted/mass_matrix", |b| {
        b.iter(|| parallel::mass_matrix(&model, &mut data, black_box(&x)).map(|m| m[(0, 1)]))
    });
    group.bench_function("generated/inverse_dynamics", |b| {
        b.iter(|| {
            let x = black_box(&x);
            AgebotWrist::igm(x).and_then(|ik| {
                AgebotWrist::inverse_dynamics(x, &ik.chain_q, black_box(&xd), black_box(&xdd))
            })
        })
    });
    group.bench_function("interpreted/inverse_dynamics", |b| {
        b.iter(|| {
            parallel::compute_inverse_dynamics(
                &model,
                &mut data,
                black_box(&x),
                black_box(&xd),
                black_box(&xdd),
            )[1]
        })
    });
    group.finish();
}

/// The whole AGEBOT at one configuration of its whole IGM, moving: the generated functions
/// take the configuration (chain joints included, from the IGM) and the actuator rates; the
/// interpreter places its workspace at the configuration (the chains' IGMs again) and takes
/// the configuration's rates.
fn bench_whole(c: &mut Criterion) {
    let robot = robot("robots/agebot.yaml");
    let mut ws = Workspace::new(&robot);
    let x = [-0.5, 1.7, 0.2, 0.6, 0.2, -0.1, 0.3];
    let configuration = whole::igm(&robot, &mut ws, &x, None).expect("reachable");
    let coordinates = ws.coordinates();
    let mut config = Vec::new();
    for &id in &robot.composition.order {
        match id {
            PartId::Serial(i) => config.extend(&coordinates.serial[i]),
            PartId::Parallel(i) => config.extend(&coordinates.parallel[i]),
        }
    }
    for &id in &robot.composition.order {
        if let PartId::Parallel(i) = id {
            config.extend(coordinates.chains[i].iter().flatten());
        }
    }
    let config: [f64; AgebotWhole::NC] = config.try_into().expect("the layout");
    let (qd, qdd) = (
        [0.1, 0.2, -0.1, 0.3, 0.02, -0.01, 0.03],
        [0.5, -0.4, 0.3, 0.2, 0.1, 0.2, -0.1],
    );
    let ud = whole::configuration_rates(&robot, &mut ws, &configuration, &qd).unwrap();
    let udd = whole::actuator_dynamics(&robot, &mut ws, &configuration, &ud)
        .unwrap()
        .configuration_accelerations(&nalgebra::DVector::from_column_slice(&qdd))
        .unwrap();
    let udd: Vec<f64> = udd.iter().copied().collect();
    let mut group = c.benchmark_group("dynamics/whole_agebot");
    group.bench_function("sin_cos_x7", |b| {
        b.iter(|| black_box(&x).map(f64::sin_cos));
    });
    group.bench_function("generated/inverse_dynamics", |b| {
        b.iter(|| {
            AgebotWhole::inverse_dynamics(black_box(&config), black_box(&qd), black_box(&qdd))
        })
    });
    group.bench_function("interpreted/inverse_dynamics", |b| {
        b.iter(|| {
            whole::configuration_inverse_dynamics(
                &robot,
                &mut ws,
                black_box(&configuration),
                black_box(&ud),
                black_box(&udd),
            )
            .map(|t| t[1])
        })
    });
    group.bench_function("generated/mass_matrix", |b| {
        b.iter(|| AgebotWhole::mass_matrix(black_box(&config)).map(|m| m[0][1]))
    });
    group.bench_function("interpreted/mass_matrix", |b| {
        b.iter(|| {
            whole::actuator_dynamics(&robot, &mut ws, black_box(&configuration), black_box(&ud))
                .map(|d| d.mass_matrix[(0, 1)])
        })
    });
    group.finish();
}

criterion_group!(benches, bench_puma, bench_panda, bench_wrist, bench_whole);
criterion_main!(benches);
