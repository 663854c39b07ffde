//! A URDF document read into its tree of links and joints, every element with its line and
//! column, every value checked: a bad element is reported (all of them, sorted by line), never
//! guessed.
//!
//! What is read: `<link>` (name, `<inertial>`: origin, mass, inertia; whether it has
//! `<visual>`/`<collision>` geometry) and `<joint>` (name, type, parent, child, origin, axis,
//! limit, mimic). Everything else (materials, transmissions, `<gazebo>`) is ignored. The
//! structure must be a tree: one root link, every other link the child of exactly one joint,
//! every joint naming links that exist.

use super::rigid_body::MassProperties;
use super::values::{Reader, child, scalar, triple};
use crate::diagnostics::{Diagnostic, Location};
use crate::math::Frame;
use crate::runtime::rpy_to_rotation;
use crate::suggest::did_you_mean;
use nalgebra::{Matrix3, Vector3};
use roxmltree::Node;
use std::collections::HashMap;

/// How far an axis may be from unit length (the description's own tolerance).
pub const AXIS_TOLERANCE: f64 = 1e-6;

/// The largest number of XML nodes read: a URDF of a real robot has a few thousand; the
/// limit bounds the memory a hostile file (within the 16 MiB input limit) can take.
const NODES_LIMIT: u32 = 4_000_000;

/// A joint's type, as URDF names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum JointType {
    /// A rotation about the axis, with position limits.
    Revolute,
    /// A rotation about the axis without position limits.
    Continuous,
    /// A translation along the axis.
    Prismatic,
    /// No motion.
    Fixed,
    /// Six degrees of freedom (a free-flying base): not a manipulator joint.
    Floating,
    /// Motion in the plane normal to the axis (three degrees of freedom).
    Planar,
}

impl JointType {
    /// The URDF name.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Revolute => "revolute",
            Self::Continuous => "continuous",
            Self::Prismatic => "prismatic",
            Self::Fixed => "fixed",
            Self::Floating => "floating",
            Self::Planar => "planar",
        }
    }

    /// True for the one-degree-of-freedom joints agebot models.
    #[must_use]
    pub fn is_moving(self) -> bool {
        matches!(self, Self::Revolute | Self::Continuous | Self::Prismatic)
    }
}

/// `<limit>` of a joint, each attribute optional.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Limits {
    /// `lower` and `upper`, when both are given and `lower < upper`.
    pub position: Option<(f64, f64)>,
    /// `velocity`, when positive (URDF writers put 0 for "not given").
    pub velocity: Option<f64>,
    /// `effort`, when positive.
    pub effort: Option<f64>,
}

/// A link: its name, where it is written, its mass properties in its own frame.
#[derive(Debug)]
pub struct Link {
    /// `name`.
    pub name: String,
    /// The `<link>` element.
    pub at: Location,
    /// `<inertial>` in the link frame (the inertial origin's rotation folded in), or zero.
    pub body: MassProperties,
    /// Whether it has `<visual>` or `<collision>` geometry (ignored, noted).
    pub has_geometry: bool,
}

/// A joint between two links.
#[derive(Debug)]
pub struct Joint {
    /// `name`.
    pub name: String,
    /// The `<joint>` element.
    pub at: Location,
    /// `type`.
    pub kind: JointType,
    /// Index of the parent link.
    pub parent: usize,
    /// Index of the child link.
    pub child: usize,
    /// `<origin>`: the child link frame in the parent link frame at zero motion.
    pub origin: Frame<f64>,
    /// `<axis xyz>`, unit length (checked for moving joints; default x as in URDF).
    pub axis: Vector3<f64>,
    /// `<limit>`.
    pub limits: Limits,
    /// Where `<mimic>` is written, when the joint has one.
    pub mimic: Option<Location>,
}

