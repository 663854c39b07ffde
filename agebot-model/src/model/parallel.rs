//! The checked model of a parallel part: serial chains that close on a common platform.
//!
//! Each chain is a [`SerialModel`] from its base frame F_i0 to its attachment point D_i (the
//! chain's flange origin), so its Jacobian, Jacobian derivative and gravity come from the
//! serial algorithms unchanged (paper §II-C, §II-D). The chain's task coordinates are the
//! closure components of the flange origin: `x, y, z` when the chain meets the platform in a
//! spherical joint, `x, y` in the planar cases (a point platform, or a rotating one).

use super::{Body, SerialModel};
use crate::math::Frame;
use nalgebra::{Matrix3, Vector3};

/// How the platform moves; fixes the generalized coordinates X.
///
/// Each variant fixes the pose as a function of X, the velocity coordinates u that
/// `(J_e^b)^-1` maps to actuator velocities, and the loads the actuators carry
/// (`runtime::parallel::pose`); the chain algorithms are the same for all.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum PlatformMotion {
    /// Three rotations about the fixed centre `centre` (the origin of F_e, in F_b):
    /// X = `[alpha, beta, gamma]`, `R_e^b = Rx(alpha) Ry(beta) Rz(gamma)` (AGEBOT.md). Its
    /// velocity coordinates are the angular velocity `omega_e^b` (3).
    Spherical {
        /// O_e in F_b, m.
        centre: Vector3<f64>,
    },
    /// The platform point (origin of F_e) moves in the x–y plane of F_b without turning:
    /// X = `[x, y]`, `O_e = (x, y, 0)`, `R_e^b = I`. Its velocity coordinates are `[v_x, v_y]`.
    Planar,
    /// The general spatial platform (a Gough–Stewart platform, a hexaglide): X =
    /// `[x, y, z, alpha, beta, gamma]`, `O_e = (x, y, z)` in F_b and `R_e^b = Rx(alpha)
    /// Ry(beta) Rz(gamma)` as for [`Self::Spherical`]. Its velocity coordinates are
    /// `[v, omega_e^b]` (6): the velocity of O_e and the angular velocity, in F_b. The chains
    /// close with spherical joints.
    Spatial,
    /// The platform translates without turning (a Delta robot, whose parallelograms hold its
    /// orientation): X = `[x, y, z]`, the origin O_e of F_e in F_b, and `R_e^b = rotation`, a
    /// constant. Its velocity coordinates are the velocity of O_e (3), in F_b. The chains
    /// close with spherical joints.
    Translational {
        /// The platform's constant orientation `R_e^b` (the identity unless stated).
        rotation: Matrix3<f64>,
    },
    /// The platform moves in the x–y plane of F_b and turns about z_b (the 3-RRR, the 3-PRR):
    /// X = `[x, y, phi]`, `O_e = (x, y, 0)` in F_b and `R_e^b = Rz(phi)`. Its velocity
    /// coordinates are `[v_x, v_y, omega_z]` (the velocity of O_e and the rate of turn, in F_b;
    /// equal to Xd). The chains close with revolute joints about z_b at the platform points
    /// D_i, so each fixes the 2 in-plane coordinates of its flange origin.
    PlanarRotating,
}

impl PlatformMotion {
    /// The number of generalized coordinates X (and of actuated joints).
    #[must_use]
    pub fn dim(&self) -> usize {
        match self {
            Self::Spherical { .. } => 3,
            Self::Planar => 2,
            Self::Spatial => 6,
            Self::Translational { .. } | Self::PlanarRotating => 3,
        }
    }

    /// The number of position components a chain's flange must match: 3 for a chain that
    /// closes with a spherical joint, 2 in the planar case. A chain has this many joints, so
    /// its closure Jacobian is square.
    #[must_use]
    pub fn closure_dim(&self) -> usize {
        match self {
            Self::Spherical { .. } | Self::Spatial | Self::Translational { .. } => 3,
            Self::Planar | Self::PlanarRotating => 2,
        }
    }

    /// True when generalized coordinate `k` is an angle (rad), false for a length (m).
    #[must_use]
    pub fn is_angle(&self, k: usize) -> bool {
        match self {
            Self::Spherical { .. } => true,
            Self::Planar | Self::Translational { .. } => false,
            Self::Spatial => k >= 3,
            Self::PlanarRotating => k == 2,
        }
    }

    /// The YAML spelling.
    #[must_use]
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Spherical { .. } => "spherical",
            Self::Planar => "planar",
            Self::Spatial => "spatial",
            Self::Translational { .. } => "translational",
            Self::PlanarRotating => "planar_rotating",
        }
    }

    /// The names of the generalized coordinates.
    #[must_use]
    pub fn coordinate_names(&self) -> &'static [&'static str] {
        match self {
            Self::Spherical { .. } => &["alpha", "beta", "gamma"],
            Self::Planar => &["x", "y"],
            Self::Spatial => &["x", "y", "z", "alpha", "beta", "gamma"],
            Self::Translational { .. } => &["x", "y", "z"],
            Self::PlanarRotating => &["x", "y", "phi"],
        }
    }
}

