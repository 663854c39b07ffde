//! A `#![no_std]` control loop on agebot's generated code: the AGEBOT arm and wrist of
//! `robots/agebot.yaml`, generated at build time with `#[robot(..., no_std)]`.
//!
//! Per tick, [`Controller::tick`] reads the joint positions and velocities ([`Measurement`])
//! and the trajectory's reference accelerations ([`Reference`]), and computes
//! - for the arm: the gravity feed-forward, the inverse-dynamics feed-forward
//!   `M(q) qdd_ref + C(q, qd) qd + g(q)`, the computed-torque law
//!   `M(q) (qdd_ref + Kd e_d + Kp e) + h(q, qd)` ([`computed_torque`], the generated
//!   `mass_matrix` and `nonlinear_effects`) and the flange pose;
//! - for the wrist: the platform pose by the DGM from the previous tick's solution with at
//!   most [`DGM_ITERATIONS`] Newton steps, the platform's angular velocity, the actuators'
//!   gravity feed-forward and the inverse-dynamics feed-forward along the reference motion.
//!
//! The tick allocates nothing (the crate has no allocator: it is `no_std` without `alloc`)
//! and never panics. A state the models cannot answer, a singular or out-of-reach
//! configuration, a DGM that does not converge within the cap, a NaN or infinite
//! measurement, is reported in the part's [`Status`], and the part's outputs hold the last
//! good tick's values; the loop keeps running, and the next good measurement resumes it.
//! `tests/allocation_free_tick.rs` checks both claims over a long random sequence of states.
//!
//! ```
//! use agebot_controller_example::{Controller, Measurement, Reference, Status};
//!
//! let mut controller = Controller::new();
//! let mut m = Measurement::default();
//! m.arm_q = [0.1, 0.3, -0.5, 0.4];
//! m.wrist_q = controller.wrist().actuated;
//! let out = controller.tick(&m, &Reference::default());
//! assert_eq!(out.arm.status, Status::Ok);
//! assert_eq!(out.wrist.status, Status::Ok);
//! assert!(out.wrist.x.iter().all(|v| v.abs() < 1e-9)); // the home pose
//! ```

#![no_std]

use agebot_derive::Robot;
use agebot_rt::{DgmState, KinematicsError, SmallLu};

/// The AGEBOT serial arm (P R R R), generated for `no_std`: `Arm::gravity`, `Arm::tick`,
/// `Arm::inverse_dynamics`, ... on fixed-size arrays.
#[derive(Robot)]
#[robot(path = "../robots/agebot.yaml", part = "arm", no_std)]
pub struct Arm;

/// The AGEBOT parallel wrist (3 x P U S), generated for `no_std`: `Wrist::dgm_from`,
/// `Wrist::gravity`, `Wrist::inverse_dynamics`, ... on fixed-size arrays.
#[derive(Robot)]
#[robot(path = "../robots/agebot.yaml", part = "wrist", no_std)]
pub struct Wrist;

/// The whole AGEBOT (the wrist mounted on the arm), generated for `no_std`: `Whole::gravity`
/// and its exact dynamics over every actuator, `Whole::inverse_dynamics`,
/// `Whole::mass_matrix`, `Whole::nonlinear_effects`, `Whole::forward_dynamics`, on
/// fixed-size arrays (the configuration as `Whole::CONFIG_NAMES`).
#[derive(Robot)]
#[robot(path = "../robots/agebot.yaml", part = "all", no_std)]
pub struct Whole;

/// The iteration cap of the wrist's DGM: the most Newton steps of each of `Wrist::dgm_from`'s
/// two solves (the reduced one, then, if it declines, the loop closure). A tick calls it from
/// the previous solution and, only if that fails, once more from the home pose: at most
/// `4 * DGM_ITERATIONS` steps, each of bounded cost (a line search of at most 12 halvings).
/// From the previous tick's solution the reduced solve needs one or two steps; the cap bounds
/// the tick's time when the wrist has jumped or left its workspace.
pub const DGM_ITERATIONS: usize = 8;

/// The arm's computed-torque gains: `Kp = w²` (1/s²) and `Kd = 2 zeta w` (1/s) for
/// `w = 20 rad/s`, `zeta = 1` (critically damped), every joint alike.
pub const ARM_GAINS: Gains = Gains {
    kp: 400.0,
    kd: 40.0,
};

