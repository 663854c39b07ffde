//! Folding the tree onto the chain's moving joints: what agebot's `convention: urdf` part
//! holds (docs/robot-format.md).
//!
//! - **Fixed joints on the chain** fold into the next moving joint's `origin`
//!   (`T = T_fixed1 T_fixed2 ... T_origin`); after the last moving joint they make the `tool`
//!   frame, the tip link's frame in the last moving joint's child frame, so that `pose` is the
//!   tip link's pose.
//! - **Link k** of the part is the rigid body that moves with moving joint k: its child link,
//!   every link fixed to it, and every link that hangs off the chain there (a finger, a sensor,
//!   a gripper beyond the tip, a branch), its joints locked at zero, up to the next moving
//!   joint of the chain. Their mass properties are moved into the child link's frame and
//!   combined by the parallel-axis theorem (`rigid_body.rs`), so the weight and the inertia
//!   the chain carries are kept.
//! - **Before the first moving joint** the links do not move: their mass loads no joint and is
//!   left out (reported in the notes).
//! - **Above `--base`**: the base link's pose in the root link at zero of the joints above it
//!   becomes the part's `base:` frame (so `pose` and `gravity` stay in the root link's frame,
//!   as without `--base`); what is above it, and its mass, is left out.

use super::chain::{Chain, path_between};
use super::rigid_body::MassProperties;
use super::tree::{JointType, Limits, Tree};
use crate::math::Frame;
use nalgebra::Vector3;

/// A moving joint of the imported part and the link it moves.
#[derive(Debug)]
pub struct FoldedJoint {
    /// The URDF joint's name.
    pub name: String,
    /// `revolute` (from `revolute` and `continuous`) or `prismatic`.
    pub prismatic: bool,
    /// The joint frame in the previous moving joint's child link frame (or the base link's),
    /// the fixed joints between them folded in.
    pub origin: Frame<f64>,
    /// The unit axis in the joint frame.
    pub axis: Vector3<f64>,
    /// The URDF `<limit>` (none for `continuous`).
    pub limits: Limits,
    /// The mass properties of everything that moves rigidly with the joint, in its child
    /// link's frame.
    pub body: MassProperties,
    /// The links lumped into `body` (the child link first).
    pub links: Vec<String>,
    /// Their indices in the tree.
    pub link_indices: Vec<usize>,
}

/// The chain folded onto its moving joints.
#[derive(Debug)]
pub struct Folded {
    /// The base link's pose in the root link (identity when the base is the root).
    pub base: Frame<f64>,
    /// The moving joints, base first.
    pub joints: Vec<FoldedJoint>,
    /// The tip link's frame in the last moving joint's child link frame.
    pub tool: Frame<f64>,
    /// The fixed joints of the chain, folded into origins or the tool.
    pub fixed_on_chain: Vec<String>,
    /// The moving joints off the chain, locked at zero: `name (type)`.
    pub locked: Vec<String>,
    /// The mass (kg) of the links that move with no joint of the chain (fixed to the base, or
    /// above `--base`, or off the chain before its first moving joint): left out.
    pub static_mass: f64,
    /// The links that have `<visual>` or `<collision>` geometry (ignored).
    pub with_geometry: usize,
}

/// Folds `chain` of `tree` (see the module doc).
#[must_use]
pub fn fold(tree: &Tree, chain: &Chain) -> Folded {
    let above = path_between(tree, tree.root, chain.base).unwrap_or_default();
    let base = above
        .iter()
        .fold(Frame::identity(), |t, &j| t.compose(&tree.joints[j].origin));
    let moving: Vec<usize> = chain
        .joints
        .iter()
        .copied()
        .filter(|&j| tree.joints[j].kind.is_moving())
        .collect();
    let mut joints = Vec::new();
    let mut pending = Frame::identity();
    let mut fixed_on_chain = Vec::new();
    let mut tool = Frame::identity();
    let mut on_chain = vec![false; tree.joints.len()];
    for &j in &chain.joints {
        on_chain[j] = true;
    }
    let mut k = 0;
    for &j in &chain.joints {
        let joint = &tree.joints[j];
        if !joint.kind.is_moving() {
            fixed_on_chain.push(joint.name.clone());
            pending = pending.compose(&joint.origin);
            continue;
        }
        let next = moving.get(k + 1).copied();
        let (body, link_indices, tip_pose) = rigid_body(tree, joint.child, next, chain.tip);
        let links = link_indices
            .iter()
            .map(|&l| tree.links[l].name.clone())
            .collect();
        if next.is_none() {
            tool = tip_pose.unwrap_or_else(Frame::identity);
        }
        joints.push(FoldedJoint {
            name: joint.name.clone(),
            prismatic: joint.kind == JointType::Prismatic,
            origin: pending.compose(&joint.origin),
            axis: joint.axis,
            limits: joint.limits,
            body,
            links,
            link_indices,
        });
        pending = Frame::identity();
        k += 1;
    }
    // The links in no moving link: the base's rigid body, the branches that hang off it,
    // and everything above `--base`.
    let mut carried = vec![false; tree.links.len()];
    for j in &joints {
        for &l in &j.link_indices {
            carried[l] = true;
        }
    }
    let static_mass: f64 = tree
        .links
        .iter()
        .zip(&carried)
        .filter(|(_, c)| !**c)
        .map(|(l, _)| l.body.mass)
        .sum();
    let locked = tree
        .joints
        .iter()
        .enumerate()
        .filter(|(j, joint)| !on_chain[*j] && joint.kind != JointType::Fixed)
        .map(|(_, joint)| {
            let mimic = if joint.mimic.is_some() { ", mimic" } else { "" };
            format!("{} ({}{mimic})", joint.name, joint.kind.as_str())
        })
        .collect();
    Folded {
        base,
        joints,
        tool,
        fixed_on_chain,
        locked,
        static_mass,
        with_geometry: tree.links.iter().filter(|l| l.has_geometry).count(),
    }
}

/// The rigid body of `carrier` and everything below it except the subtree of joint `stop`
/// (the chain's next moving joint), every joint locked at zero: its mass properties in
/// `carrier`'s frame, its links, and the pose of `tip` in it when `tip` is one of them.
fn rigid_body(
    tree: &Tree,
    carrier: usize,
    stop: Option<usize>,
    tip: usize,
) -> (MassProperties, Vec<usize>, Option<Frame<f64>>) {
    let mut body = MassProperties::zero();
    let mut links = Vec::new();
    let mut tip_pose = None;
    let mut stack = vec![(carrier, Frame::identity())];
    while let Some((link, pose)) = stack.pop() {
        let l = &tree.links[link];
        body = body.combined(&l.body.expressed_in(&pose));
        links.push(link);
        if link == tip {
            tip_pose = Some(pose);
        }
        // Reversed, so that the links are listed in document order.
        for &j in tree.child_joints[link].iter().rev() {
            if Some(j) != stop {
                stack.push((tree.joints[j].child, pose.compose(&tree.joints[j].origin)));
            }
        }
    }
    (body, links, tip_pose)
}
