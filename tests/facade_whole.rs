//! The whole robot through the library's facade (`Robot::part("all")`): its typed result holds
//! together as mechanics says it must, on the two bundled serio-parallel robots. The numbers
//! are `agebot eval --part all`'s (the command line prints this evaluation: the fingerprints of
//! tests/eval_facade.rs hold it to its output from before the facade had it).

use agebot_model::{PartKind, Robot, State};
use nalgebra::DVector;

/// Each robot with a state: its arm's actuators, then the wrist's leg lengths at platform
/// angles (0.05, 0.1, -0.1) rad. The 2SCARA's five-bar cranks put its point P at (0.15, 0.9) m
/// in the five-bar's frame, an assembly of its stated working mode.
const ROBOTS: [(&str, [f64; 7]); 2] = [
    (
        "robots/agebot.yaml",
        [0.1, 0.2, -0.3, 0.4, WRIST[0], WRIST[1], WRIST[2]],
    ),
    (
        "robots/agebot-2scara.yaml",
        [
            0.1,
            0.596_381_600_337_756_1,
            1.859_163_172_410_630_3,
            0.4,
            WRIST[0],
            WRIST[1],
            WRIST[2],
        ],
    ),
];

const WRIST: [f64; 3] = [
    0.144_592_126_779_302_3,
    0.151_699_024_740_810_73,
    0.140_440_341_355_952_65,
];

fn robot(path: &str) -> Robot {
    Robot::from_path(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).expect("a bundled robot")
}

/// The actuator forces of the statics hold the robot still: forward dynamics at rest under
/// `tau = gravity` is zero, and `tau = gravity + M e_k` accelerates actuator k alone, by 1.
#[test]
fn the_statics_hold_the_whole_robot_still_and_the_mass_matrix_moves_one_actuator() {
    let mut checked = 0;
    for (path, state) in ROBOTS {
        let robot = robot(path);
        let mut whole = robot.part("all").expect("the whole robot");
        assert_eq!(whole.kind(), PartKind::Robot);
        let n = whole.actuated_names().len();
        assert_eq!(n, state.len(), "{path}");
        let q = state.to_vec();
        let at_rest = whole
            .evaluate(&State::joints(&q))
            .expect("a reachable state");
        let e = at_rest.whole().expect("a whole-robot evaluation");
        assert_eq!(e.q.len(), n);
        for (a, b) in e.q.iter().zip(&q) {
            assert!((a - b).abs() < 1e-12, "{path}: q came back as {:?}", e.q);
        }
        let m = e.mass_matrix.clone().expect("M at a regular state");
        let h = e.nonlinear_effects.clone().expect("h at a regular state");
        let g = DVector::from_column_slice(&e.gravity);
        // At rest the velocity terms vanish: h is the statics.
        assert!(
            (&h - &g).amax() <= 1e-9 * g.amax().max(1.0),
            "{path}: h {h} g {g}"
        );
        for k in 0..=n {
            let mut target = DVector::zeros(n);
            if k < n {
                target[k] = 1.0;
            }
            let tau = &g + &m * &target;
            let state = State::joints(&q).with_tau(tau.as_slice());
            let moved = whole.evaluate(&state).expect("forward dynamics");
            let qdd = moved
                .whole()
                .unwrap()
                .forward_dynamics
                .clone()
                .expect("qdd");
            assert!(
                (&qdd - &target).amax() < 1e-8,
                "{path}: tau = g + M e_{k} gives qdd {qdd}"
            );
            checked += 1;
        }
        // The same task asked by x: the whole IGM's configuration (perhaps the arm's other
        // elbow) has that task by forward kinematics.
        let x = e.x.clone();
        let by_task = whole.evaluate(&State::task(&x)).expect("the whole IGM");
        let reached = &by_task.whole().unwrap().x;
        for (a, b) in reached.iter().zip(&x) {
            assert!(
                (a - b).abs() < 1e-9,
                "{path}: x(IGM(x)) = {reached:?}, x = {x:?}"
            );
        }
        assert_eq!(e.parts.len(), robot.parts().len(), "{path}");
    }
    assert_eq!(
        checked,
        2 * (7 + 1),
        "actuators and rest states of both robots"
    );
}

#[test]
fn fields_the_whole_robot_has_no_meaning_for_are_refused_with_the_command_lines_message() {
    let robot = robot(ROBOTS[0].0);
    let mut whole = robot.part("all").unwrap();
    let q = [0.0; 7];
    let err = whole
        .evaluate(&State::joints(&q).with_qdd(&q))
        .unwrap_err()
        .to_string();
    assert!(err.contains("--qdd does not apply to --part all"), "{err}");
    let err = whole
        .evaluate(&State::joints(&q[..3]))
        .unwrap_err()
        .to_string();
    assert!(err.contains("--q") && err.contains('7'), "{err}");
}
