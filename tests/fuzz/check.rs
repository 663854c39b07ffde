//! The oracle of the fuzzer: what must hold for every input, valid or not.
//!
//! - loading and rendering never panic (run under `catch_unwind`);
//! - every diagnostic names its line or its field path, and a line that exists;
//! - a description that loads is a model whose numbers stay finite: the interpreted models at
//!   two configurations give finite outputs, the checked entry points (IGM, IIGM, parallel
//!   evaluation, DGM) a finite answer or an error whose message has no NaN, and the code
//!   generator emits code or an error.
//!
//! Each outcome has a signature (the message with user tokens and numbers blanked, and the field
//! path without indices), so the set of signatures measures how much of the loader and the
//! validator a run reached.

use agebot_model::backend::{
    InterpretedParallel, InterpretedSerial, ParallelBackend, SerialBackend,
};
use agebot_model::codegen::{Source, expand};
use agebot_model::description::LoadError;
use agebot_model::model::Robot;
use agebot_model::runtime::KinematicsError;
use std::collections::BTreeSet;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// What one input broke.
#[derive(Clone, Debug)]
pub struct Finding {
    /// What went wrong.
    pub what: String,
    /// The input (possibly shortened).
    pub input: String,
}

/// Checks one input; returns its signatures, or what it broke.
pub fn check(text: &str) -> Result<BTreeSet<String>, Finding> {
    let finding = |what: String| Finding {
        what,
        input: text.chars().take(4000).collect(),
    };
    match catch_unwind(AssertUnwindSafe(|| check_unguarded(text))) {
        Ok(result) => result.map_err(finding),
        Err(payload) => {
            let message = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| (*s).to_string()))
                .unwrap_or_default();
            Err(finding(format!("panic: {message}")))
        }
    }
}

fn check_unguarded(text: &str) -> Result<BTreeSet<String>, String> {
    let mut signatures = BTreeSet::new();
    match Robot::from_str("fuzz.yaml", text) {
        Ok(robot) => {
            signatures.insert("valid".to_string());
            check_valid(&robot, text, &mut signatures)?;
        }
        Err(e @ LoadError::Invalid { .. }) => {
            let rendered = e.to_string();
            if !rendered.contains("fuzz.yaml") {
                return Err(format!(
                    "the rendered errors do not name the file:\n{rendered}"
                ));
            }
            let LoadError::Invalid { diagnostics, .. } = e else {
                unreachable!()
            };
            if diagnostics.is_empty() {
                return Err("rejected without a diagnostic".into());
            }
            let lines = text.lines().count() as u32 + 1;
            for d in &diagnostics {
                if d.location.is_none() && d.path.is_empty() {
                    return Err(format!("a diagnostic with neither line nor field: {d:?}"));
                }
                if d.location.is_some_and(|l| l.line > lines) {
                    return Err(format!("a diagnostic past the end of the text: {d:?}"));
                }
                if d.message.trim().is_empty() {
                    return Err(format!("a diagnostic without a message: {d:?}"));
                }
                signatures.insert(format!(
                    "invalid: {} @ {}",
                    normalize(&d.message),
                    normalize_path(&d.path)
                ));
            }
        }
        Err(e @ LoadError::Io { .. }) => return Err(format!("from_str gave an I/O error: {e}")),
        Err(e) => return Err(format!("from_str gave an error of a new kind: {e}")),
    }
    Ok(signatures)
}

fn check_valid(robot: &Robot, text: &str, signatures: &mut BTreeSet<String>) -> Result<(), String> {
    let mut seed = agebot_model::codegen::source_hash(text) | 1;
    for part in &robot.serial {
        let mut backend = InterpretedSerial::new(part);
        let random: Vec<f64> = (0..part.nq()).map(|_| 2.0 * uniform(&mut seed)).collect();
        for q in [vec![0.0; part.nq()], random] {
            serial_outputs(&mut backend, &q, part.task.len(), signatures)
                .map_err(|e| format!("part `{}` at q = {q:?}: {e}", part.name))?;
        }
        generate(robot, &part.name, text, signatures)?;
    }
    for part in &robot.parallel {
        let mut backend = InterpretedParallel::new(part);
        let zeros = vec![0.0; part.dim()];
        let evaluated = backend.evaluate(&part.home, &zeros, &zeros);
        outcome(signatures, "parallel evaluate", &evaluated)?;
        if let Ok(e) = evaluated {
            let numbers = e.q.iter().chain(&e.qd).chain(&e.qdd).chain(&e.gravity);
            finite(
                "parallel evaluate",
                numbers.chain(e.jacobian_inverse.iter().flatten()),
            )?;
            finite("potential energy", [e.potential_energy].iter())?;
            let dgm = backend.dgm(&e.q, None);
            outcome(signatures, "parallel dgm", &dgm)?;
            if let Ok(s) = dgm {
                finite("dgm", s.x.iter().chain(s.passive.iter().flatten()))?;
            }
        }
        generate(robot, &part.name, text, signatures)?;
    }
    Ok(())
}