/// How one chain's IGM is solved.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ChainIgm {
    /// Paper eq. 11 and 22: prismatic joint 1, then revolute joints 2–3 whose axes meet at the
    /// origin of F_1 (`a2 = d2 = d3 = 0`, `alpha2 = ±90°`) and a rod `a3` to D_i.
    PrismaticDistance {
        /// `true`: the slider sits below its platform point along z_i0 (minus sign of eq. 11).
        slider_below: bool,
        /// `true`: the branch `c_i2 >= 0` of eq. 22.
        passive_positive: bool,
    },
    /// Two revolute joints with axes along z_b (`alpha = 0`): a planar two-link solution.
    PlanarRr {
        /// `true`: `sin(theta2) >= 0`.
        elbow_positive: bool,
    },
    /// The Delta arm: revolute joint 1 (the actuated upper arm, length `a1`), then revolute
    /// joints 2–3 whose axes meet at the elbow (`a2 = d2 = d3 = 0`, `alpha2 = ±90°`: a
    /// universal joint) and the distal rod `a3` to D_i
    /// ([`crate::runtime::parallel::revolute_distance`]).
    RevoluteDistance {
        /// `true`: D_i on the positive side of the upper arm about z_i0 (`(E x D_i) . z_i0 >=
        /// 0`, E the elbow); with x_i0 radially outward and y_i0 down this is the Delta's
        /// usual "knee out".
        knee_positive: bool,
        /// `true`: the rod's passive branch `cos(theta3) >= 0`, as [`Self::PrismaticDistance`].
        passive_positive: bool,
    },
    /// Newton on the chain's closure from `seed` (nq joint coordinates); the seed selects
    /// the branch.
    Numeric {
        /// The start of the iteration.
        seed: Vec<f64>,
    },
}

/// One chain of a parallel part.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// The chain's name (`leg2`).
    pub name: String,
    /// The chain as a serial model in its base frame F_i0: joints, links, gravity `R_i^T g`,
    /// task = the closure components of the flange origin (`x, y, z` or `x, y`).
    pub serial: SerialModel,
    /// `t_b_i0`: the pose of F_i0 in F_b; its origin is the base point B_i.
    pub base: Frame<f64>,
    /// The attachment point D_i^e in the platform frame F_e, m (the twist applied).
    pub attach: Vector3<f64>,
    /// The first `actuated` joints are actuated, the others passive.
    pub actuated: usize,
    /// The chain's IGM.
    pub igm: ChainIgm,
}

impl Chain {
    /// The number of joints.
    #[must_use]
    pub fn nq(&self) -> usize {
        self.serial.nq()
    }

    /// The number of passive joints.
    #[must_use]
    pub fn passive(&self) -> usize {
        self.serial.nq() - self.actuated
    }
}

/// A parallel part: a platform carried by serial chains, each with its first joints actuated.
///
/// Invariants (checked when the robot is loaded): at least one chain; every chain has
/// `motion.closure_dim()` joints, at least one actuated, the actuated ones first; the actuated
/// joints number `motion.dim()` in all; every chain reaches its attachment point at `home`;
/// chain and joint names are unique.
#[derive(Clone, Debug, PartialEq)]
pub struct ParallelModel {
    /// The part's name.
    pub name: String,
    /// Gravitational acceleration in the base frame F_b, m/s².
    pub gravity: Vector3<f64>,
    /// How the platform moves.
    pub motion: PlatformMotion,
    /// The reference pose X (`motion.dim()` values).
    pub home: Vec<f64>,
    /// The platform's mass properties in F_e.
    pub platform: Body,
    /// The chains, in file order (copies of a repeated chain in turn order).
    pub chains: Vec<Chain>,
}

impl ParallelModel {
    /// The number of generalized coordinates X, equal to the number of actuated joints `m`.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.motion.dim()
    }

    /// The chain named `name`.
    #[must_use]
    pub fn chain(&self, name: &str) -> Option<&Chain> {
        self.chains.iter().find(|c| c.name == name)
    }

    /// The names of the actuated joints as `chain.joint` (`leg1.l`), in the order of q.
    #[must_use]
    pub fn actuated_names(&self) -> Vec<String> {
        self.chains
            .iter()
            .flat_map(|c| {
                c.serial.joints[..c.actuated]
                    .iter()
                    .map(move |j| format!("{}.{}", c.name, j.name))
            })
            .collect()
    }

    /// The total moving mass (chain links and platform), kg.
    #[must_use]
    pub fn moving_mass(&self) -> f64 {
        self.chains
            .iter()
            .map(|c| c.serial.moving_mass())
            .sum::<f64>()
            + self.platform.mass
    }
}
