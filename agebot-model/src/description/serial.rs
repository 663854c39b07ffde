//! Serial parts: a DH chain, its links' inertial data, gravity, task coordinates, IGM method.

use super::{Quantity, Spanned};
use serde::Deserialize;

/// A serial part (an open chain whose joints are all actuated).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SerialPartDesc {
    /// The part's name, unique in the robot (`arm`).
    pub name: Spanned<String>,
    /// How the joints are written: standard DH (the default), modified DH or URDF-style.
    #[serde(default)]
    pub convention: Option<Spanned<JointConvention>>,
    /// The part's base frame in the world frame (or in its mount frame), as URDF's `<origin>`
    /// (default: the world frame itself).
    #[serde(default)]
    pub base: Option<FrameDesc>,
    /// Gravitational acceleration in the world frame (the frame `base` is stated in; the base
    /// frame F_0 without `base`), m/s² (3 numbers).
    pub gravity: Spanned<Vec<f64>>,
    /// The joints, from the base to the flange, in the part's `convention`.
    pub joints: Spanned<Vec<JointDesc>>,
    /// A point mass (or body) carried by the flange frame F_n.
    #[serde(default)]
    pub payload: Option<BodyDesc>,
    /// The task coordinates: which rows of the 6-row Jacobian the IIGM uses.
    #[serde(default)]
    pub task: Option<Spanned<Vec<TaskCoordinateDesc>>>,
    /// How the IGM is solved.
    #[serde(default)]
    pub igm: Option<IgmDesc>,
    /// The tool frame (tool centre point and orientation) in the flange frame F_n: `pose`, the
    /// Jacobians, the task and the IGM then refer to it (default: the flange itself).
    #[serde(default)]
    pub tool: Option<FrameDesc>,
}

/// How a part's joints are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum JointConvention {
    /// Standard (distal) DH rows, `T = Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
    Dh,
    /// Modified (proximal) DH rows, Craig's `T = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i)
    /// Tz(d_i)`: each row's `alpha` and `a` are the previous link's.
    ModifiedDh,
    /// URDF-style joints: a fixed `origin`, then a motion about or along a unit `axis`.
    Urdf,
}

/// A fixed transform, as URDF's `<origin>`: the tool frame in the flange frame F_n, a part's
/// base frame in the world, a URDF-style joint's frame in the previous link's frame.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrameDesc {
    /// The frame's origin, m (3 numbers; default zero).
    #[serde(default)]
    pub xyz: Option<Spanned<Vec<f64>>>,
    /// The frame's orientation, fixed-axis roll, pitch, yaw: `R = Rz(yaw) Ry(pitch) Rx(roll)`
    /// (3 angles; default none).
    #[serde(default)]
    pub rpy: Option<Spanned<Vec<Quantity>>>,
}

/// The former name of [`FrameDesc`], when it only described the tool.
pub type ToolDesc = FrameDesc;

/// The type of a DH joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum JointKindDesc {
    /// Rotation about the joint axis z_{i-1}; the variable is `theta`.
    Revolute,
    /// Translation along the joint axis z_{i-1}; the variable is `d`.
    Prismatic,
}

/// One joint and the link it moves: a standard or modified DH row (`theta`, `d`, `a`, `alpha`,
/// `offset`), or a URDF-style joint (`origin`, `axis`), as the part's convention says.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointDesc {
    /// The joint variable's name (`theta1`, `d1`), unique in the part.
    pub name: Spanned<String>,
    /// `revolute` or `prismatic`.
    #[serde(rename = "type")]
    pub kind: Spanned<JointKindDesc>,
    /// Fixed rotation about z_{i-1} (prismatic joints only; the variable of a revolute joint).
    #[serde(default)]
    pub theta: Option<Spanned<Quantity>>,
    /// Fixed offset along z_{i-1} in m (revolute joints only; the variable of a prismatic one).
    #[serde(default)]
    pub d: Option<Spanned<Quantity>>,
    /// Link length along x_i in m.
    #[serde(default)]
    pub a: Option<Spanned<Quantity>>,
    /// Link twist about x_i.
    #[serde(default)]
    pub alpha: Option<Spanned<Quantity>>,
    /// A constant added to the joint variable (rad for revolute, m for prismatic joints).
    #[serde(default)]
    pub offset: Option<Spanned<Quantity>>,
    /// URDF-style joints: the joint frame in the previous link's frame (the part's base frame
    /// for the first joint) at zero joint value, as URDF's `<origin>`.
    #[serde(default)]
    pub origin: Option<FrameDesc>,
    /// URDF-style joints: the unit direction of the motion in the joint frame, as URDF's
    /// `<axis>` (default `[1, 0, 0]`, as URDF's).
    #[serde(default)]
    pub axis: Option<Spanned<Vec<f64>>>,
    /// The inertial data of link i (the body between this joint and the next), in its frame:
    /// the DH frame F_i, the modified-DH frame F_i, or the URDF joint frame.
    #[serde(default)]
    pub link: Option<BodyDesc>,
    /// The joint's limits (URDF's `<limit>`), each optional.
    #[serde(default)]
    pub limits: Option<LimitsDesc>,
}

