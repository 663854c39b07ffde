//! Writing the folded chain as agebot's YAML: a serial part with `convention: urdf`, every
//! number in full precision (Rust's shortest representation that reads back to the same
//! `f64`), and comments that say what the import did.

use super::fold::Folded;
use super::rigid_body::MassProperties;
use crate::math::Frame;
use crate::runtime::rotation_to_rpy;
use nalgebra::{Matrix3, Vector3};
use std::fmt::Write as _;

/// The gravity written when none is given (URDF has none): standard gravity along -z of the
/// root link's frame, z up as ROS's REP 103 has it.
pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// The longest list of names written in one comment before "and N more".
const LISTED: usize = 12;

/// What the YAML says besides the folded chain.
pub struct Header<'a> {
    /// The file the URDF was read from, as shown in messages.
    pub source_name: &'a str,
    /// The URDF's `<robot name>`: the description's `name`.
    pub robot: &'a str,
    /// The part's name.
    pub part: &'a str,
    /// The root, base and tip links' names.
    pub root: &'a str,
    /// The base link.
    pub base: &'a str,
    /// The tip link.
    pub tip: &'a str,
    /// The gravity given on the command line (`--gravity`), in the root link's frame; `None`
    /// for [`GRAVITY`].
    pub gravity: Option<[f64; 3]>,
}

/// A number as the YAML reads it back exactly: `0` for zero (either sign), otherwise Rust's
/// shortest round-trip form (`0.089159`, `1e-17`).
fn number(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else {
        let s = format!("{v:?}");
        s.strip_suffix(".0").map_or(s.clone(), str::to_string)
    }
}

fn list(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| number(*v)).collect();
    format!("[{}]", items.join(", "))
}

fn vector(v: &Vector3<f64>) -> String {
    list(&[v.x, v.y, v.z])
}

fn matrix(m: &Matrix3<f64>) -> String {
    let rows: Vec<String> = (0..3)
        .map(|r| list(&[m[(r, 0)], m[(r, 1)], m[(r, 2)]]))
        .collect();
    format!("[{}]", rows.join(", "))
}

/// A name as a YAML scalar: plain when it is a simple identifier YAML reads as a string,
/// double-quoted (escaped) otherwise.
fn scalar(name: &str) -> String {
    let simple = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-' || c == '.');
    let keyword = matches!(
        name.to_ascii_lowercase().as_str(),
        "true" | "false" | "null" | "yes" | "no" | "on" | "off" | "y" | "n"
    );
    if simple && !keyword {
        return name.to_string();
    }
    let mut out = String::from("\"");
    for c in name.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04x}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Text for a comment: one line, no control characters.
