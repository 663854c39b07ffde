//! The generated whole-robot dynamics (`#[robot(part = "all")]`: `inverse_dynamics`,
//! `mass_matrix`, `nonlinear_effects`, `forward_dynamics` over every actuator) against the
//! interpreter's (`runtime::whole`: `configuration_inverse_dynamics`, `actuator_dynamics`,
//! `forward_dynamics`) on 10,000 random states of each bundled composition (the standard AGEBOT
//! and the 2SCARA): a random task in the box of tests/backends_agree_whole.rs, its
//! configuration by the interpreter's whole IGM, random actuator velocities, accelerations and
//! forces. At least 6,000 of them reachable and well conditioned, and compared.
//!
//! Both run the same algorithm (the generated code is traced from
//! `runtime::whole::{actuator_map, configuration_mass_matrix, configuration_forces}`, which
//! agebot-model/tests/whole_traced_dynamics.rs checks against the interpreter's construction);
//! the generated expressions are folded and shared and `A` is inverted by another routine, so
//! they differ by rounding: 1e-10 relative to the largest entry compared, where the parallel
//! parts are well conditioned (condition number of `(J_e^b)^-1` at most 1e3). The forward
//! dynamics is compared by its backward error (the interpreter's `M_a qdd + h_a` at the
//! generated `qdd` against the forces): its forward error is that times the condition number
//! of `M_a`, and is printed.

mod common;

use agebot::generated::{AgebotWhole, ScaraWhole};
use agebot_model::model::{PartId, Robot};
use agebot_model::runtime::parallel::condition_number;
use agebot_model::runtime::whole::{
    Workspace, actuator_dynamics, configuration_inverse_dynamics, configuration_rates,
    forward_dynamics, igm,
};
use common::repo_path;
use nalgebra::DVector;

const CASES: usize = 10_000;
const MINIMUM: usize = 6_000;
const TOLERANCE: f64 = 1e-10;

/// The configuration in the generated code's order (as tests/backends_agree_whole.rs).
fn config(robot: &Robot, ws: &Workspace) -> Vec<f64> {
    let c = ws.coordinates();
    let mut out = Vec::new();
    for &id in &robot.composition.order {
        match id {
            PartId::Serial(i) => out.extend(&c.serial[i]),
            PartId::Parallel(i) => out.extend(&c.parallel[i]),
        }
    }
    for &id in &robot.composition.order {
        if let PartId::Parallel(i) = id {
            out.extend(c.chains[i].iter().flatten());
        }
    }
    out
}

/// A xorshift generator, uniform in `[lo, hi)`.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// A generated function of the configuration and two actuator vectors, on slices.
type Three = fn(&[f64], &[f64], &[f64]) -> Option<Vec<f64>>;

/// The generated functions of one composition, on slices.
struct Generated {
    inverse_dynamics: Three,
    mass_matrix: fn(&[f64]) -> Option<Vec<f64>>,
    nonlinear_effects: fn(&[f64], &[f64]) -> Option<Vec<f64>>,
    forward_dynamics: Three,
}

macro_rules! generated {
    ($t:ty) => {
        Generated {
            inverse_dynamics: |c, qd, qdd| {
                <$t>::inverse_dynamics(
                    &c.try_into().unwrap(),
                    &qd.try_into().unwrap(),
                    &qdd.try_into().unwrap(),
                )
                .map(|v| v.to_vec())
            },
            mass_matrix: |c| <$t>::mass_matrix(&c.try_into().unwrap()).map(|m| m.concat()),
            nonlinear_effects: |c, qd| {
                <$t>::nonlinear_effects(&c.try_into().unwrap(), &qd.try_into().unwrap())
                    .map(|v| v.to_vec())
            },
            forward_dynamics: |c, qd, tau| {
                <$t>::forward_dynamics(
                    &c.try_into().unwrap(),
                    &qd.try_into().unwrap(),
                    &tau.try_into().unwrap(),
                )
                .map(|v| v.to_vec())
            },
        }
    };
}

