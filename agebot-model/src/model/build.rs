//! Validation: from a description to a checked model, reporting every problem found.
//!
//! One function per concept; each rule carries a comment with the rule and the YAML it rejects.
//! Problems go into a [`Diagnostics`] accumulator, so one run reports all of a file's errors.

use super::build_convention::{check_fields, frame};
use super::task::{TaskAxis, TaskCoordinate};
use super::{Body, Dh, IgmMethod, Joint, JointKind, Robot, SerialModel};
use crate::description::{
    self as desc, BodyDesc, Elbow, IgmMethodDesc, JointConvention, JointDesc, JointKindDesc,
    Quantity, RobotDesc, SerialPartDesc, Spanned,
};
use crate::diagnostics::{Diagnostic, Diagnostics, Location};
use nalgebra::{Matrix3, Vector3};
use std::collections::HashMap;

pub(super) use crate::diagnostics::at;

/// The largest magnitude of a number in a description (m, kg, kg m², m/s², rad). Rule: a
/// finite number beyond it is rejected (`a: 1e308`, `mass: 1e300`): no robot is that big, it
/// is a typo or a unit mistake, and products of such numbers overflow to infinity in the models.
pub const MAX_MAGNITUDE: f64 = 1e9;

/// The diagnostic of a number out of range, if `v` is (finite numbers only).
pub(super) fn out_of_range(path: &str, v: f64, location: Option<Location>) -> Option<Diagnostic> {
    (v.abs() > MAX_MAGNITUDE).then(|| {
        Diagnostic::new(
            path,
            format!("`{v:e}` is out of range: numbers in a description are at most 1e9 in magnitude"),
        )
        .at(location)
        .help("lengths are in m, masses in kg, inertias in kg m², gravity in m/s²; a value this large is a typo or a unit mistake")
    })
}

/// Builds the checked robot, or returns every problem of the description.
pub(super) fn robot(d: &RobotDesc) -> Result<Robot, Vec<Diagnostic>> {
    let mut cx = Diagnostics::default();
    // Rule: the robot has a name. `name: ""` is rejected.
    if d.name.value.trim().is_empty() {
        cx.push(Diagnostic::new("name", "the robot's name is empty").at(at(&d.name)));
    }
    // Rule: a robot has at least one part; `serial: []` alone describes nothing.
    if d.serial.is_empty() && d.parallel.is_empty() {
        cx.push(
            Diagnostic::new("serial", "the robot has no parts")
                .at(at(&d.name))
                .help("add a serial part under `serial:` (see docs/robot-format.md)"),
        );
    }
    // Serial and parallel parts share one namespace; in file order, so that a duplicate is
    // reported at its second occurrence.
    let mut parts: Vec<_> = d
        .serial
        .iter()
        .enumerate()
        .map(|(i, p)| (format!("serial[{i}].name"), &p.name))
        .collect();
    parts.extend(
        d.parallel
            .iter()
            .enumerate()
            .map(|(i, p)| (format!("parallel[{i}].name"), &p.name)),
    );
    parts.sort_by_key(|(_, name)| at(name));
    check_unique_names(&mut cx, parts.into_iter(), "part");
    let serial: Vec<_> = d
        .serial
        .iter()
        .enumerate()
        .map(|(i, p)| serial_part(&mut cx, &format!("serial[{i}]"), p))
        .collect();
    let parallel = super::build_parallel::parts(&mut cx, &d.parallel);
    if !cx.is_empty() {
        return Err(cx.into_sorted());
    }
    let serial: Vec<SerialModel> = serial.into_iter().flatten().collect();
    let parts = super::build_composition::Parts {
        serial: &serial,
        parallel: &parallel,
    };
    let composition = super::build_composition::composition(&mut cx, d, &parts);
    if !cx.is_empty() {
        return Err(cx.into_sorted());
    }
    Ok(Robot {
        name: d.name.value.clone(),
        description: d.description.clone(),
        serial,
        parallel,
        composition,
    })
}

