//! Validation of a chain's IGM: the closed forms need the structure they solve.

use super::super::build::{Dimension, at, scalar};
use super::super::{ChainIgm, Joint, JointKind, PlatformMotion};
use crate::description::{
    BranchDesc, ChainDesc, ChainIgmMethodDesc, PassiveBranchDesc, Quantity, Spanned,
};
use crate::diagnostics::{Diagnostic, Diagnostics};

/// Rules: a closed-form IGM needs the structure it solves, and its branch fields apply to it
/// (`method: planar_rr` on a P R R chain, `branch: below` with `planar_rr`, or `passive:`
/// with `numeric` are rejected); a `numeric` seed has one value per joint.
pub(super) fn igm(
    cx: &mut Diagnostics,
    path: &str,
    d: &ChainDesc,
    motion: &PlatformMotion,
    joints: &[Joint],
) -> ChainIgm {
    let Some(igm) = &d.igm else {
        return ChainIgm::Numeric {
            seed: vec![0.0; joints.len()],
        };
    };
    let ipath = format!("{path}.igm");
    let branch = igm.branch.as_ref().map(|b| b.value);
    let reject = |cx: &mut Diagnostics, field: &str, loc, what: &str| {
        cx.push(Diagnostic::new(format!("{ipath}.{field}"), what.to_string()).at(loc));
    };
    if let (Some(s), false) = (&igm.seed, igm.method.value == ChainIgmMethodDesc::Numeric) {
        reject(
            cx,
            "seed",
            at(s),
            "`seed` only applies to `method: numeric`",
        );
    }
    if let (Some(p), false) = (
        &igm.passive,
        matches!(
            igm.method.value,
            ChainIgmMethodDesc::PrismaticDistance | ChainIgmMethodDesc::RevoluteDistance
        ),
    ) {
        reject(
            cx,
            "passive",
            at(p),
            "`passive` only applies to `method: prismatic_distance` and `revolute_distance`",
        );
    }
    let passive_positive = igm
        .passive
        .as_ref()
        .is_none_or(|p| p.value == PassiveBranchDesc::Positive);
    let bad_branch = |cx: &mut Diagnostics, valid: &str| {
        if let Some(b) = &igm.branch {
            reject(
                cx,
                "branch",
                at(b),
                &format!("this method's branches are {valid}"),
            );
        }
    };
    match igm.method.value {
        ChainIgmMethodDesc::PrismaticDistance => {
            if let Some(why) = prismatic_distance_mismatch(motion, joints) {
                reject(
                    cx,
                    "method",
                    at(&igm.method),
                    &format!("the closed form `prismatic_distance` does not apply: {why}"),
                );
            }
            if matches!(branch, Some(BranchDesc::Positive | BranchDesc::Negative)) {
                bad_branch(cx, "`below` and `above`");
            }
            ChainIgm::PrismaticDistance {
                slider_below: branch != Some(BranchDesc::Above),
                passive_positive,
            }
        }
        ChainIgmMethodDesc::RevoluteDistance => {
            if let Some(why) = revolute_distance_mismatch(motion, joints) {
                reject(
                    cx,
                    "method",
                    at(&igm.method),
                    &format!("the closed form `revolute_distance` does not apply: {why}"),
                );
            }
            if matches!(branch, Some(BranchDesc::Below | BranchDesc::Above)) {
                bad_branch(cx, "`positive` and `negative`");
            }
            ChainIgm::RevoluteDistance {
                knee_positive: branch != Some(BranchDesc::Negative),
                passive_positive,
            }
        }
        ChainIgmMethodDesc::PlanarRr => {
            if let Some(why) = planar_rr_mismatch(motion, joints) {
                reject(
                    cx,
                    "method",
                    at(&igm.method),
                    &format!("the closed form `planar_rr` does not apply: {why}"),
                );
            }
            if matches!(branch, Some(BranchDesc::Below | BranchDesc::Above)) {
                bad_branch(cx, "`positive` and `negative`");
            }
            ChainIgm::PlanarRr {
                elbow_positive: branch != Some(BranchDesc::Negative),
            }
        }
        ChainIgmMethodDesc::Numeric => {
            bad_branch(cx, "set by `seed`");
            ChainIgm::Numeric {
                seed: seed(cx, &ipath, igm.seed.as_ref(), joints),
            }
        }
    }
}