fn comment_text(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

/// `a, b, c` or `a, b, ... and N more`.
fn names(items: &[String]) -> String {
    let shown: Vec<String> = items.iter().take(LISTED).map(|n| comment_text(n)).collect();
    if items.len() > LISTED {
        format!("{}, and {} more", shown.join(", "), items.len() - LISTED)
    } else {
        shown.join(", ")
    }
}

/// `{xyz: [...], rpy: [...]}` of a frame (the zero parts left out); `None` for the identity.
fn pose(frame: &Frame<f64>) -> Option<String> {
    let rpy = rotation_to_rpy(&frame.rot);
    let mut parts = Vec::new();
    if frame.pos != Vector3::zeros() {
        parts.push(format!("xyz: {}", vector(&frame.pos)));
    }
    if frame.rot != Matrix3::identity() {
        parts.push(format!("rpy: {}", list(&rpy)));
    }
    (!parts.is_empty()).then(|| format!("{{{}}}", parts.join(", ")))
}

fn body(out: &mut String, b: &MassProperties) {
    if b.is_zero() {
        return;
    }
    let _ = writeln!(out, "        link:");
    let _ = writeln!(out, "          mass: {}", number(b.mass));
    if b.cg != Vector3::zeros() {
        let _ = writeln!(out, "          cg: {}", vector(&b.cg));
    }
    if b.inertia != Matrix3::zeros() {
        // Symmetric by construction; written symmetric exactly (the products of rounding in
        // R I Rᵀ may differ in the last bit).
        let sym = (b.inertia + b.inertia.transpose()) * 0.5;
        let _ = writeln!(out, "          inertia: {}", matrix(&sym));
    }
}

/// The description's text.
#[must_use]
pub fn write(header: &Header<'_>, folded: &Folded) -> String {
    let mut out = String::new();
    let h = header;
    let _ = writeln!(
        out,
        "# Imported by `agebot import` from {} (URDF robot `{}`): the chain from link `{}` to link `{}`.",
        comment_text(h.source_name),
        comment_text(h.robot),
        comment_text(h.base),
        comment_text(h.tip)
    );
    out.push_str(
        "# Joints in URDF's form (`convention: urdf`, docs/robot-format.md): `origin` is the joint frame in the\n\
         # previous link's frame, the motion is about or along `axis`; each link's mass properties are\n\
         # in its joint frame, URDF's inertial rotation folded in (I = R I_urdf R^T).\n",
    );
    let gravity = h.gravity.unwrap_or(GRAVITY);
    if h.gravity.is_some() {
        let _ = writeln!(
            out,
            "# Gravity: URDF states none; {} m/s² in the root link `{}`'s frame, as given (--gravity).",
            list(&gravity),
            comment_text(h.root)
        );
    } else {
        let _ = writeln!(
            out,
            "# Gravity: URDF states none; {} m/s² in the root link `{}`'s frame, z up as in ROS (REP 103).",
            list(&gravity),
            comment_text(h.root)
        );
    }
    if h.base != h.root {
        let _ = writeln!(
            out,
            "# --base `{}`: its pose in the root link (the joints above it at zero) is `base:`, so pose and\n\
             # gravity stay in the root link's frame; the links above it are left out.",
            comment_text(h.base)
        );
    }
    if !folded.fixed_on_chain.is_empty() {
        let _ = writeln!(
            out,
            "# Fixed joints folded into the next joint's origin (after the last joint: into `tool`, the tip\n\
             # link's frame): {}.",
            names(&folded.fixed_on_chain)
        );
    }
    let lumped: Vec<String> = folded
        .joints
        .iter()
        .filter(|j| j.links.len() > 1)
        .map(|j| format!("{} carries {}", j.name, j.links.join(" + ")))
        .collect();
    if !lumped.is_empty() {
        let _ = writeln!(
            out,
            "# Links fixed to a moving link or hanging off the chain, lumped into it (parallel-axis theorem):\n\
             # {}.",
            names(&lumped)
        );
    }
    if !folded.locked.is_empty() {
        let _ = writeln!(
            out,
            "# Joints off the chain, locked at zero: {}.",
            names(&folded.locked)
        );
    }
    if folded.static_mass > 0.0 {
        let _ = writeln!(
            out,
            "# Left out: {} kg on links that no joint of the chain moves (the base and what is fixed to it).",
            number(folded.static_mass)
        );
    }
    if folded.with_geometry > 0 {
        let _ = writeln!(
            out,
            "# Ignored: the visual and collision geometry (meshes, shapes) of {} link{}.",
            folded.with_geometry,
            if folded.with_geometry == 1 { "" } else { "s" }
        );
    }
    let _ = writeln!(out, "name: {}", scalar(h.robot));
    let _ = writeln!(out, "serial:");
    let _ = writeln!(out, "  - name: {}", scalar(h.part));
    let _ = writeln!(out, "    convention: urdf");
    if let Some(base) = pose(&folded.base) {
        let _ = writeln!(out, "    base: {base}");
    }
    let _ = writeln!(out, "    gravity: {}", list(&gravity));
    let _ = writeln!(out, "    joints:");
    for j in &folded.joints {
        let _ = writeln!(out, "      - name: {}", scalar(&j.name));
        let kind = if j.prismatic { "prismatic" } else { "revolute" };
        let _ = writeln!(out, "        type: {kind}");
        if let Some(origin) = pose(&j.origin) {
            let _ = writeln!(out, "        origin: {origin}");
        }
        let _ = writeln!(out, "        axis: {}", vector(&j.axis));
        let l = &j.limits;
        let mut limits = Vec::new();
        if let Some((lo, hi)) = l.position {
            limits.push(format!("position: {}", list(&[lo, hi])));
        }
        if let Some(v) = l.velocity {
            limits.push(format!("velocity: {}", number(v)));
        }
        if let Some(e) = l.effort {
            limits.push(format!("effort: {}", number(e)));
        }
        if !limits.is_empty() {
            let _ = writeln!(out, "        limits: {{{}}}", limits.join(", "));
        }
        body(&mut out, &j.body);
    }
    if let Some(tool) = pose(&folded.tool) {
        let _ = writeln!(out, "    tool: {tool}");
    }
    // A spatial arm of six joints gets the pose task (position and orientation) and the
    // numeric IGM; other arms have no square spatial task, so none is guessed.
    if folded.joints.len() == 6 {
        out.push_str(
            "    task:\n      - {axis: x}\n      - {axis: y}\n      - {axis: z}\n      - {axis: orientation, convention: rpy}\n    igm: {method: numeric}\n",
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly() {
        for v in [
            0.089159,
            -0.425,
            1e-17,
            6.123233995736766e-17,
            1.0,
            -0.0,
            123456.789,
        ] {
            let text = number(v);
            let back: f64 = text.parse().unwrap();
            assert_eq!(back, if v == 0.0 { 0.0 } else { v }, "{text}");
        }
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(2.0), "2");
    }

    #[test]
    fn names_that_yaml_would_misread_are_quoted() {
        assert_eq!(scalar("shoulder_pan_joint"), "shoulder_pan_joint");
        assert_eq!(scalar("yes"), "\"yes\"");
        assert_eq!(scalar("1st"), "\"1st\"");
        assert_eq!(scalar("a: b"), "\"a: b\"");
        assert_eq!(scalar("q\"1\\"), "\"q\\\"1\\\\\"");
    }
}
