//! The torque-driven simulation (`agebot simulate --controller`, issue 17 item 6) against
//! oracles that share none of its code:
//!
//! 1. computed torque with the exact model: the closed loop is `e'' + 2 zeta w e' + w² e = 0`
//!    per actuator, so from an initial error the error follows that ODE's closed form, to the
//!    RK4 bound derived at [`rk4_bound`] (UR5 along `scenarios/ur5-turn-tool.yaml`, the
//!    AGEBOT wrist along `scenarios/agebot-wrist.yaml`);
//! 2. free motion (tau = 0) conserves T + V, with T from the bodies' geometric velocities (no
//!    mass matrix) and V from the runtime's potential energy: the AGEBOT arm under gravity
//!    (2 s here, 10 s behind `#[ignore]`), the wrist under gravity until it collapses into a
//!    singular configuration (0.12 s: see [`wrist_free_motion`]), and the wrist tumbling
//!    without gravity (2 s, 10 s behind `#[ignore]`); the long runs:
//!    `cargo test --test torque_simulation -- --ignored`;
//! 3. PD with gravity compensation on a set point (the hold after a motion): the error goes to
//!    zero, through the command line (CSV columns, figure, summary keys);
//! 4. the plumbing: generated and interpreted serial backends simulate alike, the whole robot
//!    and a step past RK4's stability limit are refused with their reasons.
//!
//! Without `--controller` the output is unchanged: tests/simulate_unchanged.rs.

mod common;

use agebot_model::backend::{InterpretedParallel, InterpretedSerial};
use agebot_model::model::{JointKind, ParallelModel, Robot, SerialModel};
use agebot_model::runtime::parallel::{
    ParallelData, compute_configuration, compute_velocities, platform_twist,
    potential_energy as parallel_potential_energy,
};
use agebot_model::runtime::{SerialData, forward_kinematics, potential_energy};
use agebot_model::scenario::Scenario;
use agebot_model::simulation::{
    Controller, Gains, ParallelPlant, Plant, SerialPlant, Tracking, TrackingOptions, rk4_step,
    simulate_tracking_parallel, simulate_tracking_serial, simulate_tracking_whole,
};
use common::repo_path;
use nalgebra::Vector3;

fn robot(path: &str) -> Robot {
    Robot::from_path(repo_path(path)).unwrap()
}

fn scenario(robot: &Robot, path: &str) -> Scenario {
    Scenario::from_path(repo_path(path), robot).unwrap()
}

const GAINS: Gains = Gains {
    natural_frequency: 10.0,
    damping_ratio: 1.0,
};

fn options(controller: Controller, gains: Gains, initial_error: Vec<f64>) -> TrackingOptions {
    TrackingOptions {
        controller,
        gains,
        max_step: 1e-3,
        initial_error,
        hold: 0.0,
    }
}

/// `e(t)` of `e'' + 2 zeta w e' + w² e = 0` from `e(0) = e0`, `e'(0) = 0` (the simulation
/// starts at `qd = qd_ref`): critically damped `e0 (1 + w t) exp(-w t)`; underdamped
/// `e0 exp(-zeta w t) (cos(w_d t) + zeta w / w_d sin(w_d t))`, `w_d = w sqrt(1 - zeta²)`.
fn closed_form(gains: Gains, e0: f64, t: f64) -> f64 {
    let (w, zeta) = (gains.natural_frequency, gains.damping_ratio);
    if zeta == 1.0 {
        e0 * (1.0 + w * t) * (-w * t).exp()
    } else {
        assert!(zeta < 1.0);
        let wd = w * (1.0 - zeta * zeta).sqrt();
        e0 * (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin())
    }
}

