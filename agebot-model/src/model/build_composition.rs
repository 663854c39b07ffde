//! Validation of the composition: mounts and the whole robot's task groups.

use super::build::{Dimension, at, scalar, task, vector3};
use super::composition::{Composition, Mount, PartId, Site, TaskGroup, TaskSource};
use super::{ParallelModel, SerialModel};
use crate::description::{MountDesc, Quantity, RobotDesc, RobotTaskDesc, Spanned};
use crate::diagnostics::{Diagnostic, Diagnostics};
use crate::math::Frame;
use crate::suggest::did_you_mean;
use nalgebra::{Rotation3, Vector3};

/// The parts of a robot, for name lookups during validation.
pub(super) struct Parts<'a> {
    pub serial: &'a [SerialModel],
    pub parallel: &'a [ParallelModel],
}

impl Parts<'_> {
    fn names(&self) -> impl Iterator<Item = &str> {
        let serial = self.serial.iter().map(|p| p.name.as_str());
        serial.chain(self.parallel.iter().map(|p| p.name.as_str()))
    }

    fn find(&self, name: &str) -> Option<PartId> {
        if let Some(i) = self.serial.iter().position(|p| p.name == name) {
            return Some(PartId::Serial(i));
        }
        self.parallel
            .iter()
            .position(|p| p.name == name)
            .map(PartId::Parallel)
    }

    fn gravity(&self, id: PartId) -> Vector3<f64> {
        match id {
            PartId::Serial(i) => self.serial[i].gravity,
            PartId::Parallel(i) => self.parallel[i].gravity,
        }
    }

    fn all(&self) -> Vec<PartId> {
        let serial = (0..self.serial.len()).map(PartId::Serial);
        serial
            .chain((0..self.parallel.len()).map(PartId::Parallel))
            .collect()
    }

    fn dim(&self, id: PartId) -> usize {
        match id {
            PartId::Serial(i) => self.serial[i].nq(),
            PartId::Parallel(i) => self.parallel[i].dim(),
        }
    }
}

/// Builds the composition of valid parts, or reports its problems.
pub(super) fn composition(cx: &mut Diagnostics, d: &RobotDesc, parts: &Parts) -> Composition {
    let errors_before = cx.len();
    // Rule: `all` names the whole robot (`agebot eval --part all`), so no part is called so.
    let names = d
        .serial
        .iter()
        .map(|p| &p.name)
        .chain(d.parallel.iter().map(|p| &p.name));
    for name in names.filter(|n| n.value == "all") {
        cx.push(
            Diagnostic::new(
                "name",
                "the part name `all` is reserved for the whole robot",
            )
            .at(at(name))
            .help("`agebot eval --part all` evaluates every part together; rename the part"),
        );
    }
    let mut mounts: Vec<Mount> = Vec::new();
    for (i, m) in d.mounts.iter().enumerate() {
        if let Some(mount) = mount(cx, &format!("mounts[{i}]"), m, parts, &mounts) {
            mounts.push(mount);
        }
    }
    let mut composition = Composition {
        mounts,
        order: Vec::new(),
        task: Vec::new(),
    };
    if cx.len() > errors_before {
        return composition;
    }
    composition.order = order(&composition, parts);
    check_root_gravity(cx, d, &composition, parts);
    composition.task = if d.task.is_empty() {
        default_task(&composition, parts)
    } else {
        let groups: Vec<_> = d
            .task
            .iter()
            .enumerate()
            .filter_map(|(i, t)| task_group(cx, &format!("task[{i}]"), t, parts))
            .collect();
        if cx.len() == errors_before {
            check_task_determines_parts(cx, d, &composition, &groups, parts);
        }
        groups
    };
    composition
}

