//! Choosing the imported chain: the joints from the base link down to the tip link.
//!
//! - The base is `--base LINK`, by default the URDF's root link.
//! - The tip is `--tip LINK`, which must lie below the base. By default: when the moving
//!   joints below the base end in a single one (one leaf of the tree of moving joints), the
//!   child link of that last moving joint, followed on through fixed joints while each link has
//!   exactly one child (a flange or tool link that the URDF's author put at the end); otherwise
//!   an error lists the candidate tips (the child links of the last moving joints).
//! - Every joint of the chain must be one agebot models: `revolute`, `continuous`, `prismatic`
//!   or `fixed`, and not a `<mimic>` (it would not be an independent coordinate). Joints off the
//!   chain are locked at zero whatever their type (`fold.rs`).

use super::tree::{JointType, Tree};
use crate::diagnostics::Diagnostic;
use crate::suggest::did_you_mean;

/// The selected chain: its base and tip links and the joints between them, base first.
#[derive(Debug)]
pub struct Chain {
    /// The base link.
    pub base: usize,
    /// The tip link.
    pub tip: usize,
    /// The joints from the base to the tip, base first.
    pub joints: Vec<usize>,
}

/// Why a chain cannot be chosen: `--base`/`--tip` do not fit the tree (their field is the
/// flag, located at the link they name when it exists), or the chain holds a joint agebot
/// cannot model (located at the joint).
pub type ChainError = Vec<Diagnostic>;

/// A problem of a command-line choice `flag`, at `link`'s element when it exists.
fn request(tree: &Tree, flag: &str, link: Option<usize>, message: String) -> ChainError {
    vec![Diagnostic::new(flag, message).at(link.map(|l| tree.links[l].at))]
}

/// A link named on the command line (`--base`, `--tip`).
fn named_link(tree: &Tree, flag: &str, name: &str) -> Result<usize, ChainError> {
    tree.link(name).ok_or_else(|| {
        let hint = did_you_mean(name, tree.links.iter().map(|l| l.name.as_str()))
            .map_or(String::new(), |b| format!("; did you mean `{b}`?"));
        request(
            tree,
            flag,
            None,
            format!("{flag} `{name}`: the URDF has no link of that name{hint}"),
        )
    })
}

/// The joints from `ancestor` down to `link`, when `link` lies below (or is) `ancestor`.
pub fn path_between(tree: &Tree, ancestor: usize, link: usize) -> Option<Vec<usize>> {
    let mut joints = Vec::new();
    let mut at = link;
    while at != ancestor {
        let j = tree.parent_joint[at]?;
        joints.push(j);
        at = tree.joints[j].parent;
    }
    joints.reverse();
    Some(joints)
}