fn seed(
    cx: &mut Diagnostics,
    path: &str,
    s: Option<&Spanned<Vec<Spanned<Quantity>>>>,
    joints: &[Joint],
) -> Vec<f64> {
    let Some(s) = s else {
        return vec![0.0; joints.len()];
    };
    if s.value.len() != joints.len() {
        cx.push(
            Diagnostic::new(
                format!("{path}.seed"),
                format!(
                    "the seed has {} values for {} joints",
                    s.value.len(),
                    joints.len()
                ),
            )
            .at(at(s)),
        );
        return vec![0.0; joints.len()];
    }
    s.value
        .iter()
        .zip(joints)
        .enumerate()
        .map(|(k, (v, j))| {
            let dim = if j.kind == JointKind::Revolute {
                Dimension::Angle
            } else {
                Dimension::Length
            };
            scalar(cx, &format!("{path}.seed[{k}]"), Some(v), dim)
        })
        .collect()
}

/// Why the P U S closed form (eq. 11) does not fit, if it does not.
fn prismatic_distance_mismatch(motion: &PlatformMotion, joints: &[Joint]) -> Option<&'static str> {
    let kinds: Vec<JointKind> = joints.iter().map(|j| j.kind).collect();
    if motion.closure_dim() != 3 {
        Some("it closes on a spherical joint, the platform is planar")
    } else if kinds
        != [
            JointKind::Prismatic,
            JointKind::Revolute,
            JointKind::Revolute,
        ]
    {
        Some("it needs joints prismatic, revolute, revolute")
    } else if joints[1].dh.a != 0.0
        || joints[1].dh.d != 0.0
        || joints[1].sin_cos_alpha.0.abs() != 1.0
    {
        Some("joint 2 needs `a: 0`, `d: 0` and `alpha: ±90deg` (a universal joint at the slider)")
    } else if joints[2].dh.d != 0.0 || joints[2].dh.a == 0.0 {
        Some("joint 3 needs `d: 0` and the rod length as `a`")
    } else {
        None
    }
}

/// Why the R U S closed form (the Delta arm) does not fit, if it does not.
fn revolute_distance_mismatch(motion: &PlatformMotion, joints: &[Joint]) -> Option<&'static str> {
    let kinds: Vec<JointKind> = joints.iter().map(|j| j.kind).collect();
    if motion.closure_dim() != 3 {
        Some("it closes on a spherical joint, the platform is planar")
    } else if kinds != [JointKind::Revolute; 3] {
        Some("it needs three revolute joints")
    } else if joints[0].dh.a == 0.0 {
        Some("joint 1 needs the upper arm's length as `a`")
    } else if joints[1].dh.a != 0.0
        || joints[1].dh.d != 0.0
        || joints[1].sin_cos_alpha.0.abs() != 1.0
    {
        Some("joint 2 needs `a: 0`, `d: 0` and `alpha: ±90deg` (a universal joint at the elbow)")
    } else if joints[2].dh.d != 0.0 || joints[2].dh.a == 0.0 {
        Some("joint 3 needs `d: 0` and the rod length as `a`")
    } else {
        None
    }
}

/// Why the planar two-link closed form does not fit, if it does not.
fn planar_rr_mismatch(motion: &PlatformMotion, joints: &[Joint]) -> Option<&'static str> {
    if !matches!(
        motion,
        PlatformMotion::Planar | PlatformMotion::PlanarRotating
    ) {
        Some("it solves planar chains, the platform is not planar")
    } else if joints.len() != 2 || joints.iter().any(|j| j.kind != JointKind::Revolute) {
        Some("it needs two revolute joints")
    } else if joints.iter().any(|j| j.sin_cos_alpha != (0.0, 1.0)) {
        Some("it needs `alpha: 0` on both joints")
    } else if joints.iter().any(|j| j.dh.a == 0.0) {
        Some("it needs both link lengths `a` non-zero")
    } else {
        None
    }
}
