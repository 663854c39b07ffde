//! The `no_std` computed-torque law against the generated inverse dynamics (recursive
//! Newton–Euler, which shares no code with the composite-rigid-body mass matrix and the
//! nonlinear effects the law is made of): `M(q) a + h(q, qd) = ID(q, qd, a)` for the law's
//! `a = qdd_ref + Kd e_d + Kp e`, on seeded random states; and with zero error the law is the
//! inverse-dynamics feed-forward of the tick.

use agebot_controller_example::{
    ARM_GAINS, Arm, Controller, Gains, Measurement, Reference, computed_torque,
};

/// xorshift64*, seeded: a failing case can be replayed.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        #[allow(clippy::cast_precision_loss, reason = "53 random bits are plenty")]
        let unit = (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }
    fn vector(&mut self, lo: f64, hi: f64) -> [f64; 4] {
        [(); 4].map(|()| self.uniform(lo, hi))
    }
}

#[test]
fn computed_torque_is_the_inverse_dynamics_of_the_commanded_acceleration() {
    let mut rng = Rng(0x00c7_c0de_0017_0006);
    let mut worst: f64 = 0.0;
    const CASES: usize = 2000;
    for _ in 0..CASES {
        let (q, qd) = (rng.vector(-3.0, 3.0), rng.vector(-2.0, 2.0));
        let reference = Reference {
            arm_q: rng.vector(-3.0, 3.0),
            arm_qd: rng.vector(-2.0, 2.0),
            arm_qdd: rng.vector(-5.0, 5.0),
            ..Reference::default()
        };
        let gains = Gains {
            kp: rng.uniform(1.0, 900.0),
            kd: rng.uniform(1.0, 60.0),
        };
        let a: [f64; 4] = core::array::from_fn(|i| {
            reference.arm_qdd[i]
                + gains.kd * (reference.arm_qd[i] - qd[i])
                + gains.kp * (reference.arm_q[i] - q[i])
        });
        let law = computed_torque(&q, &qd, &reference, gains);
        let rnea = Arm::inverse_dynamics(&q, &qd, &a);
        for i in 0..4 {
            let scale = rnea.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            let relative = (law[i] - rnea[i]).abs() / scale;
            assert!(relative < 1e-12, "joint {i}: {} vs {}", law[i], rnea[i]);
            worst = worst.max(relative);
        }
    }
    eprintln!("{CASES} cases, largest relative difference {worst:e}");
}

#[test]
fn with_zero_error_the_law_is_the_ticks_feed_forward() {
    let mut controller = Controller::new();
    let m = Measurement {
        arm_q: [0.1, 0.3, -0.5, 0.4],
        arm_qd: [0.2, -0.1, 0.3, 0.05],
        wrist_q: controller.wrist().actuated,
        ..Measurement::default()
    };
    let r = Reference {
        arm_q: m.arm_q,
        arm_qd: m.arm_qd,
        arm_qdd: [0.5, -1.0, 0.2, 0.7],
        ..Reference::default()
    };
    let out = controller.tick(&m, &r).arm;
    for i in 0..4 {
        let d = (out.computed_torque[i] - out.feed_forward[i]).abs();
        assert!(
            d < 1e-12 * out.feed_forward[i].abs().max(1.0),
            "joint {i}: {d:e}"
        );
    }
    assert_eq!(
        ARM_GAINS.kp,
        ARM_GAINS.kd * ARM_GAINS.kd / 4.0,
        "critically damped"
    );
}
