//! The whole robot's inverse dynamics along a task motion (virtual power over its rigid bodies,
//! their motion propagated through the mounts): at rest it is the exact hybrid statics; for a
//! robot of one part it is that part's recursive Newton–Euler (serial) or its eqs. 30–34
//! closure of the chains' RNEA (parallel), which are computed by a different algorithm.

use agebot_model::model::Robot;
use agebot_model::runtime::parallel::{ParallelData, inverse_dynamics as parallel_id};
use agebot_model::runtime::whole::{Workspace, gravity, igm, inverse_dynamics};
use agebot_model::runtime::{
    SerialData, compute_inverse_dynamics, igm as serial_igm, task_accelerations, task_velocities,
};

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

/// A smooth motion around `x0`: each coordinate `x0 + a sin(w t + p)`, with its derivatives.
fn motion(x0: &[f64], a: f64) -> impl Fn(f64) -> [Vec<f64>; 3] {
    let x0 = x0.to_vec();
    move |t: f64| {
        let mut out = [Vec::new(), Vec::new(), Vec::new()];
        for (k, x) in x0.iter().enumerate() {
            let (w, p) = (1.3 + 0.4 * k as f64, 0.7 * k as f64);
            out[0].push(x + a * (w * t + p).sin());
            out[1].push(a * w * (w * t + p).cos());
            out[2].push(-a * w * w * (w * t + p).sin());
        }
        out
    }
}

fn close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() < tol * scale, "{what}: {a:?} vs {b:?}");
    }
}

#[test]
fn at_rest_the_dynamics_are_the_hybrid_statics() {
    for file in ["agebot.yaml", "agebot-2scara.yaml"] {
        let robot =
            Robot::from_path(format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap();
        let mut ws = Workspace::new(&robot);
        let x = vec![-0.5, 1.7, 0.2, 0.6, 0.2, -0.1, 0.3];
        let zero = vec![0.0; x.len()];
        let (tau, qd, _) = inverse_dynamics(&robot, &mut ws, [&x, &zero, &zero], None).unwrap();
        igm(&robot, &mut ws, &x, None).unwrap();
        close(&tau, &gravity(&robot, &mut ws), 1e-10, file);
        assert!(qd.iter().all(|v| v.abs() < 1e-9), "{qd:?}");
    }
}

#[test]
fn for_the_arm_alone_it_is_the_recursive_newton_euler() {
    let robot = arm_robot();
    let arm = robot.serial[0].clone();
    let mut ws = Workspace::new(&robot);
    let m = motion(&[-0.6, 1.5, 0.3, 0.8], 0.2);
    let mut data = SerialData::new(&arm);
    for k in 0..20 {
        let t = 0.13 * f64::from(k);
        let [x, xd, xdd] = m(t);
        let (tau, _, _) = inverse_dynamics(&robot, &mut ws, [&x, &xd, &xdd], None).unwrap();
        let q = serial_igm(&arm, &mut data, &x, None, None).unwrap();
        let qd: Vec<f64> = task_velocities(&arm, &mut data, &q, &xd)
            .unwrap()
            .iter()
            .copied()
            .collect();
        let qdd: Vec<f64> = task_accelerations(&arm, &mut data, &q, &qd, &xdd)
            .unwrap()
            .iter()
            .copied()
            .collect();
        let rnea: Vec<f64> = compute_inverse_dynamics(&arm, &mut data, &q, &qd, &qdd)
            .iter()
            .copied()
            .collect();
        close(&tau, &rnea, 1e-10, &format!("arm at t = {t}"));
    }
}

#[test]
fn for_the_wrist_alone_it_is_the_chains_newton_euler_closed_by_virtual_work() {
    let robot = wrist_robot();
    let wrist = robot.parallel[0].clone();
    let mut ws = Workspace::new(&robot);
    let m = motion(&[0.1, -0.1, 0.2], 0.3);
    let mut data = ParallelData::new(&wrist);
    for k in 0..20 {
        let t = 0.11 * f64::from(k);
        let [x, xd, xdd] = m(t);
        let (tau, _, _) = inverse_dynamics(&robot, &mut ws, [&x, &xd, &xdd], None).unwrap();
        let reference = parallel_id(&wrist, &mut data, &x, &xd, &xdd).unwrap();
        close(&tau, &reference, 1e-10, &format!("wrist at t = {t}"));
    }
}

/// robots/rus-wrist.yaml with each crank's variable shifted by `shift` (its `offset`), the
/// numeric IGM's seed shifted with it: the same mechanism, the same bodies, whose actuator
/// coordinates are the unshifted ones minus `shift`.
fn rus_wrist_shifted(shift_deg: f64) -> Robot {
    let text = std::fs::read_to_string(format!(
        "{}/../robots/rus-wrist.yaml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let text = text
        .replacen(
            "            type: revolute\n            a: 0.05\n",
            &format!("            type: revolute\n            a: 0.05\n            offset: {shift_deg}deg\n"),
            1,
        )
        .replacen(
            "seed: [-35deg,",
            &format!("seed: [{}deg,", -35.0 - shift_deg),
            1,
        );
    assert!(
        text.contains("offset:"),
        "the crank joint of rus-wrist.yaml moved"
    );
    Robot::from_str("rus-wrist-shifted.yaml", &text).unwrap()
}

/// A revolute actuator whose coordinate is next to ±pi, where the IGM's wrapped angle jumps by
/// a turn: the dynamics must not see the jump (the replaced algorithm differentiated the
/// actuator coordinates in time and over the configuration; the exact one differentiates
/// nothing, and this keeps it so). The oracle is the part's own inverse dynamics (eqs. 30–34,
/// no differences over the actuators): the same bodies, whatever the cranks' zero.
#[test]
fn revolute_actuators_crossing_the_wrap_keep_their_dynamics() {
    let m = motion(&[0.05, -0.04, 0.1], 0.15);
    let x_at = |s: f64| m(s)[0].clone();
    let plain = rus_wrist_shifted(0.0);
    let mut ws = Workspace::new(&plain);
    let mut crossed = 0;
    for k in 0..6 {
        let t = 0.17 * f64::from(k);
        // The crank's zero turned so that its coordinate at `t` is 3e-7 rad short of pi:
        // both t ± 1 ms and the configuration steps (1e-6) straddle the wrap.
        let c = igm(&plain, &mut ws, &x_at(t), None).unwrap();
        ws.place(&plain, &c).unwrap();
        let q0 = ws.actuators(&plain)[0];
        let shift = (q0 - (std::f64::consts::PI - 3e-7)).to_degrees();
        let robot = rus_wrist_shifted(shift);
        let wrist = robot.parallel[0].clone();
        let mut shifted_ws = Workspace::new(&robot);
        let mut data = ParallelData::new(&wrist);
        let [x, xd, xdd] = m(t);
        let (tau, qd, _) =
            inverse_dynamics(&robot, &mut shifted_ws, [&x, &xd, &xdd], None).unwrap();
        let reference = parallel_id(&wrist, &mut data, &x, &xd, &xdd).unwrap();
        let crank = data.q()[0];
        assert!(
            std::f64::consts::PI - crank.abs() < 1e-6,
            "t = {t}: the crank is at {crank}, not next to the wrap"
        );
        crossed += 1;
        close(
            &tau,
            &reference,
            1e-10,
            &format!("crank at the wrap, t = {t}"),
        );
        assert!(qd.iter().all(|v| v.abs() < 10.0), "t = {t}: qd {qd:?}");
    }
    assert_eq!(crossed, 6);
}
