//! The closed-form DGM of a Delta robot: the platform origin at the intersection of three
//! spheres.
//!
//! On a translational platform each chain's rod of fixed length `l_i` joins its elbow `E_i`
//! (the origin of F_1, fixed by the actuated joint alone: the upper arm's end, or a linear
//! Delta's carriage) to its platform point `D_i = O_e + R_e^b D_i^e`. With `R_e^b` constant,
//! `|O_e - (E_i - R_e^b D_i^e)| = l_i`: O_e lies on three spheres, centred at the elbows shifted
//! by `-R_e^b D_i^e`. Trilateration (the frame of the three centres: `e_x` towards the second,
//! `e_y` in their plane, `e_z = e_x x e_y`) gives two roots, mirror images through the centres'
//! plane: the Delta's two assembly modes (Clavel's thesis; Williams, "The Delta parallel
//! robot: kinematics solutions", 2016, does the same).
//!
//! The trilateration is [`agebot_rt::three_sphere_roots`], which generated code calls too; the
//! sphere centres ([`sphere_centres`]) and each mode's passive joints ([`passive_at`]) are
//! generic over [`Real`], so generated code is their trace. Each mode's passive joints come
//! from the known actuated coordinate (the elbow, or the slider, is where `q_i` puts it; the
//! rod from it to `D_i` gives the universal joint's angles, eq. 22), not from an IGM branch
//! search: the sphere equation is the rod's length, so every root assembles.

use super::dgm::DgmSolution;
use super::igm::check_input;
use super::{
    ParallelData, compute_platform_pose, prismatic_distance_passive, prismatic_distance_rod_at,
    revolute_distance_passive, wrap_angle,
};
use crate::math::{Frame, Real, dh_transform};
use crate::model::{Chain, ChainIgm, JointKind, ParallelModel, PlatformMotion};
use crate::runtime::KinematicsError;
use nalgebra::{Matrix3, Vector3};

/// True when the part has the closed-form DGM of [`dgm_three_spheres`]: a translational
/// platform with three chains, each with one actuated joint and a closed-form rod chain
/// (`revolute_distance` or `prismatic_distance`: a universal joint at F_1 and the rod `a3`).
#[must_use]
pub fn has_three_sphere_dgm(model: &ParallelModel) -> bool {
    matches!(model.motion, PlatformMotion::Translational { .. })
        && model.chains.len() == 3
        && model.chains.iter().all(|c| {
            c.actuated == 1
                && matches!(
                    c.igm,
                    ChainIgm::RevoluteDistance { .. } | ChainIgm::PrismaticDistance { .. }
                )
        })
}

/// The platform's constant rotation `R_e^b` (the identity unless stated).
fn platform_rotation(model: &ParallelModel) -> Matrix3<f64> {
    match &model.motion {
        PlatformMotion::Translational { rotation } => *rotation,
        _ => Matrix3::identity(),
    }
}

/// The origin of chain `chain`'s F_1 in F_i0 for its actuated coordinate `q1`: the elbow (the
/// upper arm's end) or the carriage. Only joint 1 moves it.
fn elbow<T: Real>(chain: &Chain, q1: T) -> Vector3<T> {
    let c = T::from_f64;
    let joint = &chain.serial.joints[0];
    let (sa, ca) = joint.sin_cos_alpha;
    let link = match joint.kind {
        JointKind::Revolute => {
            let (st, ct) = (c(joint.dh.theta) + q1).sin_cos();
            dh_transform(st, ct, c(joint.dh.d), c(joint.dh.a), c(sa), c(ca))
        }
        JointKind::Prismatic => {
            let (st, ct) = joint.sin_cos_theta;
            let d = c(joint.dh.d) + q1;
            dh_transform(c(st), c(ct), d, c(joint.dh.a), c(sa), c(ca))
        }
    };
    match &chain.serial.base {
        Some(base) => {
            Frame {
                rot: base.rot.map(c),
                pos: base.pos.map(c),
            }
            .compose(&link)
            .pos
        }
        None => link.pos,
    }
}

