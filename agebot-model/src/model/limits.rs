//! Joint limits: what the actuator and the mechanism allow, and the check of a state against
//! them. agebot reports a value outside its limit; it never clamps one.

use super::JointKind;
use super::build::{at, out_of_range};
use crate::description::{LimitsDesc, Quantity, Spanned};
use crate::diagnostics::{Diagnostic, Diagnostics};

/// The limits of one joint, in SI units (rad, rad/s, rad/s², N m for a revolute joint; m,
/// m/s, m/s², N for a prismatic one). `None` is no limit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointLimits {
    /// `(lower, upper)` of the joint variable `q` (the variable as in the description and the
    /// output, without the DH offset), lower < upper.
    pub position: Option<(f64, f64)>,
    /// The largest `|qd|`, positive.
    pub velocity: Option<f64>,
    /// The largest `|qdd|`, positive.
    pub acceleration: Option<f64>,
    /// The largest `|tau|`, positive.
    pub effort: Option<f64>,
}

/// Which limit a value exceeds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum LimitKind {
    /// Below the lower position limit.
    PositionLower,
    /// Above the upper position limit.
    PositionUpper,
    /// `|qd|` above the velocity limit.
    Velocity,
    /// `|qdd|` above the acceleration limit.
    Acceleration,
    /// `|tau|` above the effort limit.
    Effort,
}

impl LimitKind {
    /// The name used in the JSON output (`position_lower`, ...).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::PositionLower => "position_lower",
            Self::PositionUpper => "position_upper",
            Self::Velocity => "velocity",
            Self::Acceleration => "acceleration",
            Self::Effort => "effort",
        }
    }
}

/// A value outside its joint's limit.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitViolation {
    /// The joint's index in its part (0-based; the name is in the part's joints).
    pub joint: usize,
    /// Which limit.
    pub kind: LimitKind,
    /// The value (q, |qd|, |qdd| or |tau| as given, signed for q).
    pub value: f64,
    /// The limit it exceeds.
    pub limit: f64,
}

impl JointLimits {
    /// Whether no limit is given.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }

    /// Whether `q` is within the position limits (true without them).
    #[must_use]
    pub fn admits_position(&self, q: f64) -> bool {
        self.position.is_none_or(|(lo, hi)| lo <= q && q <= hi)
    }

    /// For a revolute joint, `q` moved by whole turns into the position limits when a turn
    /// gets it there (the same configuration: an IGM's angles are wrapped to (-pi, pi], and a
    /// limit such as `[0, 350deg]` admits some of them only one turn up); else `q` unchanged.
    #[must_use]
    pub fn turned_into_limits(&self, q: f64, kind: JointKind) -> f64 {
        let Some((lo, hi)) = self.position else {
            return q;
        };
        if kind != JointKind::Revolute || self.admits_position(q) {
            return q;
        }
        let tau = std::f64::consts::TAU;
        let turned = q + ((lo - q) / tau).ceil() * tau;
        if turned <= hi { turned } else { q }
    }

    /// The violations of joint `joint` at this value of each quantity given (`None`: not
    /// checked), appended to `out`.
    pub fn check(
        &self,
        joint: usize,
        [q, qd, qdd, tau]: [Option<f64>; 4],
        out: &mut Vec<LimitViolation>,
    ) {
        let mut push = |kind, value, limit| {
            out.push(LimitViolation {
                joint,
                kind,
                value,
                limit,
            });
        };
        if let (Some(q), Some((lo, hi))) = (q, self.position) {
            if q < lo {
                push(LimitKind::PositionLower, q, lo);
            } else if q > hi {
                push(LimitKind::PositionUpper, q, hi);
            }
        }
        let magnitudes = [
            (qd, self.velocity, LimitKind::Velocity),
            (qdd, self.acceleration, LimitKind::Acceleration),
            (tau, self.effort, LimitKind::Effort),
        ];
        for (value, limit, kind) in magnitudes {
            if let (Some(v), Some(l)) = (value, limit)
                && v.abs() > l
            {
                push(kind, v.abs(), l);
            }
        }
    }
}

/// Rules: a position limit is `[lower, upper]` with lower < upper (`position: [1, -1]` is
/// rejected), angles only on a revolute joint; velocity, acceleration and effort limits are
/// positive (`effort: 0` is rejected: a joint that can exert nothing is not a limit).
pub(super) fn limits(
    cx: &mut Diagnostics,
    path: &str,
    d: &LimitsDesc,
    kind: JointKind,
) -> JointLimits {
    let position = d.position.as_ref().and_then(|p| {
        let field = format!("{path}.position");
        if p.value.len() != 2 {
            cx.push(
                Diagnostic::new(
                    &field,
                    format!("a position limit has 2 values, found {}", p.value.len()),
                )
                .at(at(p))
                .help("write `position: [lower, upper]`, e.g. `[-170deg, 170deg]`"),
            );
            return None;
        }
        let lo = value(cx, &field, p, &p.value[0], kind)?;
        let hi = value(cx, &field, p, &p.value[1], kind)?;
        if lo < hi {
            Some((lo, hi))
        } else {
            cx.push(
                Diagnostic::new(
                    &field,
                    format!("the lower position limit {lo} is not below the upper one {hi}"),
                )
                .at(at(p))
                .help("write `position: [lower, upper]` with lower < upper"),
            );
            None
        }
    });
    let rate = |cx: &mut Diagnostics, name: &str, q: Option<&Spanned<Quantity>>| {
        let q = q?;
        let field = format!("{path}.{name}");
        let v = value(cx, &field, q, &q.value, kind)?;
        positive(cx, &field, q, v)
    };
    let velocity = rate(cx, "velocity", d.velocity.as_ref());
    let acceleration = rate(cx, "acceleration", d.acceleration.as_ref());
    let effort = d.effort.as_ref().and_then(|e| {
        let field = format!("{path}.effort");
        finite(cx, &field, e, e.value).and_then(|v| positive(cx, &field, e, v))
    });
    JointLimits {
        position,
        velocity,
        acceleration,
        effort,
    }
}

/// A limit's value in SI units: finite, in range, and with an angle unit only on a revolute
/// joint (`velocity: 90deg` on a prismatic joint is rejected).
fn value<T>(
    cx: &mut Diagnostics,
    field: &str,
    spanned: &Spanned<T>,
    q: &Quantity,
    kind: JointKind,
) -> Option<f64> {
    finite(cx, field, spanned, q.value)?;
    if kind == JointKind::Prismatic && q.unit.is_some() {
        cx.push(
            Diagnostic::new(field, "a prismatic joint's limit cannot have an angle unit")
                .at(at(spanned))
                .help("a prismatic joint's limits are in m, m/s, m/s² and N"),
        );
        return None;
    }
    Some(q.si())
}

fn finite<T>(cx: &mut Diagnostics, field: &str, spanned: &Spanned<T>, v: f64) -> Option<f64> {
    if !v.is_finite() {
        cx.push(Diagnostic::new(field, format!("`{v}` is not a finite number")).at(at(spanned)));
        return None;
    }
    if let Some(d) = out_of_range(field, v, at(spanned)) {
        cx.push(d);
        return None;
    }
    Some(v)
}

fn positive<T>(cx: &mut Diagnostics, field: &str, spanned: &Spanned<T>, v: f64) -> Option<f64> {
    if v > 0.0 {
        Some(v)
    } else {
        cx.push(
            Diagnostic::new(field, format!("the limit {v} is not positive"))
                .at(at(spanned))
                .help("a velocity, acceleration or effort limit is the largest magnitude allowed: a positive number"),
        );
        None
    }
}
