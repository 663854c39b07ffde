//! Criterion benchmarks of the generated code of the robots that show the framework is generic
//! (the PUMA 560, Panda and UR5 arms, the hexaglide, the rotary Delta, the 3-RRR, and the whole-robot
//! statics of the two AGEBOT designs),
//! read as ratios within one run like the AGEBOT figures
//! of `benches/kinematics.rs`: against a floor of bare `f64::sin_cos` calls measured in the same
//! run (one per revolute joint of the arm, one per Euler angle of the platform), and against the
//! interpreter doing the same work with a reused workspace.
//!
//! Run: `cargo bench --bench generality`. Figures and the machine: docs/benchmarks.md.

use agebot::generated::{
    AgebotWhole, Delta, Hexaglide, PandaArm, Puma560Arm, ScaraWhole, ThreeRrr, Ur5Arm, Ur5UrdfArm,
};
use agebot_model::__private::SerialTick;
use agebot_model::model::Robot;
use agebot_model::runtime::parallel::{self as parallel, ParallelData};
use agebot_model::runtime::{SerialData, compute_gravity, compute_jacobian, compute_jacobian_dot};
use agebot_model::urdf::import::{ImportOptions, to_yaml};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn robot(file: &str) -> Robot {
    let path = format!("{}/../{file}", env!("CARGO_MANIFEST_DIR"));
    Robot::from_path(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// A serial arm's controller tick (pose, J, Jd, gravity): the generated code, the interpreter
/// doing the same work with a reused workspace, and the floor of one bare `f64::sin_cos` per
/// joint, in one group.
fn bench_serial_tick<const N: usize>(
    c: &mut Criterion,
    group_name: &str,
    robot: &Robot,
    tick: fn(&[f64; N], &[f64; N]) -> SerialTick<N>,
    q: [f64; N],
    qd: [f64; N],
) {
    let model = robot.serial[0].clone();
    let mut data = SerialData::new(&model);
    let mut group = c.benchmark_group(group_name);
    group.bench_function(format!("sin_cos_x{N}"), |b| {
        b.iter(|| black_box(&q).map(f64::sin_cos));
    });
    group.bench_function("generated/tick", |b| {
        b.iter(|| tick(black_box(&q), black_box(&qd)))
    });
    group.bench_function("interpreted/tick", |b| {
        b.iter(|| {
            let q = black_box(&q);
            let j = compute_jacobian(&model, &mut data, q)[(0, 1)];
            let jd = compute_jacobian_dot(&model, &mut data, q, black_box(&qd))[(0, 1)];
            let g = compute_gravity(&model, &mut data, q)[1];
            j + jd + g
        });
    });
    group.finish();
}

/// The PUMA 560 (6 R, standard DH).
fn bench_puma(c: &mut Criterion) {
    bench_serial_tick(
        c,
        "puma560",
        &robot("robots/puma560.yaml"),
        Puma560Arm::tick,
        [0.3, -0.5, 0.4, 0.7, -0.6, 0.9],
        [0.2, -0.3, 0.5, 0.1, -0.4, 0.6],
    );
}

/// The Franka Panda (7 R, written in modified DH: its generated code is a DH chain with a
/// constant base and tool folded in).
fn bench_panda(c: &mut Criterion) {
    bench_serial_tick(
        c,
        "panda",
        &robot("robots/panda.yaml"),
        PandaArm::tick,
        [0.3, -0.5, 0.4, -1.7, -0.6, 1.9, 0.5],
        [0.2, -0.3, 0.5, 0.1, -0.4, 0.6, 0.3],
    );
}

/// The UR5 in standard DH (`robots/ur5.yaml`), beside its URDF twin below: an imported arm
/// must cost no more than the same arm's DH table.
fn bench_ur5(c: &mut Criterion) {
    bench_serial_tick(
        c,
        "ur5",
        &robot("robots/ur5.yaml"),
        Ur5Arm::tick,
        [0.3, -0.5, 0.4, 0.7, -0.6, 0.9],
        [0.2, -0.3, 0.5, 0.1, -0.4, 0.6],
    );
}

/// The UR5 as `robots/ur5.urdf` describes it (URDF-style joints, imported when compiled).
fn bench_ur5_urdf(c: &mut Criterion) {
    let path = format!("{}/../robots/ur5.urdf", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let options = ImportOptions {
        tip: Some("tool0"),
        ..ImportOptions::default()
    };
    let yaml = to_yaml("ur5.urdf", &text, &options).unwrap_or_else(|e| panic!("{e}"));
    let robot = Robot::from_str("ur5.urdf", &yaml).unwrap_or_else(|e| panic!("{e}"));
    bench_serial_tick(
        c,
        "ur5_urdf",
        &robot,
        Ur5UrdfArm::tick,
        [0.3, -0.5, 0.4, 0.7, -0.6, 0.9],
        [0.2, -0.3, 0.5, 0.1, -0.4, 0.6],
    );
}

/// The interpreter's parallel tick, the work of a generated `tick`: the configuration (IGM and
/// passive joints), the IIGM's accelerations, the gravity forces.
fn interpreted_parallel_tick(
    model: &agebot_model::model::ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
    xd: &[f64],
    xdd: &[f64],
) -> f64 {
    parallel::compute_configuration(model, data, black_box(x)).expect("regular");
    let qdd = parallel::compute_accelerations(model, data, x, black_box(xd), black_box(xdd))[0];
    qdd + parallel::compute_gravity(model, data)[0]
}

/// The hexaglide: the tick (IGM + IIGM velocities and accelerations + gravity) and the DGM
/// from the previous tick's solution along a 1 kHz motion.
fn bench_hexaglide(c: &mut Criterion) {
    let model = robot("robots/hexaglide.yaml").parallel[0].clone();
    let mut data = ParallelData::new(&model);
    let x: [f64; 6] = [0.02, -0.01, 0.41, 0.05, -0.04, 0.1];
    let xd: [f64; 6] = [0.1, 0.2, -0.1, 0.3, 0.2, -0.1];
    let xdd: [f64; 6] = [1.0, -0.5, 0.3, 2.0, -1.0, 0.5];
    // 1 kHz along a motion of about 0.1 m/s and 0.2 rad/s.
    let pose = |k: usize| {
        let t = k as f64 * 1e-3;
        [
            0.03 * t.sin(),
            0.02 * t.cos(),
            0.40 + 0.02 * (2.0 * t).sin(),
            0.05 * t.sin(),
            -0.04 * t.cos(),
            0.1 * t.sin(),
        ]
    };
    let qs: Vec<[f64; 6]> = (0..1024)
        .map(|k| Hexaglide::igm(&pose(k)).expect("reachable").q)
        .collect();
    let states: Vec<_> = (0..1024)
        .map(|k| Hexaglide::dgm(&qs[k], &pose(k)).expect("converges").state)
        .collect();
    let mut group = c.benchmark_group("hexaglide");
    group.bench_function("sin_cos_x3", |b| {
        b.iter(|| {
            let x = black_box(&x);
            (x[3].sin_cos(), x[4].sin_cos(), x[5].sin_cos())
        });
    });
    group.bench_function("generated/tick", |b| {
        b.iter(|| Hexaglide::tick(black_box(&x), black_box(&xd), black_box(&xdd)))
    });
    group.bench_function("interpreted/tick", |b| {
        b.iter(|| interpreted_parallel_tick(&model, &mut data, &x, &xd, &xdd));
    });
    let mut k = 0;
    group.bench_function("generated/dgm_from_previous_tick", |b| {
        b.iter(|| {
            k = (k + 1) % 1023;
            Hexaglide::dgm_from(black_box(&qs[k + 1]), &states[k], 10).map(|s| s.x[0])
        });
    });
    group.finish();
}

/// The rotary Delta (issue 18): the tick (IGM + IIGM + gravity), generated and interpreted;
/// the DGM in closed form (three spheres, generated and interpreted; every assembly mode) and by
/// generated Newton from the previous tick along a 1 kHz pick-and-place-like motion; the floor
/// is one `f64::sin_cos` per motor angle.
fn bench_delta(c: &mut Criterion) {
    let model = robot("robots/delta.yaml").parallel[0].clone();
    let mut data = ParallelData::new(&model);
    let x: [f64; 3] = [0.05, -0.08, -0.80];
    let xd: [f64; 3] = [1.0, -0.5, 0.3];
    let xdd: [f64; 3] = [10.0, -5.0, 20.0];
    // 1 kHz along a motion of about 1 m/s in the plane and 0.5 m/s up and down.
    let pose = |k: usize| {
        let t = k as f64 * 1e-3;
        [
            0.15 * (6.0 * t).sin(),
            0.10 * (6.0 * t).cos(),
            -0.80 + 0.05 * (10.0 * t).sin(),
        ]
    };
    let qs: Vec<[f64; 3]> = (0..1024)
        .map(|k| Delta::igm(&pose(k)).expect("reachable").q)
        .collect();
    let states: Vec<_> = (0..1024)
        .map(|k| Delta::dgm(&qs[k], &pose(k)).expect("converges").state)
        .collect();
    let q = Delta::igm(&x).expect("reachable").q;
    let mut group = c.benchmark_group("delta");
    group.bench_function("sin_cos_x3", |b| {
        b.iter(|| {
            let q = black_box(&q);
            (q[0].sin_cos(), q[1].sin_cos(), q[2].sin_cos())
        });
    });
    group.bench_function("generated/tick", |b| {
        b.iter(|| Delta::tick(black_box(&x), black_box(&xd), black_box(&xdd)))
    });
    group.bench_function("interpreted/tick", |b| {
        b.iter(|| interpreted_parallel_tick(&model, &mut data, &x, &xd, &xdd));
    });
    group.bench_function("interpreted/dgm_three_spheres", |b| {
        b.iter(|| {
            parallel::dgm_three_spheres(&model, &mut data, black_box(&q)).map(|modes| modes.len())
        });
    });
    group.bench_function("generated/dgm_closed_form", |b| {
        b.iter(|| Delta::dgm_closed_form(black_box(&q)).map(|modes| modes.count))
    });
    let mut k = 0;
    group.bench_function("generated/dgm_from_previous_tick", |b| {
        b.iter(|| {
            k = (k + 1) % 1023;
            Delta::dgm_from(black_box(&qs[k + 1]), &states[k], 10).map(|s| s.x[0])
        });
    });
    group.finish();
}

/// The 3-RRR (robots/3rrr.yaml, issue 18): the tick (IGM + IIGM + gravity), generated and
/// interpreted, and the DGM from the previous tick's solution along a 1 kHz motion, generated
/// (Newton on the loop closure) and interpreted (Newton from the previous pose as the seed);
/// the floor is one `f64::sin_cos` per actuated joint, as the Delta's.
fn bench_three_rrr(c: &mut Criterion) {
    let model = robot("robots/3rrr.yaml").parallel[0].clone();
    let mut data = ParallelData::new(&model);
    let home = [model.home[0], model.home[1], model.home[2]];
    let x: [f64; 3] = [home[0] + 0.01, home[1] - 0.015, home[2] + 0.2];
    let xd: [f64; 3] = [0.1, -0.05, 0.5];
    let xdd: [f64; 3] = [1.0, -0.5, 3.0];
    // 1 kHz along a motion of about 0.1 m/s and 1 rad/s, inside the tested region (±30 mm,
    // ±0.5 rad about home).
    let pose = |k: usize| {
        let t = k as f64 * 1e-3;
        [
            home[0] + 0.02 * (5.0 * t).sin(),
            home[1] + 0.02 * (5.0 * t).cos(),
            home[2] + 0.4 * (2.5 * t).sin(),
        ]
    };
    let qs: Vec<[f64; 3]> = (0..1024)
        .map(|k| ThreeRrr::igm(&pose(k)).expect("reachable").q)
        .collect();
    let states: Vec<_> = (0..1024)
        .map(|k| ThreeRrr::dgm(&qs[k], &pose(k)).expect("converges").state)
        .collect();
    let q = ThreeRrr::igm(&x).expect("reachable").q;
    let mut group = c.benchmark_group("3rrr");
    group.bench_function("sin_cos_x3", |b| {
        b.iter(|| {
            let q = black_box(&q);
            (q[0].sin_cos(), q[1].sin_cos(), q[2].sin_cos())
        });
    });
    group.bench_function("generated/tick", |b| {
        b.iter(|| ThreeRrr::tick(black_box(&x), black_box(&xd), black_box(&xdd)))
    });
    group.bench_function("interpreted/tick", |b| {
        b.iter(|| interpreted_parallel_tick(&model, &mut data, &x, &xd, &xdd));
    });
    let mut k = 0;
    group.bench_function("generated/dgm_from_previous_tick", |b| {
        b.iter(|| {
            k = (k + 1) % 1023;
            ThreeRrr::dgm_from(black_box(&qs[k + 1]), &states[k], 10).map(|s| s.x[0])
        });
    });
    let mut k = 0;
    group.bench_function("interpreted/dgm_from_previous_pose", |b| {
        b.iter(|| {
            k = (k + 1) % 1023;
            parallel::dgm(&model, &mut data, black_box(&qs[k + 1]), Some(&pose(k))).map(|s| s.x[0])
        });
    });
    group.finish();
}

/// The whole robots' hybrid statics (every part mounted on its parent): the generated
/// `gravity(config)` against the interpreter's `hybrid_gravity` on the same configuration, for
/// the standard AGEBOT and the 2SCARA design at the arm scenario's point A.
fn bench_whole(c: &mut Criterion) {
    use agebot_model::model::PartId;
    use agebot_model::runtime::whole::{PartModels, Workspace, hybrid_gravity, igm};
    let x = [-0.12, 1.98, 0.0, 17f64.to_radians(), 0.1, -0.2, 0.3];
    for (name, file) in [
        ("agebot", "robots/agebot.yaml"),
        ("agebot-2scara", "robots/agebot-2scara.yaml"),
    ] {
        let robot = robot(file);
        let mut ws = Workspace::new(&robot);
        igm(&robot, &mut ws, &x, None).expect("point A is reachable");
        let coordinates = ws.coordinates();
        let models = PartModels::new(&robot);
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
        let mut group = c.benchmark_group(format!("whole_statics/{name}"));
        if name == "agebot" {
            let config: [f64; AgebotWhole::NC] = config.clone().try_into().expect("layout");
            group.bench_function("generated", |b| {
                b.iter(|| AgebotWhole::gravity(black_box(&config)))
            });
        } else {
            let config: [f64; ScaraWhole::NC] = config.clone().try_into().expect("layout");
            group.bench_function("generated", |b| {
                b.iter(|| ScaraWhole::gravity(black_box(&config)))
            });
        }
        group.bench_function("interpreted", |b| {
            b.iter(|| hybrid_gravity(&robot, &models, black_box(&coordinates)))
        });
        group.finish();
    }
}

criterion_group!(
    benches,
    bench_puma,
    bench_panda,
    bench_ur5,
    bench_ur5_urdf,
    bench_hexaglide,
    bench_delta,
    bench_three_rrr,
    bench_whole
);
criterion_main!(benches);
