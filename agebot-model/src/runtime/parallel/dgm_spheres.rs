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

use super::dgm::DgmSolution;
use super::igm::check_input;
use super::{ParallelData, chain_igm, compute_platform_pose, wrap_angle};
use crate::model::{ChainIgm, JointKind, ParallelModel, PlatformMotion};
use crate::runtime::{KinematicsError, forward_kinematics};
use nalgebra::Vector3;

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

/// The sphere of chain `i` for its actuated coordinate `q_i`: its centre (the elbow `E_i`
/// shifted by `-R_e^b D_i^e`, in F_b) and its radius, the rod length `|a3|` (m).
fn sphere(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    i: usize,
    q: f64,
) -> (Vector3<f64>, f64) {
    let chain = &model.chains[i];
    let mut joints = vec![0.0; chain.nq()];
    joints[0] = q;
    forward_kinematics(&chain.serial, &mut data.chains[i], &joints);
    let elbow = chain.base.pos + chain.base.rot * data.chains[i].frame(1).pos;
    let rotation = match &model.motion {
        PlatformMotion::Translational { rotation } => *rotation,
        _ => nalgebra::Matrix3::identity(),
    };
    (
        elbow - rotation * chain.attach,
        chain.serial.joints[2].dh.a.abs(),
    )
}

/// Every assembly mode of a Delta robot for the actuated coordinates `q`, in closed form: the
/// two intersections of the three spheres (module documentation), sorted by x as
/// [`super::assembly_modes`]; one when they touch, none when the spheres do not meet. Each
/// mode's passive coordinates come from its chains' closed-form IGMs on the branch that gives
/// back `q` (the passive branch of the description).
///
/// # Errors
/// [`KinematicsError::Unsupported`] when the part has no such closed form
/// ([`has_three_sphere_dgm`]) or `q` has the wrong length; [`KinematicsError::NonFinite`];
/// [`KinematicsError::Singular`] (condition number infinite) when two sphere centres coincide
/// or the three are collinear (the roots are not isolated).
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
    let [(p1, r1), (p2, r2), (p3, r3)] = [0, 1, 2].map(|i| sphere(model, data, i, q[i]));
    let scale = r1.max(r2).max(r3);
    let singular = KinematicsError::Singular {
        condition: f64::INFINITY,
    };
    let d = (p2 - p1).norm();
    if d <= 1e-12 * scale {
        return Err(singular);
    }
    let ex = (p2 - p1) / d;
    let i = ex.dot(&(p3 - p1));
    let across = p3 - p1 - i * ex;
    let j = across.norm();
    if j <= 1e-12 * scale {
        return Err(singular);
    }
    let ey = across / j;
    let ez = ex.cross(&ey);
    let x = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    let y = (r1 * r1 - r3 * r3 + i * i + j * j - 2.0 * i * x) / (2.0 * j);
    let h2 = r1 * r1 - x * x - y * y;
    // Rounding on the tangent case (a parallel singularity) is one root, not none.
    let h = if h2 >= 0.0 {
        h2.sqrt()
    } else if h2 >= -1e-12 * scale * scale {
        0.0
    } else {
        return Ok(Vec::new());
    };
    let foot = p1 + x * ex + y * ey;
    let roots: Vec<Vector3<f64>> = if h == 0.0 {
        vec![foot]
    } else {
        vec![foot - h * ez, foot + h * ez]
    };
    let mut modes = Vec::new();
    for o in roots {
        let x = o.as_slice().to_vec();
        if let Some(passive) = passive_reproducing(model, data, &x, q) {
            modes.push(DgmSolution {
                x,
                passive,
                iterations: 0,
                residuals: Vec::new(),
            });
        }
    }
    modes.sort_by(|a, b| {
        a.x.iter()
            .zip(&b.x)
            .map(|(u, v)| u.total_cmp(v))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok(modes)
}

/// Per chain the passive coordinates at the pose `x` on the branch of its closed form whose
/// actuated coordinate is `q_i` (the knee, or the slider side, the passive branch the
/// description's), or `None` when no branch gives it back to 1e-8.
fn passive_reproducing(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
    q: &[f64],
) -> Option<Vec<Vec<f64>>> {
    compute_platform_pose(model, data, x);
    let mut out = Vec::new();
    for (i, chain) in model.chains.iter().enumerate() {
        let branches: [ChainIgm; 2] = match chain.igm {
            ChainIgm::RevoluteDistance {
                passive_positive, ..
            } => [true, false].map(|knee_positive| ChainIgm::RevoluteDistance {
                knee_positive,
                passive_positive,
            }),
            ChainIgm::PrismaticDistance {
                passive_positive, ..
            } => [true, false].map(|slider_below| ChainIgm::PrismaticDistance {
                slider_below,
                passive_positive,
            }),
            _ => return None,
        };
        let target = data.targets[i];
        let revolute = chain.serial.joints[0].kind == JointKind::Revolute;
        let found = branches.iter().find_map(|igm| {
            let sol = chain_igm(chain, igm, &mut data.chains[i], &target).ok()?;
            let d = if revolute {
                wrap_angle(sol[0] - q[i])
            } else {
                sol[0] - q[i]
            };
            (d.abs() < 1e-8).then(|| sol[1..].to_vec())
        })?;
        out.push(found);
    }
    Some(out)
}
