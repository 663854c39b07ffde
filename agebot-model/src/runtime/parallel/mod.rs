//! The interpreter for parallel parts: serial chains closing on a platform (paper §I-B,
//! §II-C, §II-D).
//!
//! Every chain is a [`crate::model::SerialModel`] with its own [`crate::runtime::SerialData`],
//! so its forward kinematics, Jacobian (eq. 16), Jacobian derivative (eq. 17) and gravity
//! (eqs. 19–21) come from the serial algorithms; this module adds only the closure: the
//! platform pose, the chain IGMs (eqs. 11, 22), the velocity of the attachment points (eq. 23),
//! the IIGM (eqs. 24–25), `(J_e^b)^-1` (eq. 26), the five-step statics (eqs. 27–34), the
//! inverse dynamics closed through the same Jacobians, its actuator-space mass matrix and
//! forward dynamics, the energy, and the numeric DGM with its assembly modes (and the Delta's
//! closed-form DGM, three spheres).
//!
//! Frames, units, signs:
//! - F_b is the part's base frame, F_i0 the base frame of chain i (origin B_i), F_e the
//!   platform frame (origin O_e); everything returned is in F_b unless said otherwise;
//! - X: spherical platforms, XYZ Euler angles `R_e^b = Rx(alpha) Ry(beta) Rz(gamma)` (rad);
//!   planar platforms, the platform point `(x, y)` in F_b (m); translational ones (the
//!   Delta), the platform origin `(x, y, z)` in F_b (m), its orientation constant; rotating
//!   planar ones (the 3-RRR), `(x, y, phi)`: the origin in F_b's x–y plane (m) and the turn
//!   about z_b (rad);
//! - the platform's velocity coordinates u: spherical, `omega_e^b = E(X) Xd` (rad/s);
//!   planar, `(x_d, y_d)`; rotating planar, `(x_d, y_d, phi_d)`; `(J_e^b)^-1` is m x m from u to the actuated velocities;
//! - q: the actuated joint coordinates, chain by chain in model order;
//! - gravity compensation is what the actuators apply to hold still, `tau = dV/dq`; the
//!   inverse dynamics is what they apply to move the part, `tau . qd = d(T + V)/dt`.
//!
//! Two layers:
//! - generic over [`crate::math::Real`], straight-line, branching only on the model
//!   (pose, closed-form IGM cores, IIGM, `(J_e^b)^-1`, statics, inverse dynamics, energy): what the code
//!   generator traces. They assume a non-singular configuration;
//! - `f64` entry points that check and iterate ([`compute_igm`], [`compute_configuration`],
//!   [`evaluate`], [`dgm`], [`assembly_modes`]): errors with the chain named and the condition
//!   number, never NaN.
//!
//! ```
//! use agebot_model::model::Robot;
//! use agebot_model::runtime::parallel::{ParallelData, evaluate};
//!
//! let robot = Robot::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/agebot.yaml"))?;
//! let wrist = robot.parallel_part("wrist").unwrap();
//! let mut data = ParallelData::new(wrist);
//! let e = evaluate(wrist, &mut data, &[0.0; 3], &[0.0; 3], &[0.0; 3])?;
//! assert!((e.q[0] - 0.148332).abs() < 1e-6);        // AGEBOT.md
//! assert!((e.gravity[0] - 24.525).abs() < 1e-9);    // 9.81 * (1.5 + 2 / 2)
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod assembly;
mod closure;
mod coriolis_matrix;
mod dgm;
mod dgm_reduced;
mod dgm_spheres;
mod energy;
mod evaluate;
mod forward_dynamics;
mod igm;
mod igm_closed;
mod igm_revolute;
mod iigm;
mod iigm_rods;
mod inverse_dynamics;
mod jacobian_inverse;
mod linalg;
mod mass_matrix;
mod newton;
mod newton_fixed;
mod parallel_data;
mod point_loads;
mod pose;
mod statics;
mod working_mode;

pub use assembly::{MODE_CLOSURE_TOLERANCE, assembly_modes, same_pose};
pub use closure::{loop_condition_bound_squared, loop_jacobian, loop_residual, loop_size};
pub use coriolis_matrix::coriolis_matrix;
pub use dgm::{
    DGM_MAX_ITERATIONS, DGM_TOLERANCE, DgmSolution, dgm, euler_coordinates, planar_coordinates,
    platform_coordinates, retract_rotation, spatial_coordinates,
};
pub use dgm_reduced::{
    ReducedEquations, ReducedStart, cayley_retraction, reduced_condition_bound_squared,
    reduced_newton_step, solve_reduced,
};
pub use dgm_spheres::{
    dgm_three_spheres, has_three_sphere_dgm, passive_at, sphere_centres, sphere_radii,
};
pub use energy::potential_energy;
pub use evaluate::{
    ParallelEvaluation, compute_configuration, evaluate, platform_forces, prepare_chains,
    prepare_platform, set_configuration,
};
pub use forward_dynamics::{ParallelForwardDynamics, forward_dynamics};
pub use igm::{
    CHAIN_IGM_MAX_ITERATIONS, CHAIN_IGM_TOLERANCE, boundary_root, chain_igm, compute_igm,
    planar_rr_root, prismatic_distance_root, revolute_distance_root,
};
pub use igm_closed::{
    ClosedForm, PrismaticDistanceBranch, planar_rr, planar_rr_radicand, planar_rr_with_root,
    prismatic_distance, prismatic_distance_branch, prismatic_distance_passive,
    prismatic_distance_radicand, prismatic_distance_rod, prismatic_distance_rod_at,
    prismatic_distance_with_root,
};
pub use igm_revolute::{
    revolute_distance, revolute_distance_offset, revolute_distance_passive,
    revolute_distance_radicand, revolute_distance_with_root,
};
pub use iigm::{
    closure_jacobian, compute_accelerations, compute_chain_jacobians, compute_closure_inverses,
    compute_velocities,
};
pub use iigm_rods::{has_rod_chains, rod_accelerations};
pub use inverse_dynamics::{compute_inverse_dynamics, inverse_dynamics};
pub use jacobian_inverse::compute_jacobian_inverse;
pub use linalg::{
    REGULAR_BOUND_SQUARED, SINGULAR_CONDITION, check_condition, check_condition_lu,
    condition_number, condition_of, determinant_small, inverse_qr, inverse_small, wrap_angle,
};
pub use mass_matrix::{ActuatorDynamics, actuator_dynamics, mass_matrix, nonlinear_effects};
pub use newton_fixed::{
    FixedSolution, SmallLu, check_condition_fixed, newton_direction, solve_fixed,
};
pub use parallel_data::ParallelData;
pub use point_loads::{LoadBody, PointLoad, point_load_forces};
pub use pose::{
    compute_platform_frame, compute_platform_pose, euler_rate_matrix, euler_rate_matrix_dot,
    euler_xyz, platform_pose, platform_twist, platform_twist_dot, point_velocity_basis,
    project_wrench,
};
pub use statics::{compute_gravity, compute_gravity_in, compute_platform_forces};
pub use working_mode::{WORKING_MODE_TOLERANCE, chains_off_working_mode};
