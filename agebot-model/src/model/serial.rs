//! The checked model of a serial part.

use super::{Body, Joint, TaskCoordinate};
use crate::math::Frame;
use nalgebra::Vector3;

/// How the IGM of a serial part is solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum IgmMethod {
    /// The closed form of paper eqs. 5–8 for a prismatic joint followed by three revolute
    /// joints with parallel axes; `elbow_positive` selects `sin(theta2) >= 0` by default.
    PlanarPrrr {
        /// The default branch: `true` for `sin(theta2) >= 0`.
        elbow_positive: bool,
    },
    /// Damped least squares with a line search.
    Numeric,
}

/// A serial part: an open chain whose joints are all actuated, in standard DH (a description
/// in modified DH or URDF-style joints is lowered to it when the robot is loaded, with the
/// constant transforms in `base`, `tool` and `link_frames`: see `model/lowering.rs`).
///
/// Invariants (checked when the robot is loaded): at least one joint; `links.len() ==
/// joints.len()`; joint names unique; the task coordinates distinct, at most `nq` of them,
/// and controllable (their Jacobian rows have full rank at generic configurations).
#[derive(Clone, Debug, PartialEq)]
pub struct SerialModel {
    /// The part's name.
    pub name: String,
    /// The DH base frame F_0 in the part's reference frame, the frame its poses, Jacobians,
    /// task coordinates and `gravity` are given in: the world frame, or the mount frame of a
    /// mounted part (`None`: F_0 is that frame). It holds a description's `base:` and, for
    /// modified DH or URDF-style joints, the transform to the first DH frame.
    pub base: Option<Frame<f64>>,
    /// The DH rows from the base to the flange; `joints[j - 1]` is the paper's joint `j`.
    pub joints: Vec<Joint>,
    /// `links[i]` is the body moved by `joints[i]`, in frame F_{i+1} (1-based F_i of the paper).
    pub links: Vec<Body>,
    /// The payload carried by the flange frame F_n.
    pub payload: Body,
    /// Gravitational acceleration in the base frame F_0, m/s².
    pub gravity: Vector3<f64>,
    /// The task coordinates (may be empty: then no IIGM or IGM).
    pub task: Vec<TaskCoordinate>,
    /// The IGM solver.
    pub igm: IgmMethod,
    /// The tool frame in the flange frame F_n (`None`: the flange is the end effector). The
    /// pose, the Jacobian and its derivative, the task coordinates and the IGM refer to it;
    /// it carries no mass (that is the `payload`), so the dynamics ignore it.
    pub tool: Option<Frame<f64>>,
    /// `link_frames[k]`: the frame the description gave link `k + 1` in (its `link:` body,
    /// the mounts on `PART.JOINT`), in the DH frame F_{k+1}; empty when they are the DH
    /// frames (standard DH).
    pub link_frames: Vec<Frame<f64>>,
}

/// Why the closed-form IGM `planar_prrr` (paper eqs. 5–8) cannot solve a chain of `joints`
/// with task coordinates `task`, or `None` when it can: joints prismatic, revolute, revolute,
/// revolute, every `alpha` zero (all axes parallel), and the task `[x, y, z, rz]`. The
/// loader's rule and the IGM's own guard, so a model edited after loading is refused with this
/// reason instead of reaching the closed form with a chain it does not fit.
#[must_use]
pub fn planar_prrr_misfit(joints: &[Joint], task: &[TaskCoordinate]) -> Option<&'static str> {
    let structure_ok = joints.iter().map(|j| j.kind).eq([
        super::JointKind::Prismatic,
        super::JointKind::Revolute,
        super::JointKind::Revolute,
        super::JointKind::Revolute,
    ]);
    let parallel = joints.iter().all(|j| j.sin_cos_alpha == (0.0, 1.0));
    let mut axes: Vec<&str> = task.iter().map(|t| t.axis.as_str()).collect();
    axes.sort_unstable();
    if !structure_ok {
        Some("it needs joints prismatic, revolute, revolute, revolute")
    } else if !parallel {
        Some("it needs every `alpha` to be zero (all joint axes parallel)")
    } else if axes != ["rz", "x", "y", "z"] {
        Some("it needs the task coordinates x, y, z and rz")
    } else {
        None
    }
}

impl SerialModel {
    /// The number of joints (degrees of freedom).
    #[must_use]
    pub fn nq(&self) -> usize {
        self.joints.len()
    }

    /// The sum of the DH rows' `|a| + |d|`, m: the chain's length from F_0 to the flange at
    /// zero joint values, a bound on how far it reaches (the IGM's starts and the parallel
    /// DGM's seed grids are spread over it).
    #[must_use]
    pub fn reach(&self) -> f64 {
        self.joints
            .iter()
            .map(|j| j.dh.a.abs() + j.dh.d.abs())
            .sum()
    }

    /// The total mass of the moving links and the payload, kg.
    #[must_use]
    pub fn moving_mass(&self) -> f64 {
        self.links.iter().map(|b| b.mass).sum::<f64>() + self.payload.mass
    }

    /// The frame the description gave link `k` in (1-based, `nq` the flange), in the DH frame
    /// F_k: the identity for standard DH.
    #[must_use]
    pub fn link_frame(&self, k: usize) -> Frame<f64> {
        k.checked_sub(1)
            .and_then(|i| self.link_frames.get(i))
            .copied()
            .unwrap_or_else(Frame::identity)
    }

    /// The task coordinates' rows of the 6-row geometric Jacobian.
    #[must_use]
    pub fn task_rows(&self) -> Vec<usize> {
        self.task.iter().map(|t| t.axis.jacobian_row()).collect()
    }
}
