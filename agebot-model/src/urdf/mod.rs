//! URDF export, so that a robot described for agebot can be looked at (and cross-checked) in
//! the tools that read URDF: RViz, Pinocchio, the `k` crate, MuJoCo's importer.
//!
//! - A serial part becomes a chain of links `<part>_F0 .. <part>_Fn`, the DH frames (below a
//!   root link `<part>_base` when the part has a `base:` frame), each with
//!   its body's inertial data (mass, centre of gravity, inertia about it in the link's axes, as
//!   in the YAML; a link with no mass but an inertia keeps its inertia, with mass 0 and a
//!   comment). A standard DH row `Rz(theta) Tz(d) Tx(a) Rx(alpha)` becomes the joint's
//!   motion (the joint `<part>_<joint>`: `Rz(q)` or `Tz(q)`, about z of the previous frame)
//!   followed by a fixed joint `<part>_<joint>_dh` holding the constant rest of the row (rotations commute with translations
//!   along the same axis, so the variable can come first); the massless link between them is
//!   `<part>_<joint>_moved`. The payload is the link `<part>_payload`, fixed to the flange; a
//!   `tool:` frame is the massless link `<part>_tool`, fixed to the flange at the tool transform.
//! - A parallel part's closed loops cannot be written in URDF, which describes trees. Its
//!   spanning tree is exported: every chain as a serial chain from the part's base `<part>_base`,
//!   its first joint placed at the chain's base pose, names prefixed `<part>_<chain>_`, and the platform as its own branch moved by virtual
//!   joints that realise its generalized coordinates (spherical: three revolute joints about x,
//!   y, z through the centre, `R = Rx(alpha) Ry(beta) Rz(gamma)`; planar: two prismatic joints
//!   along x and y). The loop closures (chain flange origin = platform point D_i, a spherical
//!   joint) are listed in a comment at the top of the file, and which joints are actuated.
//!
//! agebot models have no joint limits: revolute joints are `continuous`, prismatic joints get
//! limits of ±1000 m (URDF requires some).

pub mod import;
mod xml;

use crate::math::{Frame, dh_transform};
use crate::model::{Body, JointKind, ParallelModel, PlatformMotion, SerialModel};
use nalgebra::Vector3;
use xml::Urdf;

/// The URDF of a serial part, as a complete document; `robot` names the `<robot>`.
#[must_use]
pub fn serial_part(robot: &str, model: &SerialModel) -> String {
    let mut u = Urdf::new(robot);
    // With a base frame the root is the frame the part is placed in, and the first joint sits
    // at F_0 in it; without, the root is F_0 itself.
    let root = if model.base.is_some() {
        format!("{}_base", model.name)
    } else {
        format!("{}_F0", model.name)
    };
    u.comment(&format!(
        "Serial part `{}`: {} joints, all actuated, from link `{root}`.",
        model.name,
        model.nq(),
    ));
    u.link(&root, None);
    let origin = model.base.unwrap_or_else(Frame::identity);
    chain(&mut u, &model.name, &root, &origin, model);
    u.finish()
}

/// Writes the chain's links and joints below `parent`, the first joint at `origin` in it;
/// returns the name of the flange link.
fn chain(
    u: &mut Urdf,
    prefix: &str,
    parent: &str,
    origin: &Frame<f64>,
    model: &SerialModel,
) -> String {
    let mut parent = parent.to_string();
    let mut origin = *origin;
    for (i, (joint, body)) in model.joints.iter().zip(&model.links).enumerate() {
        let moved = format!("{prefix}_{}_moved", joint.name);
        let frame = format!("{prefix}_F{}", i + 1);
        u.link(&moved, None);
        // URDF's joint value is the description's variable (the offset is in the fixed rest
        // of the row below), so the limits carry over unchanged.
        let kind = match joint.kind {
            JointKind::Revolute if joint.limits.position.is_some() => "revolute",
            JointKind::Revolute => "continuous",
            JointKind::Prismatic => "prismatic",
        };
        u.joint_limited(
            &format!("{prefix}_{}", joint.name),
            kind,
            &parent,
            &moved,
            &origin,
            Some([0.0, 0.0, 1.0]),
            Some(&joint.limits),
        );
        // The constant rest of the row; theta holds a revolute joint's offset, d a prismatic
        // one's (see `Dh`), so one formula serves both.
        let (st, ct) = joint.sin_cos_theta;
        let (sa, ca) = joint.sin_cos_alpha;
        let fixed = dh_transform(st, ct, joint.dh.d, joint.dh.a, sa, ca);
        u.link(&frame, Some(body));
        u.joint(
            &format!("{prefix}_{}_dh", joint.name),
            "fixed",
            &moved,
            &frame,
            &fixed,
            None,
        );
        parent = frame;
        origin = Frame::identity();
    }
    // The tool frame: a massless link, so that URDF tools see the same end effector.
    if let Some(tool) = &model.tool {
        let link = format!("{prefix}_tool");
        u.link(&link, None);
        u.joint(
            &format!("{prefix}_tool_mount"),
            "fixed",
            &parent,
            &link,
            tool,
            None,
        );
    }
    if !model.payload.is_massless() {
        let payload = format!("{prefix}_payload");
        u.link(&payload, Some(&model.payload));
        u.joint(
            &format!("{prefix}_payload_mount"),
            "fixed",
            &parent,
            &payload,
            &Frame::identity(),
            None,
        );
    }
    parent
}