/// The links and joints of a URDF, checked to form one tree.
#[derive(Debug)]
pub struct Tree {
    /// `<robot name>`.
    pub name: String,
    /// The links in document order.
    pub links: Vec<Link>,
    /// The joints in document order.
    pub joints: Vec<Joint>,
    /// The root link (the only link that is no joint's child).
    pub root: usize,
    /// The joint whose child each link is (`None` for the root).
    pub parent_joint: Vec<Option<usize>>,
    /// The joints whose parent each link is, in document order.
    pub child_joints: Vec<Vec<usize>>,
}

impl Tree {
    /// The index of the link named `name`.
    #[must_use]
    pub fn link(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }
}

/// Parses and checks `text`; every problem found is a located [`Diagnostic`].
///
/// # Errors
/// The problems, when the text is not well-formed XML, not a `<robot>`, has a bad value or is
/// not one tree.
pub fn parse(text: &str) -> Result<Tree, Vec<Diagnostic>> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: false,
        nodes_limit: NODES_LIMIT,
        ..roxmltree::ParsingOptions::default()
    };
    let doc = roxmltree::Document::parse_with_options(text, options).map_err(|e| {
        let pos = e.pos();
        // The parser writes the position into its message (`... at 3:5`); ours is the `-->`.
        let message = e
            .to_string()
            .replace(&format!(" at {}:{}", pos.row, pos.col), "");
        vec![
            Diagnostic::new("", format!("malformed XML: {message}"))
                .at(Some(Location {
                    line: pos.row,
                    column: pos.col,
                }))
                .help("a URDF file is an XML document: `<robot name=\"...\">` with `<link>` and `<joint>` elements"),
        ]
    })?;
    let mut cx = Reader::new(text);
    let robot = doc.root_element();
    if robot.tag_name().name() != "robot" {
        return Err(vec![
            Diagnostic::new(
                "",
                format!(
                    "the document's element is `<{}>`, not `<robot>`",
                    robot.tag_name().name()
                ),
            )
            .at(Some(cx.element_at(&robot)))
            .help("a URDF file holds one `<robot name=\"...\">` element"),
        ]);
    }
    let name = robot.attribute("name").unwrap_or("robot").to_string();
    let mut links = Vec::new();
    let mut index = HashMap::new();
    for node in robot.children().filter(|n| n.has_tag_name("link")) {
        if let Some(link) = read_link(&mut cx, &node) {
            if let Some(&first) = index.get(&link.name) {
                let first: &Link = &links[first];
                cx.push(
                    Diagnostic::new(
                        format!("link[{}]", link.name),
                        format!(
                            "link `{}` is defined twice (first at line {})",
                            link.name, first.at.line
                        ),
                    )
                    .at(Some(link.at))
                    .help("link names are unique in a URDF"),
                );
                continue;
            }
            index.insert(link.name.clone(), links.len());
            links.push(link);
        }
    }
    let mut joints: Vec<Joint> = Vec::new();
    let mut joint_names: HashMap<String, usize> = HashMap::new();
    for node in robot.children().filter(|n| n.has_tag_name("joint")) {
        if let Some(joint) = read_joint(&mut cx, &node, &index, &links) {
            if let Some(&first) = joint_names.get(&joint.name) {
                cx.push(
                    Diagnostic::new(
                        format!("joint[{}]", joint.name),
                        format!(
                            "joint `{}` is defined twice (first at line {})",
                            joint.name, joints[first].at.line
                        ),
                    )
                    .at(Some(joint.at))
                    .help("joint names are unique in a URDF"),
                );
                continue;
            }
            joint_names.insert(joint.name.clone(), joints.len());
            joints.push(joint);
        }
    }
    if links.is_empty() && cx.is_empty() {
        cx.push(
            Diagnostic::new("", "the robot has no `<link>`")
                .at(Some(cx.element_at(&robot)))
                .help("a URDF robot is a tree of `<link>` elements joined by `<joint>` elements"),
        );
    }
    if !cx.is_empty() {
        return Err(cx.into_sorted());
    }
    let (root, parent_joint, child_joints) = structure(&mut cx, &links, &joints);
    match root {
        Some(root) if cx.is_empty() => Ok(Tree {
            name,
            links,
            joints,
            root,
            parent_joint,
            child_joints,
        }),
        _ => Err(cx.into_sorted()),
    }
}