/// The three spheres' centres in F_b for the actuated coordinates `q` (one per chain): the
/// elbows `E_i` shifted by `-R_e^b D_i^e` (module documentation). Needs
/// [`has_three_sphere_dgm`].
#[must_use]
pub fn sphere_centres<T: Real>(model: &ParallelModel, q: &[T]) -> [Vector3<T>; 3] {
    let rotation = platform_rotation(model);
    std::array::from_fn(|i| {
        let chain = &model.chains[i];
        let e = elbow(chain, q[i]);
        let shift = chain.base.pos - rotation * chain.attach;
        chain.base.rot.map(T::from_f64) * e + shift.map(T::from_f64)
    })
}

/// The spheres' radii, the rod lengths `|a3|` (m).
#[must_use]
pub fn sphere_radii(model: &ParallelModel) -> [f64; 3] {
    std::array::from_fn(|i| model.chains[i].serial.joints[2].dh.a.abs())
}

/// Chain `i`'s passive joints (its universal joint, eq. 22, on the description's
/// `passive` branch; DH offsets removed, not wrapped) with its actuated coordinate at `q1`
/// and the platform at the pose of the last [`compute_platform_pose`] in `data`: the rod from
/// the elbow (or carriage) to `D_i`. `None` for a chain without a rod closed form.
#[must_use]
pub fn passive_at<T: Real>(
    model: &ParallelModel,
    data: &ParallelData<T>,
    i: usize,
    q1: T,
) -> Option<[T; 2]> {
    let chain = &model.chains[i];
    let target = &data.targets[i];
    match chain.igm {
        ChainIgm::RevoluteDistance {
            passive_positive, ..
        } => {
            let (s1, c1) = (T::from_f64(chain.serial.joints[0].dh.theta) + q1).sin_cos();
            Some(revolute_distance_passive(
                &chain.serial,
                target,
                c1,
                s1,
                passive_positive,
            ))
        }
        ChainIgm::PrismaticDistance {
            passive_positive, ..
        } => {
            let rod = prismatic_distance_rod_at(&chain.serial, target, q1);
            Some(prismatic_distance_passive(
                &chain.serial,
                &rod,
                passive_positive,
            ))
        }
        _ => None,
    }
}

/// Every assembly mode of a Delta robot for the actuated coordinates `q`, in closed form: the
/// two intersections of the three spheres (module documentation), sorted by x as
/// [`super::assembly_modes`]; one when they touch, none when the spheres do not meet. Each
/// mode's passive coordinates are the universal joints' angles along its rods
/// ([`passive_at`], the description's passive branch), revolute angles in (-pi, pi].
///
/// # Errors
/// [`KinematicsError::Unsupported`] when the part has no such closed form
/// ([`has_three_sphere_dgm`]); [`KinematicsError::InputLength`] when `q` has the wrong length;
/// [`KinematicsError::NonFinite`]; [`KinematicsError::Singular`] (condition number infinite)
/// when two sphere centres coincide or the three are collinear (the roots are not isolated).
pub fn dgm_three_spheres(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    q: &[f64],
) -> Result<Vec<DgmSolution>, KinematicsError> {
    if !has_three_sphere_dgm(model) {
        return Err(KinematicsError::Unsupported {
            reason: format!(
                "part `{}` has no closed-form DGM: it needs a translational platform and three chains with one actuated joint and the closed-form IGM `revolute_distance` or `prismatic_distance`",
                model.name
            ),
        });
    }
    check_input(model, "q", q)?;
    let centres = sphere_centres(model, q).map(|c| [c.x, c.y, c.z]);
    let roots = agebot_rt::three_sphere_roots(&centres, &sphere_radii(model))
        .map_err(KinematicsError::from)?;
    let mut modes = Vec::with_capacity(roots.count);
    for o in &roots.points[..roots.count] {
        compute_platform_pose(model, data, o);
        let passive = model
            .chains
            .iter()
            .enumerate()
            .map(|(i, chain)| {
                let p = passive_at(model, data, i, q[i]).ok_or_else(|| {
                    KinematicsError::Unsupported {
                        reason: format!("chain `{}` has no rod closed form", chain.name),
                    }
                })?;
                Ok(p.iter()
                    .zip(&chain.serial.joints[1..])
                    .map(|(v, j)| {
                        if j.kind == JointKind::Revolute {
                            wrap_angle(*v)
                        } else {
                            *v
                        }
                    })
                    .collect())
            })
            .collect::<Result<Vec<Vec<f64>>, KinematicsError>>()?;
        modes.push(DgmSolution {
            x: o.to_vec(),
            passive,
            iterations: 0,
            residuals: Vec::new(),
        });
    }
    Ok(modes)
}