fn mount(
    cx: &mut Diagnostics,
    path: &str,
    m: &MountDesc,
    parts: &Parts,
    earlier: &[Mount],
) -> Option<Mount> {
    let part = part_named(cx, &format!("{path}.part"), &m.part, parts)?;
    // Rule: a part is mounted once (a second `mounts` entry for `wrist` is rejected).
    if earlier.iter().any(|e| e.part == part) {
        cx.push(
            Diagnostic::new(
                format!("{path}.part"),
                format!("part `{}` is mounted twice", m.part.value),
            )
            .at(at(&m.part))
            .help("a part sits on one frame of one parent; remove one of the entries"),
        );
        return None;
    }
    let (parent, site) = site(cx, &format!("{path}.on"), &m.on, parts)?;
    // Rule: the tree has no loops (`wrist` on `wrist.platform`, or `arm` on a frame of a part
    // mounted on `arm`, is rejected).
    let mut ancestor = Some(parent);
    while let Some(a) = ancestor {
        if a == part {
            cx.push(
                Diagnostic::new(
                    format!("{path}.on"),
                    format!(
                        "part `{}` would carry itself: `{}` is `{}` or mounted on it",
                        m.part.value, m.on.value, m.part.value
                    ),
                )
                .at(at(&m.on))
                .help("parts form a tree: mount each part on a frame of a part nearer the ground"),
            );
            return None;
        }
        ancestor = earlier.iter().find(|e| e.part == a).map(|e| e.parent);
    }
    let pos = m.xyz.as_ref().map_or(Some(Vector3::zeros()), |v| {
        vector3(cx, &format!("{path}.xyz"), v, "a mount's `xyz` (m)")
    })?;
    let rot = m.rpy.as_ref().map_or(Some(Rotation3::identity()), |r| {
        rpy(cx, &format!("{path}.rpy"), r)
    })?;
    let replaces_payload = m.replaces_payload.as_ref().is_some_and(|r| r.value);
    // Rule: only a serial flange with a payload has one to replace (`replaces_payload: true` on
    // `five_bar.platform`, or on a flange without a payload, is rejected).
    if replaces_payload {
        let has_payload = match (parent, site) {
            (PartId::Serial(i), Site::SerialFrame(k)) => {
                k == parts.serial[i].nq() && parts.serial[i].payload.mass > 0.0
            }
            _ => false,
        };
        if !has_payload {
            cx.push(
                Diagnostic::new(
                    format!("{path}.replaces_payload"),
                    format!("`{}` carries no payload to replace", m.on.value),
                )
                .at(m.replaces_payload.as_ref().and_then(at))
                .help("`replaces_payload` names a serial part's flange whose `payload` stands for the mounted part"),
            );
            return None;
        }
    }
    let stated = Frame {
        rot: rot.into_inner(),
        pos,
    };
    // The description states the mount in its own frame of the parent's link; the model's
    // site is the DH frame, which differs for modified DH and URDF-style joints.
    let transform = match (parent, site) {
        (PartId::Serial(i), Site::SerialFrame(k)) => parts.serial[i].link_frame(k).compose(&stated),
        _ => stated,
    };
    Some(Mount {
        part,
        parent,
        site,
        transform,
        replaces_payload,
    })
}

