//! The joint-space control laws of the torque-driven simulation: computed torque and PD with
//! gravity compensation.
//!
//! Both track a reference `(q_ref, qd_ref, qdd_ref)` with the error `e = q_ref - q` (wrapped
//! to `(-pi, pi]` for a revolute joint) and its rate `e_d = qd_ref - qd`. The gains are one
//! natural frequency `w` and one damping ratio `zeta` for every joint:
//! - computed torque (Siciliano et al., *Robotics*, eq. 8.57 with the outer loop 8.58):
//!   `tau = M(q) (qdd_ref + Kd e_d + Kp e) + h(q, qd)`, `Kp = w²`, `Kd = 2 zeta w` (1/s², 1/s).
//!   With the exact model the closed loop is `qdd = qdd_ref + Kd e_d + Kp e`, so each joint's
//!   error obeys `e'' + 2 zeta w e' + w² e = 0` whatever the robot;
//! - PD with gravity compensation (Takegaki & Arimoto 1981; Siciliano et al. eq. 8.51):
//!   `tau = Kp e + Kd e_d + g(q)`. Here the gains are stiffnesses (N m/rad, N/m), so they are
//!   `Kp_i = w² M_ii(q_0)`, `Kd_i = 2 zeta w M_ii(q_0)` with `M_ii(q_0)` the diagonal of the
//!   mass matrix at the initial configuration: `w` is then about joint i's own natural
//!   frequency. For a set point (`qd_ref = 0`) the equilibrium `e = 0` is globally
//!   asymptotically stable for any positive gains; along a motion the law has no feed-forward,
//!   so it lags.

use nalgebra::{DMatrix, DVector};

/// The control law.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Controller {
    /// `tau = M(q) (qdd_ref + Kd e_d + Kp e) + h(q, qd)`.
    ComputedTorque,
    /// `tau = Kp e + Kd e_d + g(q)`.
    PdGravity,
}

impl Controller {
    /// The name on the command line and in the summaries: `computed-torque`, `pd-gravity`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::ComputedTorque => "computed-torque",
            Self::PdGravity => "pd-gravity",
        }
    }
}

/// One natural frequency and one damping ratio for every joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// `w`, rad/s.
    pub natural_frequency: f64,
    /// `zeta` (1: critically damped).
    pub damping_ratio: f64,
}

impl Gains {
    /// `Kp = w²`, 1/s².
    #[must_use]
    pub fn kp(&self) -> f64 {
        self.natural_frequency * self.natural_frequency
    }

    /// `Kd = 2 zeta w`, 1/s.
    #[must_use]
    pub fn kd(&self) -> f64 {
        2.0 * self.damping_ratio * self.natural_frequency
    }
}

/// The reference at one instant, in the actuated coordinates (m or rad, their rates and
/// accelerations).
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceState {
    /// `q_ref`.
    pub q: Vec<f64>,
    /// `qd_ref`.
    pub qd: Vec<f64>,
    /// `qdd_ref`.
    pub qdd: Vec<f64>,
}

/// The model terms a law needs at the current state.
#[non_exhaustive]
pub enum ModelTerms<'a> {
    /// `M(q)` and `h(q, qd)`, for computed torque.
    Dynamics {
        /// The mass matrix.
        mass_matrix: &'a DMatrix<f64>,
        /// The nonlinear effects (Coriolis, centrifugal, gravity).
        nonlinear_effects: &'a DVector<f64>,
    },
    /// `g(q)` and the per-joint stiffness scale `M_ii(q_0)`, for PD with gravity.
    Gravity {
        /// The gravity compensation.
        gravity: &'a DVector<f64>,
        /// `M_ii(q_0)`, kg or kg m².
        scale: &'a [f64],
    },
}

/// The actuator forces of the law (N or N m) for the tracking error `e`, `e_d` (see the module
/// documentation for the laws and their gains).
#[must_use]
pub fn control_law(
    gains: Gains,
    terms: &ModelTerms<'_>,
    reference: &ReferenceState,
    e: &[f64],
    e_d: &[f64],
) -> DVector<f64> {
    let (kp, kd) = (gains.kp(), gains.kd());
    match terms {
        ModelTerms::Dynamics {
            mass_matrix,
            nonlinear_effects,
        } => {
            let v = DVector::from_fn(e.len(), |i, _| reference.qdd[i] + kd * e_d[i] + kp * e[i]);
            *mass_matrix * v + *nonlinear_effects
        }
        ModelTerms::Gravity { gravity, scale } => DVector::from_fn(e.len(), |i, _| {
            scale[i] * (kp * e[i] + kd * e_d[i]) + gravity[i]
        }),
    }
}