/// Joint-space gains of the computed-torque law, the same for every joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Position gain `Kp`, 1/s².
    pub kp: f64,
    /// Velocity gain `Kd`, 1/s.
    pub kd: f64,
}

/// The computed-torque law (Siciliano et al., *Robotics*, eqs. 8.57–8.58) for the arm:
/// `tau = M(q) (qdd_ref + Kd (qd_ref - qd) + Kp (q_ref - q)) + h(q, qd)` (N, N m), with the
/// generated `Arm::mass_matrix` and `Arm::nonlinear_effects` (`h = C qd + g`). With the exact
/// model each joint's error `e = q_ref - q` then obeys `e'' + Kd e' + Kp e = 0`. The error is
/// not wrapped: give `q_ref` on the same turn as `q`. Fixed-size, allocation-free; with finite
/// inputs the result is finite unless the state overflows.
#[must_use]
pub fn computed_torque(
    q: &[f64; 4],
    qd: &[f64; 4],
    reference: &Reference,
    gains: Gains,
) -> [f64; 4] {
    let v: [f64; 4] = core::array::from_fn(|i| {
        reference.arm_qdd[i]
            + gains.kd * (reference.arm_qd[i] - qd[i])
            + gains.kp * (reference.arm_q[i] - q[i])
    });
    let (m, h) = (Arm::mass_matrix(q), Arm::nonlinear_effects(q, qd));
    core::array::from_fn(|i| h[i] + (0..4).map(|j| m[i][j] * v[j]).sum::<f64>())
}

/// What the controller reads each tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measurement {
    /// The arm's joint positions `[d1, theta1, theta2, theta3]` (m, rad).
    pub arm_q: [f64; 4],
    /// The arm's joint velocities (m/s, rad/s).
    pub arm_qd: [f64; 4],
    /// The wrist's actuator positions `[l11, l21, l31]` (m).
    pub wrist_q: [f64; 3],
    /// The wrist's actuator velocities (m/s).
    pub wrist_qd: [f64; 3],
}

/// The trajectory's reference motion for the feed-forward and the computed-torque law (zero:
/// holding the arm at `q = 0`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Reference {
    /// The arm's reference joint positions (m, rad).
    pub arm_q: [f64; 4],
    /// The arm's reference joint velocities (m/s, rad/s).
    pub arm_qd: [f64; 4],
    /// The arm's reference joint accelerations (m/s², rad/s²).
    pub arm_qdd: [f64; 4],
    /// The wrist's reference platform rates: XYZ Euler angle rates (rad/s).
    pub wrist_xd: [f64; 3],
    /// The wrist's reference platform accelerations: Euler angle accelerations (rad/s²).
    pub wrist_xdd: [f64; 3],
}

/// How a part's outputs of one tick were obtained.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Status {
    /// Every output was computed from this tick's measurement.
    Ok,
    /// Computed from this tick's measurement, and valid, but the arm is at or near a
    /// singularity (a stretched or folded elbow): its task Jacobian's condition number is
    /// above 1e8, so task-space velocities are not determined there.
    NearSingular {
        /// The task Jacobian's condition number (infinite when it loses rank).
        condition: f64,
    },
    /// A measurement or reference is NaN or infinite, or an output would be: the outputs
    /// hold the last good tick's values.
    NonFinite,
    /// The model has no answer at this measurement (the DGM did not converge within
    /// [`DGM_ITERATIONS`] steps, or a chain or the platform is singular or out of reach):
    /// the outputs hold the last good tick's values.
    Held(KinematicsError),
}

/// The arm's outputs of one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmOutput {
    /// Gravity compensation `g(q)`: what the actuators apply to hold the arm still (N, N m).
    pub gravity: [f64; 4],
    /// Inverse dynamics `M(q) qdd_ref + C(q, qd) qd + g(q)` (N, N m).
    pub feed_forward: [f64; 4],
    /// The computed-torque law at [`ARM_GAINS`] ([`computed_torque`]), N, N m.
    pub computed_torque: [f64; 4],
    /// The flange pose `t_0_n`, rows of the 4x4 homogeneous transform in F_0 (m).
    pub pose: [[f64; 4]; 4],
    /// How these values were obtained.
    pub status: Status,
}

