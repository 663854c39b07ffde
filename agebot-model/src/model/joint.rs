//! DH joints.

use super::JointLimits;

/// The type of a joint.
///
/// Exhaustive on purpose, unlike the crate's other public enums: a DH joint is revolute or
/// prismatic, and every unit, limit and algorithm branches on which; a new kind of joint would
/// have to be handled everywhere a match names these two.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// The variable is the DH `theta` (rad).
    Revolute,
    /// The variable is the DH `d` (m).
    Prismatic,
}

/// The constant part of a standard DH row, `T = Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
///
/// For a revolute joint `theta` holds the joint's constant offset (the transform uses
/// `theta + q`), for a prismatic joint `d` does (`d + q`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dh {
    /// Rotation about z_{i-1} (rad); the offset of a revolute joint's variable.
    pub theta: f64,
    /// Translation along z_{i-1} (m); the offset of a prismatic joint's variable.
    pub d: f64,
    /// Translation along x_i (m).
    pub a: f64,
    /// Rotation about x_i (rad).
    pub alpha: f64,
}

/// `(sin, cos)` of a fixed angle, with values within 1e-15 of 0 or ±1 made exact.
///
/// `cos(pi/2)` is 6.1e-17 in floating point; a DH table means 0. Snapping keeps the model's
/// matrices exact (and lets generated code drop the terms).
#[must_use]
pub fn exact_sin_cos(angle: f64) -> (f64, f64) {
    let snap = |v: f64| {
        for exact in [0.0, 1.0, -1.0] {
            if (v - exact).abs() < 1e-15 {
                return exact;
            }
        }
        v
    };
    let (s, c) = angle.sin_cos();
    (snap(s), snap(c))
}

/// One joint of a serial chain and the link it moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The joint variable's name, as written in the YAML (`theta1`).
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// The constant DH values.
    pub dh: Dh,
    /// `(sin alpha, cos alpha)`, exact for right angles.
    pub sin_cos_alpha: (f64, f64),
    /// `(sin theta, cos theta)` of the constant theta (used by prismatic joints).
    pub sin_cos_theta: (f64, f64),
    /// Position, velocity, acceleration and effort limits (none by default). Reported, never
    /// enforced: the algorithms compute at any configuration.
    pub limits: JointLimits,
}

impl Joint {
    /// A joint from its DH row.
    #[must_use]
    pub fn new(name: impl Into<String>, kind: JointKind, dh: Dh) -> Self {
        Self {
            name: name.into(),
            kind,
            dh,
            sin_cos_alpha: exact_sin_cos(dh.alpha),
            sin_cos_theta: exact_sin_cos(dh.theta),
            limits: JointLimits::default(),
        }
    }
}