/// `<link>`: its name, inertial data and whether it has geometry.
fn read_link(cx: &mut Reader<'_>, node: &Node<'_, '_>) -> Option<Link> {
    let at = cx.element_at(node);
    let Some(name) = node.attribute("name") else {
        cx.push(
            Diagnostic::new("link", "a `<link>` has no `name`")
                .at(Some(at))
                .help("write `<link name=\"...\">`"),
        );
        return None;
    };
    let path = format!("link[{name}]");
    let has_geometry = node
        .children()
        .any(|c| c.has_tag_name("visual") || c.has_tag_name("collision"));
    let body = match child(node, "inertial") {
        None => MassProperties::zero(),
        // A bad inertial is reported; the link stays, so that the joints naming it do not
        // add errors of their own.
        Some(inertial) => read_inertial(cx, &inertial, &format!("{path}/inertial"))
            .unwrap_or_else(MassProperties::zero),
    };
    Some(Link {
        name: name.to_string(),
        at,
        body,
        has_geometry,
    })
}

/// `<inertial>`: mass, centre of gravity (`<origin xyz>`) and the inertia about it, turned
/// from the inertial frame (`<origin rpy>`) into the link's axes, `I_link = R I Rᵀ`.
fn read_inertial(cx: &mut Reader<'_>, node: &Node<'_, '_>, path: &str) -> Option<MassProperties> {
    let before = cx.len();
    let origin = origin(cx, node, path);
    let mass = match child(node, "mass") {
        None => 0.0,
        Some(m) => {
            let value = scalar(cx, &m, &format!("{path}/mass"), "value").ok()?;
            let value = value.unwrap_or(0.0);
            if value < 0.0 {
                cx.push(
                    Diagnostic::new(
                        format!("{path}/mass@value"),
                        format!("mass {value} kg is negative"),
                    )
                    .at(Some(cx.attribute_at(&m, "value")))
                    .help("masses are in kg and cannot be negative; a massless link has `value=\"0\"` or no `<inertial>`"),
                );
            }
            value
        }
    };
    let inertia = match child(node, "inertia") {
        None => Matrix3::zeros(),
        Some(i) => {
            let ipath = format!("{path}/inertia");
            let mut get = |name: &str| scalar(cx, &i, &ipath, name).map(|v| v.unwrap_or(0.0));
            let (Ok(xx), Ok(xy), Ok(xz), Ok(yy), Ok(yz), Ok(zz)) = (
                get("ixx"),
                get("ixy"),
                get("ixz"),
                get("iyy"),
                get("iyz"),
                get("izz"),
            ) else {
                return None;
            };
            let m = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
            if let Some(smallest) = crate::model::negative_principal_moment(&m) {
                cx.push(
                    Diagnostic::new(
                        ipath.clone(),
                        format!("the inertia of link `{}` is not positive semi-definite (smallest eigenvalue {smallest:e} kg m²)", path.trim_start_matches("link[").split(']').next().unwrap_or("")),
                    )
                    .at(Some(cx.element_at(&i)))
                    .help("a body's principal moments are positive or zero (all six zero for a point mass); check the signs of ixy, ixz, iyz"),
                );
            }
            m
        }
    };
    let origin = origin?;
    if cx.len() > before {
        return None;
    }
    Some(MassProperties {
        mass,
        cg: origin.pos,
        inertia: origin.rot * inertia * origin.rot.transpose(),
    })
}

/// `<origin xyz rpy>` below `node` (identity when absent; each attribute default zero).
fn origin(cx: &mut Reader<'_>, node: &Node<'_, '_>, path: &str) -> Option<Frame<f64>> {
    let Some(o) = child(node, "origin") else {
        return Some(Frame::identity());
    };
    let opath = format!("{path}/origin");
    let xyz = triple(cx, &o, &opath, "xyz");
    let rpy = triple(cx, &o, &opath, "rpy");
    let (Ok(xyz), Ok(rpy)) = (xyz, rpy) else {
        return None;
    };
    let rpy = rpy.unwrap_or_else(Vector3::zeros);
    Some(Frame {
        rot: rpy_to_rotation([rpy.x, rpy.y, rpy.z]),
        pos: xyz.unwrap_or_else(Vector3::zeros),
    })
}

