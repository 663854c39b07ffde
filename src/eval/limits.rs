//! `agebot eval --part all`'s report of a state against the joints' limits (`limits:` in the
//! description): a flag and the list of what is outside, never a clamp.

use super::output::Object;
use agebot_model::facade::{LimitViolation, limit_violations};
use agebot_model::model::Joint;
use serde_json::Value;

/// Inserts `within_limits` (true when no value is outside a limit, and for joints without
/// limits) and `limit_violations` (one object per value outside: `joint`, `limit`, `value`,
/// `bound`, in the units of the contract) for the state `q, qd, qdd` and the actuator forces
/// `tau` (compared with the effort limits), each checked when given. `names` name the joints
/// in the output.
pub fn insert_limit_report(
    out: &mut Object,
    joints: &[&Joint],
    names: &[String],
    [q, qd, qdd, tau]: [Option<&[f64]>; 4],
) {
    let violations = limit_violations(joints, names, [q, qd, qdd, tau]);
    out.insert("within_limits".into(), violations.is_empty().into());
    out.insert(
        "limit_violations".into(),
        Value::Array(violations.iter().map(LimitViolation::to_json).collect()),
    );
}