/// Rule: names are unique in their scope (parts in a robot, joints in a part):
/// two joints named `theta1` are rejected at the second one.
pub(super) fn check_unique_names<'a>(
    cx: &mut Diagnostics,
    names: impl Iterator<Item = (String, &'a Spanned<String>)>,
    what: &str,
) {
    let mut seen: HashMap<&str, Option<Location>> = HashMap::new();
    for (path, name) in names {
        if name.value.trim().is_empty() {
            cx.push(Diagnostic::new(path, format!("the {what} name is empty")).at(at(name)));
            continue;
        }
        if let Some(first) = seen.get(name.value.as_str()) {
            let first = first.map_or(String::new(), |l| {
                format!(" (first defined at line {})", l.line)
            });
            cx.push(
                Diagnostic::new(
                    path,
                    format!("duplicate {what} name `{}`{first}", name.value),
                )
                .at(at(name))
                .help(format!("give each {what} its own name")),
            );
        } else {
            seen.insert(name.value.as_str(), at(name));
        }
    }
}

fn serial_part(cx: &mut Diagnostics, path: &str, p: &SerialPartDesc) -> Option<SerialModel> {
    let errors_before = cx.len();
    let gravity = gravity(cx, &format!("{path}.gravity"), &p.gravity);
    // Rule: a serial part has at least one joint. `joints: []` is rejected.
    if p.joints.value.is_empty() {
        cx.push(
            Diagnostic::new(format!("{path}.joints"), "the part has no joints").at(at(&p.joints)),
        );
    }
    check_unique_names(
        cx,
        p.joints
            .value
            .iter()
            .enumerate()
            .map(|(j, joint)| (format!("{path}.joints[{j}].name"), &joint.name)),
        "joint",
    );
    let convention = p
        .convention
        .as_ref()
        .map_or(JointConvention::Dh, |c| c.value);
    let mut joints = Vec::new();
    let mut links = Vec::new();
    let mut axes = Vec::new();
    for (j, jd) in p.joints.value.iter().enumerate() {
        let jpath = format!("{path}.joints[{j}]");
        check_fields(cx, &jpath, jd, convention);
        if convention == JointConvention::Urdf {
            let joint = urdf_joint(cx, &jpath, jd);
            axes.extend(super::build_convention::axis_joint(cx, &jpath, jd));
            joints.push(joint);
        } else {
            joints.push(joint(cx, &jpath, jd));
        }
        links.push(
            jd.link
                .as_ref()
                .map_or_else(Body::massless, |b| body(cx, &format!("{jpath}.link"), b)),
        );
    }
    let payload = p
        .payload
        .as_ref()
        .map_or_else(Body::massless, |b| body(cx, &format!("{path}.payload"), b));
    let task = task(
        cx,
        &format!("{path}.task"),
        p.task.as_ref(),
        joints.len(),
        true,
    );
    let igm = igm(cx, path, p, &joints, &task);
    let tool = p
        .tool
        .as_ref()
        .and_then(|t| frame(cx, &format!("{path}.tool"), t, "a tool's"));
    let base = p
        .base
        .as_ref()
        .and_then(|b| frame(cx, &format!("{path}.base"), b, "a base's"));
    // Rule: the closed form of eqs. 5-8 solves for the flange in F_0, so a part with a tool
    // frame, a base frame or joints that are not standard DH uses the numeric IGM
    // (`tool:` with `igm: {method: planar_prrr}` is rejected).
    if let (IgmMethod::PlanarPrrr { .. }, Some(method)) = (igm, p.igm.as_ref().map(|i| &i.method)) {
        let reason = if p.tool.is_some() {
            Some(("a tool frame", "drop `tool:` and solve for the flange"))
        } else if p.base.is_some() {
            Some((
                "a base frame",
                "drop `base:` and place the part with a mount",
            ))
        } else if convention != JointConvention::Dh {
            Some((
                "joints that are not standard DH",
                "write the joints as standard DH rows",
            ))
        } else {
            None
        };
        if let Some((what, alternative)) = reason {
            cx.push(
                Diagnostic::new(
                    format!("{path}.igm.method"),
                    format!(
                        "{what} needs the numeric IGM: `planar_prrr` solves for the flange in F_0"
                    ),
                )
                .at(at(method))
                .help(format!("use `method: numeric`, or {alternative}")),
            );
        }
    }
    if cx.len() > errors_before {
        return None;
    }
    let chain =
        super::build_convention::to_dh(convention, joints, links, payload, &axes, base, tool);
    let model = SerialModel {
        name: p.name.value.clone(),
        base: chain.base,
        joints: chain.joints,
        links: chain.links,
        payload: chain.payload,
        gravity: gravity?,
        task,
        igm,
        tool: chain.tool,
        link_frames: chain.link_frames,
    };
    check_task_controllable(cx, &format!("{path}.task"), p.task.as_ref(), &model);
    // A coordinate the chain cannot move at all is reported as such, not as inexact.
    if cx.len() == errors_before {
        check_planar_angles(cx, &format!("{path}.task"), p.task.as_ref(), &model);
    }
    (cx.len() == errors_before).then_some(model)
}

