//! The facade's controller-rate path (issue 19): `SerialPart::tick` allocates nothing in a
//! loop of 10,000 calls after the handle is made (a counting allocator on the test's thread);
//! `ParallelPart::tick` allocates the parallel interpreter's small temporaries, the same number
//! every tick and all freed (no growth, no leak: docs/library.md says so). Both give the
//! numbers of `evaluate` at the same state: bit for bit where the same functions run on the
//! same inputs, to the IGM's tolerance where a chain's numeric IGM warm-starts from the
//! previous tick.

use agebot_model::{Robot, State};

const TICKS: usize = 10_000;

fn robot(file: &str) -> Robot {
    Robot::from_path(format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// A deterministic pseudo-random sequence in [-1, 1) (no dependency, reproducible).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    fn vector(&mut self, n: usize, scale: f64) -> Vec<f64> {
        (0..n).map(|_| scale * self.next()).collect()
    }
}

#[test]
fn a_serial_tick_allocates_nothing_and_equals_evaluate() {
    let mut checked = 0;
    for (file, part) in [
        ("agebot.yaml", "arm"),
        ("puma560.yaml", "arm"),
        ("panda.yaml", "arm"),
        ("ur5.yaml", "arm"),
    ] {
        let robot = robot(file);
        let mut handle = robot.part(part).unwrap();
        let n = handle.as_serial_mut().unwrap().model().nq();
        let mut rng = Lcg(7);
        let states: Vec<[Vec<f64>; 2]> = (0..TICKS)
            .map(|_| [rng.vector(n, 1.5), rng.vector(n, 2.0)])
            .collect();
        let arm = handle.as_serial_mut().unwrap();
        arm.tick(&states[0][0], &states[0][1]).unwrap();
        let mut sum = 0.0;
        let info = allocation_counter::measure(|| {
            for [q, qd] in &states {
                let t = arm.tick(q, qd).unwrap();
                sum += t.pose[(0, 3)] + t.jacobian[(0, 0)] + t.jacobian_dot[(1, 0)] + t.gravity[0];
            }
        });
        assert_eq!(
            info.count_total, 0,
            "{file}: {} allocations",
            info.count_total
        );
        assert!(sum.is_finite());
        // Every 100th state against `evaluate` (which allocates, and is the contract's).
        for [q, qd] in states.iter().step_by(100) {
            let e = arm.evaluate(&State::joints(q).with_qd(qd)).unwrap();
            let t = arm.tick(q, qd).unwrap();
            assert_eq!(t.pose, e.pose, "{file}");
            assert_eq!(*t.jacobian, e.jacobian, "{file}");
            assert_eq!(*t.jacobian_dot, e.jacobian_dot, "{file}");
            assert_eq!(*t.gravity, e.gravity, "{file}");
            checked += 1;
        }
    }
    assert_eq!(checked, 4 * TICKS / 100);
}