/// The a priori bound on |e_RK4(t_N) - e(t_N)| after N RK4 steps of at most h on the error
/// ODE from `e0` (with `e'(0) = 0`).
///
/// Derivation. In the scaled state `z = (w e, e')` the ODE is `z' = A z`,
/// `A = w [[0, 1], [-1, -2 zeta]]`, and `|z|² = w² e² + e'²` has the rate `-4 zeta w e'² <= 0`,
/// so `|exp(t A)| <= 1` in the Euclidean norm. One RK4 step is `R(hA) = sum_{k<=4} (hA)^k/k!`,
/// so `|R(hA) - exp(hA)| <= sum_{k>=5} x^k/k! <= x^5/120 e^x =: delta`, `x = h |A|`,
/// `|A| = w sigma_max([[0, 1], [-1, -2 zeta]])`, and `|R| <= 1 + delta`. Telescoping
/// `R^N - E^N = sum_k R^(N-1-k) (R - E) E^k` gives `|z_N - z(t_N)| <= N delta (1 + delta)^N
/// |z_0|`, and `|z_0| = w |e0|`, `|e| <= |z| / w`: the bound `N delta (1 + delta)^N |e0|`.
/// (Steps shorter than h, at the grid's knots, have a smaller delta.) At w = 10 rad/s,
/// zeta = 1, h = 1 ms: x = 0.0241, delta = 6.9e-11, so 5000 steps give 3.4e-7 |e0|.
fn rk4_bound(gains: Gains, h: f64, steps: usize, e0: f64) -> f64 {
    let (w, zeta) = (gains.natural_frequency, gains.damping_ratio);
    // B^T B for B = [[0, 1], [-1, -2 zeta]] is [[1, 2 zeta], [2 zeta, 1 + 4 zeta²]].
    let (p, r, s) = (1.0, 2.0 * zeta, 1.0 + 4.0 * zeta * zeta);
    let largest = 0.5 * (p + s) + (0.25 * (p - s) * (p - s) + r * r).sqrt();
    let x = h * w * largest.sqrt();
    let delta = x.powi(5) / 120.0 * x.exp();
    steps as f64 * delta * (1.0 + delta).powf(steps as f64) * e0.abs()
}

/// What the rounding of the dynamics adds to a closed loop that is linear only up to it
/// (`M^-1 (M v + h - h)`, and for a parallel part the DGM's closure to 1e-12 m): the
/// difference of two runs is compared, so this is a margin on both, m or rad.
const ROUNDING: f64 = 1e-10;

/// Checks the closed form on `tracked` (from `e0` per actuator) against `free` (the same run
/// from zero error): by the linearity of the exact closed loop their difference is the
/// homogeneous solution, the reference's own RK4 error cancelling. Returns the largest
/// deviation and the bound at the end.
fn check_closed_form(tracked: &Tracking, free: &Tracking, e0: &[f64]) -> (f64, f64) {
    assert_eq!(tracked.samples.len(), free.samples.len());
    assert!(tracked.largest_step <= 1e-3 + 1e-15);
    let gains = tracked.options.gains;
    let bound_at_end = |k: usize| rk4_bound(gains, 1e-3, tracked.steps, e0[k]) + ROUNDING;
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    for (a, b) in tracked.samples.iter().zip(&free.samples) {
        assert_eq!(a.t, b.t);
        for (k, &e0k) in e0.iter().enumerate() {
            let got = a.error[k] - b.error[k];
            let expected = closed_form(gains, e0k, a.t);
            let deviation = (got - expected).abs();
            // The bound grows with the steps taken: the one at the end holds everywhere.
            assert!(
                deviation <= bound_at_end(k),
                "actuator {k} at t = {}: error {got:e}, closed form {expected:e}, deviation \
                 {deviation:e} above the RK4 bound {:e}",
                a.t,
                bound_at_end(k)
            );
            worst = worst.max(deviation);
            checked += 1;
        }
    }
    assert!(checked >= 500 * e0.len(), "{checked} values checked");
    // The zero-error run is the reference's own RK4 error. A step across one of the profile's
    // jumps D in qdd_ref would leave about h D / 2 in e_d, so e of about h D / (2 w) = 3e-5 rad
    // (D = 6 rad/s², the UR5's) to 5e-5 m (D = 1, the wrist): steps ending on the switches
    // keep it below 1e-8.
    let reference_error = largest_error(free);
    assert!(
        reference_error < 1e-8,
        "the reference itself is integrated to {reference_error:e}"
    );
    // The run tracked: the error decayed by a hundred at least, not stayed flat.
    let last = tracked.samples.last().unwrap();
    let largest = e0.iter().fold(0.0_f64, |m, e| m.max(e.abs()));
    assert!(
        last.error.iter().all(|e| e.abs() < 1e-2 * largest),
        "{:?}",
        last.error
    );
    (worst, bound_at_end(0))
}

