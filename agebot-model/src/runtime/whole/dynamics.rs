//! The whole robot's exact dynamics in its actuator coordinates, by virtual power over its
//! rigid bodies: inverse dynamics, the mass matrix `M_a`, the nonlinear effects `h_a` and the
//! forward dynamics.
//!
//! A part mounted on a moving frame sees its base turn and accelerate, which the parts' own
//! recursive Newton–Euler algorithms do not take as input. The whole robot is therefore treated
//! as its set of rigid bodies (every link, payload and platform), whose motion comes from the
//! configuration's rates through the mounts ([`super::motion`], no differences): body b's twist
//! is `J_b ud` (`J_b` 6 x n over the configuration rates, rows `[v_cg; w]` in the world) and its
//! acceleration `J_b udd + bias_b(ud)`. The actuator velocities are linear in `ud` too,
//! `qd = A ud` (identity for serial joints, `(J_e^b)^-1 E(X)` for a parallel part: eq. 26 with
//! the Euler rate matrix of §II-C), `qdd = A udd + c(ud)`. By d'Alembert's principle the
//! actuators' power balances the bodies' inertial and gravity loads over every motion,
//! `tau . qd = sum_b (J_b ud) . L_b`, so
//!
//! ```text
//! tau = A^-T sum_b J_b^T L_b,   L_b = (m_b (a_b - g), I_b w_dot_b + w_b x I_b w_b)
//! ```
//!
//! (Siciliano et al. §7.1 for the Lagrangian form, RBDA §1.3 for the body's Newton–Euler load)
//! and, with `M_u = sum_b J_b^T diag(m_b 1, I_b) J_b` and `h_u` the same sum at `udd = 0`,
//!
//! ```text
//! M_a = A^-T M_u A^-1,   h_a = A^-T (h_u - M_u A^-1 c),   tau = M_a qdd + h_a.
//! ```
//!
//! `I_b` is the body's inertia about its centre of gravity turned into the world. The static
//! part is the hybrid statics, and for a robot of one part this is that part's recursive
//! Newton–Euler (serial) or eqs. 30–34 closure (parallel); `tests/whole_exact_dynamics.rs`
//! checks both, and the finite-difference algorithm this replaced is kept there as an oracle.

use super::motion::{BodyState, WholeMotion, coordinates, rates_from, whole_motion, zero_rates};
use super::task_rates::task_rates;
use super::{Configuration, WholeError, Workspace, igm};
use crate::model::{PartId, Robot};
use crate::runtime::KinematicsError;
use crate::runtime::SINGULAR_CONDITION;
use crate::runtime::ldlt::{ldlt_factor, ldlt_solve};
use crate::runtime::parallel::condition_number;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

/// The whole robot's dynamics in its actuator coordinates at one state.
#[derive(Clone, Debug, PartialEq)]
pub struct WholeDynamics {
    /// `M_a` (n x n over the actuators, the order of [`Robot::actuated_names`]; kg for
    /// prismatic, kg m² for revolute actuators, kg m across them): `tau = M_a qdd + h_a`,
    /// kinetic energy `½ qd^T M_a qd`. Symmetric by construction (`A^-T M_u A^-1`).
    pub mass_matrix: DMatrix<f64>,
    /// `h_a` (n; N or N m): the actuator forces at zero actuator acceleration: gravity,
    /// centrifugal and Coriolis effects of every body, the mounts' motion included.
    pub nonlinear_effects: DVector<f64>,
    /// The actuator velocities `qd = A ud` (m/s or rad/s).
    pub qd: DVector<f64>,
    /// `A = dq/du` (n x n): actuator rates per unit configuration rate (columns in the order
    /// of the configuration's coordinates, parts in composition order).
    pub actuator_jacobian: DMatrix<f64>,
    /// `c` (n): the actuator accelerations at `udd = 0`, so `qdd = A udd + c`.
    pub actuator_bias: DVector<f64>,
}

impl WholeDynamics {
    /// The configuration accelerations `udd = A^-1 (qdd - c)` that go with the actuator
    /// accelerations `qdd` (in the order of the configuration's coordinates).
    ///
    /// # Errors
    /// [`WholeError::Input`] when `A` is singular (cannot be here: [`actuator_dynamics`]
    /// refused it).
    pub fn configuration_accelerations(
        &self,
        qdd: &DVector<f64>,
    ) -> Result<DVector<f64>, WholeError> {
        let a_inv = inverse(&self.actuator_jacobian)?;
        Ok(a_inv * (qdd - &self.actuator_bias))
    }
}