/// `<joint>`: its type, links, origin, axis, limits and mimic.
fn read_joint(
    cx: &mut Reader<'_>,
    node: &Node<'_, '_>,
    index: &HashMap<String, usize>,
    links: &[Link],
) -> Option<Joint> {
    let at = cx.element_at(node);
    let Some(name) = node.attribute("name") else {
        cx.push(
            Diagnostic::new("joint", "a `<joint>` has no `name`")
                .at(Some(at))
                .help("write `<joint name=\"...\" type=\"...\">`"),
        );
        return None;
    };
    let path = format!("joint[{name}]");
    let before = cx.len();
    let kind = match node.attribute("type") {
        Some("revolute") => Some(JointType::Revolute),
        Some("continuous") => Some(JointType::Continuous),
        Some("prismatic") => Some(JointType::Prismatic),
        Some("fixed") => Some(JointType::Fixed),
        Some("floating") => Some(JointType::Floating),
        Some("planar") => Some(JointType::Planar),
        other => {
            let kinds = [
                "revolute",
                "continuous",
                "prismatic",
                "fixed",
                "floating",
                "planar",
            ];
            let found = other.map_or("no `type`".to_string(), |t| format!("type `{t}`"));
            let mut d = Diagnostic::new(
                format!("{path}@type"),
                format!(
                    "joint `{name}` has {found}; URDF's types are {}",
                    kinds.join(", ")
                ),
            )
            .at(Some(cx.attribute_at(node, "type")));
            if let Some(best) = other.and_then(|t| did_you_mean(t, kinds)) {
                d = d.help(format!("did you mean `{best}`?"));
            }
            cx.push(d);
            None
        }
    };
    let parent = link_ref(cx, node, &path, name, "parent", index, links);
    let child_link = link_ref(cx, node, &path, name, "child", index, links);
    let origin = origin(cx, node, &path);
    let moving = kind.is_some_and(JointType::is_moving);
    let axis = match child(node, "axis") {
        None => Some(Vector3::x()),
        Some(a) => match triple(cx, &a, &format!("{path}/axis"), "xyz") {
            Err(()) => None,
            Ok(None) => Some(Vector3::x()),
            Ok(Some(v)) => {
                let norm = v.norm();
                if moving && (norm - 1.0).abs() > AXIS_TOLERANCE {
                    let help = if norm == 0.0 {
                        "the axis is the direction of the motion: write a unit vector such as `xyz=\"0 0 1\"`".to_string()
                    } else {
                        let u = v / norm;
                        format!(
                            "write the unit vector `xyz=\"{} {} {}\"` (URDF readers differ on whether they normalise it, so agebot asks for it)",
                            u.x, u.y, u.z
                        )
                    };
                    cx.push(
                        Diagnostic::new(
                            format!("{path}/axis@xyz"),
                            format!(
                                "the axis of joint `{name}` has length {norm}, not 1 (within {AXIS_TOLERANCE:e})"
                            ),
                        )
                        .at(Some(cx.attribute_at(&a, "xyz")))
                        .help(help),
                    );
                }
                Some(v)
            }
        },
    };
    let limits = limits(cx, node, &path, name, kind);
    let mimic = child(node, "mimic").map(|m| cx.element_at(&m));
    if cx.len() > before {
        return None;
    }
    Some(Joint {
        name: name.to_string(),
        at,
        kind: kind?,
        parent: parent?,
        child: child_link?,
        origin: origin?,
        axis: axis?,
        limits: limits?,
        mimic,
    })
}