#[test]
fn computed_torque_error_follows_the_closed_form_on_the_ur5() {
    let robot = robot("robots/ur5.yaml");
    let part = robot.serial_part("arm").unwrap();
    // The bundled scenario at the default gains; an underdamped pair on its first segment
    // (through pitch = 90°'s neighbourhood on SO(3) as the whole does), to keep the time small.
    let first_segment = Scenario::from_str(
        "ur5-first-segment.yaml",
        "name: first-segment\npart: arm\nsample_rate: 500\nlimits: {velocity: 1.5, acceleration: 6}\n\
         points:\n  - {name: A, at: [-0.45, -0.25, 0.35, 180deg, 0deg, 90deg]}\n\
         \x20 - {name: C, at: [-0.45, -0.20, 0.30, 180deg, 90deg, 0deg]}\n",
        &robot,
    )
    .unwrap();
    let e0: Vec<f64> = (0..6)
        .map(|k| 0.02 * (1.0 + k as f64) * (-1.0f64).powi(k))
        .collect();
    for (gains, s) in [
        (GAINS, scenario(&robot, "scenarios/ur5-turn-tool.yaml")),
        (
            Gains {
                natural_frequency: 15.0,
                damping_ratio: 0.4,
            },
            first_segment,
        ),
    ] {
        let run = |e0: Vec<f64>| {
            let (mut plant, mut reference) =
                (InterpretedSerial::new(part), InterpretedSerial::new(part));
            simulate_tracking_serial(
                part,
                &mut plant,
                &mut reference,
                &s,
                &options(Controller::ComputedTorque, gains, e0),
                &mut |_, _| {},
            )
            .unwrap()
        };
        let (tracked, free) = (run(e0.clone()), run(vec![0.0; 6]));
        let (worst, bound) = check_closed_form(&tracked, &free, &e0);
        eprintln!(
            "UR5 w = {} zeta = {}: {} steps, largest deviation {worst:e}, bound {bound:e}; \
             zero-error run's largest error {:e}",
            gains.natural_frequency,
            gains.damping_ratio,
            tracked.steps,
            largest_error(&free)
        );
    }
}

#[test]
fn computed_torque_error_follows_the_closed_form_on_the_agebot_wrist() {
    let robot = robot("robots/agebot.yaml");
    let part = robot.parallel_part("wrist").unwrap();
    // The paper's first direction and back (scenarios/agebot-wrist.yaml's start), 2.2 s: the
    // error has decayed to 1e-10 of e_0 by then.
    let s = Scenario::from_str(
        "wrist-there-and-back.yaml",
        "name: there-and-back\npart: wrist\nsample_rate: 1000\n\
         limits: {velocity: 1, acceleration: 1}\ndirections:\n  start: [0, 0, 0]\n  gamma: 0\n\
         \x20 vectors:\n    - {name: d1, z: [0.258819, 0, 0.965926]}\n    - {name: up, z: [0, 0, 1]}\n",
        &robot,
    )
    .unwrap();
    let e0 = vec![0.01, -0.005, 0.002];
    let run = |e0: Vec<f64>| {
        let mut reference = InterpretedParallel::new(part);
        simulate_tracking_parallel(
            part,
            &mut reference,
            &s,
            &options(Controller::ComputedTorque, GAINS, e0),
            &mut |_, _| {},
        )
        .unwrap()
    };
    let (tracked, free) = (run(e0.clone()), run(vec![0.0; 3]));
    let (worst, bound) = check_closed_form(&tracked, &free, &e0);
    eprintln!(
        "wrist: {} steps, largest deviation {worst:e}, bound {bound:e}; zero-error run's \
         largest error {:e}",
        tracked.steps,
        largest_error(&free)
    );
}