/// Rule: gravity is 3 finite numbers, not all zero (`gravity: [0, -9.81]` and
/// `gravity: [0, 0, 0]` are rejected: statics would be meaningless).
pub(super) fn gravity(
    cx: &mut Diagnostics,
    path: &str,
    g: &Spanned<Vec<f64>>,
) -> Option<Vector3<f64>> {
    let v = vector3(cx, path, g, "gravity (m/s²)")?;
    if v.norm() == 0.0 {
        cx.push(
            Diagnostic::new(path, "gravity is zero")
                .at(at(g))
                .help("give the gravitational acceleration in the part's base frame, e.g. `[0, -9.81, 0]` when y points up"),
        );
        return None;
    }
    Some(v)
}

/// Rule: a 3-vector has exactly 3 finite numbers (`cg: [0.1, 0]` is rejected).
pub(super) fn vector3(
    cx: &mut Diagnostics,
    path: &str,
    v: &Spanned<Vec<f64>>,
    what: &str,
) -> Option<Vector3<f64>> {
    if v.value.len() != 3 {
        cx.push(
            Diagnostic::new(
                path,
                format!("{what} needs 3 numbers, found {}", v.value.len()),
            )
            .at(at(v)),
        );
        return None;
    }
    if let Some((k, bad)) = v.value.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        cx.push(
            Diagnostic::new(
                format!("{path}[{k}]"),
                format!("{what}: `{bad}` is not a finite number"),
            )
            .at(at(v)),
        );
        return None;
    }
    if let Some(d) = v
        .value
        .iter()
        .enumerate()
        .find_map(|(k, x)| out_of_range(&format!("{path}[{k}]"), *x, at(v)))
    {
        cx.push(d);
        return None;
    }
    Some(Vector3::new(v.value[0], v.value[1], v.value[2]))
}

/// What a DH field measures, for unit checks.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Dimension {
    Length,
    Angle,
}

/// Rule: a number is finite, and carries an angle unit only if it is an angle
/// (`a: 90deg` is rejected; `alpha: 90deg` and `alpha: 1.5707963267948966` are fine).
pub(super) fn scalar(
    cx: &mut Diagnostics,
    path: &str,
    q: Option<&Spanned<Quantity>>,
    dim: Dimension,
) -> f64 {
    let Some(q) = q else { return 0.0 };
    if !q.value.value.is_finite() {
        cx.push(
            Diagnostic::new(path, format!("`{}` is not a finite number", q.value.value)).at(at(q)),
        );
        return 0.0;
    }
    if let Some(d) = out_of_range(path, q.value.value, at(q)) {
        cx.push(d);
        return 0.0;
    }
    if dim == Dimension::Length && q.value.unit.is_some() {
        cx.push(
            Diagnostic::new(path, "a length cannot have an angle unit")
                .at(at(q))
                .help("lengths are plain numbers in metres"),
        );
    }
    if dim == Dimension::Angle
        && q.value.unit.is_none()
        && q.value.value.abs() > 2.0 * std::f64::consts::TAU
    {
        cx.push(
            Diagnostic::new(
                path,
                format!(
                    "angle {} rad is more than two turns; it looks like degrees",
                    q.value.value
                ),
            )
            .at(at(q))
            .help(format!(
                "angles are in radians; write `{}deg` for degrees",
                q.value.value
            )),
        );
    }
    q.value.si()
}

