//! Task coordinates: the components of the flange motion the IIGM controls.

/// A component of the flange motion, expressed in the part's base frame F_0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum TaskAxis {
    /// x of the flange origin.
    X,
    /// y of the flange origin.
    Y,
    /// z of the flange origin.
    Z,
    /// Rotation about x of F_0.
    Rx,
    /// Rotation about y of F_0.
    Ry,
    /// Rotation about z of F_0.
    Rz,
    /// Roll of the flange's orientation in the roll-pitch-yaw chart (URDF/ROS:
    /// `R = Rz(yaw) Ry(pitch) Rx(roll)`); its velocity row is the angular velocity about x of F_0.
    Roll,
    /// Pitch of the roll-pitch-yaw chart, in `[-pi/2, pi/2]`; velocity row: about y of F_0.
    Pitch,
    /// Yaw of the roll-pitch-yaw chart; velocity row: about z of F_0.
    Yaw,
}

impl TaskAxis {
    /// The row of the 6-row geometric Jacobian `[v_x, v_y, v_z, w_x, w_y, w_z]` this
    /// coordinate's velocity is.
    #[must_use]
    pub fn jacobian_row(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::Z => 2,
            Self::Rx | Self::Roll => 3,
            Self::Ry | Self::Pitch => 4,
            Self::Rz | Self::Yaw => 5,
        }
    }

    /// The YAML spelling.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Roll => "roll",
            Self::Pitch => "pitch",
            Self::Yaw => "yaw",
            _ => ["x", "y", "z", "rx", "ry", "rz"][self.jacobian_row()],
        }
    }

    /// True for the three coordinates of a spatial orientation (the roll-pitch-yaw chart of
    /// one `{axis: orientation}` entry): their values are a chart of SO(3), their velocity rows
    /// the angular velocity, and the two differ by the matrix `E(rpy)`
    /// ([`crate::runtime::rpy_rate_matrix`]).
    #[must_use]
    pub fn is_orientation(self) -> bool {
        matches!(self, Self::Roll | Self::Pitch | Self::Yaw)
    }

    /// True for the planar angles `rx`, `ry`, `rz`.
    #[must_use]
    pub fn is_planar_angle(self) -> bool {
        matches!(self, Self::Rx | Self::Ry | Self::Rz)
    }

    /// True for the rotation axes.
    #[must_use]
    pub fn is_rotation(self) -> bool {
        self.jacobian_row() >= 3
    }
}

/// One task coordinate of a serial part.
///
/// A position coordinate is the flange origin's component in F_0. A rotation coordinate is the
/// flange's angle about that axis of F_0, measured from `zero`: for `rz`,
/// `atan2(R[1][0], R[0][0]) - zero` (likewise `atan2(R[2][1], R[1][1])` for `rx` and
/// `atan2(R[0][2], R[2][2])` for `ry`). This is the true rotation angle when the flange only
/// turns about that axis (a planar chain such as the AGEBOT arm); its rate is then the angular
/// velocity component, the Jacobian row the IIGM uses (paper eqs. 12–16). Validation accepts
/// `rx`, `ry`, `rz` only on such chains.
///
/// The orientation coordinates `roll`, `pitch`, `yaw` (always the three together, in this
/// order) are the roll-pitch-yaw chart of the flange rotation, `R = Rz(yaw) Ry(pitch)
/// Rx(roll)`, for any chain; their velocity rows are the angular velocity in F_0.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskCoordinate {
    /// Which component.
    pub axis: TaskAxis,
    /// Its printed name (`phi`).
    pub name: String,
    /// For rotations: the angle at which the coordinate reads zero (rad).
    pub zero: f64,
}