/// The limits of a joint: what the actuator and the mechanism allow. Each is optional; a
/// missing one is no limit.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsDesc {
    /// `[lower, upper]` of the joint variable as written in this file (rad, or with `deg`, for
    /// a revolute joint; m for a prismatic one), lower < upper.
    #[serde(default)]
    pub position: Option<Spanned<Vec<Quantity>>>,
    /// The largest speed `|qd|`: rad/s (`180deg` is 180 deg/s) or m/s, positive.
    #[serde(default)]
    pub velocity: Option<Spanned<Quantity>>,
    /// The largest acceleration `|qdd|`: rad/s² (`deg` allowed) or m/s², positive.
    #[serde(default)]
    pub acceleration: Option<Spanned<Quantity>>,
    /// The largest actuator force `|tau|`: N m for a revolute joint, N for a prismatic one,
    /// positive.
    #[serde(default)]
    pub effort: Option<Spanned<f64>>,
}

/// A rigid body's mass properties, in the frame of the link that carries it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyDesc {
    /// Mass in kg.
    pub mass: Spanned<f64>,
    /// Centre of gravity in the link frame, m (3 numbers; default the frame origin).
    #[serde(default)]
    pub cg: Option<Spanned<Vec<f64>>>,
    /// Inertia about the centre of gravity in the link frame's axes, kg m² (3 rows of 3).
    #[serde(default)]
    pub inertia: Option<Spanned<Vec<Vec<f64>>>>,
}

/// A component of the flange's motion that the IIGM controls.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum TaskAxis {
    /// x of the flange origin in F_0.
    X,
    /// y of the flange origin in F_0.
    Y,
    /// z of the flange origin in F_0.
    Z,
    /// Rotation about the x axis of F_0.
    Rx,
    /// Rotation about the y axis of F_0.
    Ry,
    /// Rotation about the z axis of F_0.
    Rz,
    /// The flange's whole orientation in a chart named by `convention` (three coordinates).
    Orientation,
}

/// The chart of an `orientation` task entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum OrientationConvention {
    /// URDF/ROS roll-pitch-yaw: `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    Rpy,
}

/// One task coordinate.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskCoordinateDesc {
    /// Which component of the flange motion.
    pub axis: Spanned<TaskAxis>,
    /// The name printed for it (default: the axis name).
    #[serde(default)]
    pub name: Option<Spanned<String>>,
    /// For `orientation`: the chart (`rpy`).
    #[serde(default)]
    pub convention: Option<Spanned<OrientationConvention>>,
    /// For `orientation`: the names of its three coordinates (default `roll, pitch, yaw`).
    #[serde(default)]
    pub names: Option<Spanned<Vec<String>>>,
    /// For rotations: the flange angle at which the coordinate is zero.
    #[serde(default)]
    pub zero: Option<Spanned<Quantity>>,
}

/// The IGM solver of a serial part.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum IgmMethodDesc {
    /// The closed form of the paper's eqs. 5–8: a prismatic joint followed by three revolute
    /// joints whose axes are parallel to it (the AGEBOT arm).
    PlanarPrrr,
    /// Damped least squares with a line search, for any chain.
    Numeric,
}

/// The sign of `sin(theta2)` that selects the elbow branch of the closed-form IGM.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum Elbow {
    /// `sin(theta2) >= 0`.
    Positive,
    /// `sin(theta2) < 0`.
    Negative,
}

/// How the IGM is solved.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IgmDesc {
    /// `planar_prrr` (closed form) or `numeric`.
    pub method: Spanned<IgmMethodDesc>,
    /// The default elbow branch of the closed form.
    #[serde(default)]
    pub elbow: Option<Spanned<Elbow>>,
}