pub(super) fn joint(cx: &mut Diagnostics, path: &str, j: &JointDesc) -> Joint {
    let kind = match j.kind.value {
        JointKindDesc::Revolute => JointKind::Revolute,
        JointKindDesc::Prismatic => JointKind::Prismatic,
    };
    // Rule: the variable's own DH field is not written; a constant is an `offset`.
    // `type: revolute` with `theta: 10deg` is rejected (is it a fixed angle or an offset?).
    let (variable_field, variable) = match kind {
        JointKind::Revolute => ("theta", j.theta.as_ref()),
        JointKind::Prismatic => ("d", j.d.as_ref()),
    };
    if let Some(v) = variable {
        cx.push(
            Diagnostic::new(
                format!("{path}.{variable_field}"),
                format!(
                    "`{variable_field}` is the variable of a {} joint",
                    kind_name(kind)
                ),
            )
            .at(at(v))
            .help(format!(
                "write a constant added to the variable as `offset:`, e.g. `offset: {}`",
                if kind == JointKind::Revolute {
                    "90deg"
                } else {
                    "0.1"
                }
            )),
        );
    }
    let offset_dim = if kind == JointKind::Revolute {
        Dimension::Angle
    } else {
        Dimension::Length
    };
    let offset = scalar(cx, &format!("{path}.offset"), j.offset.as_ref(), offset_dim);
    let mut dh = Dh {
        theta: scalar(
            cx,
            &format!("{path}.theta"),
            j.theta.as_ref(),
            Dimension::Angle,
        ),
        d: scalar(cx, &format!("{path}.d"), j.d.as_ref(), Dimension::Length),
        a: scalar(cx, &format!("{path}.a"), j.a.as_ref(), Dimension::Length),
        alpha: scalar(
            cx,
            &format!("{path}.alpha"),
            j.alpha.as_ref(),
            Dimension::Angle,
        ),
    };
    match kind {
        JointKind::Revolute => dh.theta = offset,
        JointKind::Prismatic => dh.d = offset,
    }
    let mut joint = Joint::new(j.name.value.clone(), kind, dh);
    if let Some(l) = &j.limits {
        joint.limits = super::limits::limits(cx, &format!("{path}.limits"), l, kind);
    }
    joint
}

/// A URDF-style joint's name, type and limits; its DH row is found when the chain is lowered.
pub(super) fn urdf_joint(cx: &mut Diagnostics, path: &str, j: &JointDesc) -> Joint {
    let kind = match j.kind.value {
        JointKindDesc::Revolute => JointKind::Revolute,
        JointKindDesc::Prismatic => JointKind::Prismatic,
    };
    let mut joint = Joint::new(
        j.name.value.clone(),
        kind,
        super::build_convention::zero_row(),
    );
    if let Some(l) = &j.limits {
        joint.limits = super::limits::limits(cx, &format!("{path}.limits"), l, kind);
    }
    joint
}

fn kind_name(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "revolute",
        JointKind::Prismatic => "prismatic",
    }
}