/// `A^-1`, refusing a singular or ill-conditioned `A` (an actuator singularity).
fn inverse(a: &DMatrix<f64>) -> Result<DMatrix<f64>, WholeError> {
    let condition = condition_number(a);
    let refused = || WholeError::Input {
        reason: format!(
            "the actuators do not determine the configuration here (an actuator singularity, condition number {condition:.3e})"
        ),
    };
    // NaN (a non-finite A) is refused too.
    if condition.is_nan() || condition > SINGULAR_CONDITION {
        return Err(refused());
    }
    a.clone().try_inverse().ok_or_else(refused)
}

/// The motion for `ud = e_j` (no acceleration) for every configuration coordinate j: the
/// columns of every body's Jacobian, of `A` and of the task's Jacobian over u.
fn unit_motions(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
) -> Vec<(Configuration, WholeMotion)> {
    let n = coordinates(robot, config).len();
    let zero = zero_rates(config);
    (0..n)
        .map(|j| {
            let unit: Vec<f64> = (0..n).map(|k| f64::from(u8::from(k == j))).collect();
            let ud = rates_from(robot, config, &unit);
            let m = whole_motion(robot, ws, &ud, &zero);
            (ud, m)
        })
        .collect()
}

/// Each body's 6 x n Jacobian `[dv_cg/du; dw/du]` (world) from the unit motions.
fn body_jacobians(units: &[(Configuration, WholeMotion)]) -> Vec<DMatrix<f64>> {
    let n = units.len();
    let nb = units.first().map_or(0, |(_, m)| m.bodies.len());
    (0..nb)
        .map(|b| {
            DMatrix::from_fn(6, n, |r, j| {
                let m = &units[j].1.bodies[b].motion;
                if r < 3 { m.v[r] } else { m.w[r - 3] }
            })
        })
        .collect()
}

/// `A` (n x n) from the unit motions.
fn actuator_jacobian(units: &[(Configuration, WholeMotion)]) -> DMatrix<f64> {
    let n = units.len();
    DMatrix::from_fn(n, n, |r, j| units[j].1.qd[r])
}

/// The body's world inertia about its centre of gravity.
fn world_inertia(b: &BodyState) -> Matrix3<f64> {
    b.rot * b.body.inertia * b.rot.transpose()
}

/// The load `L_b` a body's motion and weight put on the actuators: `m (a - g)` at its centre
/// of gravity and `I w_dot + w x I w` about it.
fn body_load(b: &BodyState, g: &Vector3<f64>) -> DVector<f64> {
    let inertia = world_inertia(b);
    let m = &b.motion;
    let force = (m.a - g) * b.body.mass;
    let moment = inertia * m.w_dot + m.w.cross(&(inertia * m.w));
    DVector::from_column_slice(&[force.x, force.y, force.z, moment.x, moment.y, moment.z])
}

/// `sum_b J_b^T L_b` over the bodies of `motion`: the generalized forces over u.
fn generalized_forces(
    jacobians: &[DMatrix<f64>],
    motion: &WholeMotion,
    g: &Vector3<f64>,
) -> DVector<f64> {
    let n = jacobians.first().map_or(0, DMatrix::ncols);
    let mut out = DVector::zeros(n);
    for (j, b) in jacobians.iter().zip(&motion.bodies) {
        out += j.transpose() * body_load(b, g);
    }
    out
}

fn check_rates(
    robot: &Robot,
    config: &Configuration,
    name: &str,
    rates: &[f64],
) -> Result<(), WholeError> {
    let n = coordinates(robot, config).len();
    if rates.len() != n {
        return Err(WholeError::Input {
            reason: format!(
                "{name} has {} values for the {n} configuration coordinates",
                rates.len()
            ),
        });
    }
    if rates.iter().any(|v| !v.is_finite()) {
        return Err(WholeError::Input {
            reason: format!("{name}: a value is not a finite number"),
        });
    }
    Ok(())
}

