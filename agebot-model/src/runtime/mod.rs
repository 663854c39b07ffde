//! The runtime interpreter: the reference implementation of every model.
//!
//! Every algorithm has the shape `compute_x(&model, &mut data, inputs) -> &x` (Pinocchio's
//! `computeX`): the model is immutable and shared, `data` is a workspace allocated once by
//! [`SerialData::new`] and reused, so a call allocates nothing (the dynamics' nq x nq matrices
//! are made by their first call, or up front by [`SerialData::with_dynamics`]). Results stay
//! readable in `data`.
//!
//! The geometric algorithms are generic over [`crate::math::Real`] and branch only on the
//! model's structure (joint types, task axes), never on values: the code generator can trace
//! them instead of restating the mathematics. Solves, decompositions and iterations (IIGM, IGM,
//! condition numbers) work on `f64` only.
//!
//! Frames, units and signs, once for all outputs:
//! - everything is expressed in the part's base frame F_0, SI units, angles in radians;
//! - the Jacobian's rows are `[v_x, v_y, v_z, w_x, w_y, w_z]`: the velocity of the flange
//!   origin and the flange's angular velocity (Pinocchio's `LOCAL_WORLD_ALIGNED`);
//! - gravity compensation is what the actuators apply to hold the part still, `tau = dV/dq`;
//! - the potential energy is `V = -sum m_i g . p_cg,i`, zero with every mass at the base origin.

pub(crate) mod christoffel_coriolis;
mod coriolis_matrix;
mod dynamics_local;
mod energy;
mod error;
mod forward_dynamics;
mod gravity;
#[cfg(feature = "numeric")]
mod igm;
pub(crate) mod igm_closed_form;
#[cfg(feature = "numeric")]
mod iigm;
mod inverse_dynamics;
mod jacobian;
mod jacobian_dot;
mod kinematics;
pub(crate) mod ldlt;
mod mass_matrix;
mod nonlinear_effects;
mod operational_space_inertia;
mod orientation;
pub mod parallel;
mod point_load;
mod serial_data;
mod singular_values;
mod task;
mod tool;
pub mod whole;
mod wrench;

pub use coriolis_matrix::compute_coriolis_matrix;
pub use dynamics_local::{local_inverse_dynamics, local_mass_matrix};
pub use energy::potential_energy;
pub use error::{KinematicsError, MASS_MATRIX_PIVOT, SINGULAR_CONDITION};
pub use forward_dynamics::forward_dynamics;
pub use gravity::{compute_gravity, compute_gravity_in};
#[cfg(feature = "numeric")]
pub use igm::{
    NUMERIC_IGM_MAX_ITERATIONS, NUMERIC_IGM_STARTS, NUMERIC_IGM_TOLERANCE, igm, igm_all_solutions,
    igm_all_solutions_from, igm_numeric,
};
pub use igm_closed_form::{
    PrrrWrist, igm_planar_prrr, planar_prrr_check_reach, planar_prrr_joints, planar_prrr_wrist,
    wrap,
};
#[cfg(feature = "numeric")]
pub use iigm::{condition_number, task_accelerations, task_jacobian, task_velocities};
pub use inverse_dynamics::compute_inverse_dynamics;
pub use jacobian::compute_jacobian;
pub use jacobian_dot::compute_jacobian_dot;
pub use kinematics::forward_kinematics;
pub use ldlt::{UncheckedSolve, ldlt_factor_solve};
pub use mass_matrix::compute_mass_matrix;
pub use nonlinear_effects::compute_nonlinear_effects;
pub use operational_space_inertia::compute_operational_space_inertia;
pub use orientation::{
    RPY_SINGULAR_COS_PITCH, rotation_to_rpy, rpy_rate_matrix, rpy_rates, rpy_to_rotation, so3_exp,
    so3_log,
};
pub use point_load::add_point_load;
pub use serial_data::SerialData;
pub use task::{frame_coordinates, task_coordinate_jacobian, task_coordinates};
pub use tool::tool_frame;
pub use wrench::compute_joint_forces;
