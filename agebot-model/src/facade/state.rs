//! What a part is evaluated at.

/// The branch of a closed-form IGM (`--elbow`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Elbow {
    /// The positive branch.
    Positive,
    /// The negative branch.
    Negative,
}

/// A request for one evaluation, as `agebot eval`'s flags give it; every vector is borrowed, in
/// SI units and radians, and absent values are zeros where the contract says so.
///
/// - A serial part: `q` (with `qd`, `qdd`), or the task coordinates `x` (with `xd`, `xdd`,
///   `elbow`, `seed`) through the IGM and IIGM; `tau` adds `forward_dynamics`, `wrench` adds
///   `joint_forces`, `all_solutions` (with `x`) adds every IGM solution.
/// - A parallel part: the platform coordinates `x` (with `xd`, `xdd`), or the actuator
///   coordinates `q` (with `seed`, a platform pose) through the DGM and every assembly mode;
///   `tau` adds `forward_dynamics`.
///
/// Built with the constructors and the `with_` methods, or from [`State::default`] by
/// setting fields.
#[derive(Clone, Copy, Debug, Default)]
#[non_exhaustive]
pub struct State<'a> {
    /// Joint coordinates (serial) or actuator coordinates (parallel, runs the DGM).
    pub q: Option<&'a [f64]>,
    /// Joint velocities (serial only).
    pub qd: Option<&'a [f64]>,
    /// Joint accelerations (serial only).
    pub qdd: Option<&'a [f64]>,
    /// Task coordinates (serial, runs the IGM) or platform coordinates (parallel).
    pub x: Option<&'a [f64]>,
    /// Task or platform velocities.
    pub xd: Option<&'a [f64]>,
    /// Task or platform accelerations.
    pub xdd: Option<&'a [f64]>,
    /// The IGM's branch (serial, closed-form IGM).
    pub elbow: Option<Elbow>,
    /// The start of a numeric IGM (serial: joint coordinates) or of the DGM (parallel: a
    /// platform pose).
    pub seed: Option<&'a [f64]>,
    /// Actuator forces/torques for the forward dynamics.
    pub tau: Option<&'a [f64]>,
    /// A wrench the flange exerts, `[f_x, f_y, f_z, m_x, m_y, m_z]` (serial only).
    pub wrench: Option<&'a [f64]>,
    /// Every IGM solution (serial, with `x`).
    pub all_solutions: bool,
}

impl<'a> State<'a> {
    /// At joint (serial) or actuator (parallel) coordinates `q`.
    #[must_use]
    pub fn joints(q: &'a [f64]) -> Self {
        Self {
            q: Some(q),
            ..Self::default()
        }
    }
    /// At task (serial) or platform (parallel) coordinates `x`.
    #[must_use]
    pub fn task(x: &'a [f64]) -> Self {
        Self {
            x: Some(x),
            ..Self::default()
        }
    }
    /// With joint velocities `qd`.
    #[must_use]
    pub fn with_qd(self, qd: &'a [f64]) -> Self {
        Self {
            qd: Some(qd),
            ..self
        }
    }
    /// With joint accelerations `qdd`.
    #[must_use]
    pub fn with_qdd(self, qdd: &'a [f64]) -> Self {
        Self {
            qdd: Some(qdd),
            ..self
        }
    }
    /// With task or platform velocities `xd`.
    #[must_use]
    pub fn with_xd(self, xd: &'a [f64]) -> Self {
        Self {
            xd: Some(xd),
            ..self
        }
    }
    /// With task or platform accelerations `xdd`.
    #[must_use]
    pub fn with_xdd(self, xdd: &'a [f64]) -> Self {
        Self {
            xdd: Some(xdd),
            ..self
        }
    }
    /// With actuator forces `tau` (adds the forward dynamics).
    #[must_use]
    pub fn with_tau(self, tau: &'a [f64]) -> Self {
        Self {
            tau: Some(tau),
            ..self
        }
    }

    /// Checks that every value given is finite (the command line's parser refuses the others
    /// alike).
    ///
    /// # Errors
    /// The message naming the first value that is not: `--q value 2 (`NaN`) is not finite`.
    pub fn check_finite(&self) -> Result<(), String> {
        let vectors = [
            ("q", self.q),
            ("qd", self.qd),
            ("qdd", self.qdd),
            ("x", self.x),
            ("xd", self.xd),
            ("xdd", self.xdd),
            ("seed", self.seed),
            ("tau", self.tau),
            ("wrench", self.wrench),
        ];
        let named = vectors.map(|(name, values)| (name, values.unwrap_or_default()));
        first_non_finite(&named)
    }
}

/// `Err` naming the first value of `named` that is not finite: `--q value 2 (`NaN`) is not
/// finite` (the facade's evaluations and ticks say it alike).
pub(super) fn first_non_finite(named: &[(&str, &[f64])]) -> Result<(), String> {
    for (name, values) in named {
        if let Some((k, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(format!("--{name} value {} (`{v}`) is not finite", k + 1));
        }
    }
    Ok(())
}