/// The whole robot's `M_a`, `h_a` and the actuator map at the configuration `config` moving
/// with the configuration rates `ud` (in the order of the configuration's coordinates: serial
/// joint rates, platform coordinate rates: Euler angle rates for a spherical platform). Places
/// `ws` at `config`. See the module documentation for the construction (n + 1 motion passes).
///
/// # Errors
/// As [`Workspace::place`]; [`WholeError::Input`] for rates of the wrong number or non-finite,
/// and at an actuator singularity (`A` singular).
pub fn actuator_dynamics(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
    ud: &[f64],
) -> Result<WholeDynamics, WholeError> {
    ws.place(robot, config)?;
    check_rates(robot, config, "ud", ud)?;
    let units = unit_motions(robot, ws, config);
    let jacobians = body_jacobians(&units);
    let a = actuator_jacobian(&units);
    let a_inv = inverse(&a)?;
    let n = a.nrows();
    let mut m_u = DMatrix::zeros(n, n);
    let bias = whole_motion(
        robot,
        ws,
        &rates_from(robot, config, ud),
        &zero_rates(config),
    );
    for (j, b) in jacobians.iter().zip(&bias.bodies) {
        let inertia = world_inertia(b);
        let mut spatial = DMatrix::zeros(6, 6);
        for k in 0..3 {
            spatial[(k, k)] = b.body.mass;
        }
        spatial.view_mut((3, 3), (3, 3)).copy_from(&inertia);
        m_u += j.transpose() * spatial * j;
    }
    let h_u = generalized_forces(&jacobians, &bias, &ws.gravity);
    let c = DVector::from_vec(bias.qdd.clone());
    let a_inv_t = a_inv.transpose();
    let mass_matrix = &a_inv_t * &m_u * &a_inv;
    let nonlinear_effects = &a_inv_t * (h_u - &m_u * (&a_inv * &c));
    Ok(WholeDynamics {
        mass_matrix,
        nonlinear_effects,
        qd: DVector::from_vec(bias.qd),
        actuator_jacobian: a,
        actuator_bias: c,
    })
}

/// The whole robot's inverse dynamics at the configuration `config` moving with the
/// configuration rates `ud`, `udd`: the actuator forces (the order of
/// [`Robot::actuated_names`], N or N m) that move it so, gravity included, with the sign of the
/// statics (`tau . qd = d(T + V)/dt`). Computed from the bodies' accelerations at `udd` (not
/// through `M_a`, so that `M_a qdd + h_a = tau` is a check). Places `ws` at `config`.
///
/// # Errors
/// As [`actuator_dynamics`].
pub fn configuration_inverse_dynamics(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
    ud: &[f64],
    udd: &[f64],
) -> Result<Vec<f64>, WholeError> {
    ws.place(robot, config)?;
    check_rates(robot, config, "ud", ud)?;
    check_rates(robot, config, "udd", udd)?;
    let units = unit_motions(robot, ws, config);
    let jacobians = body_jacobians(&units);
    let a_inv = inverse(&actuator_jacobian(&units))?;
    let motion = whole_motion(
        robot,
        ws,
        &rates_from(robot, config, ud),
        &rates_from(robot, config, udd),
    );
    let forces = generalized_forces(&jacobians, &motion, &ws.gravity);
    Ok((a_inv.transpose() * forces).iter().copied().collect())
}

/// The configuration rates `ud` that give the actuator velocities `qd` at `config`
/// (`ud = A^-1 qd`). Places `ws` at `config`.
///
/// # Errors
/// As [`actuator_dynamics`].
pub fn configuration_rates(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
    qd: &[f64],
) -> Result<Vec<f64>, WholeError> {
    ws.place(robot, config)?;
    check_rates(robot, config, "qd", qd)?;
    let units = unit_motions(robot, ws, config);
    let a_inv = inverse(&actuator_jacobian(&units))?;
    Ok((a_inv * DVector::from_column_slice(qd))
        .iter()
        .copied()
        .collect())
}

/// The motion that actuator forces produce at one state of the whole robot.
#[derive(Clone, Debug, PartialEq)]
pub struct WholeForwardDynamics {
    /// The actuator accelerations `qdd = M_a^-1 (tau - h_a)` (m/s² or rad/s²), the order of
    /// [`Robot::actuated_names`].
    pub qdd: DVector<f64>,
    /// The configuration accelerations that go with them, `udd = A^-1 (qdd - c)`.
    pub udd: DVector<f64>,
    /// `M_a`, `h_a` they were solved with.
    pub dynamics: WholeDynamics,
}

