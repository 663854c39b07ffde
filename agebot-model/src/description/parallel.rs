//! Parallel parts: serial chains from a base to a common platform (closed loops).
//!
//! ```yaml
//! parallel:
//!   - name: wrist
//!     gravity: [0, 0, -9.81]            # in the part's base frame F_b
//!     platform:
//!       motion: spherical               # spherical | planar | planar_rotating | spatial | translational
//!       centre: [0, 0, 0.278]           # spherical: the fixed rotation centre O_e in F_b
//!       body: {mass: 5, cg: [0, 0, 0]}  # in the platform frame F_e
//!     chains:
//!       - name: leg                     # copies `leg1`, `leg2`, `leg3`
//!         repeat: {count: 3, frames: parallel}
//!         base: [0.0749, 0, 0]          # B_1 in F_b
//!         attach: [0.0584, 0, 0]        # D_1^e in F_e, before the twist
//!         twist: 60deg
//!         actuated: [l]
//!         joints: [...]                 # DH rows from B_i to D_i, as in serial parts
//!         igm: {method: prismatic_distance, branch: below, passive: positive}
//! ```

use super::{BodyDesc, JointConvention, JointDesc, Quantity, Spanned};
use serde::Deserialize;

/// A parallel part: a platform carried by serial chains that close on it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParallelPartDesc {
    /// The part's name, unique in the robot (`wrist`).
    pub name: Spanned<String>,
    /// Gravitational acceleration in the part's base frame F_b, m/s² (3 numbers).
    pub gravity: Spanned<Vec<f64>>,
    /// The platform (end effector) and how it moves.
    pub platform: PlatformDesc,
    /// The chains from the base to the platform.
    pub chains: Spanned<Vec<ChainDesc>>,
}

/// How the platform moves: its generalized coordinates X (one variant here and in
/// [`crate::model::PlatformMotion`] per kind of motion).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum PlatformMotionDesc {
    /// Three rotations about a fixed centre; X = XYZ Euler angles `[alpha, beta, gamma]`,
    /// `R_e^b = Rx(alpha) Ry(beta) Rz(gamma)`. The chains close with spherical joints.
    Spherical,
    /// The platform point moves in the base's x–y plane without turning; X = `[x, y]` of
    /// the point in F_b. The chains close with revolute joints whose axes are along z_b.
    Planar,
    /// Translations and rotations (a Gough–Stewart platform, a hexaglide); X = `[x, y, z,
    /// alpha, beta, gamma]`, the origin of F_e in F_b and `R_e^b = Rx(alpha) Ry(beta)
    /// Rz(gamma)`. The chains close with spherical joints.
    Spatial,
    /// The platform translates without turning (a Delta robot); X = `[x, y, z]`, the origin of
    /// F_e in F_b, `R_e^b` constant (`rotation`, default the identity). The chains close with
    /// spherical joints.
    Translational,
    /// The platform moves in the base's x–y plane and turns about z_b (a 3-RRR); X = `[x, y,
    /// phi]`, the origin of F_e in F_b and `R_e^b = Rz(phi)`. The chains close with revolute
    /// joints whose axes are along z_b, at the platform points D_i.
    #[serde(rename = "planar_rotating")]
    PlanarRotating,
}

/// The platform.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlatformDesc {
    /// `spherical`, `planar`, `planar_rotating`, `spatial` or `translational`.
    pub motion: Spanned<PlatformMotionDesc>,
    /// Spherical platforms: the fixed rotation centre O_e (the origin of F_e) in F_b, m.
    #[serde(default)]
    pub centre: Option<Spanned<Vec<f64>>>,
    /// Translational platforms: the constant orientation `R_e^b` as XYZ Euler angles
    /// `[rx, ry, rz]` (`R = Rx(rx) Ry(ry) Rz(rz)`); default the identity.
    #[serde(default)]
    pub rotation: Option<Spanned<Vec<Spanned<Quantity>>>>,
    /// The reference pose X at which the description is checked (every chain must reach its
    /// attachment point there) and from which the DGM starts by default. Default zeros.
    #[serde(default)]
    pub home: Option<Spanned<Vec<Spanned<Quantity>>>>,
    /// The platform's mass properties in F_e (default massless).
    #[serde(default)]
    pub body: Option<BodyDesc>,
}