/// `max |a - b| / max(1, max |b|)`.
fn relative(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// Runs the comparison on [`CASES`] random states; returns how many were compared.
fn compared(file: &str, generated: &Generated, seed: u64) -> usize {
    let robot = Robot::from_path(repo_path(file)).unwrap();
    let n = robot.actuated_names().len();
    let mut ws = Workspace::new(&robot);
    let mut rng = Rng(seed | 1);
    let (mut count, mut worst, mut forward_error) = (0, [0.0f64; 4], 0.0f64);
    for _ in 0..CASES {
        let w: Vec<f64> = (0..3).map(|_| rng.uniform(-0.4, 0.4)).collect();
        let x = [
            rng.uniform(-1.0, 0.2),
            rng.uniform(0.9, 2.0),
            rng.uniform(-0.5, 0.5),
            rng.uniform(-0.2, 1.8),
            w[0],
            w[1],
            w[2],
        ];
        let qd: Vec<f64> = (0..n).map(|_| rng.uniform(-0.5, 0.5)).collect();
        let qdd: Vec<f64> = (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect();
        let push: Vec<f64> = (0..n).map(|_| rng.uniform(-5.0, 5.0)).collect();
        let Ok(configuration) = igm(&robot, &mut ws, &x, None) else {
            continue;
        };
        let condition = (0..robot.parallel.len())
            .map(|i| condition_number(ws.jacobian_inverse(i)))
            .fold(1.0f64, f64::max);
        if condition > 1e3 {
            continue;
        }
        let c = config(&robot, &ws);
        // The interpreter, in configuration rates.
        let Ok(ud) = configuration_rates(&robot, &mut ws, &configuration, &qd) else {
            continue;
        };
        let d = actuator_dynamics(&robot, &mut ws, &configuration, &ud).unwrap();
        let udd = d
            .configuration_accelerations(&DVector::from_column_slice(&qdd))
            .unwrap();
        let tau =
            configuration_inverse_dynamics(&robot, &mut ws, &configuration, &ud, udd.as_slice())
                .unwrap();
        let forces: Vec<f64> = d
            .nonlinear_effects
            .iter()
            .zip(&push)
            .map(|(h, p)| h + p)
            .collect();
        let fd = forward_dynamics(&robot, &mut ws, &configuration, &ud, &forces).unwrap();
        forward_error = forward_error.max(relative(
            &(generated.forward_dynamics)(&c, &qd, &forces).expect("generated refused"),
            fd.qdd.as_slice(),
        ));
        let mass: Vec<f64> = d.mass_matrix.transpose().iter().copied().collect();
        // The generated code.
        let g_tau = (generated.inverse_dynamics)(&c, &qd, &qdd).expect("generated refused");
        let g_mass = (generated.mass_matrix)(&c).expect("generated refused");
        let g_h = (generated.nonlinear_effects)(&c, &qd).expect("generated refused");
        let g_fd = (generated.forward_dynamics)(&c, &qd, &forces).expect("generated refused");
        for (k, (what, e)) in [
            ("inverse_dynamics", relative(&g_tau, &tau)),
            ("mass_matrix", relative(&g_mass, &mass)),
            (
                "nonlinear_effects",
                relative(&g_h, d.nonlinear_effects.as_slice()),
            ),
            // A solve's forward error grows with the condition number of M_a (a 7 x 7 matrix
            // of kg and kg m² entries): its backward error, the interpreter's equations of
            // motion evaluated at the generated accelerations, is what rounding bounds.
            ("forward_dynamics (residual)", {
                let closed =
                    &d.mass_matrix * DVector::from_column_slice(&g_fd) + &d.nonlinear_effects;
                relative(closed.as_slice(), &forces)
            }),
        ]
        .into_iter()
        .enumerate()
        {
            assert!(
                e < TOLERANCE,
                "{file} {what}: {e:.1e} at x = {x:?}, qd = {qd:?}"
            );
            worst[k] = worst[k].max(e);
        }
        count += 1;
    }
    eprintln!(
        "{file}: {count} of {CASES} states compared; worst inverse_dynamics {:.1e}, mass_matrix {:.1e}, nonlinear_effects {:.1e}, forward_dynamics residual {:.1e} (forward error {forward_error:.1e})",
        worst[0], worst[1], worst[2], worst[3]
    );
    count
}

#[test]
fn standard_whole_dynamics_generated_equal_interpreted() {
    let n = compared("robots/agebot.yaml", &generated!(AgebotWhole), 0xD1A6);
    assert!(n >= MINIMUM, "only {n} states compared");
}

#[test]
fn scara_whole_dynamics_generated_equal_interpreted() {
    let n = compared("robots/agebot-2scara.yaml", &generated!(ScaraWhole), 0x5CA4);
    assert!(n >= MINIMUM, "only {n} states compared");
}

/// A NaN configuration or velocity is refused, not answered.
#[test]
fn generated_whole_dynamics_refuse_non_finite_input() {
    let config = [f64::NAN; AgebotWhole::NC];
    assert!(AgebotWhole::mass_matrix(&config).is_none());
    let zero = [0.0; AgebotWhole::NA];
    assert!(AgebotWhole::inverse_dynamics(&config, &zero, &zero).is_none());
    assert!(AgebotWhole::forward_dynamics(&config, &zero, &zero).is_none());
}