/// Selects the chain for `base` and `tip` (command-line link names, or `None` for the
/// defaults above).
///
/// # Errors
/// A [`ChainError`] naming the links, or the joints of the chain that cannot be imported.
pub fn select(tree: &Tree, base: Option<&str>, tip: Option<&str>) -> Result<Chain, ChainError> {
    let base = match base {
        Some(name) => named_link(tree, "--base", name)?,
        None => tree.root,
    };
    let tip = match tip {
        Some(name) => named_link(tree, "--tip", name)?,
        None => default_tip(tree, base)?,
    };
    let Some(joints) = path_between(tree, base, tip) else {
        return Err(request(
            tree,
            "--tip",
            Some(tip),
            format!(
                "--tip `{}` is not below the base link `{}` (its chain from the root is {}); give a link of the subtree of `{}`",
                tree.links[tip].name,
                tree.links[base].name,
                root_path(tree, tip),
                tree.links[base].name
            ),
        ));
    };
    let mut problems = Vec::new();
    for &j in &joints {
        let joint = &tree.joints[j];
        let refused = match joint.kind {
            JointType::Floating => Some((
                "is `floating` (six degrees of freedom, a free-flying base)",
                "import the arm from the link after it: `--base LINK`",
            )),
            JointType::Planar => Some((
                "is `planar` (three degrees of freedom)",
                "describe it as two prismatic joints and a revolute one, or start the chain after it with `--base LINK`",
            )),
            _ if joint.mimic.is_some() => Some((
                "is a `<mimic>` joint (it follows another joint, so it is no coordinate of its own)",
                "agebot's joints are independent coordinates: end the chain before it (`--tip LINK`), or remove the `<mimic>` to import it as an independent joint",
            )),
            _ => None,
        };
        if let Some((what, help)) = refused {
            problems.push(
                Diagnostic::new(
                    format!("joint[{}]", joint.name),
                    format!(
                        "joint `{}` {what}: agebot cannot import it into the chain `{}` -> `{}`",
                        joint.name, tree.links[base].name, tree.links[tip].name
                    ),
                )
                .at(Some(joint.mimic.unwrap_or(joint.at)))
                .help(help),
            );
        }
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    if !joints.iter().any(|&j| tree.joints[j].kind.is_moving()) {
        return Err(request(
            tree,
            "--tip",
            Some(tip),
            format!(
                "the chain from `{}` to `{}` has no moving joint: nothing to model (give --base and --tip around the arm's joints)",
                tree.links[base].name, tree.links[tip].name
            ),
        ));
    }
    Ok(Chain { base, tip, joints })
}

/// The links from the root down to `link`, for messages: `` `a` -> `b` -> `c` ``.
fn root_path(tree: &Tree, link: usize) -> String {
    let mut names = vec![format!("`{}`", tree.links[link].name)];
    let mut at = link;
    while let Some(j) = tree.parent_joint[at] {
        at = tree.joints[j].parent;
        names.push(format!("`{}`", tree.links[at].name));
    }
    names.reverse();
    names.join(" -> ")
}

/// The default tip below `base` (see the module doc).
fn default_tip(tree: &Tree, base: usize) -> Result<usize, ChainError> {
    // The links below the base, parents before children.
    let mut order = vec![base];
    let mut k = 0;
    while k < order.len() {
        for &j in &tree.child_joints[order[k]] {
            order.push(tree.joints[j].child);
        }
        k += 1;
    }
    // Whether a moving joint lies below each link, children before parents.
    let mut moving_below = vec![false; tree.links.len()];
    for &link in order.iter().rev() {
        moving_below[link] = tree.child_joints[link]
            .iter()
            .any(|&j| tree.joints[j].kind.is_moving() || moving_below[tree.joints[j].child]);
    }
    // The last moving joints: moving joints below the base with no moving joint below them.
    let mut leaves: Vec<usize> = order
        .iter()
        .flat_map(|&link| tree.child_joints[link].iter().copied())
        .filter(|&j| tree.joints[j].kind.is_moving() && !moving_below[tree.joints[j].child])
        .collect();
    leaves.sort_unstable();
    match leaves.as_slice() {
        [] => Err(request(
            tree,
            "--base",
            Some(base),
            format!(
                "no moving joint below link `{}`: nothing to import",
                tree.links[base].name
            ),
        )),
        [last] => {
            let mut tip = tree.joints[*last].child;
            while let [only] = tree.child_joints[tip].as_slice()
                && tree.joints[*only].kind == JointType::Fixed
            {
                tip = tree.joints[*only].child;
            }
            Ok(tip)
        }
        several => {
            let names: Vec<String> = several
                .iter()
                .map(|&j| format!("`{}`", tree.links[tree.joints[j].child].name))
                .collect();
            Err(request(
                tree,
                "--tip",
                Some(base),
                format!(
                    "the tree below `{}` has {} chains of moving joints, ending at the links {}: choose the end effector with --tip LINK (links beyond it, such as fingers, are folded into it)",
                    tree.links[base].name,
                    several.len(),
                    names.join(", ")
                ),
            ))
        }
    }
}