/// The wrist's outputs of one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WristOutput {
    /// The actuator positions the values below belong to (m): this tick's measurement, or
    /// the last good one when held.
    pub actuated: [f64; 3],
    /// The platform pose from the DGM: XYZ Euler angles (rad).
    pub x: [f64; 3],
    /// Every chain's joint coordinates at that pose `[l_i1, theta_i1, theta_i2]`.
    pub chain_q: [[f64; 3]; 3],
    /// The platform's angular velocity in the base frame (rad/s), from the actuator
    /// velocities through `(J_e^b)^-1`.
    pub omega: [f64; 3],
    /// Gravity compensation of the actuators (N).
    pub gravity: [f64; 3],
    /// Inverse dynamics along the reference motion, gravity included (N).
    pub feed_forward: [f64; 3],
    /// Newton steps the DGM took this tick.
    pub dgm_iterations: usize,
    /// How these values were obtained.
    pub status: Status,
}

/// Both parts' outputs of one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickOutput {
    /// The arm's.
    pub arm: ArmOutput,
    /// The wrist's.
    pub wrist: WristOutput,
}

/// The control loop's state between ticks: the last good outputs and the DGM's last solution
/// (the next tick's start).
#[derive(Clone, Copy, Debug)]
pub struct Controller {
    arm: ArmOutput,
    wrist: WristOutput,
    dgm: DgmState<3, 3>,
}

impl Default for Controller {
    fn default() -> Self {
        Self::new()
    }
}

impl Controller {
    /// A controller at the home configuration: the arm at `q = 0`, the wrist at its home pose
    /// (`Wrist::HOME`), whose actuator positions the IGM gives.
    #[must_use]
    pub fn new() -> Self {
        let q = [0.0; 4];
        let tick = Arm::tick(&q, &q);
        let feed_forward = Arm::inverse_dynamics(&q, &q, &q);
        let arm = ArmOutput {
            gravity: tick.gravity,
            feed_forward,
            computed_torque: feed_forward,
            pose: tick.pose,
            status: Status::Ok,
        };
        let (actuated, chain_q, gravity) = match Wrist::igm(&Wrist::HOME) {
            Ok(igm) => (
                igm.q,
                igm.chain_q,
                Wrist::gravity(&Wrist::HOME, &igm.chain_q).unwrap_or([0.0; 3]),
            ),
            // Not for AGEBOT: its home pose is in reach. Zeros keep the constructor total.
            Err(_) => ([0.0; 3], [[0.0; 3]; 3], [0.0; 3]),
        };
        let wrist = WristOutput {
            actuated,
            x: Wrist::HOME,
            chain_q,
            omega: [0.0; 3],
            gravity,
            feed_forward: gravity,
            dgm_iterations: 0,
            status: Status::Ok,
        };
        Self {
            arm,
            wrist,
            dgm: Wrist::dgm_start(&actuated, &Wrist::HOME),
        }
    }

    /// The arm's last good outputs.
    #[must_use]
    pub fn arm(&self) -> &ArmOutput {
        &self.arm
    }

    /// The wrist's last good outputs.
    #[must_use]
    pub fn wrist(&self) -> &WristOutput {
        &self.wrist
    }

    /// One control tick: the feed-forward and poses of both parts from `measurement`, along
    /// `reference`. Never panics, never allocates; see [`Status`] for what a held output
    /// means.
    pub fn tick(&mut self, measurement: &Measurement, reference: &Reference) -> TickOutput {
        let arm = match arm_outputs(measurement, reference) {
            Ok(out) => {
                self.arm = out;
                out
            }
            Err(status) => ArmOutput { status, ..self.arm },
        };
        let wrist = match self.wrist_outputs(measurement, reference) {
            Ok((out, state)) => {
                self.wrist = out;
                self.dgm = state;
                out
            }
            Err(status) => WristOutput {
                status,
                dgm_iterations: 0,
                ..self.wrist
            },
        };
        TickOutput { arm, wrist }
    }