/// One chain, or `repeat.count` copies of it turned about z_b.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChainDesc {
    /// The chain's name; copies are named `{name}1`, `{name}2`, ...
    pub name: Spanned<String>,
    /// Identical copies, the i-th (1-based) turned by `(i - 1) * 360° / count` about z_b.
    #[serde(default)]
    pub repeat: Option<RepeatDesc>,
    /// The base point B_i (origin of the chain's base frame F_i0) in F_b, m.
    pub base: Spanned<Vec<f64>>,
    /// The orientation of F_i0 in F_b as XYZ Euler angles `[rx, ry, rz]`
    /// (`R = Rx(rx) Ry(ry) Rz(rz)`); default: axes parallel to F_b.
    #[serde(default)]
    pub rotation: Option<Spanned<Vec<Spanned<Quantity>>>>,
    /// The attachment point D_i^e in the platform frame F_e, m, before the twist.
    pub attach: Spanned<Vec<f64>>,
    /// A rotation of the attachment point about z_e (AGEBOT.md: 60° for the wrist).
    #[serde(default)]
    pub twist: Option<Spanned<Quantity>>,
    /// The names of the actuated joints; they come first in `joints`.
    pub actuated: Spanned<Vec<Spanned<String>>>,
    /// How the joints are written: standard DH (the default), modified DH or URDF-style, as
    /// in serial parts.
    #[serde(default)]
    pub convention: Option<Spanned<JointConvention>>,
    /// The joints from F_i0 to the chain's last link, in the chain's `convention`.
    pub joints: Spanned<Vec<JointDesc>>,
    /// The chain's end D_i (where it meets the platform) in its last link's frame, m.
    /// Default: that frame's origin (a standard DH chain's flange origin, so DH chains need
    /// none; a modified-DH or URDF-style chain's last frame sits on its last joint's axis).
    #[serde(default)]
    pub end: Option<Spanned<Vec<f64>>>,
    /// How the chain's IGM is solved (default: `numeric` from zeros).
    #[serde(default)]
    pub igm: Option<ChainIgmDesc>,
}

/// Copies of a chain around z_b.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RepeatDesc {
    /// The number of copies (`3` for a tripod).
    pub count: Spanned<u32>,
    /// Whether the copies' base frames turn with them or stay parallel to F_b.
    pub frames: Spanned<RepeatFramesDesc>,
}

/// The base frames of repeated chains.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum RepeatFramesDesc {
    /// Every copy's F_i0 keeps the axes of the first (the paper's `R_e^i0 = R_e^b`); only the
    /// base and attachment points turn.
    Parallel,
    /// Every copy's F_i0 turns with it (a revolute actuator whose axis is tangential).
    Rotated,
}

/// The IGM solver of a chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum ChainIgmMethodDesc {
    /// Paper eq. 11 and 22: a prismatic joint, then a universal joint (two revolute joints
    /// with intersecting perpendicular axes) and a rod to D_i: the P U S leg.
    PrismaticDistance,
    /// A revolute joint (the Delta's upper arm), then a universal joint at the elbow and a rod
    /// to D_i: the R U S leg, `A cos(t) + B sin(t) = C` for the actuator.
    RevoluteDistance,
    /// Two revolute joints with axes along z_b (a planar R R leg, the five-bar).
    PlanarRr,
    /// Newton on the chain's loop closure from `seed`.
    Numeric,
}

/// The IGM branch of a closed-form chain solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum BranchDesc {
    /// `prismatic_distance`: the slider below its platform point (the minus sign of eq. 11).
    Below,
    /// `prismatic_distance`: the slider above its platform point.
    Above,
    /// `planar_rr`: `sin(theta2) >= 0`; `revolute_distance`: D_i on the positive side of the
    /// upper arm about z_i0 (the Delta's knee out with x_i0 outward, y_i0 down).
    Positive,
    /// `planar_rr`: `sin(theta2) < 0`; `revolute_distance`: the other side.
    Negative,
}

/// The branch of the passive angles of eq. 22 (the sign of `c_i2`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum PassiveBranchDesc {
    /// `c_i2 >= 0` (AGEBOT.md).
    Positive,
    /// `c_i2 < 0`.
    Negative,
}

/// How a chain's IGM is solved.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChainIgmDesc {
    /// `prismatic_distance`, `revolute_distance`, `planar_rr` or `numeric`.
    pub method: Spanned<ChainIgmMethodDesc>,
    /// The branch of the closed forms (default `below` / `positive`).
    #[serde(default)]
    pub branch: Option<Spanned<BranchDesc>>,
    /// `prismatic_distance`, `revolute_distance`: the passive-angle branch (default
    /// `positive`).
    #[serde(default)]
    pub passive: Option<Spanned<PassiveBranchDesc>>,
    /// `numeric`: the joint coordinates the solver starts from (default zeros); it selects
    /// the branch.
    #[serde(default)]
    pub seed: Option<Spanned<Vec<Spanned<Quantity>>>>,
}