/// The accelerations that the actuator forces `tau` (N or N m, the order of
/// [`Robot::actuated_names`]) produce at `config` moving with the configuration rates `ud`:
/// `qdd = M_a^-1 (tau - h_a)` by the square-root-free Cholesky factorisation `M_a = L D L^T`
/// (Golub & Van Loan Algorithm 4.1.2, as the parts' forward dynamics). Inverse of
/// [`configuration_inverse_dynamics`]. Places `ws` at `config`.
///
/// # Errors
/// As [`actuator_dynamics`]; [`WholeError::Input`] for a `tau` of the wrong length or
/// non-finite; [`WholeError::Part`] with [`KinematicsError::MassMatrixSingular`] naming the part
/// and its actuator (1-based, the part's order) whose pivot fails when `M_a` is not positive
/// definite (an actuator that moves no mass).
pub fn forward_dynamics(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
    ud: &[f64],
    tau: &[f64],
) -> Result<WholeForwardDynamics, WholeError> {
    let dynamics = actuator_dynamics(robot, ws, config, ud)?;
    let n = dynamics.mass_matrix.nrows();
    if tau.len() != n || tau.iter().any(|v| !v.is_finite()) {
        return Err(WholeError::Input {
            reason: format!(
                "tau needs {n} finite values (one per actuator), {} were given",
                tau.len()
            ),
        });
    }
    let mut factor = DMatrix::zeros(n, n);
    if let Err(KinematicsError::MassMatrixSingular { joint, ratio }) =
        ldlt_factor(&dynamics.mass_matrix, &mut factor)
    {
        return Err(singular_actuator(robot, joint, ratio));
    }
    let mut qdd = DVector::from_fn(n, |k, _| tau[k] - dynamics.nonlinear_effects[k]);
    ldlt_solve(&factor, qdd.as_mut_slice());
    let udd = dynamics.configuration_accelerations(&qdd)?;
    Ok(WholeForwardDynamics { qdd, udd, dynamics })
}

/// The part and its own actuator (1-based) of the whole robot's actuator `joint` (1-based).
fn singular_actuator(robot: &Robot, joint: usize, ratio: f64) -> WholeError {
    let mut first = 0;
    for &id in &robot.composition.order {
        let count = match id {
            PartId::Serial(i) => robot.serial[i].nq(),
            PartId::Parallel(i) => robot.parallel[i].dim(),
        };
        if joint <= first + count {
            return WholeError::Part {
                part: robot.part_name(id).to_string(),
                source: KinematicsError::MassMatrixSingular {
                    joint: joint - first,
                    ratio,
                },
            };
        }
        first += count;
    }
    WholeError::Input {
        reason: format!("the mass matrix is singular at actuator {joint}"),
    }
}

/// The configuration and its rates for the whole task `x` moving with `xd`, `xdd` (every task
/// group's coordinates and their time derivatives, concatenated; roll-pitch-yaw slots too take
/// the chart's rates, not the angular velocity: [`super::rpy_derivatives`] converts): the whole
/// IGM from `seed`, then `ud = J_u^-1 xd` and
/// `udd = J_u^-1 (xdd - xdd_0(ud))` with the analytic task Jacobian over the configuration
/// `J_u` and the task acceleration at `udd = 0` (`task_rates.rs`). Leaves `ws` placed.
///
/// # Errors
/// As [`igm`]; [`WholeError::Input`] for rates of the wrong length or non-finite, or where the
/// task does not determine the configuration's rates (a task singularity).
pub fn task_motion(
    robot: &Robot,
    ws: &mut Workspace,
    motion: [&[f64]; 3],
    seed: Option<&Configuration>,
) -> Result<(Configuration, Vec<f64>, Vec<f64>), WholeError> {
    let [x, xd, xdd] = motion;
    let config = igm(robot, ws, x, seed)?;
    for (name, v) in [("xd", xd), ("xdd", xdd)] {
        if v.len() != x.len() || v.iter().any(|e| !e.is_finite()) {
            return Err(WholeError::Input {
                reason: format!(
                    "{name} needs {} finite values (the task's), {} were given",
                    x.len(),
                    v.len()
                ),
            });
        }
    }
    let (j_u, _) = task_jacobian_over_configuration(robot, ws, &config)?;
    let condition = condition_number(&j_u);
    let singular = || WholeError::Input {
        reason: format!(
            "the task does not determine the configuration's rates here (a task singularity, condition number {condition:.3e})"
        ),
    };
    // NaN (a non-finite Jacobian) is refused too.
    if condition.is_nan() || condition > SINGULAR_CONDITION {
        return Err(singular());
    }
    let lu = j_u.lu();
    let ud = lu
        .solve(&DVector::from_column_slice(xd))
        .ok_or_else(singular)?;
    let ud_rates = rates_from(robot, &config, ud.as_slice());
    let zero = zero_rates(&config);
    let bias_motion = whole_motion(robot, ws, &ud_rates, &zero);
    let (_, bias) = task_rates(robot, ws, &bias_motion, &ud_rates, &zero)?;
    let rhs = DVector::from_fn(x.len(), |k, _| xdd[k] - bias[k]);
    let udd = lu.solve(&rhs).ok_or_else(singular)?;
    Ok((
        config,
        ud.iter().copied().collect(),
        udd.iter().copied().collect(),
    ))
}