#[test]
fn a_parallel_tick_allocates_a_bounded_amount_and_equals_evaluate() {
    let mut checked = 0;
    for (file, part, scale) in [
        ("agebot.yaml", "wrist", 0.3),
        ("five-bar.yaml", "five_bar", 0.02),
        ("delta.yaml", "delta", 0.05),
        ("linear-delta.yaml", "delta", 0.03),
        ("3rrr.yaml", "platform", 0.02),
        ("hexaglide.yaml", "platform", 0.01),
        ("rus-wrist.yaml", "wrist", 0.1),
    ] {
        let robot = robot(file);
        let mut handle = robot.part(part).unwrap();
        let model = handle.as_parallel_mut().unwrap().model();
        let (m, home) = (model.dim(), model.home.clone());
        let numeric_chains = model
            .chains
            .iter()
            .any(|c| matches!(c.igm, agebot_model::model::ChainIgm::Numeric { .. }));
        // A slow motion about the home pose (each tick the next sample of a smooth path, as a
        // controller's, so a warm-started numeric IGM stays on its branch).
        let states: Vec<[Vec<f64>; 3]> = (0..TICKS)
            .map(|k| {
                let t = k as f64 * 1e-3;
                let phase = |i: usize| 1.3 * t + i as f64;
                let x = (0..m).map(|i| home[i] + scale * phase(i).sin()).collect();
                let xd = (0..m).map(|i| scale * 1.3 * phase(i).cos()).collect();
                let xdd = (0..m).map(|i| -scale * 1.69 * phase(i).sin()).collect();
                [x, xd, xdd]
            })
            .collect();
        let p = handle.as_parallel_mut().unwrap();
        p.tick(&states[0][0], &states[0][1], &states[0][2]).unwrap();
        let one = allocation_counter::measure(|| {
            p.tick(&states[1][0], &states[1][1], &states[1][2]).unwrap();
        });
        let mut sum = 0.0;
        let info = allocation_counter::measure(|| {
            for [x, xd, xdd] in &states {
                let t = p.tick(x, xd, xdd).unwrap();
                sum += t.q[0] + t.qd[0] + t.qdd[0] + t.gravity[0] + t.inverse_dynamics[0];
            }
        });
        // Bounded: the numeric IGM's iterations vary by a few along the path, the closed
        // forms' temporaries not at all; every byte is given back.
        let per_tick = info.count_total as f64 / TICKS as f64;
        if numeric_chains {
            assert!(
                per_tick <= 2.0 * one.count_total as f64,
                "{file}: {per_tick} per tick"
            );
        } else {
            assert_eq!(info.count_total, TICKS as u64 * one.count_total, "{file}");
        }
        assert_eq!(info.bytes_current, 0, "{file}: the ticks kept memory");
        assert!(
            one.bytes_max < 4096,
            "{file}: {} bytes at once",
            one.bytes_max
        );
        println!("{file}: {} allocations per tick", one.count_total);
        assert!(sum.is_finite());
        for [x, xd, xdd] in states.iter().step_by(100) {
            let e = p
                .evaluate(&State::task(x).with_xd(xd).with_xdd(xdd))
                .unwrap();
            let t = p.tick(x, xd, xdd).unwrap();
            let pairs = [
                (t.q, &e.q, "q"),
                (t.qd, &e.qd, "qd"),
                (t.qdd, &e.qdd, "qdd"),
                (t.gravity, &e.gravity, "gravity"),
                (t.inverse_dynamics, &e.inverse_dynamics, "inverse_dynamics"),
            ];
            for (tick, evaluated, key) in pairs {
                assert_eq!(tick.len(), evaluated.len());
                for (a, b) in tick.iter().zip(evaluated.iter()) {
                    if numeric_chains {
                        assert!(
                            (a - b).abs() <= 1e-8 * (1.0 + b.abs()),
                            "{file} {key}: {a} vs {b}"
                        );
                    } else {
                        assert_eq!(a, b, "{file} {key}");
                    }
                }
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 7 * TICKS / 100);
}

#[test]
fn a_tick_refuses_bad_input_with_the_evaluations_message() {
    let robot = robot("agebot.yaml");
    let mut arm = robot.part("arm").unwrap();
    let arm = arm.as_serial_mut().unwrap();
    let short = arm.tick(&[0.1, 0.2], &[0.0; 4]).unwrap_err().to_string();
    assert!(short.contains("q") && short.contains('4'), "{short}");
    let nan = arm.tick(&[0.1, f64::NAN, 0.0, 0.0], &[0.0; 4]).unwrap_err();
    let evaluated = arm
        .evaluate(&State::joints(&[0.1, f64::NAN, 0.0, 0.0]))
        .unwrap_err();
    assert_eq!(nan.to_string(), evaluated.to_string());

    let five_bar = self::robot("five-bar.yaml");
    let mut part = five_bar.part("five_bar").unwrap();
    let part = part.as_parallel_mut().unwrap();
    // Far outside the five-bar's reach: the same refusal as `evaluate`.
    let x = [3.0, 3.0];
    let ticked = part.tick(&x, &[0.0; 2], &[0.0; 2]).unwrap_err();
    let evaluated = part.evaluate(&State::task(&x)).unwrap_err();
    assert_eq!(ticked.to_string(), evaluated.to_string());
    assert!(ticked.to_string().contains("reach"), "{ticked}");
}