fn largest_error(t: &Tracking) -> f64 {
    t.samples
        .iter()
        .flat_map(|s| s.error.iter())
        .fold(0.0, |m, e| m.max(e.abs()))
}

/// The kinetic energy of a serial chain from the frames of its forward kinematics and the
/// joint rates: each body's velocity as the sum over the joints below it (`z_j qd_j` for a
/// prismatic joint, `z_j x (p_cg - p_j) qd_j` and `z_j qd_j` for a revolute one), then
/// `1/2 m v_cg² + 1/2 w^T I w` with I rotated into F_0. No mass matrix, no recursion.
fn serial_kinetic_energy(model: &SerialModel, q: &[f64], qd: &[f64]) -> f64 {
    let mut data = SerialData::new(model);
    forward_kinematics(model, &mut data, q);
    let n = model.nq();
    let bodies = model.links.iter().chain(std::iter::once(&model.payload));
    let mut t = 0.0;
    for (k, body) in bodies.enumerate() {
        let carried_by = (k + 1).min(n);
        let cg = *data.centre_of_gravity(k);
        let (mut v, mut w) = (Vector3::zeros(), Vector3::zeros());
        for (j, joint) in model.joints.iter().enumerate().take(carried_by) {
            let z = data.frame(j).z_axis();
            match joint.kind {
                JointKind::Prismatic => v += z * qd[j],
                JointKind::Revolute => {
                    v += z.cross(&(cg - data.frame(j).pos)) * qd[j];
                    w += z * qd[j];
                }
            }
        }
        let rot = data.frame(carried_by).rot;
        let inertia = rot * body.inertia * rot.transpose();
        t += 0.5 * body.mass * v.norm_squared() + 0.5 * w.dot(&(inertia * w));
    }
    t
}

/// The kinetic energy of a parallel part at the platform pose `x` moving with `xd`: every
/// chain's links by [`serial_kinetic_energy`] at the chain's joints and joint rates of the IGM
/// and IIGM (paper eqs. 11, 22–24; each chain in its own fixed base frame), plus the
/// platform's `1/2 m v_cg² + 1/2 w^T I w` from its twist.
fn parallel_kinetic_energy(model: &ParallelModel, x: &[f64], xd: &[f64]) -> f64 {
    let mut data = ParallelData::new(model);
    compute_configuration(model, &mut data, x).unwrap();
    compute_velocities(model, &mut data, x, xd);
    let mut t = 0.0;
    for (i, chain) in model.chains.iter().enumerate() {
        t += serial_kinetic_energy(&chain.serial, data.chain_q(i), data.chain_qd(i));
    }
    let (v, w) = platform_twist(&model.motion, x, xd);
    let pose = data.platform();
    let body = &model.platform;
    let v_cg = v + w.cross(&(pose.rot * body.cg));
    let inertia = pose.rot * body.inertia * pose.rot.transpose();
    t + 0.5 * body.mass * v_cg.norm_squared() + 0.5 * w.dot(&(inertia * w))
}

/// Integrates free motion (tau = 0) by the simulation's RK4 step and plant for `duration`
/// seconds at 1 ms; returns the energy `T + V` every 10 ms.
fn free_motion(
    plant: &mut dyn Plant,
    q0: &[f64],
    qd0: &[f64],
    duration: f64,
    energy: &mut dyn FnMut(&[f64], &[f64]) -> f64,
) -> Vec<f64> {
    let n = q0.len();
    let h = 1e-3;
    let zero = vec![0.0; n];
    let mut y: Vec<f64> = q0.iter().chain(qd0).copied().collect();
    let mut energies = vec![energy(&y[..n], &y[n..])];
    let steps = (duration / h).round() as usize;
    for k in 0..steps {
        y = rk4_step(k as f64 * h, h, &y, &mut |_, y: &[f64]| {
            let qdd = plant.forward_dynamics(&y[..n], &y[n..], &zero)?;
            Ok::<_, agebot_model::runtime::KinematicsError>(
                y[n..].iter().copied().chain(qdd.iter().copied()).collect(),
            )
        })
        .unwrap();
        plant.accept(&y[..n]).unwrap();
        if (k + 1) % 10 == 0 {
            energies.push(energy(&y[..n], &y[n..]));
        }
    }
    energies
}

