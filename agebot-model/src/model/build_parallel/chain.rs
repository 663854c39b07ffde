//! Validation of one chain description, and its expansion into copies (`repeat`).

use super::super::build::urdf_joint;
use super::super::build::{Dimension, at, body, check_unique_names, joint, scalar, vector3};
use super::super::build_convention::{axis_joint, chain_to_dh, check_fields};
use super::super::lowering::AxisJoint;
use super::super::{
    Body, Chain, IgmMethod, Joint, JointKind, PlatformMotion, SerialModel, TaskAxis, TaskCoordinate,
};
use super::chain_igm::igm;
use crate::description::{ChainDesc, JointConvention, RepeatFramesDesc, Spanned};
use crate::diagnostics::{Diagnostic, Diagnostics};
use crate::math::Frame;
use crate::math::euler_xyz;
use crate::suggest::did_you_mean;
use nalgebra::{Matrix3, Rotation3, Vector3};
use std::f64::consts::TAU;

/// The largest `repeat.count` accepted.
const MAX_COPIES: u32 = 64;

/// Checks a chain description and returns its copies (one without `repeat`); empty when the
/// description has problems (they are in `cx`).
pub(super) fn chains(
    cx: &mut Diagnostics,
    path: &str,
    d: &ChainDesc,
    motion: &PlatformMotion,
    gravity: Option<&Vector3<f64>>,
) -> Vec<Chain> {
    let before = cx.len();
    let base = vector3(cx, &format!("{path}.base"), &d.base, "a base point (m)");
    let attach = vector3(
        cx,
        &format!("{path}.attach"),
        &d.attach,
        "an attachment point (m)",
    );
    let rotation = rotation(cx, &format!("{path}.rotation"), d.rotation.as_ref());
    let twist = scalar(
        cx,
        &format!("{path}.twist"),
        d.twist.as_ref(),
        Dimension::Angle,
    );
    let convention = d
        .convention
        .as_ref()
        .map_or(JointConvention::Dh, |c| c.value);
    let (joints, links, axes) = joints(cx, path, d, convention);
    let end = d
        .end
        .as_ref()
        .and_then(|e| vector3(cx, &format!("{path}.end"), e, "a chain's end point (m)"));
    let actuated = actuated(cx, path, d, &joints);
    check_passive_limits(cx, path, d, actuated);
    check_closure_size(cx, path, d, motion, &joints);
    // Lowered first, so that the structural rules below judge the DH chain the algorithms
    // will solve; URDF-style joints with a bad `origin` or `axis` have none.
    let lowered = (convention != JointConvention::Urdf || axes.len() == joints.len())
        .then(|| chain_to_dh(convention, joints, links, &axes, end));
    let Some(lowered) = lowered else {
        return Vec::new();
    };
    let first_axes = rotation * lowered.base.rot;
    check_planar(
        cx,
        path,
        d,
        motion,
        &lowered.joints,
        &first_axes,
        attach.as_ref(),
    );
    let igm = igm(cx, path, d, motion, &lowered.joints);
    let copies = copies(cx, path, d);
    let (Some(base), Some(attach), Some(gravity)) = (base, attach, gravity) else {
        return Vec::new();
    };
    if cx.len() > before {
        return Vec::new();
    }
    let frames_turn = d
        .repeat
        .as_ref()
        .is_some_and(|r| r.frames.value == RepeatFramesDesc::Rotated);
    (0..copies)
        .map(|i| {
            let turn = Rotation3::from_axis_angle(
                &Vector3::z_axis(),
                TAU * f64::from(i) / f64::from(copies),
            );
            let twisted = Rotation3::from_axis_angle(&Vector3::z_axis(), twist);
            let rot = if frames_turn {
                turn.matrix() * rotation
            } else {
                rotation
            };
            let name = if d.repeat.is_some() {
                format!("{}{}", d.name.value, i + 1)
            } else {
                d.name.value.clone()
            };
            // F_0 of the DH chain, in F_b: the chain's base frame, then the lowering's.
            let base = Frame {
                rot,
                pos: turn * base,
            }
            .compose(&lowered.base);
            let serial = SerialModel {
                name: name.clone(),
                base: None,
                link_frames: lowered.link_frames.clone(),
                joints: lowered.joints.clone(),
                links: lowered.links.clone(),
                payload: Body::massless(),
                gravity: base.rot.transpose() * gravity,
                task: closure_task(motion),
                igm: IgmMethod::Numeric,
                tool: None,
            };
            Chain {
                name,
                serial,
                base,
                attach: turn * (twisted * attach),
                actuated,
                igm: igm.clone(),
            }
        })
        .collect()
}

