//! The facade at a controller's rate: one tick's quantities written into the part's workspace
//! and lent out, so that a loop allocates nothing after the handle is made (the role of
//! Pinocchio's `Data`), where [`super::SerialPart::evaluate`] returns every key of the
//! contract as owned values.
//!
//! A tick is the interpreter's, whatever backend [`super::SerialPart::with_backend`] chose:
//! the backend traits return owned values, and generated code is allocation-free on its own
//! (call its functions directly: docs/controller.md). The numbers are those of
//! [`super::SerialPart::evaluate`] and [`super::ParallelPart::evaluate`] with the interpreter at
//! the same state, bit for bit (the same functions on the same inputs), except that a parallel
//! part's chains with a numeric IGM start from the previous tick's solution, as a controller
//! warm-starts, where `evaluate` starts afresh: those agree to the IGM's tolerance
//! (agebot-model/tests/facade_tick.rs checks both).

use super::state::first_non_finite;
use super::{Error, ParallelPart, SerialPart};
use crate::runtime::parallel::{
    compute_configuration, compute_gravity as parallel_gravity, compute_inverse_dynamics,
};
use crate::runtime::{self, KinematicsError};
use nalgebra::{DVector, Matrix4, Matrix6xX};

/// A serial part's tick: the quantities a controller reads at every period (the generated
/// code's `tick` has the same four), borrowed from the part's workspace until its next call.
#[derive(Clone, Copy, Debug)]
#[non_exhaustive]
pub struct SerialTick<'p> {
    /// The flange (or tool) frame in the base frame, 4 x 4 (the contract's `pose`).
    pub pose: Matrix4<f64>,
    /// Geometric Jacobian, 6 x n, rows `[v_x, v_y, v_z, w_x, w_y, w_z]` in the base frame
    /// (paper eq. 16; the contract's `jacobian`).
    pub jacobian: &'p Matrix6xX<f64>,
    /// Its time derivative for `qd` (paper eq. 17; `jacobian_dot`).
    pub jacobian_dot: &'p Matrix6xX<f64>,
    /// Joint forces that hold the part still, N or N m (paper eqs. 19–21; `gravity`).
    pub gravity: &'p DVector<f64>,
}

/// A parallel part's tick from the platform's motion: the IGM and IIGM (paper eqs. 23–25)
/// and the actuator forces, borrowed from the part's workspace until its next call.
#[derive(Clone, Copy, Debug)]
#[non_exhaustive]
pub struct ParallelTick<'p> {
    /// Actuated joint coordinates (the contract's `q`), m or rad.
    pub q: &'p DVector<f64>,
    /// Actuated joint velocities (`qd`).
    pub qd: &'p DVector<f64>,
    /// Actuated joint accelerations (`qdd`).
    pub qdd: &'p DVector<f64>,
    /// Actuator forces holding the part still (eqs. 27–34; `gravity`), N or N m.
    pub gravity: &'p DVector<f64>,
    /// Actuator forces along the motion, gravity included (`inverse_dynamics`), N or N m.
    pub inverse_dynamics: &'p DVector<f64>,
}

/// `Err` naming the first value that is not finite, in the evaluation's words.
fn check_finite(file: &str, named: &[(&str, &[f64])]) -> Result<(), Error> {
    first_non_finite(named).map_err(|m| Error::request(file, m))
}

impl SerialPart<'_> {
    /// One controller tick at joint coordinates `q` and velocities `qd` (n values each: rad
    /// for revolute joints, m for prismatic ones): pose, Jacobian, its derivative and gravity,
    /// by the interpreter, without allocating.
    ///
    /// # Errors
    /// [`Error::Request`] when `q` or `qd` has the wrong length or a value that is not finite
    /// (only the error allocates its message).
    pub fn tick(&mut self, q: &[f64], qd: &[f64]) -> Result<SerialTick<'_>, Error> {
        let (model, file) = (self.model, self.file);
        let n = model.nq();
        for (name, v) in [("q", q), ("qd", qd)] {
            KinematicsError::check_length(name, v, n)
                .map_err(|e| Error::request(file, format!("part `{}`: {e}", model.name)))?;
        }
        check_finite(file, &[("q", q), ("qd", qd)])?;
        let data = &mut *self.workspace;
        runtime::compute_jacobian(model, data, q);
        runtime::compute_jacobian_dot(model, data, q, qd);
        runtime::compute_gravity(model, data, q);
        let pose = runtime::tool_frame(model, data.flange()).to_homogeneous();
        let data = &*self.workspace;
        Ok(SerialTick {
            pose,
            jacobian: data.jacobian(),
            jacobian_dot: data.jacobian_dot(),
            gravity: data.gravity(),
        })
    }
}

impl ParallelPart<'_> {
    /// One controller tick at the platform pose `x` moving with rates `xd` and accelerations
    /// `xdd` (the part's task coordinates, as [`super::State::task`]): the IGM, the IIGM and the
    /// actuator forces, by the interpreter, without allocating.
    ///
    /// # Errors
    /// [`Error::Request`] for a value of the wrong length or not finite, an unreachable pose or
    /// a singular configuration, with the message of [`ParallelPart::evaluate`] (only the
    /// error allocates its message).
    pub fn tick(&mut self, x: &[f64], xd: &[f64], xdd: &[f64]) -> Result<ParallelTick<'_>, Error> {
        let (model, file) = (self.model, self.file);
        let m = model.dim();
        let rejected =
            |e: KinematicsError| Error::request(file, format!("part `{}`: {e}", model.name));
        for (name, v) in [("x", x), ("xd", xd), ("xdd", xdd)] {
            KinematicsError::check_length(name, v, m).map_err(rejected)?;
        }
        check_finite(file, &[("x", x), ("xd", xd), ("xdd", xdd)])?;
        let data = &mut *self.workspace;
        compute_configuration(model, data, x).map_err(rejected)?;
        compute_inverse_dynamics(model, data, x, xd, xdd);
        parallel_gravity(model, data);
        let data = &*self.workspace;
        // As `runtime::parallel::evaluate`: a degenerate platform passes the relative checks
        // and overflows; the actuators do not hold it.
        let outputs = [
            data.q(),
            data.qd(),
            data.qdd(),
            data.gravity(),
            data.inverse_dynamics(),
        ];
        if outputs.iter().any(|v| v.iter().any(|x| !x.is_finite())) {
            return Err(rejected(KinematicsError::Singular {
                condition: f64::INFINITY,
            }));
        }
        Ok(ParallelTick {
            q: data.q(),
            qd: data.qd(),
            qdd: data.qdd(),
            gravity: data.gravity(),
            inverse_dynamics: data.inverse_dynamics(),
        })
    }
}
