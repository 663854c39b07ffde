//! A controller on a page (docs/controller.md): a UR5 and the AGEBOT wrist, generated from
//! their YAML, run at 1 kHz for one second; the UR5 by computed torque on a simulated arm.
//! Units SI (m, rad, N, N m); frames: each part's F_0.
use std::time::Instant;

#[derive(agebot_derive::Robot)]
#[robot(path = "../../robots/ur5.yaml", part = "arm")]
struct Arm;

#[derive(agebot_derive::Robot)]
#[robot(path = "../../robots/agebot.yaml", part = "wrist")]
struct Wrist;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (dt, started, kp, kd) = (1e-3, Instant::now(), 400.0, 40.0); // w = 20 rad/s, zeta = 1
    let (mut peak, mut worst, mut steps) = ([0.0f64; 6], [0.0f64; 3], 0);
    // Warm starts: the arm's IGM and the wrist's DGM each start from the previous tick.
    let mut q = [0.3, -1.2, 1.4, -1.6, -1.5, 0.2];
    let (mut qm, mut qdm) = (q.map(|v| v + 0.01), [0.0; 6]); // the simulated arm, 0.01 rad off
    let mut wrist = Wrist::dgm_start(&Wrist::igm(&[0.0; 3])?.q, &[0.0; 3]);
    for k in 0..1000 {
        let t = f64::from(k) * dt;
        // Arm: the flange pose (x y z roll pitch yaw) of a joint-space sine, then its IGM.
        let reference: [f64; 6] = core::array::from_fn(|i| q[i] + 0.5 * dt * (t + i as f64).cos());
        let x = Arm::task_coordinates(&reference);
        let ik = Arm::igm_from(&x, &q, 8)?; // at most 8 steps from the last tick's q
        let qd: [f64; 6] = core::array::from_fn(|i| (ik.q[i] - q[i]) / dt);
        worst[0] = (0..6).fold(worst[0], |w, i| w.max((ik.q[i] - reference[i]).abs()));
        // Computed torque: tau = M(q) (qdd_ref + Kd e_d + Kp e) + h(q, qd) at the arm's state.
        let v: [f64; 6] = core::array::from_fn(|i| {
            -0.5 * (t + i as f64).sin() + kd * (qd[i] - qdm[i]) + kp * (ik.q[i] - qm[i])
        });
        worst[2] = (0..6).fold(0.0, |w, i| w.max((ik.q[i] - qm[i]).abs())); // this tick's |e|
        let (m, h) = (Arm::mass_matrix(&qm), Arm::nonlinear_effects(&qm, &qdm));
        let tau: [f64; 6] =
            core::array::from_fn(|i| h[i] + (0..6).map(|j| m[i][j] * v[j]).sum::<f64>());
        // The simulated arm: its forward dynamics, one semi-implicit Euler step.
        let qdd = Arm::forward_dynamics(&qm, &qdm, &tau)?;
        qdm = core::array::from_fn(|i| qdm[i] + dt * qdd[i]);
        qm = core::array::from_fn(|i| qm[i] + dt * qdm[i]);
        (q, steps) = (ik.q, steps.max(ik.iterations));
        peak = core::array::from_fn(|i| peak[i].max(tau[i].abs()));
        // Wrist: the platform's orientation (rad) from the measured actuators (m).
        let x = [0.2 * t.sin(), 0.1 * t, -0.1 * t];
        let q_wrist = Wrist::igm(&x)?.q; // stands in for the encoders
        let dgm = Wrist::dgm_from(&q_wrist, &wrist, 8)?; // at most 8 Newton steps
        worst[1] = (0..3).fold(worst[1], |w, i| w.max((dgm.x[i] - x[i]).abs()));
        (wrist, steps) = (dgm.state, steps.max(dgm.iterations as u32));
    }
    let per_tick = started.elapsed().as_secs_f64() / 1000.0;
    println!("peak |tau| (N m): {peak:.2?}; <= {steps} solver steps per tick");
    let [igm, dgm, tracking] = worst;
    println!("arm IGM, wrist DGM errors (rad): {igm:.1e}, {dgm:.1e}");
    println!("arm tracking error after 1 s (rad): {tracking:.1e}, from 1.0e-2");
    println!("time per tick: {:.2} us", per_tick * 1e6);
    Ok(())
}