/// The energy drift bound, `1e-6 max T + 1e-12 J`. RK4's local error is about
/// `(h lambda)^5 / 120` of the state per step for the motion's fastest rate lambda, and the
/// energy's error is that relative to the kinetic energy (the velocities carry it). The free
/// arm and wrist turn at up to a few rad/s (lambda <= 20 /s with margin), so at h = 1 ms a step
/// costs `2.7e-11` and 1e4 steps (10 s) `2.7e-7` of max T, below the 1e-6. The 1e-12 J is the
/// rounding of T (computed exactly from the frames) and of V.
fn drift_bound(max_kinetic: f64) -> f64 {
    1e-6 * max_kinetic + 1e-12
}

fn arm_free_motion(duration: f64) {
    let robot = robot("robots/agebot.yaml");
    let part = robot.serial_part("arm").unwrap().clone();
    let mut backend = InterpretedSerial::new(&part);
    let kinds: Vec<_> = part.joints.iter().map(|j| j.kind).collect();
    let mut plant = SerialPlant::new(&mut backend, &kinds);
    let (mut max_t, mut v_data) = (0.0_f64, SerialData::new(&part));
    let mut energy = |q: &[f64], qd: &[f64]| {
        let t = serial_kinetic_energy(&part, q, qd);
        max_t = max_t.max(t);
        t + potential_energy(&part, &mut v_data, q)
    };
    let e = free_motion(
        &mut plant,
        &[0.3, 0.4, 1.2, -0.7],
        &[0.0, 0.5, -0.3, 0.8],
        duration,
        &mut energy,
    );
    let drift = e.iter().fold(0.0_f64, |m, v| m.max((v - e[0]).abs()));
    eprintln!(
        "arm free motion {duration} s: {} energies, drift {drift:e} J, max T {max_t:e} J",
        e.len()
    );
    assert!(e.len() as f64 >= duration * 100.0);
    assert!(max_t > 1.0, "the arm hardly moved: max T {max_t} J");
    assert!(
        drift <= drift_bound(max_t),
        "T + V drifts by {drift:e} J, bound {:e}",
        drift_bound(max_t)
    );
}

/// Free motion of the wrist from the pose `x0` with the platform rates `xd0`, with or without
/// gravity. With gravity the free wrist collapses: its legs slide down and the platform
/// twists about its axis until, after about 0.16 s from the tilted start used here, no
/// assembly is near (the DGM stops: a singular configuration), so that case runs 0.12 s;
/// without gravity a slow tumble stays regular for 10 s.
fn wrist_free_motion(duration: f64, gravity: bool, x0: [f64; 3], xd0: [f64; 3]) {
    let robot = robot("robots/agebot.yaml");
    let mut part = robot.parallel_part("wrist").unwrap().clone();
    if !gravity {
        // The chains carry gravity in their own base frames too.
        part.gravity = Vector3::zeros();
        for chain in &mut part.chains {
            chain.serial.gravity = Vector3::zeros();
        }
    }
    let mut data = ParallelData::new(&part);
    compute_configuration(&part, &mut data, &x0).unwrap();
    let q0: Vec<f64> = data.q().iter().copied().collect();
    let qd0: Vec<f64> = compute_velocities(&part, &mut data, &x0, &xd0)
        .iter()
        .copied()
        .collect();
    let mut plant = ParallelPlant::new(&part, &x0);
    let (mut max_t, mut v_data) = (0.0_f64, ParallelData::new(&part));
    // The energy needs the platform pose of the plant's state, so the loop is written out
    // here (as in [`free_motion`]).
    let n = part.dim();
    let h = 1e-3;
    let zero = vec![0.0; n];
    let mut y: Vec<f64> = q0.iter().chain(&qd0).copied().collect();
    let mut energies = Vec::new();
    let steps = (duration / h).round() as usize;
    let mut record = |plant: &mut ParallelPlant, y: &[f64], max_t: &mut f64| {
        let (x, xd) = plant.platform_state(&y[..n], &y[n..]).unwrap();
        let t = parallel_kinetic_energy(&part, &x, &xd);
        *max_t = max_t.max(t);
        compute_configuration(&part, &mut v_data, &x).unwrap();
        t + parallel_potential_energy(&part, &mut v_data)
    };
    energies.push(record(&mut plant, &y, &mut max_t));
    for k in 0..steps {
        y = rk4_step(k as f64 * h, h, &y, &mut |_, y: &[f64]| {
            let qdd = plant.forward_dynamics(&y[..n], &y[n..], &zero)?;
            Ok::<_, agebot_model::runtime::KinematicsError>(
                y[n..].iter().copied().chain(qdd.iter().copied()).collect(),
            )
        })
        .unwrap_or_else(|e| panic!("step {k}: {e:?}, pose {:?}", plant.pose()));
        plant.accept(&y[..n]).unwrap();
        if (k + 1) % 10 == 0 {
            energies.push(record(&mut plant, &y, &mut max_t));
        }
    }
    let drift = energies
        .iter()
        .fold(0.0_f64, |m, v| m.max((v - energies[0]).abs()));
    eprintln!(
        "wrist free motion {duration} s: {} energies, drift {drift:e} J, max T {max_t:e} J, \
         final pose {:?}",
        energies.len(),
        plant.pose()
    );
    assert!(energies.len() as f64 >= duration * 100.0 - 1.0);
    let moved = x0
        .iter()
        .zip(plant.pose())
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(moved > 0.15, "the wrist hardly moved: {moved} rad");
    assert!(
        drift <= drift_bound(max_t),
        "T + V drifts by {drift:e} J, bound {:e}",
        drift_bound(max_t)
    );
}

