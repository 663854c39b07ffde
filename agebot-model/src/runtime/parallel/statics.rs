//! Statics of a parallel part in the paper's five steps (eqs. 27–34).
//!
//! Sign convention (as the serial part): the results are what the actuators apply to hold the
//! part still, `tau = dV/dq` for the potential energy V. The steps:
//! 1. each chain's gravity compensation `tau_i = sum_k J_cg,ik^T (-m_ik g)` (eqs. 27–29, the
//!    serial algorithm with the chain's gravity `R_i^T g`);
//! 2. the equivalent force at the attachment point, `F_Di = (J_i^T)^-1 tau_i` (eq. 30);
//! 3. their moment about O_e, `sum_i R_e^b D_i^e x F_Di` (eq. 31);
//! 4. plus the platform's own weight, `R_e^b cg_e x (-m_e g)` (eq. 32), giving `M_e^b` (eq. 33);
//! 5. `tau_P = (J_e^b)^T M_e^b` (eq. 34), with `J_e^b` the inverse of eq. 26.
//!
//! For a planar platform the same steps run on the in-plane force at the platform point
//! instead of the moment (see [`super::project_wrench`]). The virtual-work argument behind
//! step 5: `dV = sum_i tau_i . dΘ_i + dV_e` with `dΘ_i = J_i^-1 dD_i` and `dq = (J_e^b)^-1 du`.
//!
//! Steps 2 and 5 serve the inverse dynamics too ([`super::compute_inverse_dynamics`]), with
//! the chains' Newton–Euler forces in place of their gravity compensation.

use super::linalg::inverse_small;
use super::{ParallelData, project_wrench};
use crate::math::Real;
use crate::model::{Chain, ParallelModel};
use crate::runtime::compute_gravity_in as chain_gravity_in;
use nalgebra::{DMatrix, DVector, Vector3};

/// Computes the actuator forces/torques that hold the part still against gravity (m values:
/// N for prismatic, N m for revolute actuators), by eqs. 27–34. Also leaves `F_Di` and
/// `M_e^b` in `data` ([`ParallelData::chain_forces`], [`ParallelData::platform_load`]).
///
/// Preconditions: the IGM, closure inverses and [`super::compute_jacobian_inverse`] at the
/// pose ([`super::compute_configuration`]).
#[track_caller]
pub fn compute_gravity<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
) -> &'d DVector<T> {
    let chain_gravity = |c: &Chain| c.serial.gravity.map(T::from_f64);
    compute_gravity_with(model, data, model.gravity.map(T::from_f64), chain_gravity)
}

/// [`compute_gravity`] with the gravity `g` (m/s², F_b) given instead of the model's: a part
/// mounted on a moving frame feels gravity turned by its parent's configuration
/// ([`crate::runtime::whole`]). Each chain feels `R_i^T g` in F_i0.
#[track_caller]
pub fn compute_gravity_in<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
    g: Vector3<T>,
) -> &'d DVector<T> {
    let chain_gravity = |c: &Chain| c.base.rot.transpose().map(T::from_f64) * g;
    compute_gravity_with(model, data, g, chain_gravity)
}

fn compute_gravity_with<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
    g: Vector3<T>,
    chain_g: impl Fn(&Chain) -> Vector3<T>,
) -> &'d DVector<T> {
    debug_assert!(data.fits(model), "the workspace was made for another model");
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for (i, chain) in model.chains.iter().enumerate() {
        // Step 1 (eq. 27): the chain's own gravity compensation, in F_i0.
        let tau = chain_gravity_in(
            &chain.serial,
            &mut data.chains[i],
            &data.q[i],
            chain_g(chain),
        );
        // Steps 2–3 (eqs. 30–31).
        let f = attachment_force(chain, &data.closure_inverse[i], tau);
        data.chain_forces[i] = f;
        force += f;
        moment += data.attach[i].cross(&f);
    }
    // Step 4 (eqs. 32–33): the platform's weight at its centre of gravity.
    let weight = g * T::from_f64(-model.platform.mass);
    let cg = data.platform.rot * model.platform.cg.map(T::from_f64);
    force += weight;
    moment += cg.cross(&weight);
    // Step 5 (eq. 34).
    data.platform_load = actuate_platform(
        model,
        &data.jacobian_inverse,
        &force,
        &moment,
        &mut data.gravity,
    );
    &data.gravity
}

/// Step 2 (eq. 30): the force `F_Di = R_i J_i^-T tau_i` at chain i's attachment point, in
/// F_b, that its joint forces `tau_i` (all its joints, in F_i0) stand for: by virtual work,
/// `tau_i . Θd_i = F_Di . v_Di` for every velocity `v_Di = R_i J_i Θd_i` of D_i.
pub(super) fn attachment_force<T: Real>(
    chain: &Chain,
    closure_inverse: &DMatrix<T>,
    tau: &DVector<T>,
) -> Vector3<T> {
    let mut local = Vector3::zeros();
    for r in 0..closure_inverse.ncols() {
        for k in 0..chain.nq() {
            local[r] += closure_inverse[(k, r)] * tau[k];
        }
    }
    chain.base.rot.map(T::from_f64) * local
}

/// Step 5 (eq. 34): the actuator forces `out = (J_e^b)^T L` that carry the total load, given
/// as a force at O_e and a moment about O_e in F_b; `L` is its projection on the platform's
/// velocity coordinates ([`project_wrench`]), which is returned.
pub(super) fn actuate_platform<T: Real>(
    model: &ParallelModel,
    jacobian_inverse: &DMatrix<T>,
    force: &Vector3<T>,
    moment: &Vector3<T>,
    out: &mut DVector<T>,
) -> DVector<T> {
    let load = project_wrench(&model.motion, force, moment);
    transpose_platform_jacobian(jacobian_inverse, &load, out);
    load
}

/// The actuator forces that balance an external wrench `[f_x, f_y, f_z, m_x, m_y, m_z]` (N,
/// N m) that the platform exerts at O_e, in F_b (the environment pushes on the platform with
/// its opposite): `tau = (J_e^b)^T G^T W`, the parallel counterpart of the serial eq. 18
/// (same sign convention). The spherical joint carries the force of a spherical platform, the
/// plane carries `f_z` and the moments of a planar one.
///
/// Preconditions as [`compute_gravity`].
#[track_caller]
pub fn compute_platform_forces<'d, T: Real>(
    model: &ParallelModel,
    data: &'d mut ParallelData<T>,
    wrench: &[T; 6],
) -> &'d DVector<T> {
    let f = Vector3::new(wrench[0], wrench[1], wrench[2]);
    let m = Vector3::new(wrench[3], wrench[4], wrench[5]);
    actuate_platform(model, &data.jacobian_inverse, &f, &m, &mut data.forces);
    &data.forces
}

/// `out = (J_e^b)^T load` with `J_e^b = ((J_e^b)^-1)^-1`.
fn transpose_platform_jacobian<T: Real>(
    jacobian_inverse: &DMatrix<T>,
    load: &DVector<T>,
    out: &mut DVector<T>,
) {
    let je = inverse_small(jacobian_inverse);
    for k in 0..out.len() {
        let mut s = T::zero();
        for r in 0..load.len() {
            s += je[(r, k)] * load[r];
        }
        out[k] = s;
    }
}
