//! Validation of a serial part's joint convention (`convention:`), its URDF-style joints
//! (`origin`, `axis`) and its `base:`, and their lowering to the standard DH model.

use super::build::{at, vector3};
use super::lowering::{self, AxisJoint};
use super::{Body, Dh, Joint};
use crate::description::{FrameDesc, JointConvention, JointDesc, Spanned};
use crate::diagnostics::{Diagnostic, Diagnostics};
use crate::math::Frame;
use nalgebra::Vector3;

/// The name of a convention as written in YAML.
fn name(c: JointConvention) -> &'static str {
    match c {
        JointConvention::Dh => "dh",
        JointConvention::ModifiedDh => "modified_dh",
        JointConvention::Urdf => "urdf",
    }
}

/// Rule: a joint writes only its convention's fields: DH rows (`dh`, `modified_dh`) have
/// `theta`, `d`, `a`, `alpha`, `offset` and no `origin` or `axis`; URDF-style joints the
/// reverse (`convention: urdf` with `a: 0.4` is rejected, and so is `axis:` in a DH part or
/// chain).
pub(super) fn check_fields(
    cx: &mut Diagnostics,
    path: &str,
    j: &JointDesc,
    convention: JointConvention,
) {
    let urdf = convention == JointConvention::Urdf;
    let mut wrong = Vec::new();
    if urdf {
        let dh_fields = [
            ("theta", &j.theta),
            ("d", &j.d),
            ("a", &j.a),
            ("alpha", &j.alpha),
            ("offset", &j.offset),
        ];
        for (field, value) in dh_fields {
            if let Some(v) = value {
                wrong.push((field, at(v)));
            }
        }
    } else {
        if j.origin.is_some() {
            wrong.push(("origin", at(&j.name)));
        }
        if let Some(axis) = &j.axis {
            wrong.push(("axis", at(axis)));
        }
    }
    for (field, location) in wrong {
        let (message, help) = if urdf {
            (
                format!(
                    "`{field}` is a DH field; these joints are URDF-style (`convention: urdf`)"
                ),
                "a URDF-style joint is `origin: {xyz, rpy}` then `axis: [x, y, z]`; or write the joints in DH (drop `convention: urdf`)",
            )
        } else {
            (
                format!(
                    "`{field}` is a URDF-style joint field; these joints are DH rows (`convention: {}`)",
                    name(convention)
                ),
                "set `convention: urdf` on the part (or the chain) to write its joints as `origin` and `axis`",
            )
        };
        cx.push(
            Diagnostic::new(format!("{path}.{field}"), message)
                .at(location.or_else(|| at(&j.name)))
                .help(help),
        );
    }
}

/// Rule: a URDF-style joint's `axis` is 3 finite numbers of unit length, within 1e-6 (URDF
/// readers differ in whether they normalise it; `axis: [0, 0, 2]` and `axis: [0, 0, 0]` are
/// rejected), and its `origin` a transform (`xyz`, `rpy`).
pub(super) fn axis_joint(cx: &mut Diagnostics, path: &str, j: &JointDesc) -> Option<AxisJoint> {
    let origin = j.origin.as_ref().map_or(Some(Frame::identity()), |o| {
        frame(cx, &format!("{path}.origin"), o, "a joint origin's")
    });
    let axis = match &j.axis {
        None => Some(Vector3::x()),
        Some(a) => unit_axis(cx, &format!("{path}.axis"), a),
    };
    Some(AxisJoint {
        origin: origin?,
        axis: axis?,
    })
}

fn unit_axis(cx: &mut Diagnostics, path: &str, a: &Spanned<Vec<f64>>) -> Option<Vector3<f64>> {
    let v = vector3(cx, path, a, "a joint axis")?;
    let norm = v.norm();
    if (norm - 1.0).abs() > 1e-6 {
        let message = if norm == 0.0 {
            "the joint axis is zero".to_string()
        } else {
            format!("the joint axis has length {norm}, not 1")
        };
        cx.push(
            Diagnostic::new(path, message)
                .at(at(a))
                .help("give the axis as a unit vector in the joint frame, e.g. `axis: [0, 0, 1]`"),
        );
        return None;
    }
    Some(v / norm)
}

/// Rule: a transform is `xyz` (3 finite numbers, m) and `rpy` (3 angles), either optional
/// (`origin: {xyz: [0, 0]}` is rejected).
/// `whose` names the frame in messages (`a tool's`).
pub(super) fn frame(
    cx: &mut Diagnostics,
    path: &str,
    t: &FrameDesc,
    whose: &str,
) -> Option<Frame<f64>> {
    let pos = t.xyz.as_ref().map_or(Some(Vector3::zeros()), |v| {
        vector3(cx, &format!("{path}.xyz"), v, &format!("{whose} `xyz` (m)"))
    });
    let rot = t
        .rpy
        .as_ref()
        .map_or(Some(nalgebra::Rotation3::identity()), |r| {
            super::build_composition::rpy(cx, &format!("{path}.rpy"), r)
        });
    Some(Frame {
        rot: rot?.into_inner(),
        pos: pos?,
    })
}