#[test]
fn free_motion_of_the_arm_conserves_energy_over_2_s() {
    arm_free_motion(2.0);
}

#[test]
fn free_motion_of_the_wrist_under_gravity_conserves_energy_until_it_collapses() {
    wrist_free_motion(0.12, true, [0.15, -0.1, 0.05], [0.0; 3]);
}

#[test]
fn free_motion_of_the_wrist_without_gravity_conserves_energy_over_2_s() {
    wrist_free_motion(2.0, false, [0.0, 0.0, 0.0], [0.1, 0.05, 0.0]);
}

#[test]
#[ignore = "10 s of free motion: cargo test --test torque_simulation -- --ignored"]
fn free_motion_of_the_arm_conserves_energy_over_10_s() {
    arm_free_motion(10.0);
}

#[test]
#[ignore = "10 s of free motion: cargo test --test torque_simulation -- --ignored"]
fn free_motion_of_the_wrist_without_gravity_conserves_energy_over_10_s() {
    wrist_free_motion(10.0, false, [0.0, 0.0, 0.0], [0.1, 0.05, 0.0]);
}

/// The CSV as its header and rows of numbers.
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// `agebot simulate --controller pd-gravity` on a set point: a 1 mm (or 1 mrad) motion, then
/// `--hold 3` at rest, from an initial error. The error decays to zero (Takegaki & Arimoto:
/// PD plus gravity compensation is asymptotically stable at a set point for any positive
/// gains), and the summary's figures are those of the CSV's error column.
fn pd_gravity_set_point(
    robot: &str,
    part: &str,
    from: &str,
    to: &str,
    actuators: &[(&str, &str)],
    e0: f64,
) {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("set-point.yaml");
    std::fs::write(
        &scenario,
        format!(
            "name: set-point\npart: {part}\nsample_rate: 100\nlimits: {{velocity: 1, acceleration: 1}}\n\
             points:\n  - {{name: A, at: {from}}}\n  - {{name: B, at: {to}}}\n"
        ),
    )
    .unwrap();
    let out = dir.path().join("out");
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_agebot"))
        .arg("simulate")
        .arg(repo_path(robot))
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .args(["--json", "--controller", "pd-gravity", "--hold", "3"])
        .arg(format!("--initial-error={e0}"))
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let reports: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let report = &reports[0];
    let tracking = &report["tracking"];
    assert_eq!(tracking["controller"], "pd-gravity");
    let (header, rows) = read_csv(&out.join("set-point.csv"));
    assert_eq!(rows.len() as u64, tracking["samples"].as_u64().unwrap());
    let t: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert!(t[t.len() - 1] >= 3.0, "the hold is in the CSV");
    for (k, (a, unit)) in actuators.iter().enumerate() {
        let column = header
            .iter()
            .position(|h| h == &format!("error {a} [{unit}]"))
            .unwrap_or_else(|| panic!("no error column for {a}: {header:?}"));
        assert!(
            header
                .iter()
                .any(|h| h.starts_with(&format!("applied {a} [")))
        );
        let e: Vec<f64> = rows.iter().map(|r| r[column]).collect();
        assert!((e[0] - e0).abs() < 1e-12, "{a}: e(0) = {}", e[0]);
        // Asymptotic stability: the error's envelope falls second by second over the hold,
        // and ends far below where it started.
        let envelope = |from: f64, to: f64| {
            t.iter()
                .zip(&e)
                .filter(|(t, _)| **t >= from && **t < to)
                .fold(0.0_f64, |m, (_, e)| m.max(e.abs()))
        };
        let end = t[t.len() - 1];
        for s in 1..3 {
            let (earlier, later) = (
                envelope(end - s as f64 - 1.0, end - s as f64),
                envelope(end - s as f64, end - s as f64 + 1.0 + 1e-9),
            );
            // Down at rounding (1e-15 m) the envelope is noise, not decay.
            assert!(
                later < earlier || earlier < 1e-13,
                "{a}: the error does not decay: {later:e} after {earlier:e}"
            );
        }
        let last = e[e.len() - 1].abs();
        assert!(last < 1e-4 * e0, "{a}: final error {last:e}");
        // The summary's figures are the CSV's.
        let s = &tracking["actuators"][k];
        assert_eq!(s["name"], *a);
        let close = |key: &str, expected: f64| {
            let got = s[key].as_f64().unwrap();
            assert!(
                (got - expected).abs() <= 1e-12 * expected.abs().max(1e-3),
                "{a} {key}: {got} vs {expected}"
            );
        };
        close("final_error", last);
        close("peak_error", e.iter().fold(0.0_f64, |m, v| m.max(v.abs())));
        close(
            "rms_error",
            (e.iter().map(|v| v * v).sum::<f64>() / e.len() as f64).sqrt(),
        );
        eprintln!("{robot} {a}: final error {last:e} from {e0}");
    }
    let files = &report["files"];
    for key in ["tracking_svg", "tracking_png"] {
        assert!(
            std::path::Path::new(files[key].as_str().unwrap()).exists(),
            "{key}"
        );
    }
}