/// Rules: mass is finite and `>= 0` (`mass: -3` is rejected); the centre of gravity is a
/// 3-vector; the inertia, if given, is 3x3, finite, symmetric and positive semi-definite
/// (`inertia: [[1, 2, 0], [0, 1, 0], [0, 0, 1]]` is rejected as non-symmetric).
pub(super) fn body(cx: &mut Diagnostics, path: &str, b: &BodyDesc) -> Body {
    let mass_path = format!("{path}.mass");
    let mass = b.mass.value;
    if !mass.is_finite() {
        cx.push(
            Diagnostic::new(mass_path, format!("mass `{mass}` is not a finite number"))
                .at(at(&b.mass)),
        );
    } else if let Some(d) = out_of_range(&mass_path, mass, at(&b.mass)) {
        cx.push(d);
    } else if mass < 0.0 {
        cx.push(
            Diagnostic::new(mass_path, format!("mass {mass} kg is negative"))
                .at(at(&b.mass))
                .help("masses are in kg and cannot be negative; a massless link omits `link:`"),
        );
    }
    let cg =
        b.cg.as_ref()
            .and_then(|cg| vector3(cx, &format!("{path}.cg"), cg, "a centre of gravity (m)"))
            .unwrap_or_else(Vector3::zeros);
    let inertia = b
        .inertia
        .as_ref()
        .and_then(|i| inertia(cx, &format!("{path}.inertia"), i))
        .unwrap_or_else(Matrix3::zeros);
    Body { mass, cg, inertia }
}

fn inertia(cx: &mut Diagnostics, path: &str, i: &Spanned<Vec<Vec<f64>>>) -> Option<Matrix3<f64>> {
    let rows = &i.value;
    if rows.len() != 3 || rows.iter().any(|r| r.len() != 3) {
        let shape: Vec<String> = rows.iter().map(|r| r.len().to_string()).collect();
        cx.push(
            Diagnostic::new(
                path,
                format!(
                    "an inertia is 3 rows of 3 numbers, found {} rows of [{}]",
                    rows.len(),
                    shape.join(", ")
                ),
            )
            .at(at(i))
            .help("write `inertia: [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]` in kg m²"),
        );
        return None;
    }
    if rows.iter().flatten().any(|x| !x.is_finite()) {
        cx.push(Diagnostic::new(path, "the inertia has a non-finite number").at(at(i)));
        return None;
    }
    if let Some(d) = rows
        .iter()
        .flatten()
        .find_map(|x| out_of_range(path, *x, at(i)))
    {
        cx.push(d);
        return None;
    }
    let m = Matrix3::from_fn(|r, c| rows[r][c]);
    let scale = m.abs().max().max(f64::MIN_POSITIVE);
    let asymmetry = (m - m.transpose()).abs().max();
    if asymmetry > 1e-9 * scale {
        cx.push(
            Diagnostic::new(path, format!("the inertia is not symmetric (largest |I[r][c] - I[c][r]| = {asymmetry:e})"))
                .at(at(i))
                .help("an inertia matrix about the centre of gravity is symmetric: I[0][1] = I[1][0], ..."),
        );
        return None;
    }
    if let Some(smallest) = super::body::negative_principal_moment(&m) {
        cx.push(
            Diagnostic::new(path, format!("the inertia is not positive semi-definite (smallest eigenvalue {smallest:e} kg m²)"))
                .at(at(i))
                .help("a physical body's principal moments are positive or zero (a thin rod's smallest is 0); check signs of the products of inertia"),
        );
        return None;
    }
    Some(m)
}