/// Rule: a part name names a part (`part: wirst` is rejected, with `did you mean wrist`).
fn part_named(
    cx: &mut Diagnostics,
    path: &str,
    name: &Spanned<String>,
    parts: &Parts,
) -> Option<PartId> {
    let found = parts.find(&name.value);
    if found.is_none() {
        let mut d = Diagnostic::new(path, format!("no part named `{}`", name.value)).at(at(name));
        d = match did_you_mean(&name.value, parts.names()) {
            Some(s) => d.help(format!("did you mean `{s}`?")),
            None => d.help(format!(
                "the parts are {}",
                parts
                    .names()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        };
        cx.push(d);
    }
    found
}

/// Rule: a frame is `PART.flange`, `PART.JOINT`, `PART.platform` or `PART.CHAIN.JOINT` of an
/// existing part (`arm.flang`, `wrist.leg4.l` are rejected, with the frames that exist).
fn site(
    cx: &mut Diagnostics,
    path: &str,
    on: &Spanned<String>,
    parts: &Parts,
) -> Option<(PartId, Site)> {
    let mut words = on.value.split('.');
    let head = words.next().unwrap_or_default();
    let rest: Vec<&str> = words.collect();
    let part_name = Spanned {
        value: head.to_string(),
        referenced: on.referenced,
        defined: on.defined,
    };
    let id = part_named(cx, path, &part_name, parts)?;
    let (site, frames) = match id {
        PartId::Serial(i) => {
            let p = &parts.serial[i];
            let site = match rest.as_slice() {
                ["flange"] => Some(Site::SerialFrame(p.nq())),
                [joint] => p
                    .joints
                    .iter()
                    .position(|j| j.name == *joint)
                    .map(|k| Site::SerialFrame(k + 1)),
                _ => None,
            };
            let frames = std::iter::once(format!("{head}.flange"))
                .chain(p.joints.iter().map(|j| format!("{head}.{}", j.name)))
                .collect::<Vec<_>>();
            (site, frames)
        }
        PartId::Parallel(i) => {
            let p = &parts.parallel[i];
            let site = match rest.as_slice() {
                ["platform"] => Some(Site::Platform),
                [chain, joint] => p
                    .chains
                    .iter()
                    .position(|c| c.name == *chain)
                    .and_then(|c| {
                        let joints = &p.chains[c].serial.joints;
                        joints
                            .iter()
                            .position(|j| j.name == *joint)
                            .map(|k| Site::ChainFrame {
                                chain: c,
                                frame: k + 1,
                            })
                    }),
                _ => None,
            };
            let frames = std::iter::once(format!("{head}.platform"))
                .chain(p.chains.iter().flat_map(|c| {
                    c.serial
                        .joints
                        .iter()
                        .map(move |j| format!("{head}.{}.{}", c.name, j.name))
                }))
                .collect::<Vec<_>>();
            (site, frames)
        }
    };
    if site.is_none() {
        let mut d =
            Diagnostic::new(path, format!("`{}` is not a frame of `{head}`", on.value)).at(at(on));
        d = match did_you_mean(&on.value, frames.iter().map(String::as_str)) {
            Some(s) => d.help(format!("did you mean `{s}`?")),
            None => d.help(format!("the frames of `{head}` are {}", frames.join(", "))),
        };
        cx.push(d);
    }
    site.map(|s| (id, s))
}

/// Rule: `rpy` is 3 angles (`rpy: [0, 90deg]` is rejected).
pub(super) fn rpy(
    cx: &mut Diagnostics,
    path: &str,
    r: &Spanned<Vec<Quantity>>,
) -> Option<Rotation3<f64>> {
    if r.value.len() != 3 {
        cx.push(
            Diagnostic::new(
                path,
                format!(
                    "`rpy` needs 3 angles (roll, pitch, yaw), found {}",
                    r.value.len()
                ),
            )
            .at(at(r)),
        );
        return None;
    }
    let angles: Vec<f64> = r
        .value
        .iter()
        .enumerate()
        .map(|(k, q)| {
            let spanned = Spanned {
                value: *q,
                referenced: r.referenced,
                defined: r.defined,
            };
            scalar(
                cx,
                &format!("{path}[{k}]"),
                Some(&spanned),
                Dimension::Angle,
            )
        })
        .collect();
    Some(Rotation3::from_euler_angles(
        angles[0], angles[1], angles[2],
    ))
}

/// Parents before children: the roots in file order, then breadth first.
fn order(c: &Composition, parts: &Parts) -> Vec<PartId> {
    let mut order: Vec<PartId> = parts
        .all()
        .into_iter()
        .filter(|&p| c.mount_of(p).is_none())
        .collect();
    let mut k = 0;
    while k < order.len() {
        let parent = order[k];
        order.extend(c.children(parent).map(|m| m.part));
        k += 1;
    }
    order
}

/// Rule: the root parts share the world frame, so their gravities are equal (two roots with
/// `[0, -9.81, 0]` and `[0, 0, -9.81]` are rejected; a mounted part's own gravity is for its
/// analysis alone).
fn check_root_gravity(cx: &mut Diagnostics, d: &RobotDesc, c: &Composition, parts: &Parts) {
    let roots: Vec<PartId> = c
        .order
        .iter()
        .copied()
        .filter(|&p| c.mount_of(p).is_none())
        .collect();
    let Some(&first) = roots.first() else { return };
    let g0 = parts.gravity(first);
    for &r in &roots[1..] {
        if (parts.gravity(r) - g0).norm() > 1e-9 * g0.norm() {
            let (path, g) = match r {
                PartId::Serial(i) => (format!("serial[{i}].gravity"), &d.serial[i].gravity),
                PartId::Parallel(i) => (format!("parallel[{i}].gravity"), &d.parallel[i].gravity),
            };
            cx.push(
                Diagnostic::new(path, "the root parts' gravities differ")
                    .at(at(g))
                    .help("parts mounted on nothing share the world frame; give them the same gravity, or mount one on the other under `mounts:`"),
            );
        }
    }
}

/// Without a `task:` list: one group per part that has coordinates of its own (a serial part
/// with task coordinates, every parallel part), named after it.
fn default_task(c: &Composition, parts: &Parts) -> Vec<TaskGroup> {
    c.order
        .iter()
        .filter_map(|&id| {
            let (name, names) = match id {
                PartId::Serial(i) => {
                    let p = &parts.serial[i];
                    let names: Vec<String> = p.task.iter().map(|t| t.name.clone()).collect();
                    if names.is_empty() {
                        return None;
                    }
                    (p.name.clone(), names)
                }
                PartId::Parallel(i) => {
                    let p = &parts.parallel[i];
                    let names = p.motion.coordinate_names().iter().map(|n| (*n).to_string());
                    (p.name.clone(), names.collect())
                }
            };
            let home = match id {
                PartId::Parallel(i) => Some(parts.parallel[i].home.clone()),
                PartId::Serial(_) => None,
            };
            Some(TaskGroup {
                name,
                source: TaskSource::Part(id),
                names,
                home,
            })
        })
        .collect()
}

fn task_group(
    cx: &mut Diagnostics,
    path: &str,
    t: &RobotTaskDesc,
    parts: &Parts,
) -> Option<TaskGroup> {
    let errors_before = cx.len();
    let (source, names) = match (&t.part, &t.frame) {
        (Some(p), None) => {
            let id = part_named(cx, &format!("{path}.part"), p, parts)?;
            if let Some(c) = &t.coordinates {
                cx.push(
                    Diagnostic::new(
                        format!("{path}.coordinates"),
                        "`coordinates` go with `frame`; a `part` group uses the part's own coordinates",
                    )
                    .at(at(c)),
                );
            }
            let names: Vec<String> = match id {
                PartId::Serial(i) => parts.serial[i]
                    .task
                    .iter()
                    .map(|c| c.name.clone())
                    .collect(),
                PartId::Parallel(i) => {
                    let motion = &parts.parallel[i].motion;
                    motion
                        .coordinate_names()
                        .iter()
                        .map(|n| (*n).to_string())
                        .collect()
                }
            };
            // Rule: a serial part's own coordinates exist and determine it (`part: carriage`
            // for a part without `task`, or with fewer task coordinates than joints, is
            // rejected).
            if let PartId::Serial(i) = id
                && names.len() != parts.serial[i].nq()
            {
                cx.push(
                    Diagnostic::new(
                        format!("{path}.part"),
                        format!(
                            "part `{}` has {} task coordinates for {} joints",
                            p.value,
                            names.len(),
                            parts.serial[i].nq()
                        ),
                    )
                    .at(at(p))
                    .help("a `part` group needs the part's own IGM: as many task coordinates as joints; measure a frame with `frame:` instead"),
                );
            }
            (TaskSource::Part(id), names)
        }
        (None, Some(f)) => {
            let (part, site) = site(cx, &format!("{path}.frame"), f, parts)?;
            // Rule: a `frame` group measures a DH frame; on a part written in modified DH or
            // URDF-style joints that is not the link frame the description names, so it is
            // rejected rather than measured in the wrong frame.
            if let (PartId::Serial(i), Site::SerialFrame(k)) = (part, site)
                && !parts.serial[i].link_frames.is_empty()
                && parts.serial[i].link_frame(k) != Frame::identity()
            {
                cx.push(
                    Diagnostic::new(
                        format!("{path}.frame"),
                        format!("a `frame` group on `{}` is not supported yet: the part's joints are not standard DH, and its link frames are not the model's", f.value),
                    )
                    .at(at(f))
                    .help("use the part's own task (`part:`), or write the part in standard DH"),
                );
                return None;
            }
            let Some(coords) = &t.coordinates else {
                cx.push(
                    Diagnostic::new(path, "a `frame` group lists its `coordinates`")
                        .at(at(f))
                        .help("for example `coordinates: [{axis: x}, {axis: y}, {axis: rz, name: phi}]`"),
                );
                return None;
            };
            let coordinates = task(cx, &format!("{path}.coordinates"), Some(coords), 6, false);
            let names = coordinates.iter().map(|c| c.name.clone()).collect();
            let source = TaskSource::Frame {
                part,
                site,
                coordinates,
            };
            (source, names)
        }
        // Rule: a group is either a part's coordinates or a frame's (`part` and `frame`
        // together, or neither, are rejected).
        _ => {
            cx.push(
                Diagnostic::new(path, "a task group has either `part:` or `frame:`")
                    .at(at(&t.name))
                    .help("`part: wrist` for a part's own coordinates, `frame: forearm.flange` with `coordinates` for a frame's pose in the world"),
            );
            return None;
        }
    };
    let home = t
        .home
        .as_ref()
        .map(|h| home(cx, &format!("{path}.home"), h, names.len()));
    let default_home = match source {
        TaskSource::Part(PartId::Parallel(i)) => Some(parts.parallel[i].home.clone()),
        _ => None,
    };
    (cx.len() == errors_before).then(|| TaskGroup {
        name: t.name.value.clone(),
        source,
        names,
        home: home.or(default_home),
    })
}

/// Rule: `home` has one value per coordinate of its group.
fn home(cx: &mut Diagnostics, path: &str, h: &Spanned<Vec<Quantity>>, dim: usize) -> Vec<f64> {
    if h.value.len() != dim {
        cx.push(
            Diagnostic::new(
                path,
                format!(
                    "the group has {dim} coordinates, `home` has {}",
                    h.value.len()
                ),
            )
            .at(at(h)),
        );
        return vec![0.0; dim];
    }
    h.value
        .iter()
        .enumerate()
        .map(|(k, q)| {
            let spanned = Spanned {
                value: *q,
                referenced: h.referenced,
                defined: h.defined,
            };
            // Positions and angles share the list; an angle unit is the user's to write.
            if q.unit.is_some() {
                scalar(
                    cx,
                    &format!("{path}[{k}]"),
                    Some(&spanned),
                    Dimension::Angle,
                )
            } else {
                scalar(
                    cx,
                    &format!("{path}[{k}]"),
                    Some(&spanned),
                    Dimension::Length,
                )
            }
        })
        .collect()
}

/// Rules: group names are unique; each part is determined by exactly the groups that measure
/// it. A `part` group fixes its part; the parts at and above a `frame` group's frame that no
/// `part` group fixes are solved together from the `frame` groups, which must have as many
/// coordinates as those parts have unknowns (serial joints, platform coordinates); every part
/// is fixed one way or the other (a wrist left out of the task is rejected).
fn check_task_determines_parts(
    cx: &mut Diagnostics,
    d: &RobotDesc,
    c: &Composition,
    groups: &[TaskGroup],
    parts: &Parts,
) {
    super::build::check_unique_names(
        cx,
        d.task
            .iter()
            .enumerate()
            .map(|(i, t)| (format!("task[{i}].name"), &t.name)),
        "task group",
    );
    let fixed = Composition::fixed_by_parts(groups);
    for (k, p) in fixed.iter().enumerate() {
        if fixed[..k].contains(p) {
            cx.push(
                Diagnostic::new(
                    format!("task[{k}].part"),
                    "two task groups measure the same part",
                )
                .at(d.task.get(k).and_then(|t| t.part.as_ref()).and_then(at)),
            );
        }
    }
    let solved = c.solved_by_frames(groups);
    let unknowns: usize = solved.iter().map(|&p| parts.dim(p)).sum();
    let equations: usize = groups
        .iter()
        .filter(|g| matches!(g.source, TaskSource::Frame { .. }))
        .map(TaskGroup::dim)
        .sum();
    let location = d.task.first().map(|t| &t.name).and_then(at);
    if unknowns != equations {
        let names: Vec<String> = solved
            .iter()
            .map(|&p| format!("`{}` ({})", part_name(parts, p), parts.dim(p)))
            .collect();
        cx.push(
            Diagnostic::new(
                "task",
                format!(
                    "the `frame` groups have {equations} coordinates for {unknowns} unknowns of {}",
                    if names.is_empty() { "no part".to_string() } else { names.join(", ") }
                ),
            )
            .at(location)
            .help("the whole-robot IGM needs as many coordinates as the parts below the measured frames have joints (serial) or platform coordinates (parallel)"),
        );
    }
    for &p in &c.order {
        if !fixed.contains(&p) && !solved.contains(&p) {
            cx.push(
                Diagnostic::new(
                    "task",
                    format!("no task group determines part `{}`", part_name(parts, p)),
                )
                .at(location)
                .help("add a `part` group for it, or measure a frame of it or of a part mounted on it"),
            );
        }
    }
}

fn part_name<'a>(parts: &'a Parts, id: PartId) -> &'a str {
    match id {
        PartId::Serial(i) => &parts.serial[i].name,
        PartId::Parallel(i) => &parts.parallel[i].name,
    }
}
