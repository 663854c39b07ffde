//! All assembly modes of a parallel part for given actuator positions.
//!
//! Multi-start Newton ([`super::dgm`]) from a grid of platform poses; every solution is
//! verified independently of the iteration (fresh forward kinematics of every chain closes its
//! loop, and the chain's closed-form IGM, on one of its branches, gives back the actuated
//! coordinates) and kept once (poses compared by rotation matrix, or point).

use super::dgm::{DgmSolution, initial_state, solve_from};
use super::igm::check_input;
use super::{ParallelData, chain_igm, compute_platform_pose, euler_xyz};
use crate::model::{ChainIgm, JointKind, ParallelModel, PlatformMotion};
use crate::runtime::{KinematicsError, forward_kinematics};

/// A loop counts as closed at a verified mode when its flange is this close to its
/// attachment point (m).
pub const MODE_CLOSURE_TOLERANCE: f64 = 1e-9;

/// Finds the assembly modes of the part for the actuated coordinates `q` (m values).
///
/// Seeds: spherical platforms, the home pose and the Euler-angle grid alpha, gamma in
/// {±30°, ±90°, ±150°}, beta in {±20°, ±60°} (145 seeds over all of SO(3)); planar platforms,
/// a 9 x 9 grid over the square that holds every chain's reach; rotating planar platforms, a
/// 7 x 7 grid over that square times eight turns 45° apart about home's; spatial platforms, home and
/// the 728 poses of a 3^6 grid about it (±half the longest link, ±30°); translational
/// platforms, a 5^3 grid over the cube about the base points that holds every chain's reach.
/// Singular or unconverged starts
/// are dropped. The modes come sorted by x. A mode whose basin no seed hits can be missed:
/// the enumeration is a search, not a proof.
///
/// # Errors
/// [`KinematicsError::Unsupported`] / [`KinematicsError::NonFinite`] for a bad `q`.
pub fn assembly_modes(
    model: &ParallelModel,
    q: &[f64],
) -> Result<Vec<DgmSolution>, KinematicsError> {
    check_input(model, "q", q)?;
    let mut data = ParallelData::new(model);
    let mut modes: Vec<DgmSolution> = Vec::new();
    for seed in seeds(model) {
        let start = initial_state(model, &mut data, q, &seed);
        let Ok(mode) = solve_from(model, &mut data, start) else {
            continue;
        };
        if verify(model, &mut data, q, &mode)
            && !modes
                .iter()
                .any(|m| same_pose(&model.motion, &m.x, &mode.x))
        {
            modes.push(mode);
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

/// True when two platform coordinate vectors describe the same pose.
#[must_use]
pub fn same_pose(motion: &PlatformMotion, a: &[f64], b: &[f64]) -> bool {
    match motion {
        PlatformMotion::Spherical { .. } => (euler_xyz(a) - euler_xyz(b)).norm() < 1e-6,
        PlatformMotion::Planar | PlatformMotion::Translational { .. } => {
            a.iter().zip(b).all(|(u, v)| (u - v).abs() < 1e-7)
        }
        PlatformMotion::PlanarRotating => {
            a[..2]
                .iter()
                .zip(&b[..2])
                .all(|(u, v)| (u - v).abs() < 1e-7)
                && super::linalg::wrap_angle(a[2] - b[2]).abs() < 1e-7
        }
        PlatformMotion::Spatial => {
            a[..3]
                .iter()
                .zip(&b[..3])
                .all(|(u, v)| (u - v).abs() < 1e-7)
                && (euler_xyz(&a[3..]) - euler_xyz(&b[3..])).norm() < 1e-6
        }
    }
}

fn seeds(model: &ParallelModel) -> Vec<Vec<f64>> {
    let mut seeds = vec![model.home.clone()];
    match model.motion {
        PlatformMotion::Spherical { .. } => {
            let ring = [-150.0, -90.0, -30.0, 30.0, 90.0, 150.0_f64].map(f64::to_radians);
            let tilt = [-60.0, -20.0, 20.0, 60.0_f64].map(f64::to_radians);
            for a in ring {
                for b in tilt {
                    seeds.extend(ring.iter().map(|&g| vec![a, b, g]));
                }
            }
        }
        PlatformMotion::Planar => seeds.extend(planar_grid(model, 9)),
        // The planar grid times eight turns: a 3-RRR has up to six modes for given actuators
        // (Gosselin & Angeles 1988), among them platforms turned by about pi.
        PlatformMotion::PlanarRotating => {
            for p in planar_grid(model, 7) {
                for k in 0..8 {
                    let phi = (f64::from(k) - 3.5) * std::f64::consts::FRAC_PI_4;
                    seeds.push(vec![p[0], p[1], model.home[2] + phi]);
                }
            }
        }
        // A grid about home: the origin moved by half a link's reach along each axis, the
        // platform tilted by ±30° about each axis (3^6 = 729 seeds; the modes of a
        // Gough–Stewart platform far from home, up to 40, are not all found).
        PlatformMotion::Spatial => {
            let reach = model
                .chains
                .iter()
                .flat_map(|c| &c.serial.joints)
                .map(|j| j.dh.a.abs() + j.dh.d.abs())
                .fold(0.0, f64::max);
            let steps = [-1.0, 0.0, 1.0];
            let mut offsets = vec![Vec::new()];
            for k in 0..6 {
                let step = if k < 3 {
                    0.5 * reach
                } else {
                    30f64.to_radians()
                };
                offsets = offsets
                    .iter()
                    .flat_map(|o| {
                        steps.iter().map(move |s| {
                            let mut o = o.clone();
                            o.push(s * step);
                            o
                        })
                    })
                    .collect();
            }
            seeds.extend(
                offsets
                    .iter()
                    .filter(|o| o.iter().any(|v| *v != 0.0))
                    .map(|o| o.iter().zip(&model.home).map(|(d, h)| h + d).collect()),
            );
        }
        // A 5 x 5 x 5 grid over the cube about the base points' centroid that holds every
        // chain's reach: the Delta's two modes are mirror images through the base plane.
        PlatformMotion::Translational { .. } => {
            let n = model.chains.len() as f64;
            let centre = model
                .chains
                .iter()
                .fold(nalgebra::Vector3::zeros(), |c, chain| {
                    c + chain.base.pos / n
                });
            let half = model
                .chains
                .iter()
                .map(|c| {
                    let reach = c.serial.reach();
                    (c.base.pos - centre).norm() + reach
                })
                .fold(0.0, f64::max);
            let steps = [-1.0, -0.5, 0.0, 0.5, 1.0];
            for i in steps {
                for j in steps {
                    for k in steps {
                        seeds.push(vec![
                            centre.x + half * i,
                            centre.y + half * j,
                            centre.z + half * k,
                        ]);
                    }
                }
            }
        }
    }
    seeds
}

/// An `n x n` grid of platform origins over the square about the base points' centroid that
/// holds every chain's reach (and, for a rotating platform, its attachment point's distance
/// from O_e).
fn planar_grid(model: &ParallelModel, n: u32) -> Vec<Vec<f64>> {
    let count = model.chains.len() as f64;
    let (cx, cy) = model.chains.iter().fold((0.0, 0.0), |(x, y), c| {
        (x + c.base.pos.x / count, y + c.base.pos.y / count)
    });
    let half = model
        .chains
        .iter()
        .map(|c| {
            let reach = c.serial.reach() + c.attach.xy().norm();
            (c.base.pos.x - cx).hypot(c.base.pos.y - cy) + reach
        })
        .fold(0.0, f64::max);
    let step = |i: u32| f64::from(2 * i) / f64::from(n - 1) - 1.0;
    (0..n)
        .flat_map(|i| (0..n).map(move |j| vec![cx + half * step(i), cy + half * step(j)]))
        .collect()
}

/// Independent check of a mode: every loop closes with fresh forward kinematics, and a
/// closed-form chain's IGM on one of its branches reproduces its actuated coordinates.
fn verify(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    q: &[f64],
    mode: &DgmSolution,
) -> bool {
    compute_platform_pose(model, data, &mode.x);
    let c = model.motion.closure_dim();
    let mut row = 0;
    for (i, chain) in model.chains.iter().enumerate() {
        let actuated = &q[row..row + chain.actuated];
        row += chain.actuated;
        let full: Vec<f64> = actuated.iter().chain(&mode.passive[i]).copied().collect();
        let target = data.targets[i];
        let p = forward_kinematics(&chain.serial, &mut data.chains[i], &full).pos;
        if (0..c)
            .map(|k| (p[k] - target[k]).powi(2))
            .sum::<f64>()
            .sqrt()
            > MODE_CLOSURE_TOLERANCE
        {
            return false;
        }
        let branches: Vec<ChainIgm> = match chain.igm {
            ChainIgm::PrismaticDistance {
                passive_positive, ..
            } => [true, false]
                .map(|slider_below| ChainIgm::PrismaticDistance {
                    slider_below,
                    passive_positive,
                })
                .to_vec(),
            ChainIgm::RevoluteDistance {
                passive_positive, ..
            } => [true, false]
                .map(|knee_positive| ChainIgm::RevoluteDistance {
                    knee_positive,
                    passive_positive,
                })
                .to_vec(),
            ChainIgm::PlanarRr { .. } => [true, false]
                .map(|elbow_positive| ChainIgm::PlanarRr { elbow_positive })
                .to_vec(),
            ChainIgm::Numeric { .. } => continue,
        };
        let reproduced = branches.iter().any(|igm| {
            chain_igm(chain, igm, &mut data.chains[i], &target).is_ok_and(|sol| {
                sol.iter()
                    .zip(actuated)
                    .zip(&chain.serial.joints)
                    .all(|((s, a), j)| {
                        let d = if j.kind == JointKind::Revolute {
                            super::linalg::wrap_angle(s - a)
                        } else {
                            s - a
                        };
                        d.abs() < 1e-8
                    })
            })
        });
        if !reproduced {
            return false;
        }
    }
    true
}