/// Rules: task axes are distinct (no two coordinates on one velocity row), at most one per
/// joint, and a rotation's `zero` is an angle (`task: [{axis: x}, {axis: x}]` is rejected; so is
/// `zero:` on a position axis). An `orientation` entry names its chart (`convention: rpy`) and
/// stands for three coordinates (`roll`, `pitch`, `yaw`, or its `names`); `orientation_allowed`
/// is false where the consumer has no SO(3) residual yet (whole-robot `frame` groups).
pub(super) fn task(
    cx: &mut Diagnostics,
    path: &str,
    t: Option<&Spanned<Vec<desc::TaskCoordinateDesc>>>,
    nq: usize,
    orientation_allowed: bool,
) -> Vec<TaskCoordinate> {
    let Some(t) = t else { return Vec::new() };
    let count: usize = t.value.iter().map(|c| task_entry_width(c.axis.value)).sum();
    if count > nq {
        cx.push(
            Diagnostic::new(path, format!("{count} task coordinates for {nq} joints"))
                .at(at(t))
                .help("a chain controls at most as many task coordinates as it has joints (an `orientation` entry is three)"),
        );
    }
    let mut out: Vec<TaskCoordinate> = Vec::new();
    for (k, c) in t.value.iter().enumerate() {
        let cpath = format!("{path}[{k}]");
        let axes: Vec<TaskAxis> = match c.axis.value {
            desc::TaskAxis::X => vec![TaskAxis::X],
            desc::TaskAxis::Y => vec![TaskAxis::Y],
            desc::TaskAxis::Z => vec![TaskAxis::Z],
            desc::TaskAxis::Rx => vec![TaskAxis::Rx],
            desc::TaskAxis::Ry => vec![TaskAxis::Ry],
            desc::TaskAxis::Rz => vec![TaskAxis::Rz],
            desc::TaskAxis::Orientation => vec![TaskAxis::Roll, TaskAxis::Pitch, TaskAxis::Yaw],
        };
        let orientation = c.axis.value == desc::TaskAxis::Orientation;
        if orientation && !orientation_allowed {
            cx.push(
                Diagnostic::new(
                    format!("{cpath}.axis"),
                    "an `orientation` entry is not supported in a whole-robot `frame` group yet",
                )
                .at(at(&c.axis))
                .help("measure a planar frame's angle with `rx`, `ry` or `rz`, or give the part its own `orientation` task"),
            );
        }
        match (&c.convention, orientation) {
            (None, true) => cx.push(
                Diagnostic::new(
                    format!("{cpath}.convention"),
                    "an `orientation` entry needs its chart: `convention: rpy`",
                )
                .at(at(&c.axis))
                .help("`rpy` is URDF's roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll) (docs/robot-format.md)"),
            ),
            (Some(conv), false) => cx.push(
                Diagnostic::new(
                    format!("{cpath}.convention"),
                    "`convention` only applies to an `orientation` entry",
                )
                .at(at(conv)),
            ),
            _ => {}
        }
        if let (Some(names), false) = (&c.names, orientation) {
            cx.push(
                Diagnostic::new(
                    format!("{cpath}.names"),
                    "`names` only applies to an `orientation` entry; name one coordinate with `name`",
                )
                .at(at(names)),
            );
        }
        if let (Some(name), true) = (&c.name, orientation) {
            cx.push(
                Diagnostic::new(
                    format!("{cpath}.name"),
                    "an `orientation` entry has three coordinates: name them with `names: [roll, pitch, yaw]`",
                )
                .at(at(name)),
            );
        }
        if let Some(names) = c
            .names
            .as_ref()
            .filter(|n| orientation && n.value.len() != 3)
        {
            cx.push(
                Diagnostic::new(
                    format!("{cpath}.names"),
                    format!(
                        "an `orientation` entry has 3 coordinates, `names` gives {}",
                        names.value.len()
                    ),
                )
                .at(at(names)),
            );
        }
        for axis in &axes {
            if let Some(o) = out
                .iter()
                .find(|o| o.axis.jacobian_row() == axis.jacobian_row())
            {
                let message = if o.axis == *axis {
                    format!("task axis `{}` is listed twice", axis.as_str())
                } else {
                    format!(
                        "task axes `{}` and `{}` both control the angular velocity about {} of F_0",
                        o.axis.as_str(),
                        axis.as_str(),
                        ["x", "y", "z"][axis.jacobian_row() - 3]
                    )
                };
                cx.push(Diagnostic::new(format!("{cpath}.axis"), message).at(at(&c.axis)));
                break;
            }
        }
        if let (Some(z), false) = (&c.zero, axes[0].is_planar_angle()) {
            cx.push(
                Diagnostic::new(
                    format!("{cpath}.zero"),
                    "`zero` only applies to the planar rotation axes (rx, ry, rz)",
                )
                .at(at(z)),
            );
        }
        let zero = scalar(
            cx,
            &format!("{cpath}.zero"),
            c.zero.as_ref(),
            Dimension::Angle,
        );
        for (i, axis) in axes.into_iter().enumerate() {
            let name = match (&c.name, &c.names) {
                (Some(n), _) if !orientation => n.value.clone(),
                (_, Some(n)) if orientation && n.value.len() == 3 => n.value[i].clone(),
                _ => axis.as_str().to_string(),
            };
            out.push(TaskCoordinate { axis, name, zero });
        }
    }
    out
}