#[test]
fn pd_gravity_brings_a_set_point_error_to_zero_on_the_arm() {
    pd_gravity_set_point(
        "robots/agebot.yaml",
        "arm",
        "[-0.12, 1.98, 0.00, 17deg]",
        "[-0.121, 1.98, 0.00, 17deg]",
        &[
            ("d1", "m"),
            ("theta1", "rad"),
            ("theta2", "rad"),
            ("theta3", "rad"),
        ],
        0.05,
    );
}

#[test]
fn pd_gravity_brings_a_set_point_error_to_zero_on_the_wrist() {
    pd_gravity_set_point(
        "robots/agebot.yaml",
        "wrist",
        "[0, 0, 0]",
        "[0.001, 0, 0]",
        &[("leg1.l", "m"), ("leg2.l", "m"), ("leg3.l", "m")],
        // 5 mm on every leg (0.15 m long at home): 5 cm would leave no assembly.
        0.005,
    );
}

/// The whole 2SCARA robot (carriage, five-bar, forearm and wrist, each riding its mount) under
/// computed torque with the exact model: the error over all seven actuators follows the
/// closed form, and from zero error the run stays on the reference, which ties the plant (the
/// whole DGM and `M_a`, `h_a` through the mounts) to the reference (the whole IGM and the task
/// motion), computed by other paths.
#[test]
fn computed_torque_error_follows_the_closed_form_on_the_whole_2scara() {
    let robot = robot("robots/agebot-2scara.yaml");
    // 0.1 of the arm's task from point A (0.63 s at the limits of 1).
    let s = Scenario::from_str(
        "short-arm.yaml",
        "name: short-arm\npart: arm\nsample_rate: 1000\n\
         limits: {velocity: 1, acceleration: 1}\npoints:\n\
         \x20 - {name: A, at: [-0.12, 1.98, 0.00, 17deg]}\n\
         \x20 - {name: B, at: [-0.18, 1.93, 0.03, 20deg]}\n",
        &robot,
    )
    .unwrap();
    let gains = Gains {
        natural_frequency: 20.0,
        damping_ratio: 1.0,
    };
    let e0 = vec![0.005, 0.003, -0.002, 0.004, 0.002, -0.001, 0.0015];
    let run = |e0: Vec<f64>| {
        simulate_tracking_whole(
            &robot,
            &s,
            &options(Controller::ComputedTorque, gains, e0),
            &mut |_, _| {},
        )
        .unwrap()
    };
    let (tracked, free) = (run(e0.clone()), run(vec![0.0; 7]));
    let (worst, bound) = check_closed_form(&tracked, &free, &e0);
    eprintln!(
        "whole 2SCARA: {} steps, largest deviation {worst:e}, bound {bound:e}; zero-error run's \
         largest error {:e}",
        tracked.steps,
        largest_error(&free)
    );
}

