//! The whole robot's exact dynamics (motion propagated through the mounts, virtual power over
//! the bodies) against oracles that do not share its motion propagation:
//! - for a robot of one part it is the part's own recursive Newton–Euler (serial) or eqs. 30–34
//!   closure (parallel), computed by other algorithms;
//! - the task motion's configuration rates reproduce the task's time derivatives, and the
//!   analytic task Jacobian the central differences of the task (placements only);
//! - on the bundled whole robots along the paper's scenarios it matches the finite-difference
//!   algorithm it replaced (`whole_common::fd_inverse_dynamics`) to that algorithm's own error;
//! - `M_a` is symmetric positive definite, `M_a qdd + h_a` is the inverse dynamics, the forward
//!   dynamics inverts it, and `½ qd^T M_a qd` is the bodies' kinetic energy from differenced
//!   poses;
//! - free motion (`tau = 0`) conserves `T + V`.

mod whole_common;

use agebot_model::model::Robot;
use agebot_model::runtime::parallel::{ParallelData, inverse_dynamics as parallel_id};
use agebot_model::runtime::whole::{
    Configuration, Workspace, actuator_dynamics, configuration_inverse_dynamics, forward_dynamics,
    gravity, igm, inverse_dynamics, kinetic_energy, potential_energy, task_jacobian, task_motion,
    task_values,
};
use agebot_model::runtime::{SerialData, compute_inverse_dynamics, parallel::wrap_angle};
use agebot_model::scenario::Scenario;
use nalgebra::{DMatrix, DVector};
use whole_common::{
    Rng, TIME_STEP, coordinates, fd_inverse_dynamics, fd_kinetic_energy, moved, relative_error,
    robot,
};

const WHOLE_ROBOTS: [&str; 2] = ["agebot.yaml", "agebot-2scara.yaml"];