/// `dx/du` (task rows, configuration columns) and `A = dq/du` at `config`, analytically (one
/// motion pass per coordinate). Places `ws` at `config`.
///
/// # Errors
/// As [`Workspace::place`]; [`WholeError::Input`] for a task that is not square or has a
/// coordinate without a rate here.
pub(super) fn task_jacobian_over_configuration(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
) -> Result<(DMatrix<f64>, DMatrix<f64>), WholeError> {
    ws.place(robot, config)?;
    let units = unit_motions(robot, ws, config);
    let n = units.len();
    let zero = zero_rates(config);
    let mut columns = Vec::with_capacity(n);
    for (ud, m) in &units {
        let (rates, _) = task_rates(robot, ws, m, ud, &zero)?;
        columns.push(DVector::from_vec(rates));
    }
    let m = columns.first().map_or(0, DVector::len);
    if m != n {
        return Err(WholeError::Input {
            reason: format!(
                "the task has {m} coordinates for {n} configuration coordinates: no square task Jacobian"
            ),
        });
    }
    Ok((DMatrix::from_columns(&columns), actuator_jacobian(&units)))
}

/// The whole robot's inverse dynamics at a point of a task motion: the whole task `x`, its
/// rates `xd` and accelerations `xdd` ([`task_motion`]). Returns the actuator forces (the
/// order of [`Robot::actuated_names`], N or N m) that move it along the motion, gravity
/// included, with the sign of the statics; the actuator velocities; and the configuration
/// (`seed` is the previous one: it keeps the branch). Leaves `ws` placed there.
///
/// # Errors
/// As [`task_motion`] and [`configuration_inverse_dynamics`].
pub fn inverse_dynamics(
    robot: &Robot,
    ws: &mut Workspace,
    motion: [&[f64]; 3],
    seed: Option<&Configuration>,
) -> Result<(Vec<f64>, Vec<f64>, Configuration), WholeError> {
    let (config, ud, udd) = task_motion(robot, ws, motion, seed)?;
    ws.place(robot, &config)?;
    let units = unit_motions(robot, ws, &config);
    let jacobians = body_jacobians(&units);
    let a = actuator_jacobian(&units);
    let a_inv = inverse(&a)?;
    let here = whole_motion(
        robot,
        ws,
        &rates_from(robot, &config, &ud),
        &rates_from(robot, &config, &udd),
    );
    let forces = generalized_forces(&jacobians, &here, &ws.gravity);
    let tau = (a_inv.transpose() * forces).iter().copied().collect();
    Ok((tau, here.qd, config))
}

/// The whole robot's kinetic energy `½ sum_b (m_b |v_b|² + w_b . I_b w_b)` (J) at `config`
/// moving with the configuration rates `ud`, from the bodies' motion (no mass matrix). Places
/// `ws` at `config`.
///
/// # Errors
/// As [`Workspace::place`]; [`WholeError::Input`] for bad rates.
pub fn kinetic_energy(
    robot: &Robot,
    ws: &mut Workspace,
    config: &Configuration,
    ud: &[f64],
) -> Result<f64, WholeError> {
    ws.place(robot, config)?;
    check_rates(robot, config, "ud", ud)?;
    let m = whole_motion(
        robot,
        ws,
        &rates_from(robot, config, ud),
        &zero_rates(config),
    );
    Ok(m.bodies
        .iter()
        .map(|b| {
            let w = &b.motion.w;
            0.5 * (b.body.mass * b.motion.v.norm_squared() + w.dot(&(world_inertia(b) * w)))
        })
        .sum())
}