    /// The wrist's outputs and the DGM state to start from next tick, or why they are held.
    fn wrist_outputs(
        &self,
        m: &Measurement,
        r: &Reference,
    ) -> Result<(WristOutput, DgmState<3, 3>), Status> {
        let q = &m.wrist_q;
        if !finite(q) || !finite(&m.wrist_qd) || !finite(&r.wrist_xd) || !finite(&r.wrist_xdd) {
            return Err(Status::NonFinite);
        }
        // From the previous solution; if that fails (the wrist jumped, or comes back into its
        // workspace far from where it left it), once from the home pose. Both are capped.
        let solution = Wrist::dgm_from(q, &self.dgm, DGM_ITERATIONS)
            .or_else(|_| Wrist::dgm_from(q, &Wrist::dgm_start(q, &Wrist::HOME), DGM_ITERATIONS))
            .map_err(Status::Held)?;
        let (x, chain_q) = (solution.x, solution.chain_q);
        let jacobian_inverse = Wrist::jacobian_inverse(&x, &chain_q).map_err(Status::Held)?;
        let gravity = Wrist::gravity(&x, &chain_q).map_err(Status::Held)?;
        let feed_forward = Wrist::inverse_dynamics(&x, &chain_q, &r.wrist_xd, &r.wrist_xdd)
            .map_err(Status::Held)?;
        // qd = (J_e^b)^-1 omega; the check above passed, so the factorisation exists.
        let omega = SmallLu::new(jacobian_inverse)
            .map(|lu| lu.solve(&m.wrist_qd))
            .ok_or(Status::Held(KinematicsError::Singular {
                condition: f64::INFINITY,
            }))?;
        if !finite(&omega) || !finite(&gravity) || !finite(&feed_forward) {
            return Err(Status::NonFinite);
        }
        let out = WristOutput {
            actuated: *q,
            x,
            chain_q,
            omega,
            gravity,
            feed_forward,
            dgm_iterations: solution.iterations,
            status: Status::Ok,
        };
        Ok((out, solution.state))
    }
}

/// The arm's outputs, or why they are held.
fn arm_outputs(m: &Measurement, r: &Reference) -> Result<ArmOutput, Status> {
    let (q, qd) = (&m.arm_q, &m.arm_qd);
    if !finite(q) || !finite(qd) || !finite(&r.arm_qdd) || !finite(&r.arm_q) || !finite(&r.arm_qd) {
        return Err(Status::NonFinite);
    }
    let tick = Arm::tick(q, qd);
    let feed_forward = Arm::inverse_dynamics(q, qd, &r.arm_qdd);
    let computed_torque = computed_torque(q, qd, r, ARM_GAINS);
    // Finite inputs can still overflow (a prismatic joint at 1e300 m: out of any workspace).
    if !finite(&tick.gravity)
        || !finite(&feed_forward)
        || !finite(&computed_torque)
        || !tick.pose.iter().all(|r| finite(r))
    {
        return Err(Status::NonFinite);
    }
    // The IIGM's singularity check, with a zero task velocity: whether task-space velocities
    // are determined here (an SVD of the 4 x 4 task Jacobian, on the stack).
    let status = match Arm::task_velocities(q, &[0.0; 4]) {
        Err(KinematicsError::Singular { condition }) => Status::NearSingular { condition },
        _ => Status::Ok,
    };
    Ok(ArmOutput {
        gravity: tick.gravity,
        feed_forward,
        computed_torque,
        pose: tick.pose,
        status,
    })
}

fn finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// The other bundled robots, generated for `no_std` too: not used by the loop, compiled so
/// that this crate's build checks the generator's `no_std` output on every kind of part it
/// has (a planar five-bar, a 3-RUS wrist with numeric chain IGMs, a 6R arm with the numeric
/// serial IGM and forward dynamics, a Delta with its closed-form DGM), not only on AGEBOT's.
#[doc(hidden)]
pub mod other_robots {
    use agebot_derive::Robot;

    /// `robots/five-bar.yaml`.
    #[derive(Robot)]
    #[robot(path = "../robots/five-bar.yaml", part = "five_bar", no_std)]
    pub struct FiveBar;

    /// `robots/rus-wrist.yaml`.
    #[derive(Robot)]
    #[robot(path = "../robots/rus-wrist.yaml", part = "wrist", no_std)]
    pub struct RusWrist;

    /// `robots/ur5.yaml`: a 6R arm with a full-orientation task, whose IGM is the generated
    /// numeric one (`igm`, `igm_from`), with its mass matrix and forward dynamics.
    #[derive(Robot)]
    #[robot(path = "../robots/ur5.yaml", part = "arm", no_std)]
    pub struct Ur5;

    /// `robots/delta.yaml`: a translational platform, with the closed-form DGM (three
    /// spheres, `dgm_closed_form`).
    #[derive(Robot)]
    #[robot(path = "../robots/delta.yaml", part = "delta", no_std)]
    pub struct Delta;
}