/// A serial part's chain in standard DH, with its constant transforms.
pub(super) struct DhChain {
    pub joints: Vec<Joint>,
    pub links: Vec<Body>,
    pub payload: Body,
    pub base: Option<Frame<f64>>,
    pub tool: Option<Frame<f64>>,
    pub link_frames: Vec<Frame<f64>>,
}

/// The part's chain in standard DH: DH rows pass through; modified DH rows and URDF-style
/// joints (`axes`, one per joint) are lowered (model/lowering.rs), their bodies moved into the
/// DH frames, the flange's offset folded into the tool and the first DH frame into the base.
pub(super) fn to_dh(
    convention: JointConvention,
    mut joints: Vec<Joint>,
    links: Vec<Body>,
    payload: Body,
    axes: &[AxisJoint],
    base: Option<Frame<f64>>,
    tool: Option<Frame<f64>>,
) -> DhChain {
    let axes: Vec<AxisJoint> = match convention {
        JointConvention::Dh => {
            return DhChain {
                joints,
                links,
                payload,
                base,
                tool,
                link_frames: Vec::new(),
            };
        }
        JointConvention::ModifiedDh => joints
            .iter()
            .map(|j| lowering::modified_dh(&j.dh))
            .collect(),
        JointConvention::Urdf => axes.to_vec(),
    };
    let lowered = lowering::lower(&axes);
    for (joint, row) in joints.iter_mut().zip(&lowered.rows) {
        let limits = joint.limits;
        *joint = Joint::new(joint.name.clone(), joint.kind, *row);
        joint.limits = limits;
    }
    let links = links
        .iter()
        .zip(&lowered.link_frames)
        .map(|(b, f)| body_in(b, f))
        .collect();
    let flange = *lowered.link_frames.last().expect("a part has joints");
    let payload = body_in(&payload, &flange);
    let tool = match tool {
        Some(t) => Some(flange.compose(&t)),
        None => Some(flange),
    }
    .filter(|t| !lowering::is_identity(t));
    let base = match base {
        Some(b) => b.compose(&lowered.base),
        None => lowered.base,
    };
    let link_frames = if lowered.link_frames.iter().all(lowering::is_identity) {
        Vec::new()
    } else {
        lowered.link_frames
    };
    DhChain {
        joints,
        links,
        payload,
        base: (!lowering::is_identity(&base)).then_some(base),
        tool,
        link_frames,
    }
}

/// A parallel part's chain in standard DH, ending at its end point D_i.
pub(super) struct DhClosingChain {
    pub joints: Vec<Joint>,
    pub links: Vec<Body>,
    /// The DH base frame F_0 in the chain's base frame F_i0.
    pub base: Frame<f64>,
    pub link_frames: Vec<Frame<f64>>,
}

/// A chain's joints in standard DH, its flange origin at the chain's end `end` (in the last
/// link's frame; `None`: that frame's origin): lowered as a serial part's ([`to_dh`]), then the
/// last row re-placed so that the flange origin is the end ([`lowering::end_at`]), since the
/// parallel algorithms close every chain on its flange origin.
pub(super) fn chain_to_dh(
    convention: JointConvention,
    mut joints: Vec<Joint>,
    links: Vec<Body>,
    axes: &[AxisJoint],
    end: Option<Vector3<f64>>,
) -> DhClosingChain {
    let lowered = to_dh(
        convention,
        joints.clone(),
        links,
        Body::massless(),
        axes,
        None,
        None,
    );
    let base = lowered.base.unwrap_or_else(Frame::identity);
    let mut links = lowered.links;
    let n = links.len();
    let mut link_frames = if lowered.link_frames.is_empty() {
        vec![Frame::identity(); n]
    } else {
        lowered.link_frames
    };
    // The end in F_n: through the flange offset the lowering folded into the tool.
    let flange = lowered.tool.unwrap_or_else(Frame::identity);
    let end = flange.transform_point(&end.unwrap_or_else(Vector3::zeros));
    joints = lowered.joints;
    if let (Some(last), true) = (joints.last_mut(), end != Vector3::zeros()) {
        let (row, old_in_new) = lowering::end_at(&last.dh, &end);
        let limits = last.limits;
        *last = Joint::new(last.name.clone(), last.kind, row);
        last.limits = limits;
        links[n - 1] = body_in(&links[n - 1], &old_in_new);
        link_frames[n - 1] = old_in_new.compose(&link_frames[n - 1]);
    }
    if link_frames.iter().all(lowering::is_identity) {
        link_frames.clear();
    }
    DhClosingChain {
        joints,
        links,
        base,
        link_frames,
    }
}

/// A DH row with every constant zero, for joints whose DH row is computed later.
pub(super) fn zero_row() -> Dh {
    Dh {
        theta: 0.0,
        d: 0.0,
        a: 0.0,
        alpha: 0.0,
    }
}

/// The body `b`, given in a frame whose pose in the DH frame is `f`, in the DH frame: the
/// centre of gravity moved, the inertia about it turned, `R I R^T` (Siciliano et al. eq. 7.12).
fn body_in(b: &Body, f: &Frame<f64>) -> Body {
    Body {
        mass: b.mass,
        cg: f.transform_point(&b.cg),
        inertia: f.rot * b.inertia * f.rot.transpose(),
    }
}
