//! A valid inline robot: the derive compiles and every generated function can be called.

#[derive(agebot_derive::Robot)]
#[robot(yaml = "name: prrr
serial:
  - name: arm
    gravity: [0, -9.81, 0]
    joints:
      - {name: d1, type: prismatic, theta: 90deg, a: 0.26, link: {mass: 28, cg: [-0.13, 0, 0]}}
      - {name: theta1, type: revolute, a: 0.67, link: {mass: 10, cg: [-0.2, 0, 0.09]}}
      - {name: theta2, type: revolute, a: 0.44, link: {mass: 5, cg: [-0.13, 0, 0.05]}}
      - {name: theta3, type: revolute, a: 0.84, link: {mass: 8, cg: [-0.5, 0, 0.01]}}
    payload: {mass: 1.5}
    task: [{axis: x}, {axis: y}, {axis: z}, {axis: rz, name: phi, zero: 90deg}]
    igm: {method: planar_prrr, elbow: positive}
", part = "arm")]
struct Arm;

fn main() {
    let q = [0.1, 0.4, -0.7, 0.2];
    let qd = [0.1, 0.2, 0.3, 0.4];
    let _: [[f64; 4]; 4] = Arm::pose(&q);
    let x: [f64; 4] = Arm::task_coordinates(&q);
    let _: [[f64; 4]; 6] = Arm::jacobian(&q);
    let _: [[f64; 4]; 6] = Arm::jacobian_dot(&q, &qd);
    let _: [f64; 4] = Arm::gravity(&q);
    let _: f64 = Arm::potential_energy(&q);
    let _: [f64; 4] = Arm::joint_forces(&q, &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let tick = Arm::tick(&q, &qd);
    let _: [[f64; 4]; 4] = Arm::task_jacobian(&q);
    let _: [f64; 4] = Arm::task_bias(&q, &qd);
    let back = Arm::igm(&x, false).expect("reachable");
    let qd_back = Arm::task_velocities(&back, &[0.1, 0.0, 0.0, 0.0]).expect("regular");
    let _ = Arm::task_accelerations(&back, &qd_back, &[0.0; 4]).expect("regular");
    assert!((tick.gravity[1] - Arm::gravity(&q)[1]).abs() < 1e-9);
    assert_eq!((Arm::NQ, Arm::NX, Arm::PART), (4, 4, "arm"));
    let _ = (Arm::JOINT_NAMES, Arm::TASK_NAMES, Arm::SOURCE_HASH);
}
