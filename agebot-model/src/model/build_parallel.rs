//! Validation of parallel parts: from a [`ParallelPartDesc`] to a [`ParallelModel`].
//!
//! Part-level rules live here (platform, home pose, chain names, the count of actuated joints,
//! reachability at home); the rules of one chain are in [`chain`]. Each rule has a comment
//! with the YAML it rejects, as in [`super::build`].

mod chain;
mod chain_igm;

use super::build::{Dimension, at, body, check_unique_names, gravity, scalar, vector3};
use super::{Body, ParallelModel, PlatformMotion};
use crate::description::{ParallelPartDesc, PlatformDesc, PlatformMotionDesc, Spanned};
use crate::diagnostics::{Diagnostic, Diagnostics};
use crate::runtime::KinematicsError;
use crate::runtime::parallel::{ParallelData, compute_igm};

/// Builds every parallel part; problems go into `cx` (a part with problems is left out).
pub(super) fn parts(cx: &mut Diagnostics, parts: &[ParallelPartDesc]) -> Vec<ParallelModel> {
    parts
        .iter()
        .enumerate()
        .filter_map(|(i, p)| part(cx, &format!("parallel[{i}]"), p))
        .collect()
}

fn part(cx: &mut Diagnostics, path: &str, p: &ParallelPartDesc) -> Option<ParallelModel> {
    let before = cx.len();
    let gravity = gravity(cx, &format!("{path}.gravity"), &p.gravity);
    let motion = motion(cx, &format!("{path}.platform"), &p.platform);
    let home = home(cx, &format!("{path}.platform.home"), &p.platform, &motion);
    let platform = p.platform.body.as_ref().map_or_else(Body::massless, |b| {
        body(cx, &format!("{path}.platform.body"), b)
    });
    check_planar_platform_body(cx, path, p, &motion, &platform);
    // Rule: a parallel part has at least one chain. `chains: []` is rejected.
    if p.chains.value.is_empty() {
        cx.push(
            Diagnostic::new(format!("{path}.chains"), "the part has no chains").at(at(&p.chains)),
        );
    }
    let mut chains = Vec::new();
    let mut origin = Vec::new();
    let chains_before = cx.len();
    for (k, d) in p.chains.value.iter().enumerate() {
        let copies = chain::chains(
            cx,
            &format!("{path}.chains[{k}]"),
            d,
            &motion,
            gravity.as_ref(),
        );
        origin.extend(std::iter::repeat_n(k, copies.len()));
        chains.extend(copies);
    }
    let names: Vec<(String, Spanned<String>)> = chains
        .iter()
        .zip(&origin)
        .map(|(c, &k)| {
            let n = &p.chains.value[k].name;
            (
                format!("{path}.chains[{k}].name"),
                Spanned::new(c.name.clone(), n.referenced, n.defined),
            )
        })
        .collect();
    check_unique_names(cx, names.iter().map(|(path, n)| (path.clone(), n)), "chain");
    // A chain with problems has no copies; counting its actuators would only add noise.
    if cx.len() == chains_before {
        check_actuated_count(cx, path, p, &motion, &chains);
    }
    if cx.len() > before {
        return None;
    }
    let model = ParallelModel {
        name: p.name.value.clone(),
        gravity: gravity?,
        motion,
        home,
        platform,
        chains,
    };
    check_reachable_at_home(cx, path, p, &model, &origin);
    (cx.len() == before).then_some(model)
}

/// Rules: a spherical platform gives its rotation centre, a planar, spatial or translational
/// one does not (`motion: spherical` without `centre:` is rejected; so is `centre:` with
/// `motion: planar`, `spatial` or `translational`, whose platform point is part of X); only a
/// translational platform states a constant `rotation` (`rotation:` with `motion: spatial` is
/// rejected: its orientation is part of X).
fn motion(cx: &mut Diagnostics, path: &str, p: &PlatformDesc) -> PlatformMotion {
    if let (Some(r), false) = (
        &p.rotation,
        p.motion.value == PlatformMotionDesc::Translational,
    ) {
        cx.push(
            Diagnostic::new(
                format!("{path}.rotation"),
                "`rotation` only applies to translational platforms",
            )
            .at(at(r))
            .help("a spherical or spatial platform's orientation is part of X, a planar one does not turn; remove `rotation:`"),
        );
    }
    let (motion, help) = match p.motion.value {
        PlatformMotionDesc::Spherical => {
            let Some(c) = &p.centre else {
                cx.push(
                    Diagnostic::new(format!("{path}.motion"), "a spherical platform needs its rotation centre")
                        .at(at(&p.motion))
                        .help("add `centre: [x, y, z]`, the centre of the spherical joint in the part's base frame (m)"),
                );
                return PlatformMotion::Spherical {
                    centre: nalgebra::Vector3::zeros(),
                };
            };
            let centre = vector3(cx, &format!("{path}.centre"), c, "the rotation centre (m)");
            return PlatformMotion::Spherical {
                centre: centre.unwrap_or_else(nalgebra::Vector3::zeros),
            };
        }
        PlatformMotionDesc::Planar => (
            PlatformMotion::Planar,
            "a planar platform's coordinates X = [x, y] are its point in the base frame; remove `centre:`",
        ),
        PlatformMotionDesc::Spatial => (
            PlatformMotion::Spatial,
            "a spatial platform's coordinates X = [x, y, z, alpha, beta, gamma] start with its origin in the base frame; remove `centre:`",
        ),
        PlatformMotionDesc::PlanarRotating => (
            PlatformMotion::PlanarRotating,
            "a rotating planar platform's coordinates X = [x, y, phi] are its origin in the base frame and its turn about z; remove `centre:`",
        ),
        PlatformMotionDesc::Translational => (
            PlatformMotion::Translational {
                rotation: chain::rotation(cx, &format!("{path}.rotation"), p.rotation.as_ref()),
            },
            "a translational platform's coordinates X = [x, y, z] are its origin in the base frame; remove `centre:`",
        ),
    };
    if let Some(c) = &p.centre {
        cx.push(
            Diagnostic::new(
                format!("{path}.centre"),
                "`centre` only applies to spherical platforms",
            )
            .at(at(c))
            .help(help),
        );
    }
    motion
}