/// How many task coordinates a task entry stands for.
fn task_entry_width(axis: desc::TaskAxis) -> usize {
    if axis == desc::TaskAxis::Orientation {
        3
    } else {
        1
    }
}

/// The index of the task entry (in the YAML list) that model coordinate `k` comes from.
fn task_entry_of(t: &[desc::TaskCoordinateDesc], k: usize) -> usize {
    let mut first = 0;
    for (i, c) in t.iter().enumerate() {
        first += task_entry_width(c.axis.value);
        if k < first {
            return i;
        }
    }
    t.len().saturating_sub(1)
}

/// Rule: the planar angles `rx`, `ry`, `rz` are exact, i.e. every revolute joint turns the
/// flange about that axis of F_0. Then the flange rotation is `Rot(axis, sum of angles) R(0)`
/// at every configuration (by induction along the chain: a joint whose axis is the common one
/// at q = 0 keeps it whatever the joints before it do), so the joint axes at q = 0 decide. On
/// any other chain the angle read by `atan2` is not the flange's rotation (the three `rx`, `ry`,
/// `rz` of a 6R arm do not even define one), and the spatial form is named instead.
fn check_planar_angles(
    cx: &mut Diagnostics,
    path: &str,
    t: Option<&Spanned<Vec<desc::TaskCoordinateDesc>>>,
    model: &SerialModel,
) {
    let Some(t) = t else { return };
    let mut data = crate::runtime::SerialData::<f64>::new(model);
    crate::runtime::forward_kinematics(model, &mut data, &vec![0.0; model.nq()]);
    for (k, c) in model.task.iter().enumerate() {
        if !c.axis.is_planar_angle() {
            continue;
        }
        let mut axis = nalgebra::Vector3::zeros();
        axis[c.axis.jacobian_row() - 3] = 1.0;
        let off = model.joints.iter().enumerate().find(|(j, joint)| {
            joint.kind == crate::model::JointKind::Revolute
                && data.frames[*j].z_axis().cross(&axis).norm() > 1e-9
        });
        if let Some((j, joint)) = off {
            let z = data.frames[j].z_axis();
            let entry = task_entry_of(&t.value, k);
            cx.push(
                Diagnostic::new(
                    format!("{path}[{entry}].axis"),
                    format!(
                        "task axis `{}` is the flange's angle about {} of F_0, exact only when every revolute joint turns about that axis; joint `{}` turns about ({:.3}, {:.3}, {:.3}) at q = 0",
                        c.axis.as_str(),
                        &c.axis.as_str()[1..],
                        joint.name,
                        z.x + 0.0,
                        z.y + 0.0,
                        z.z + 0.0
                    ),
                )
                .at(at(&t.value[entry].axis))
                .help("for a chain that turns its flange about several axes, give the whole orientation as one entry: `{axis: orientation, convention: rpy}` (roll, pitch, yaw; docs/robot-format.md)"),
            );
        }
    }
}