fn text() -> String {
    std::fs::read_to_string(format!(
        "{}/../robots/agebot.yaml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

/// The arm alone: robots/agebot.yaml up to its parallel part (with its lumped payload).
fn arm_robot() -> Robot {
    let t = text();
    Robot::from_str("arm.yaml", &t[..t.find("\nparallel:").unwrap()]).unwrap()
}

/// The wrist alone: its parallel part, without the composition.
fn wrist_robot() -> Robot {
    let t = text();
    let start = t.find("\nparallel:").unwrap();
    let end = t.find("\nmounts:").unwrap();
    Robot::from_str("wrist.yaml", &format!("name: wrist\n{}", &t[start..end])).unwrap()
}

/// A configuration of a whole robot near the one the tests of tests/whole_dynamics.rs use,
/// from its IGM; `None` where the perturbed task is out of reach.
fn random_configuration(robot: &Robot, ws: &mut Workspace, rng: &mut Rng) -> Option<Configuration> {
    let base = [-0.5, 1.7, 0.2, 0.6, 0.2, -0.1, 0.3];
    let x: Vec<f64> = base.iter().map(|v| v + 0.15 * rng.unit()).collect();
    igm(robot, ws, &x, None).ok()
}

/// For a serial robot of one part, the whole robot's inverse dynamics over its configuration
/// rates is the part's RNEA (Siciliano et al. §7.5), to rounding.
#[test]
fn for_a_serial_robot_of_one_part_it_is_the_recursive_newton_euler() {
    let mut rng = Rng::new(17);
    let mut worst = 0.0f64;
    let mut cases = 0;
    for (name, robot) in [
        ("arm", arm_robot()),
        ("puma560", robot("puma560.yaml")),
        ("panda", robot("panda.yaml")),
        ("ur5", robot("ur5.yaml")),
    ] {
        assert_eq!(robot.composition.order.len(), 1, "{name}");
        let model = robot.serial[0].clone();
        let n = model.nq();
        let mut ws = Workspace::new(&robot);
        let mut data = SerialData::new(&model);
        for _ in 0..50 {
            let (q, qd, qdd) = (rng.units(n, 1.5), rng.units(n, 2.0), rng.units(n, 3.0));
            let config = Configuration {
                serial: vec![q.clone()],
                parallel: vec![],
            };
            let tau = configuration_inverse_dynamics(&robot, &mut ws, &config, &qd, &qdd).unwrap();
            let rnea: Vec<f64> = compute_inverse_dynamics(&model, &mut data, &q, &qd, &qdd)
                .iter()
                .copied()
                .collect();
            let e = relative_error(&tau, &rnea, 1.0);
            assert!(e < 1e-10, "{name} at q = {q:?}: {tau:?} vs {rnea:?}");
            worst = worst.max(e);
            cases += 1;
        }
    }
    assert_eq!(cases, 200);
    eprintln!("serial parts alone: {cases} states, worst relative error {worst:.1e}");
}

/// For a parallel robot of one part, it is the part's eqs. 30–34 (the chains' RNEA closed by
/// virtual work through `(J_e^b)^-T`), to rounding.
#[test]
fn for_a_parallel_robot_of_one_part_it_is_the_chains_newton_euler_closed_by_virtual_work() {
    let mut rng = Rng::new(5);
    let mut worst = 0.0f64;
    for (name, robot, spread) in [
        ("wrist", wrist_robot(), 0.3),
        ("rus-wrist", robot("rus-wrist.yaml"), 0.15),
        ("five-bar", robot("five-bar.yaml"), 0.05),
        ("hexaglide", robot("hexaglide.yaml"), 0.02),
    ] {
        let model = robot.parallel[0].clone();
        let m = model.dim();
        let mut ws = Workspace::new(&robot);
        let mut data = ParallelData::new(&model);
        let (mut cases, mut unreachable) = (0, 0);
        while cases < 40 {
            let x: Vec<f64> = model.home.iter().map(|h| h + spread * rng.unit()).collect();
            let (xd, xdd) = (rng.units(m, 0.5), rng.units(m, 1.0));
            let config = Configuration {
                serial: vec![],
                parallel: vec![x.clone()],
            };
            let Ok(tau) = configuration_inverse_dynamics(&robot, &mut ws, &config, &xd, &xdd)
            else {
                unreachable += 1;
                assert!(unreachable < 40, "{name}: too many unreachable poses");
                continue;
            };
            let reference = parallel_id(&model, &mut data, &x, &xd, &xdd).unwrap();
            let e = relative_error(&tau, reference.as_slice(), 1.0);
            assert!(e < 1e-10, "{name} at X = {x:?}: {tau:?} vs {reference:?}");
            worst = worst.max(e);
            cases += 1;
        }
    }
    eprintln!("parallel parts alone: 160 states, worst relative error {worst:.1e}");
}

/// The task motion's configuration and rates reproduce the task and its first two time
/// derivatives (central differences of the task values along `u + t ud + t²/2 udd`, placements
/// only), and the analytic task Jacobian is the central differences of the task over the
/// actuators (as the replaced algorithm computed it).
#[test]
fn the_task_motion_and_the_task_jacobian_are_the_derivatives_of_the_task() {
    let mut rng = Rng::new(23);
    for file in WHOLE_ROBOTS {
        let robot = robot(file);
        let mut ws = Workspace::new(&robot);
        let mut cases = 0;
        while cases < 20 {
            let Some(c0) = random_configuration(&robot, &mut ws, &mut rng) else {
                continue;
            };
            let x = task_values(&robot, &ws);
            let n = x.len();
            let (xd, xdd) = (rng.units(n, 0.5), rng.units(n, 1.0));
            let (config, ud, udd) =
                task_motion(&robot, &mut ws, [&x, &xd, &xdd], Some(&c0)).unwrap();
            let h = 1e-4;
            let at = |ws: &mut Workspace, t: f64| {
                let c = moved(&robot, &moved(&robot, &config, &ud, t), &udd, 0.5 * t * t);
                ws.place(&robot, &c).unwrap();
                task_values(&robot, ws)
            };
            let (xp, x0, xm) = (at(&mut ws, h), at(&mut ws, 0.0), at(&mut ws, -h));
            for k in 0..n {
                let (dp, dm) = (wrap_angle(xp[k] - x0[k]), wrap_angle(x0[k] - xm[k]));
                let rate = (dp + dm) / (2.0 * h);
                let acceleration = (dp - dm) / (h * h);
                assert!(
                    (rate - xd[k]).abs() < 1e-7 * (1.0 + xd[k].abs()),
                    "{file}: task rate {k}: {rate} vs {}",
                    xd[k]
                );
                assert!(
                    (acceleration - xdd[k]).abs() < 2e-5 * (1.0 + xdd[k].abs()),
                    "{file}: task acceleration {k}: {acceleration} vs {}",
                    xdd[k]
                );
            }
            // dx/dq by central differences over the configuration, divided by dq/du.
            let coords = coordinates(&robot, &config);
            let (mut dx, mut dq) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
            for (col, &(p, k)) in coords.iter().enumerate() {
                let step = 1e-6 * (1.0 + config.part(p)[k].abs());
                let probe = |ws: &mut Workspace, s: f64| {
                    let mut c = config.clone();
                    c.part_mut(p)[k] += s;
                    ws.place(&robot, &c).unwrap();
                    (task_values(&robot, ws), ws.actuators(&robot))
                };
                let ((xp, qp), (xm, qm)) = (probe(&mut ws, step), probe(&mut ws, -step));
                for r in 0..n {
                    dx[(r, col)] = wrap_angle(xp[r] - xm[r]) / (2.0 * step);
                    dq[(r, col)] = wrap_angle(qp[r] - qm[r]) / (2.0 * step);
                }
            }
            let fd = dx * dq.try_inverse().unwrap();
            let exact = task_jacobian(&robot, &mut ws, &config).unwrap();
            let scale = fd.amax().max(1.0);
            assert!(
                (&exact - &fd).amax() < 1e-8 * scale,
                "{file}: {exact} vs {fd}"
            );
            cases += 1;
        }
    }
}

/// The instants of a path within `margin` of a switch of its bang-bang profiles (where the
/// differences in time blend two accelerations) are left out.
fn near_a_switch(switches: &[f64], t: f64, margin: f64) -> bool {
    switches.iter().any(|s| (s - t).abs() < margin)
}

/// On the bundled whole robots along the paper's scenarios (§III), the exact inverse dynamics
/// matches the finite-difference algorithm it replaced to that algorithm's own error: its
/// accelerations are central differences in time over 1 ms of an IGM exact to 1e-12 (about
/// 1e-6 m/s², rad/s²) and its Jacobians central differences over the configuration (about
/// 1e-10 relative).
#[test]
fn the_exact_dynamics_match_the_replaced_finite_differences_on_the_papers_scenarios() {
    let (mut worst, mut worst_qd) = (0.0f64, 0.0f64);
    for file in WHOLE_ROBOTS {
        let robot = robot(file);
        for scenario in ["agebot-arm.yaml", "agebot-wrist.yaml"] {
            let scenario = Scenario::from_path(
                format!("{}/../scenarios/{scenario}", env!("CARGO_MANIFEST_DIR")),
                &robot,
            )
            .unwrap();
            let groups = &robot.composition.task;
            let moving = groups.iter().position(|g| g.name == scenario.part).unwrap();
            let whole = |xg: &[f64], rest: &dyn Fn(usize) -> Vec<f64>| -> Vec<f64> {
                let mut x = Vec::new();
                for (gi, g) in groups.iter().enumerate() {
                    if gi == moving {
                        x.extend_from_slice(xg);
                    } else {
                        x.extend(rest(g.dim()));
                    }
                }
                x
            };
            let home = |gi: usize| groups[gi].home.clone().unwrap();
            let x_at = |t: f64| {
                let s = scenario.path.sample(t);
                let mut x = Vec::new();
                for (gi, _) in groups.iter().enumerate() {
                    if gi == moving {
                        x.extend_from_slice(&s.x);
                    } else {
                        x.extend(home(gi));
                    }
                }
                x
            };
            let mut switches = scenario.path.switching_times();
            switches.extend((0..scenario.path.points().len()).map(|k| scenario.path.arrival(k)));
            let mut ws = Workspace::new(&robot);
            let mut fd_ws = Workspace::new(&robot);
            let mut seed: Option<Configuration> = None;
            let (mut cases, mut skipped) = (0, 0);
            for (k, sample) in scenario.path.samples(scenario.sample_rate).enumerate() {
                if k % 37 != 0 {
                    continue;
                }
                if near_a_switch(&switches, sample.t, 2.0 * TIME_STEP) {
                    skipped += 1;
                    continue;
                }
                let x = x_at(sample.t);
                let xd = whole(&sample.xd, &|d| vec![0.0; d]);
                let xdd = whole(&sample.xdd, &|d| vec![0.0; d]);
                let (tau, qd, config) =
                    inverse_dynamics(&robot, &mut ws, [&x, &xd, &xdd], seed.as_ref()).unwrap();
                let (fd_tau, fd_qd, _) =
                    fd_inverse_dynamics(&robot, &mut fd_ws, &x_at, sample.t, seed.as_ref())
                        .unwrap();
                let e = relative_error(&tau, &fd_tau, 1.0);
                assert!(
                    e < 1e-6,
                    "{file}, {} at t = {}: {tau:?} vs {fd_tau:?} ({e:.1e})",
                    scenario.name,
                    sample.t
                );
                // The differenced qd errs by h²/6 q''' (q is not quadratic in t where x is).
                let e_qd = relative_error(&qd, &fd_qd, 1.0);
                assert!(e_qd < 1e-5, "{qd:?} vs {fd_qd:?}");
                worst = worst.max(e);
                worst_qd = worst_qd.max(e_qd);
                cases += 1;
                seed = Some(config);
            }
            assert!(
                cases >= 60,
                "{file}, {}: only {cases} samples",
                scenario.name
            );
            eprintln!(
                "{file}, {}: {cases} samples ({skipped} next to a switch left out)",
                scenario.name
            );
        }
    }
    eprintln!(
        "exact vs finite differences on the scenarios: worst relative {worst:.1e} (tau), {worst_qd:.1e} (qd)"
    );
}

/// At rest, the exact dynamics are the exact hybrid statics, and `h_a` is them too.
#[test]
fn at_rest_the_dynamics_are_the_hybrid_statics() {
    for file in WHOLE_ROBOTS {
        let robot = robot(file);
        let mut ws = Workspace::new(&robot);
        let x = vec![-0.5, 1.7, 0.2, 0.6, 0.2, -0.1, 0.3];
        let zero = vec![0.0; x.len()];
        let (tau, qd, config) =
            inverse_dynamics(&robot, &mut ws, [&x, &zero, &zero], None).unwrap();
        ws.place(&robot, &config).unwrap();
        let statics = gravity(&robot, &mut ws);
        assert!(
            relative_error(&tau, &statics, 1.0) < 1e-10,
            "{file}: {tau:?} vs {statics:?}"
        );
        assert!(qd.iter().all(|v| v.abs() < 1e-15), "{qd:?}");
        let d = actuator_dynamics(&robot, &mut ws, &config, &zero).unwrap();
        assert!(relative_error(d.nonlinear_effects.as_slice(), &statics, 1.0) < 1e-10);
    }
}

/// `M_a` is symmetric and positive definite; `M_a qdd + h_a` is the inverse dynamics computed
/// from the bodies' accelerations; the forward dynamics returns the accelerations the inverse
/// dynamics was given.
#[test]
fn the_mass_matrix_closes_the_inverse_dynamics_and_the_forward_dynamics_inverts_it() {
    let mut rng = Rng::new(41);
    let (mut worst_id, mut worst_fd) = (0.0f64, 0.0f64);
    for file in WHOLE_ROBOTS {
        let robot = robot(file);
        let mut ws = Workspace::new(&robot);
        let mut cases = 0;
        while cases < 25 {
            let Some(config) = random_configuration(&robot, &mut ws, &mut rng) else {
                continue;
            };
            let n = coordinates(&robot, &config).len();
            let (ud, udd) = (rng.units(n, 1.0), rng.units(n, 2.0));
            let d = actuator_dynamics(&robot, &mut ws, &config, &ud).unwrap();
            let m = &d.mass_matrix;
            let asymmetry = (m - m.transpose()).amax() / m.amax();
            assert!(
                asymmetry < 1e-12,
                "{file}: M_a asymmetric by {asymmetry:.1e}"
            );
            let eigen = m.clone().symmetric_eigen().eigenvalues;
            assert!(
                eigen.min() > 0.0,
                "{file}: M_a not positive definite: {eigen}"
            );
            let tau = configuration_inverse_dynamics(&robot, &mut ws, &config, &ud, &udd).unwrap();
            let qdd = &d.actuator_jacobian * DVector::from_column_slice(&udd) + &d.actuator_bias;
            let closed = m * &qdd + &d.nonlinear_effects;
            let e = relative_error(closed.as_slice(), &tau, 1.0);
            assert!(e < 1e-10, "{file}: M qdd + h = {closed} vs {tau:?}");
            worst_id = worst_id.max(e);
            let f = forward_dynamics(&robot, &mut ws, &config, &ud, &tau).unwrap();
            let e = relative_error(f.qdd.as_slice(), qdd.as_slice(), 1.0);
            assert!(
                e < 1e-9,
                "{file}: forward(inverse(qdd)) = {} vs {qdd}",
                f.qdd
            );
            assert!(relative_error(f.udd.as_slice(), &udd, 1.0) < 1e-9);
            worst_fd = worst_fd.max(e);
            cases += 1;
        }
    }
    eprintln!("M qdd + h vs ID: {worst_id:.1e}; forward(inverse): {worst_fd:.1e}");
}

/// `½ qd^T M_a qd` is the kinetic energy of every body with its velocities from central
/// differences of the body poses over the configuration (placements only), and `qd` the
/// differenced actuator coordinates.
#[test]
fn half_qd_m_qd_is_the_bodies_kinetic_energy_from_differenced_poses() {
    let mut rng = Rng::new(3);
    let mut worst = 0.0f64;
    for file in WHOLE_ROBOTS {
        let robot = robot(file);
        let mut ws = Workspace::new(&robot);
        let mut cases = 0;
        while cases < 25 {
            let Some(config) = random_configuration(&robot, &mut ws, &mut rng) else {
                continue;
            };
            let n = coordinates(&robot, &config).len();
            let ud = rng.units(n, 1.0);
            let d = actuator_dynamics(&robot, &mut ws, &config, &ud).unwrap();
            let t = 0.5 * d.qd.dot(&(&d.mass_matrix * &d.qd));
            let (fd, fd_qd) = fd_kinetic_energy(&robot, &mut ws, &config, &ud);
            let e = (t - fd).abs() / fd;
            assert!(e < 1e-8, "{file}: ½ qd M qd = {t} vs {fd}");
            assert!(relative_error(d.qd.as_slice(), &fd_qd, 1.0) < 1e-8);
            let bodies = kinetic_energy(&robot, &mut ws, &config, &ud).unwrap();
            assert!((bodies - fd).abs() < 1e-8 * fd, "{bodies} vs {fd}");
            worst = worst.max(e);
            cases += 1;
        }
    }
    eprintln!("kinetic energy vs differenced poses: worst relative {worst:.1e}");
}

/// The inverse dynamics on random states with every part moving at once (the scenarios move
/// one group at a time, so the cross terms between a moving mount and the part on it, such as
/// the Coriolis force of a wrist leg sliding on a turning arm, appear only here): its power
/// `tau . qd` is the rate of the energy `T + V` along `u(t) = u + t ud + t²/2 udd`, with `T`
/// from differenced body poses and `V` the potential energy, differenced in time.
#[test]
fn the_power_of_the_inverse_dynamics_is_the_rate_of_the_energy_with_every_part_moving() {
    let mut rng = Rng::new(29);
    let mut worst = 0.0f64;
    for file in WHOLE_ROBOTS {
        let robot = robot(file);
        let mut ws = Workspace::new(&robot);
        let mut cases = 0;
        while cases < 20 {
            let Some(config) = random_configuration(&robot, &mut ws, &mut rng) else {
                continue;
            };
            let n = coordinates(&robot, &config).len();
            let (ud, udd) = (rng.units(n, 1.0), rng.units(n, 2.0));
            let tau = configuration_inverse_dynamics(&robot, &mut ws, &config, &ud, &udd).unwrap();
            let (_, qd) = fd_kinetic_energy(&robot, &mut ws, &config, &ud);
            let power: f64 = tau.iter().zip(&qd).map(|(t, v)| t * v).sum();
            let energy = |ws: &mut Workspace, t: f64| {
                let c = moved(&robot, &moved(&robot, &config, &ud, t), &udd, 0.5 * t * t);
                let rates: Vec<f64> = ud.iter().zip(&udd).map(|(v, a)| v + t * a).collect();
                let (kinetic, _) = fd_kinetic_energy(&robot, ws, &c, &rates);
                ws.place(&robot, &c).unwrap();
                kinetic + potential_energy(&robot, ws)
            };
            let h = 1e-4;
            let rate = (energy(&mut ws, h) - energy(&mut ws, -h)) / (2.0 * h);
            let scale: f64 = tau
                .iter()
                .zip(&qd)
                .map(|(t, v)| (t * v).abs())
                .sum::<f64>()
                .max(1.0);
            let e = (power - rate).abs() / scale;
            assert!(
                e < 1e-6,
                "{file}: tau . qd = {power} vs d(T + V)/dt = {rate}"
            );
            worst = worst.max(e);
            cases += 1;
        }
    }
    eprintln!("power balance with every part moving: worst relative {worst:.1e}");
}

/// `T + V` over a free motion (`tau = 0`) of the whole AGEBOT integrated by RK4 with step `dt`
/// for `steps` steps from rest at a configuration near the tests' one: the largest drift of
/// `T + V` and the largest `T`.
fn free_motion_drift(dt: f64, steps: usize) -> (f64, f64) {
    let robot = robot("agebot.yaml");
    let mut ws = Workspace::new(&robot);
    let x = vec![-0.5, 1.7, 0.2, 0.6, 0.2, -0.1, 0.3];
    let c0 = igm(&robot, &mut ws, &x, None).unwrap();
    let n = coordinates(&robot, &c0).len();
    let tau = vec![0.0; n];
    let energy = |ws: &mut Workspace, c: &Configuration, ud: &[f64]| {
        let t = kinetic_energy(&robot, ws, c, ud).unwrap();
        (t, t + potential_energy(&robot, ws))
    };
    let accel = |ws: &mut Workspace, c: &Configuration, ud: &[f64]| -> Vec<f64> {
        forward_dynamics(&robot, ws, c, ud, &tau)
            .unwrap()
            .udd
            .iter()
            .copied()
            .collect()
    };
    let (mut c, mut ud) = (c0, vec![0.0; n]);
    let (_, e0) = energy(&mut ws, &c, &ud);
    let (mut drift, mut peak) = (0.0f64, 0.0f64);
    let add = |a: &[f64], b: &[f64], s: f64| -> Vec<f64> {
        a.iter().zip(b).map(|(x, y)| x + s * y).collect()
    };
    for _ in 0..steps {
        let k1v = ud.clone();
        let k1a = accel(&mut ws, &c, &ud);
        let c2 = moved(&robot, &c, &k1v, dt / 2.0);
        let k2v = add(&ud, &k1a, dt / 2.0);
        let k2a = accel(&mut ws, &c2, &k2v);
        let c3 = moved(&robot, &c, &k2v, dt / 2.0);
        let k3v = add(&ud, &k2a, dt / 2.0);
        let k3a = accel(&mut ws, &c3, &k3v);
        let c4 = moved(&robot, &c, &k3v, dt);
        let k4v = add(&ud, &k3a, dt);
        let k4a = accel(&mut ws, &c4, &k4v);
        let mut step_v = vec![0.0; n];
        let mut step_a = vec![0.0; n];
        for k in 0..n {
            step_v[k] = (k1v[k] + 2.0 * k2v[k] + 2.0 * k3v[k] + k4v[k]) / 6.0;
            step_a[k] = (k1a[k] + 2.0 * k2a[k] + 2.0 * k3a[k] + k4a[k]) / 6.0;
        }
        c = moved(&robot, &c, &step_v, dt);
        ud = add(&ud, &step_a, dt);
        let (t, e) = energy(&mut ws, &c, &ud);
        drift = drift.max((e - e0).abs());
        peak = peak.max(t);
    }
    (drift, peak)
}

/// Free motion of the whole AGEBOT (tau = 0, gravity on) conserves `T + V`: over 0.1 s with
/// RK4 at 1 ms the drift stays below 1e-6 of the kinetic energy it reaches (the wrist falls
/// on the moving arm, every body's weight and inertia exchanged with the others).
#[test]
fn free_motion_of_the_whole_agebot_conserves_its_energy() {
    let (drift, peak) = free_motion_drift(1e-3, 100);
    eprintln!("free motion, 0.1 s: T reaches {peak:.3e} J, T + V drifts {drift:.2e} J");
    assert!(peak > 1e-2, "the robot does not move: T = {peak}");
    assert!(
        drift < 1e-6 * peak,
        "T + V drifts by {drift:.2e} J (T up to {peak:.3e} J)"
    );
}

/// The same over 2 s (long: run with `--ignored`).
#[test]
#[ignore = "long (2 s of free motion): cargo test -p agebot-model --test whole_exact_dynamics -- --ignored"]
fn free_motion_of_the_whole_agebot_conserves_its_energy_over_two_seconds() {
    let (drift, peak) = free_motion_drift(1e-3, 2000);
    eprintln!("free motion, 2 s: T reaches {peak:.3e} J, T + V drifts {drift:.2e} J");
    assert!(
        drift < 1e-5 * peak,
        "T + V drifts by {drift:.2e} J (T up to {peak:.3e} J)"
    );
}