/// Rules: `home` has one value per platform coordinate, angles for a spherical platform,
/// lengths for a planar or translational one, three lengths then three angles for a spatial
/// one, two lengths then an angle for a rotating planar one (`home: [0, 0]`
/// on a spherical platform and `home: [0.1m, 0]` are rejected). Default: zeros.
fn home(cx: &mut Diagnostics, path: &str, p: &PlatformDesc, motion: &PlatformMotion) -> Vec<f64> {
    let Some(h) = &p.home else {
        return vec![0.0; motion.dim()];
    };
    if h.value.len() != motion.dim() {
        cx.push(
            Diagnostic::new(
                path,
                format!(
                    "a {} platform has {} coordinates, `home` has {}",
                    motion.as_str(),
                    motion.dim(),
                    h.value.len()
                ),
            )
            .at(at(h))
            .help(format!(
                "write `home: [{}]`",
                motion.coordinate_names().join(", ")
            )),
        );
        return vec![0.0; motion.dim()];
    }
    h.value
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let dim = if motion.is_angle(k) {
                Dimension::Angle
            } else {
                Dimension::Length
            };
            scalar(cx, &format!("{path}[{k}]"), Some(v), dim)
        })
        .collect()
}

/// Rule: a planar platform is the point where the chains meet in a revolute joint, which
/// carries no moment: its centre of gravity is that point (`cg: [0.1, 0, 0]` is rejected).
fn check_planar_platform_body(
    cx: &mut Diagnostics,
    path: &str,
    p: &ParallelPartDesc,
    motion: &PlatformMotion,
    body: &Body,
) {
    if !matches!(motion, PlatformMotion::Planar) || body.cg.norm() == 0.0 {
        return;
    }
    let cg = p.platform.body.as_ref().and_then(|b| b.cg.as_ref());
    cx.push(
        Diagnostic::new(format!("{path}.platform.body.cg"), "the centre of gravity of a planar platform must be its point")
            .at(cg.and_then(at))
            .help("the chains meet in one revolute joint that carries no moment; write `cg: [0, 0, 0]` (a body hanging off it belongs to a chain link)"),
    );
}

/// Rule: the actuated joints of all chains number the platform's degrees of freedom: a
/// spherical, translational or rotating planar platform needs 3, a planar one 2, a spatial one 6 (a tripod with `actuated: [l, theta1]` in every
/// leg is rejected: 6 actuators for 3 rotations).
fn check_actuated_count(
    cx: &mut Diagnostics,
    path: &str,
    p: &ParallelPartDesc,
    motion: &PlatformMotion,
    chains: &[super::Chain],
) {
    let m: usize = chains.iter().map(|c| c.actuated).sum();
    if chains.is_empty() || m == motion.dim() {
        return;
    }
    cx.push(
        Diagnostic::new(
            format!("{path}.chains"),
            format!(
                "a {} platform has {} degrees of freedom, but the chains have {m} actuated joints",
                motion.as_str(),
                motion.dim()
            ),
        )
        .at(at(&p.chains))
        .help(format!(
            "list {} actuated joints in all under the chains' `actuated:`",
            motion.dim()
        )),
    );
}

/// Rule: at the home pose every chain reaches its attachment point (its IGM succeeds): a leg
/// whose rod is shorter than the distance from its slider axis to its platform point is
/// rejected, naming the chain.
fn check_reachable_at_home(
    cx: &mut Diagnostics,
    path: &str,
    p: &ParallelPartDesc,
    model: &ParallelModel,
    origin: &[usize],
) {
    let mut data = ParallelData::new(model);
    let Err(e) = compute_igm(model, &mut data, &model.home) else {
        return;
    };
    let (chain, reason) = match &e {
        KinematicsError::ChainUnreachable { chain, .. } => (chain.clone(), e.to_string()),
        other => (String::new(), other.to_string()),
    };
    let k = model
        .chains
        .iter()
        .position(|c| c.name == chain)
        .map_or(0, |i| origin[i]);
    let location = p
        .chains
        .value
        .get(k)
        .map_or_else(|| at(&p.name), |d| at(&d.name));
    cx.push(
        Diagnostic::new(format!("{path}.chains[{k}]"), format!("at the home pose X = {:?}, {reason}", model.home))
            .at(location)
            .help("check the chain's `base`, `attach` and link lengths, or set `platform.home` to a pose every chain reaches"),
    );
}