/// `<parent link="...">` or `<child link="...">`: the index of a link that exists.
fn link_ref(
    cx: &mut Reader<'_>,
    node: &Node<'_, '_>,
    path: &str,
    joint: &str,
    element: &str,
    index: &HashMap<String, usize>,
    links: &[Link],
) -> Option<usize> {
    let Some(e) = child(node, element) else {
        cx.push(
            Diagnostic::new(
                format!("{path}/{element}"),
                format!("joint `{joint}` has no `<{element}>` element naming its {element} link"),
            )
            .at(Some(cx.element_at(node)))
            .help("a joint names its parent and its child link"),
        );
        return None;
    };
    let name = e.attribute("link").unwrap_or("");
    if let Some(&i) = index.get(name) {
        return Some(i);
    }
    let mut d = Diagnostic::new(
        format!("{path}/{element}@link"),
        format!("joint `{joint}` names {element} link `{name}`, which is not defined"),
    )
    .at(Some(cx.attribute_at(&e, "link")));
    d = match did_you_mean(name, links.iter().map(|l| l.name.as_str())) {
        Some(best) => d.help(format!("did you mean `{best}`?")),
        None => d.help("every link a joint names needs its `<link name=\"...\">` element"),
    };
    cx.push(d);
    None
}

/// `<limit lower upper velocity effort>`: position limits kept when `lower < upper`
/// (`lower = upper`, as some writers put for "none", is dropped; `lower > upper` is an
/// error); a velocity or effort of 0 is URDF's "not given".
fn limits(
    cx: &mut Reader<'_>,
    node: &Node<'_, '_>,
    path: &str,
    joint: &str,
    kind: Option<JointType>,
) -> Option<Limits> {
    let Some(l) = child(node, "limit") else {
        return Some(Limits::default());
    };
    let lpath = format!("{path}/limit");
    let lower = scalar(cx, &l, &lpath, "lower");
    let upper = scalar(cx, &l, &lpath, "upper");
    let velocity = scalar(cx, &l, &lpath, "velocity");
    let effort = scalar(cx, &l, &lpath, "effort");
    let (Ok(lower), Ok(upper), Ok(velocity), Ok(effort)) = (lower, upper, velocity, effort) else {
        return None;
    };
    let mut ok = true;
    for (name, value) in [("velocity", velocity), ("effort", effort)] {
        if value.is_some_and(|v| v < 0.0) {
            cx.push(
                Diagnostic::new(
                    format!("{lpath}@{name}"),
                    format!("the {name} limit of joint `{joint}` is negative"),
                )
                .at(Some(cx.attribute_at(&l, name)))
                .help("a limit on |qd| or |tau| is positive (0 means not given)"),
            );
            ok = false;
        }
    }
    // Continuous joints have no position limits, whatever `<limit>` says.
    let position = match (lower, upper) {
        _ if kind == Some(JointType::Continuous) => None,
        (Some(lo), Some(hi)) if lo > hi => {
            cx.push(
                Diagnostic::new(
                    format!("{lpath}@lower"),
                    format!("the position limits of joint `{joint}` are reversed: lower {lo} > upper {hi}"),
                )
                .at(Some(cx.attribute_at(&l, "lower")))
                .help("write `lower` below `upper`"),
            );
            ok = false;
            None
        }
        (Some(lo), Some(hi)) if lo < hi => Some((lo, hi)),
        _ => None,
    };
    ok.then_some(Limits {
        position,
        velocity: velocity.filter(|v| *v > 0.0),
        effort: effort.filter(|v| *v > 0.0),
    })
}