/// The chain's task: the closure components of its flange origin.
fn closure_task(motion: &PlatformMotion) -> Vec<TaskCoordinate> {
    [TaskAxis::X, TaskAxis::Y, TaskAxis::Z][..motion.closure_dim()]
        .iter()
        .map(|&axis| TaskCoordinate {
            axis,
            name: axis.as_str().into(),
            zero: 0.0,
        })
        .collect()
}

/// Rule: `rotation` is three angles, XYZ Euler (`rotation: [90deg, 0]` is rejected).
pub(super) fn rotation(
    cx: &mut Diagnostics,
    path: &str,
    r: Option<&Spanned<Vec<Spanned<crate::description::Quantity>>>>,
) -> Matrix3<f64> {
    let Some(r) = r else {
        return Matrix3::identity();
    };
    if r.value.len() != 3 {
        cx.push(
            Diagnostic::new(path, format!("a rotation is 3 angles (XYZ Euler), found {}", r.value.len()))
                .at(at(r))
                .help("write `rotation: [rx, ry, rz]` for R = Rx(rx) Ry(ry) Rz(rz), e.g. `[-90deg, 0, 0]`"),
        );
        return Matrix3::identity();
    }
    let angles: Vec<f64> = r
        .value
        .iter()
        .enumerate()
        .map(|(k, a)| scalar(cx, &format!("{path}[{k}]"), Some(a), Dimension::Angle))
        .collect();
    euler_xyz(&angles)
}

/// Rules: a chain has joints with unique names (`joints: []` is rejected); each row is checked
/// as in serial parts.
fn joints(
    cx: &mut Diagnostics,
    path: &str,
    d: &ChainDesc,
    convention: JointConvention,
) -> (Vec<Joint>, Vec<Body>, Vec<AxisJoint>) {
    if d.joints.value.is_empty() {
        cx.push(
            Diagnostic::new(format!("{path}.joints"), "the chain has no joints").at(at(&d.joints)),
        );
    }
    check_unique_names(
        cx,
        d.joints
            .value
            .iter()
            .enumerate()
            .map(|(j, jd)| (format!("{path}.joints[{j}].name"), &jd.name)),
        "joint",
    );
    let mut joints = Vec::new();
    let mut links = Vec::new();
    let mut axes = Vec::new();
    for (j, jd) in d.joints.value.iter().enumerate() {
        let jpath = format!("{path}.joints[{j}]");
        let link = jd
            .link
            .as_ref()
            .map_or_else(Body::massless, |b| body(cx, &format!("{jpath}.link"), b));
        check_fields(cx, &jpath, jd, convention);
        if convention == JointConvention::Urdf {
            joints.push(urdf_joint(cx, &jpath, jd));
            axes.extend(axis_joint(cx, &jpath, jd));
        } else {
            joints.push(joint(cx, &jpath, jd));
        }
        links.push(link);
    }
    (joints, links, axes)
}

/// Rules: `actuated` names joints of the chain, once each, and they come first
/// (`actuated: [theta1]` with `joints: [l, theta1, theta2]` is rejected: a chain is solved
/// from its actuated joints outwards). Returns how many.
fn actuated(cx: &mut Diagnostics, path: &str, d: &ChainDesc, joints: &[Joint]) -> usize {
    let apath = format!("{path}.actuated");
    let mut indices = Vec::new();
    for (k, name) in d.actuated.value.iter().enumerate() {
        let Some(j) = joints.iter().position(|j| j.name == name.value) else {
            let mut diag = Diagnostic::new(
                format!("{apath}[{k}]"),
                format!("`{}` is not a joint of this chain", name.value),
            )
            .at(at(name));
            if let Some(best) = did_you_mean(&name.value, joints.iter().map(|j| j.name.as_str())) {
                diag = diag.help(format!("did you mean `{best}`?"));
            }
            cx.push(diag);
            continue;
        };
        if indices.contains(&j) {
            cx.push(
                Diagnostic::new(
                    format!("{apath}[{k}]"),
                    format!("joint `{}` is listed twice", name.value),
                )
                .at(at(name)),
            );
            continue;
        }
        indices.push(j);
    }
    let n = indices.len();
    if let Some((k, &j)) = indices.iter().enumerate().find(|(_, j)| **j >= n) {
        let first_passive = (0..n).find(|i| !indices.contains(i)).unwrap_or(0);
        cx.push(
            Diagnostic::new(
                format!("{apath}[{k}]"),
                format!("actuated joint `{}` comes after the passive joint `{}`", joints[j].name, joints[first_passive].name),
            )
            .at(at(&d.actuated.value[k]))
            .help("the actuated joints are the first rows of `joints:`; reorder the DH rows or the list"),
        );
    }
    n
}