/// Rule: every task coordinate can be moved by the chain, independently of the others. Checked
/// on the Jacobian's task rows at a handful of pseudo-random configurations: a chain whose
/// joint axes are all parallel to z cannot control `rx`, and is rejected with the axis named.
fn check_task_controllable(
    cx: &mut Diagnostics,
    path: &str,
    t: Option<&Spanned<Vec<desc::TaskCoordinateDesc>>>,
    model: &SerialModel,
) {
    let Some(t) = t else { return };
    if model.task.is_empty() || model.task.len() > model.nq() {
        return;
    }
    let rows = model.task_rows();
    let mut data = crate::runtime::SerialData::<f64>::new(model);
    let mut best_rank = 0;
    let mut moved = vec![false; rows.len()];
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    for _ in 0..8 {
        let q: Vec<f64> = (0..model.nq())
            .map(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                #[allow(clippy::cast_precision_loss, reason = "a uniform sample in [-1, 1)")]
                let u = (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                2.5 * u
            })
            .collect();
        let j = crate::runtime::compute_jacobian(model, &mut data, &q);
        let task_j = nalgebra::DMatrix::from_fn(rows.len(), model.nq(), |r, c| j[(rows[r], c)]);
        for (r, m) in moved.iter_mut().enumerate() {
            *m |= task_j.row(r).norm() > 1e-9;
        }
        let sv = task_j.svd(false, false).singular_values;
        let scale = sv.max().max(f64::MIN_POSITIVE);
        best_rank = best_rank.max(sv.iter().filter(|s| **s > 1e-9 * scale).count());
    }
    for (k, m) in moved.iter().enumerate() {
        if !m {
            cx.push(
                Diagnostic::new(format!("{path}[{}].axis", task_entry_of(&t.value, k)), format!("the chain cannot move its flange along task axis `{}`", model.task[k].axis.as_str()))
                    .at(at(&t.value[task_entry_of(&t.value, k)].axis))
                    .help("choose task axes the joints can move, e.g. `rz` for a planar arm whose joint axes are along z"),
            );
        }
    }
    if moved.iter().all(|m| *m) && best_rank < rows.len() {
        cx.push(
            Diagnostic::new(path, format!("the task coordinates are not independent: their Jacobian rows have rank {best_rank} < {}", rows.len()))
                .at(at(t))
                .help("remove a task coordinate the others already determine"),
        );
    }
}

/// Rules: the closed-form IGM `planar_prrr` needs the structure it solves (paper eqs. 5–8):
/// joints P, R, R, R, every `alpha` zero (all axes parallel), and the task `[x, y, z, rz]`;
/// `elbow:` only applies to it.
fn igm(
    cx: &mut Diagnostics,
    path: &str,
    p: &SerialPartDesc,
    joints: &[Joint],
    task: &[TaskCoordinate],
) -> IgmMethod {
    let Some(igm) = &p.igm else {
        return IgmMethod::Numeric;
    };
    let mpath = format!("{path}.igm.method");
    match igm.method.value {
        IgmMethodDesc::Numeric => {
            if let Some(e) = &igm.elbow {
                cx.push(
                    Diagnostic::new(
                        format!("{path}.igm.elbow"),
                        "`elbow` only applies to the closed-form `planar_prrr` IGM",
                    )
                    .at(at(e)),
                );
            }
            IgmMethod::Numeric
        }
        IgmMethodDesc::PlanarPrrr => {
            if let Some(why) = super::serial::planar_prrr_misfit(joints, task) {
                cx.push(
                    Diagnostic::new(
                        mpath,
                        format!(
                            "the closed-form IGM `planar_prrr` does not apply to this chain: {why}"
                        ),
                    )
                    .at(at(&igm.method))
                    .help("use `method: numeric` for other chains"),
                );
            }
            let elbow_positive = igm
                .elbow
                .as_ref()
                .is_none_or(|e| e.value == Elbow::Positive);
            IgmMethod::PlanarPrrr { elbow_positive }
        }
    }
}