/// The URDF of a parallel part's spanning tree, as a complete document (see the module doc).
#[must_use]
pub fn parallel_part(robot: &str, model: &ParallelModel) -> String {
    let mut u = Urdf::new(robot);
    let base = format!("{}_base", model.name);
    let mut closures = Vec::new();
    u.link(&base, None);
    for chain_model in &model.chains {
        let prefix = format!("{}_{}", model.name, chain_model.name);
        let flange = chain(
            &mut u,
            &prefix,
            &base,
            &chain_model.base,
            &chain_model.serial,
        );
        let actuated: Vec<_> = chain_model.serial.joints[..chain_model.actuated]
            .iter()
            .map(|j| format!("{prefix}_{}", j.name))
            .collect();
        // The joint at the platform: spherical, or in the planar cases a revolute about z.
        let closing = match model.motion {
            PlatformMotion::Planar | PlatformMotion::PlanarRotating => {
                "a revolute joint about z, the in-plane position"
            }
            _ => "a spherical joint",
        };
        closures.push(format!(
            "loop closure: the origin of link `{flange}` coincides with the platform point \
             {} of link `{}_platform` ({closing}); actuated: {}",
            vector(&chain_model.attach),
            model.name,
            actuated.join(", ")
        ));
    }
    let platform = format!("{}_platform", model.name);
    match &model.motion {
        PlatformMotion::Spherical { centre } => {
            let centre_frame = Frame {
                rot: nalgebra::Matrix3::identity(),
                pos: *centre,
            };
            let names = ["alpha", "beta", "gamma"];
            let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
            let mut parent = base.clone();
            for (k, (name, axis)) in names.iter().zip(axes).enumerate() {
                let child = if k == 2 {
                    platform.clone()
                } else {
                    format!("{}_{name}_moved", model.name)
                };
                let origin = if k == 0 {
                    centre_frame
                } else {
                    Frame::identity()
                };
                u.link(&child, (k == 2).then_some(&model.platform));
                u.joint(
                    &format!("{}_{name}", model.name),
                    "continuous",
                    &parent,
                    &child,
                    &origin,
                    Some(axis),
                );
                parent = child;
            }
            closures.insert(0, format!(
                "platform: virtual joints {0}_alpha, {0}_beta, {0}_gamma about x, y, z through the centre {1}: R = Rx(alpha) Ry(beta) Rz(gamma), the part's X",
                model.name,
                vector(centre)
            ));
        }
        PlatformMotion::Planar => {
            let joints = [("x", "prismatic", 0), ("y", "prismatic", 1)];
            virtual_joints(&mut u, model, &base, Some(&platform), &joints);
            closures.insert(0, format!(
                "platform: virtual prismatic joints {0}_x, {0}_y: the platform point (x, y, 0), the part's X",
                model.name
            ));
        }
        PlatformMotion::PlanarRotating => {
            // Virtual slides along x, y of F_b, then a turn about z, in the order of X.
            let joints = [
                ("x", "prismatic", 0),
                ("y", "prismatic", 1),
                ("phi", "continuous", 2),
            ];
            virtual_joints(&mut u, model, &base, Some(&platform), &joints);
            closures.insert(0, format!(
                "platform: virtual prismatic joints {0}_x, {0}_y along x, y and {0}_phi about z: O_e = (x, y, 0), R = Rz(phi), the part's X",
                model.name
            ));
        }
        PlatformMotion::Spatial => {
            // Six virtual joints in the order of X: slides along x, y, z of F_b, then turns
            // about x, y, z (R = Rx(alpha) Ry(beta) Rz(gamma)); the last child is the platform.
            let joints = [
                ("x", "prismatic", 0),
                ("y", "prismatic", 1),
                ("z", "prismatic", 2),
                ("alpha", "continuous", 0),
                ("beta", "continuous", 1),
                ("gamma", "continuous", 2),
            ];
            virtual_joints(&mut u, model, &base, Some(&platform), &joints);
            closures.insert(0, format!(
                "platform: virtual joints {0}_x, {0}_y, {0}_z along and {0}_alpha, {0}_beta, {0}_gamma about x, y, z: O_e = (x, y, z), R = Rx(alpha) Ry(beta) Rz(gamma), the part's X",
                model.name
            ));
        }
        PlatformMotion::Translational { rotation } => {
            // Three virtual slides along x, y, z of F_b in the order of X, then the constant
            // orientation as a fixed joint (the parallelograms hold it).
            let joints = [
                ("x", "prismatic", 0),
                ("y", "prismatic", 1),
                ("z", "prismatic", 2),
            ];
            let parent = virtual_joints(&mut u, model, &base, None, &joints);
            u.link(&platform, Some(&model.platform));
            u.joint(
                &format!("{}_orientation", model.name),
                "fixed",
                &parent,
                &platform,
                &Frame {
                    rot: *rotation,
                    pos: Vector3::zeros(),
                },
                None,
            );
            closures.insert(0, format!(
                "platform: virtual prismatic joints {0}_x, {0}_y, {0}_z along x, y, z: O_e = (x, y, z), the part's X; the orientation is constant (fixed joint {0}_orientation: the parallelograms hold it)",
                model.name
            ));
        }
    }
    u.comment_first(&format!(
        "Parallel part `{}`: the spanning tree of its closed loops (URDF describes trees).\n{}",
        model.name,
        closures.join("\n")
    ));
    u.finish()
}

