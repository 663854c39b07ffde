//! The closed-form IGM of a Delta arm: an R U S chain (Clavel's Delta, its parallelogram
//! modelled as a universal joint at the elbow and one rod to the platform point).
//!
//! Straight-line and generic over [`Real`], as [`super::igm_closed`]: the branch comes from
//! the model, and the target is in reach when the returned radicand is non-negative, which the
//! `f64` caller checks ([`agebot_rt::revolute_distance_root`]).

use super::igm_closed::ClosedForm;
use crate::math::Real;
use crate::model::SerialModel;
use nalgebra::Vector3;

/// The IGM of an R U S chain, the Delta's arm.
///
/// Structure (checked by validation): joint 1 revolute about z_i0 with the upper arm `a1` (and
/// any `d1`, `alpha1`), so the elbow is `E = (a1 cos t1, a1 sin t1, d1)` in F_i0 with `t1 = q1 +
/// theta1_offset`; joints 2–3 revolute with `a2 = d2 = d3 = 0` and `alpha2 = ±90°` (a universal
/// joint at the elbow), joint 3's `a3` the rod `l` to D_i. `target` is D_i in F_i0.
///
/// - the actuator: with `w = D_i - (0, 0, d1)`, `|w - E|² = l²` reads `A cos t1 + B sin t1 =
///   C` with `A = w_x`, `B = w_y`, `C = (|w|² + a1² - l²) / (2 a1)`. With `rho² = A² + B²` and
///   the root `r = sqrt(rho² - C²)` (the radicand), `t1 = atan2(B, A) -+ atan2(r, C)`, i.e.
///   `cos t1 = (A C ± B r) / rho²`, `sin t1 = (B C -+ A r) / rho²`; the upper signs
///   (`knee_positive`) put D_i on the positive side of the upper arm about z_i0, `(E x w) . z =
///   a1 r >= 0`. (The same equation, solved as a quadratic in `tan(t1 / 2)`, is Clavel's.)
/// - the passive angles: the rod in F_1, `u = R_1^T (w - E') / l` with `E' = E - (0, 0, d1)`
///   and `R_1 = Rz(t1) Rx(alpha1)`, is `(c3 c2, c3 s2, sigma s3)` (`sigma = sin alpha2`), as in
///   eq. 22: `c3 = ±sqrt(u_x² + u_y²)` (`passive_positive`: `+`), `t3 = atan2(sigma u_z, c3)`,
///   `t2 = atan2(u_y / c3, u_x / c3)`.
///
/// Units: rad, DH offsets removed (the joint coordinates `q`).
#[must_use]
pub fn revolute_distance<T: Real>(
    chain: &SerialModel,
    target: &Vector3<T>,
    knee_positive: bool,
    passive_positive: bool,
) -> ClosedForm<T, 3> {
    let radicand = revolute_distance_radicand(chain, target);
    let q = revolute_distance_with_root(
        chain,
        target,
        radicand.sqrt(),
        knee_positive,
        passive_positive,
    );
    ClosedForm { q, radicand }
}

/// `w = D_i - (0, 0, d1)` of [`revolute_distance`]: the target seen from the plane the
/// elbow turns in (the input of [`agebot_rt::revolute_distance_root`]'s reach message).
#[must_use]
pub fn revolute_distance_offset<T: Real>(chain: &SerialModel, target: &Vector3<T>) -> Vector3<T> {
    target - Vector3::new(T::zero(), T::zero(), T::from_f64(chain.joints[0].dh.d))
}

/// `C = (|w|² + a1² - l²) / (2 a1)` of [`revolute_distance`] (m).
fn elbow_constant<T: Real>(chain: &SerialModel, w: &Vector3<T>) -> T {
    let a1 = chain.joints[0].dh.a;
    let rod = chain.joints[2].dh.a;
    let c = T::from_f64;
    (w.x * w.x + w.y * w.y + w.z * w.z + c(a1 * a1 - rod * rod)) * c(0.5 / a1)
}

/// The radicand `rho² - C²` of [`revolute_distance`] (m²): non-negative exactly when the rod
/// reaches from some point of the elbow's circle to D_i.
#[must_use]
pub fn revolute_distance_radicand<T: Real>(chain: &SerialModel, target: &Vector3<T>) -> T {
    let w = revolute_distance_offset(chain, target);
    let c = elbow_constant(chain, &w);
    w.x * w.x + w.y * w.y - c * c
}

/// [`revolute_distance`] with the square root of the radicand given (`root >= 0`), so that the
/// `f64` caller can put a target that rounding left just outside the reach on its boundary.
/// Needs `rho > 0` (D_i off the actuator axis; the caller checks it).
#[must_use]
pub fn revolute_distance_with_root<T: Real>(
    chain: &SerialModel,
    target: &Vector3<T>,
    root: T,
    knee_positive: bool,
    passive_positive: bool,
) -> [T; 3] {
    let c = T::from_f64;
    let j1 = &chain.joints[0];
    let w = revolute_distance_offset(chain, target);
    let k = elbow_constant(chain, &w);
    let rho2 = w.x * w.x + w.y * w.y;
    let knee = c(if knee_positive { 1.0 } else { -1.0 });
    let inverse = T::one() / rho2;
    let cos1 = (w.x * k + knee * w.y * root) * inverse;
    let sin1 = (w.y * k - knee * w.x * root) * inverse;
    // `root² = rho² - k²`: `(cos1, sin1)` is on the unit circle.
    let t1 = sin1.atan2_unit(cos1);
    let [q2, q3] = revolute_distance_passive(chain, target, cos1, sin1, passive_positive);
    [t1 - c(j1.dh.theta), q2, q3]
}

/// The passive joints (elbow, eq. 22) of [`revolute_distance`] with the upper arm at `t1`
/// given by its cosine and sine (`t1 = q1 + theta1_offset`): the DGM knows the actuated angle
/// and needs only these. `target` is D_i in F_i0; DH offsets removed.
#[must_use]
pub fn revolute_distance_passive<T: Real>(
    chain: &SerialModel,
    target: &Vector3<T>,
    cos1: T,
    sin1: T,
    passive_positive: bool,
) -> [T; 2] {
    let c = T::from_f64;
    let [j1, j2, j3] = [&chain.joints[0], &chain.joints[1], &chain.joints[2]];
    let w = revolute_distance_offset(chain, target);
    // The rod `w - E'` in F_1: Rz(t1)^T, then Rx(alpha1)^T.
    let a1 = c(j1.dh.a);
    let (x, y, z) = (cos1 * w.x + sin1 * w.y - a1, cos1 * w.y - sin1 * w.x, w.z);
    let (sa, ca) = (c(j1.sin_cos_alpha.0), c(j1.sin_cos_alpha.1));
    let rod = T::one() / c(j3.dh.a);
    let u = Vector3::new(x, ca * y + sa * z, ca * z - sa * y) * rod;
    let branch = c(if passive_positive { 1.0 } else { -1.0 });
    let sigma = c(j2.sin_cos_alpha.0);
    let c3 = (u.x * u.x + u.y * u.y).sqrt() * branch;
    // `|u| = 1` on the solution: `(c3, sigma u_z)` is on the unit circle.
    let t3 = (sigma * u.z).atan2_unit(c3);
    let t2 = (u.y * branch).atan2(u.x * branch);
    [t2 - c(j2.dh.theta), t3 - c(j3.dh.theta)]
}
