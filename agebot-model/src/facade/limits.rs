//! A state against the joints' limits (`limits:` in the description): the values outside,
//! never a clamp.

use crate::model::Joint;
use serde_json::{Value, json};

/// One value of a state outside its joint's limit (`limit_violations` in the JSON).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct LimitViolation {
    /// The joint's name (`part.joint` for the whole robot).
    pub joint: String,
    /// `position_lower`, `position_upper`, `velocity`, `acceleration` or `effort`.
    pub limit: &'static str,
    /// The value: q signed; the magnitude of qd, qdd, tau (SI units).
    pub value: f64,
    /// The limit it exceeds.
    pub bound: f64,
}

impl LimitViolation {
    /// The JSON object of the contract: `joint`, `limit`, `value`, `bound`.
    #[must_use]
    pub fn to_json(&self) -> Value {
        json!({
            "joint": self.joint,
            "limit": self.limit,
            "value": self.value,
            "bound": self.bound,
        })
    }
}

/// The values of the state `q, qd, qdd` and the actuator forces `tau` (compared with the
/// effort limits) outside the limits of `joints`, each checked when given; `names` name the
/// joints.
#[must_use]
pub fn limit_violations(
    joints: &[&Joint],
    names: &[String],
    [q, qd, qdd, tau]: [Option<&[f64]>; 4],
) -> Vec<LimitViolation> {
    let mut violations = Vec::new();
    let at = |v: Option<&[f64]>, k: usize| v.map(|v| v[k]);
    for (k, joint) in joints.iter().enumerate() {
        joint.limits.check(
            k,
            [at(q, k), at(qd, k), at(qdd, k), at(tau, k)],
            &mut violations,
        );
    }
    violations
        .iter()
        .map(|v| LimitViolation {
            joint: names[v.joint].clone(),
            limit: v.kind.name(),
            value: v.value,
            bound: v.limit,
        })
        .collect()
}

/// Whether `q` is within the joints' position limits.
pub(super) fn admits(joints: &[Joint], q: &[f64]) -> bool {
    joints
        .iter()
        .zip(q)
        .all(|(j, &v)| j.limits.admits_position(v))
}

/// An IGM solution's revolute angles moved by whole turns into their position limits where a
/// turn gets them there: the same configuration, reported as the robot can reach it.
pub(super) fn turn_into_limits(joints: &[Joint], q: &mut [f64]) {
    for (v, j) in q.iter_mut().zip(joints) {
        *v = j.limits.turned_into_limits(*v, j.kind);
    }
}