/// The tree's shape: its root, each link's parent joint and child joints. Reports a link that
/// is the child of two joints, several roots, no root, and a cycle of joints (each a loop:
/// URDF describes trees; a closed chain needs agebot's parallel parts).
#[allow(clippy::type_complexity)]
fn structure(
    cx: &mut Reader<'_>,
    links: &[Link],
    joints: &[Joint],
) -> (Option<usize>, Vec<Option<usize>>, Vec<Vec<usize>>) {
    let mut parent_joint: Vec<Option<usize>> = vec![None; links.len()];
    let mut child_joints = vec![Vec::new(); links.len()];
    for (j, joint) in joints.iter().enumerate() {
        child_joints[joint.parent].push(j);
        if joint.parent == joint.child {
            cx.push(
                Diagnostic::new(
                    format!("joint[{}]", joint.name),
                    format!(
                        "joint `{}` joins link `{}` to itself: a loop",
                        joint.name, links[joint.child].name
                    ),
                )
                .at(Some(joint.at))
                .help("URDF describes trees; a closed chain is a parallel part in agebot (docs/robot-format.md)"),
            );
            continue;
        }
        match parent_joint[joint.child] {
            Some(first) => cx.push(
                Diagnostic::new(
                    format!("joint[{}]", joint.name),
                    format!(
                        "link `{}` is the child of two joints, `{}` and `{}`: a loop",
                        links[joint.child].name, joints[first].name, joint.name
                    ),
                )
                .at(Some(joint.at))
                .help("URDF describes trees: each link has one parent joint; a closed chain is a parallel part in agebot (docs/robot-format.md)"),
            ),
            None => parent_joint[joint.child] = Some(j),
        }
    }
    let roots: Vec<usize> = (0..links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    if roots.len() > 1 {
        let names: Vec<String> = roots
            .iter()
            .map(|&l| format!("`{}`", links[l].name))
            .collect();
        for &extra in &roots[1..] {
            cx.push(
                Diagnostic::new(
                    format!("link[{}]", links[extra].name),
                    format!(
                        "the URDF has {} root links ({}): link `{}` is no joint's child",
                        roots.len(),
                        names.join(", "),
                        links[extra].name
                    ),
                )
                .at(Some(links[extra].at))
                .help(
                    "a robot is one tree: join this link to the others with a joint, or remove it",
                ),
            );
        }
    }
    // A cycle: following parents from a link never reaches a root. Each link is walked once
    // (a walk stops at a link already decided), so a long chain costs linear time; each cycle
    // is reported once, at its first joint in the document.
    const UNKNOWN: usize = usize::MAX;
    const TREE: usize = usize::MAX - 1;
    let mut state = vec![UNKNOWN; links.len()]; // the walk that visited it, or TREE
    let mut reported = false;
    for start in 0..links.len() {
        let mut walk = Vec::new();
        let mut link = start;
        let closes = loop {
            if state[link] == TREE {
                break None;
            }
            if state[link] == start {
                break Some(link);
            }
            if state[link] != UNKNOWN {
                // Reached a link of an earlier walk that was not a tree link: its cycle is
                // reported already.
                break None;
            }
            state[link] = start;
            walk.push(link);
            match parent_joint[link] {
                Some(j) => link = joints[j].parent,
                None => break None,
            }
        };
        let Some(entry) = closes else {
            if parent_joint[link].is_none() || state[link] == TREE {
                for &l in &walk {
                    state[l] = TREE;
                }
            }
            continue;
        };
        let cycle_start = walk.iter().position(|&l| l == entry).unwrap_or(0);
        let cycle: Vec<usize> = walk[cycle_start..]
            .iter()
            .filter_map(|&l| parent_joint[l])
            .collect();
        let names: Vec<String> = cycle
            .iter()
            .map(|&j| format!("`{}`", joints[j].name))
            .collect();
        if let Some(&first) = cycle.iter().min_by_key(|&&j| joints[j].at) {
            reported = true;
            cx.push(
                Diagnostic::new(
                    format!("joint[{}]", joints[first].name),
                    format!("the joints {} form a loop", names.join(", ")),
                )
                .at(Some(joints[first].at))
                .help("URDF describes trees; a closed chain is a parallel part in agebot (docs/robot-format.md)"),
            );
        }
    }
    let root = match roots.as_slice() {
        [root] => Some(*root),
        [] => {
            if !reported {
                cx.push(
                    Diagnostic::new(
                        "",
                        "the URDF has no root link: every link is a joint's child",
                    )
                    .help("a robot is a tree with one root link"),
                );
            }
            None
        }
        _ => None,
    };
    (root, parent_joint, child_joints)
}