fn serial_outputs(
    b: &mut InterpretedSerial<'_>,
    q: &[f64],
    m: usize,
    signatures: &mut BTreeSet<String>,
) -> Result<(), String> {
    let ones = vec![0.5; q.len()];
    // The slices have the part's lengths: an error here is a finding.
    let ok = |what: &str, e: agebot_model::runtime::KinematicsError| format!("{what}: {e}");
    finite("pose", b.pose(q).map_err(|e| ok("pose", e))?.iter())?;
    finite(
        "jacobian",
        b.jacobian(q).map_err(|e| ok("jacobian", e))?.iter(),
    )?;
    finite(
        "jacobian_dot",
        b.jacobian_dot(q, &ones)
            .map_err(|e| ok("jacobian_dot", e))?
            .iter(),
    )?;
    finite(
        "gravity",
        b.gravity(q).map_err(|e| ok("gravity", e))?.iter(),
    )?;
    finite(
        "potential energy",
        [b.potential_energy(q).map_err(|e| ok("energy", e))?].iter(),
    )?;
    finite(
        "inverse dynamics",
        b.inverse_dynamics(q, &ones, &ones)
            .map_err(|e| ok("inverse dynamics", e))?
            .iter(),
    )?;
    finite(
        "joint forces",
        b.joint_forces(q, &[1.0, 2.0, 3.0, 0.1, 0.2, 0.3])
            .map_err(|e| ok("joint forces", e))?
            .iter(),
    )?;
    let x = b
        .task_coordinates(q)
        .map_err(|e| ok("task coordinates", e))?;
    finite("task coordinates", x.iter())?;
    if m > 0 {
        let igm = b.igm(&x, None, None);
        outcome(signatures, "serial igm", &igm)?;
        if let Ok(q) = &igm {
            finite("igm", q.iter())?;
        }
        let v = b.task_velocities(q, &vec![0.5; m]);
        outcome(signatures, "serial iigm", &v)?;
        if let Ok(v) = v {
            finite("iigm", v.iter())?;
        }
    }
    Ok(())
}

/// The code generator on a valid model: code or an error, never a panic.
fn generate(
    robot: &Robot,
    part: &str,
    text: &str,
    signatures: &mut BTreeSet<String>,
) -> Result<(), String> {
    let ident = proc_macro2::Ident::new("Fuzzed", proc_macro2::Span::call_site());
    let source = Source {
        display_name: "fuzz.yaml",
        absolute_path: None,
        text,
    };
    match expand(robot, part, &ident, &source) {
        Ok(tokens) => {
            if tokens.is_empty() {
                return Err(format!("codegen of part `{part}` emitted nothing"));
            }
            signatures.insert("codegen: ok".into());
        }
        Err(e) => {
            signatures.insert(format!("codegen: {}", normalize(&e)));
        }
    }
    Ok(())
}

fn outcome<T>(
    signatures: &mut BTreeSet<String>,
    what: &str,
    r: &Result<T, KinematicsError>,
) -> Result<(), String> {
    let kind = match r {
        Ok(_) => "ok".to_string(),
        Err(e) => {
            let message = e.to_string();
            if message.contains("NaN") || message.contains("nan ") {
                return Err(format!("{what}: an error message with NaN: {message}"));
            }
            format!("{e:?}")
                .split([' ', '{'])
                .next()
                .unwrap_or("")
                .to_string()
        }
    };
    signatures.insert(format!("numeric: {what}: {kind}"));
    Ok(())
}

fn finite<'a>(what: &str, values: impl Iterator<Item = &'a f64>) -> Result<(), String> {
    let values: Vec<f64> = values.copied().collect();
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(format!("{what} is not finite: {values:?}"))
    }
}

fn uniform(seed: &mut u64) -> f64 {
    *seed ^= *seed << 13;
    *seed ^= *seed >> 7;
    *seed ^= *seed << 17;
    #[allow(clippy::cast_precision_loss, reason = "a uniform sample in [-1, 1)")]
    let u = (*seed >> 11) as f64 / (1u64 << 53) as f64;
    2.0 * u - 1.0
}

/// A message with what the user wrote (backticked or quoted tokens) and numbers blanked, so
/// that one rule's messages have one signature.
pub fn normalize(message: &str) -> String {
    let mut out = String::new();
    let mut chars = message.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '`' | '"' => {
                for d in chars.by_ref() {
                    if d == c {
                        break;
                    }
                }
                out.push_str("`_`");
            }
            '0'..='9' => {
                while chars
                    .peek()
                    .is_some_and(|d| d.is_ascii_alphanumeric() || ".+-".contains(*d))
                {
                    chars.next();
                }
                out.push('N');
            }
            _ => out.push(c),
        }
    }
    out.chars().take(140).collect()
}

/// A field path without its indices: `serial[].joints[].a`.
pub fn normalize_path(path: &str) -> String {
    let mut out = String::new();
    let mut in_index = false;
    for c in path.chars() {
        match c {
            '[' => {
                in_index = true;
                out.push_str("[]");
            }
            ']' => in_index = false,
            _ if in_index => {}
            _ => out.push(c),
        }
    }
    out
}