fn vector(v: &Vector3<f64>) -> String {
    format!("({}, {}, {})", v.x, v.y, v.z)
}

/// `(xyz, rpy)` of a frame, URDF's fixed-axis roll-pitch-yaw: `R = Rz(yaw) Ry(pitch) Rx(roll)`.
/// The angles come from [`crate::runtime::rotation_to_rpy`], which reproduces the rotation to
/// rounding at pitch ±90° too (nalgebra's `euler_angles` loses about 1e-8 there).
fn origin(frame: &Frame<f64>) -> ([f64; 3], [f64; 3]) {
    let rpy = crate::runtime::rotation_to_rpy(&frame.rot);
    ([frame.pos.x, frame.pos.y, frame.pos.z], rpy)
}

/// Mass properties as URDF writes them: the centre of gravity as the inertial origin, the
/// inertia about it in the link's axes.
fn inertial(body: &Body) -> (f64, [f64; 3], [f64; 6]) {
    let i = &body.inertia;
    (
        body.mass,
        [body.cg.x, body.cg.y, body.cg.z],
        [
            i[(0, 0)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 1)],
            i[(1, 2)],
            i[(2, 2)],
        ],
    )
}

/// The virtual joints that give a platform its coordinates X in URDF: `(name, type, axis)`
/// in the order of X, each about or along an axis of F_b (0, 1, 2: x, y, z), from `base`; each
/// child is a massless `<part>_<name>_moved` link but the last, which is `platform` (with the
/// platform's body) when given. Returns the last child.
fn virtual_joints(
    u: &mut Urdf,
    model: &ParallelModel,
    base: &str,
    platform: Option<&str>,
    joints: &[(&str, &str, usize)],
) -> String {
    let mut parent = base.to_string();
    for (k, &(name, kind, axis_index)) in joints.iter().enumerate() {
        let last = k + 1 == joints.len();
        let (child, body) = match platform {
            Some(p) if last => (p.to_string(), Some(&model.platform)),
            _ => (format!("{}_{name}_moved", model.name), None),
        };
        let mut axis = [0.0; 3];
        axis[axis_index] = 1.0;
        u.link(&child, body);
        u.joint(
            &format!("{}_{name}", model.name),
            kind,
            &parent,
            &child,
            &Frame::identity(),
            Some(axis),
        );
        parent = child;
    }
    parent
}

#[cfg(test)]
mod tests {
    use super::origin;
    use crate::math::Frame;
    use crate::runtime::rpy_to_rotation;
    use nalgebra::{Rotation3, Vector3};

    /// An exported origin's `rpy` gives back the frame's rotation to rounding, at and next to
    /// pitch ±90° (the chart's singularity) as elsewhere.
    #[test]
    fn origins_keep_their_rotation_next_to_pitch_ninety_degrees() {
        let mut checked = 0;
        for pitch in [
            std::f64::consts::FRAC_PI_2,
            -std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2 - 1e-9,
            -std::f64::consts::FRAC_PI_2 + 3e-8,
            0.3,
        ] {
            for (roll, yaw) in [(0.4, -1.1), (-2.9, 0.2), (0.0, 3.0)] {
                let rot = *Rotation3::from_euler_angles(roll, pitch, yaw).matrix();
                let (_, rpy) = origin(&Frame {
                    rot,
                    pos: Vector3::zeros(),
                });
                let error = (rpy_to_rotation(rpy) - rot).abs().max();
                assert!(
                    error < 1e-15,
                    "pitch {pitch}: the rotation is {error:e} off"
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 15);
    }
}