/// A step RK4 cannot take stably on the closed loop is refused, with the longest one it can.
#[test]
fn a_step_past_rk4s_stability_limit_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_agebot"))
        .arg("simulate")
        .arg(repo_path("robots/agebot.yaml"))
        .arg(repo_path("scenarios/agebot-wrist.yaml"))
        .arg("--out")
        .arg(dir.path().join("out"))
        .args(["--controller", "computed-torque", "--frequency", "5000"])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("RK4 is stable only") && stderr.contains("give --step 5.000e-4"),
        "{stderr}"
    );
}

/// The generated code drives the same simulation as the interpreter (serial parts take either
/// backend as plant and reference): the AGEBOT arm from A to B of the paper's scenario with
/// an initial error, computed torque and pd-gravity, to 1e-9 of the error.
#[test]
fn generated_and_interpreted_arms_simulate_alike() {
    let robot = robot("robots/agebot.yaml");
    let part = robot.serial_part("arm").unwrap();
    let s = Scenario::from_str(
        "arm-a-b.yaml",
        "name: a-b\npart: arm\nsample_rate: 200\nlimits: {velocity: 1, acceleration: 1}\n\
         elbow: positive\npoints:\n  - {name: A, at: [-0.12, 1.98, 0.00, 17deg]}\n\
         \x20 - {name: B, at: [-0.80, 1.78, 0.40, 50deg]}\n",
        &robot,
    )
    .unwrap();
    let mut compared = 0;
    for controller in [Controller::ComputedTorque, Controller::PdGravity] {
        let o = options(controller, GAINS, vec![0.01, -0.02, 0.03, 0.01]);
        let (mut p, mut r) = (InterpretedSerial::new(part), InterpretedSerial::new(part));
        let interpreted =
            simulate_tracking_serial(part, &mut p, &mut r, &s, &o, &mut |_, _| {}).unwrap();
        let (mut p, mut r) = (agebot::generated::AgebotArm, agebot::generated::AgebotArm);
        let generated =
            simulate_tracking_serial(part, &mut p, &mut r, &s, &o, &mut |_, _| {}).unwrap();
        for (a, b) in interpreted.samples.iter().zip(&generated.samples) {
            for k in 0..4 {
                assert!(
                    (a.error[k] - b.error[k]).abs() < 1e-9 * 0.03,
                    "{controller:?} t = {}: {} vs {}",
                    a.t,
                    a.error[k],
                    b.error[k]
                );
                let scale = a.torque[k].abs().max(1.0);
                assert!((a.torque[k] - b.torque[k]).abs() < 1e-8 * scale);
                compared += 1;
            }
        }
    }
    assert!(compared > 2 * 4 * 300, "{compared} values compared");
}