/// Rule: limits are for actuated joints (`limits:` on a passive joint is rejected): the
/// actuators' strokes, rates and forces are what `eval`, `simulate` and `compare` check, and a
/// passive joint's range that is read and then ignored would look checked.
fn check_passive_limits(cx: &mut Diagnostics, path: &str, d: &ChainDesc, actuated: usize) {
    for (j, jd) in d.joints.value.iter().enumerate().skip(actuated) {
        let Some(limits) = &jd.limits else { continue };
        let located = limits
            .position
            .as_ref()
            .map(at)
            .or_else(|| limits.velocity.as_ref().map(at))
            .or_else(|| limits.acceleration.as_ref().map(at))
            .or_else(|| limits.effort.as_ref().map(at))
            .flatten()
            .or_else(|| at(&jd.name));
        cx.push(
            Diagnostic::new(
                format!("{path}.joints[{j}].limits"),
                format!("joint `{}` is passive: only a chain's actuated joints take limits", jd.name.value),
            )
            .at(located)
            .help("move `limits:` to the chain's actuated joint (its stroke, rate and force), or remove it"),
        );
    }
}

/// Rule: a chain has exactly as many joints as the closure fixes coordinates of its flange
/// origin: 3 for a spherical platform (the chain ends in a spherical joint at D_i), 2 for a
/// planar one. `joints: [l, theta1]` under a spherical platform is rejected.
fn check_closure_size(
    cx: &mut Diagnostics,
    path: &str,
    d: &ChainDesc,
    motion: &PlatformMotion,
    joints: &[Joint],
) {
    let c = motion.closure_dim();
    if joints.is_empty() || joints.len() == c {
        return;
    }
    cx.push(
        Diagnostic::new(
            format!("{path}.joints"),
            format!("a chain of a {} platform has {c} joints (its flange origin matches {c} coordinates of its attachment point), found {}", motion.as_str(), joints.len()),
        )
        .at(at(&d.joints))
        .help("model the joint at the platform as the chain's end: a spherical joint closes 3 coordinates, a planar revolute joint 2"),
    );
}

/// Rules for planar platforms (point or rotating): the chain's joints are revolute with axes
/// along z_b (`alpha` 0 or 180°, a base `rotation` about z only), and the chains of a point
/// platform meet in its point (`attach: [0, 0, 0]`); `type: prismatic` or `alpha: 90deg` is
/// rejected. A rotating platform's points D_i may sit at any height: the revolute joint there
/// is along z, so only its in-plane position closes the loop.
fn check_planar(
    cx: &mut Diagnostics,
    path: &str,
    d: &ChainDesc,
    motion: &PlatformMotion,
    joints: &[Joint],
    rotation: &Matrix3<f64>,
    attach: Option<&Vector3<f64>>,
) {
    if !matches!(
        motion,
        PlatformMotion::Planar | PlatformMotion::PlanarRotating
    ) {
        return;
    }
    for (j, (joint, jd)) in joints.iter().zip(&d.joints.value).enumerate() {
        if joint.kind != JointKind::Revolute || joint.sin_cos_alpha.0 != 0.0 {
            cx.push(
                Diagnostic::new(format!("{path}.joints[{j}]"), format!("joint `{}` leaves the plane of a planar platform", joint.name))
                    .at(at(&jd.name))
                    .help("a planar chain has revolute joints with axes along z of the base frame (`alpha: 0` or `180deg`)"),
            );
        }
    }
    if (rotation[(2, 2)] - 1.0).abs() > 1e-12
        && let Some(r) = &d.rotation
    {
        cx.push(
            Diagnostic::new(
                format!("{path}.rotation"),
                "the base frame of a planar chain must keep z along z_b",
            )
            .at(at(r))
            .help("rotate the chain's base frame about z only: `rotation: [0, 0, angle]`"),
        );
    }
    // A rotating platform's chains meet it at distinct points D_i: only the point platform
    // has them all at its origin.
    if matches!(motion, PlatformMotion::Planar) && attach.is_some_and(|a| a.norm() != 0.0) {
        cx.push(
            Diagnostic::new(
                format!("{path}.attach"),
                "the chains of a planar platform meet in its point",
            )
            .at(at(&d.attach))
            .help("write `attach: [0, 0, 0]`: the platform point is X = [x, y]"),
        );
    }
}

/// Rules: `repeat.count` is between 1 and 64 (`count: 0` is rejected). Returns the copies.
fn copies(cx: &mut Diagnostics, path: &str, d: &ChainDesc) -> u32 {
    let Some(r) = &d.repeat else { return 1 };
    if r.count.value == 0 || r.count.value > MAX_COPIES {
        cx.push(
            Diagnostic::new(
                format!("{path}.repeat.count"),
                format!(
                    "`count: {}` is not between 1 and {MAX_COPIES}",
                    r.count.value
                ),
            )
            .at(at(&r.count)),
        );
        return 1;
    }
    r.count.value
}
