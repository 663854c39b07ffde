//! Closed-form chain IGMs (paper eqs. 11 and 22; the planar two-link solution).
//!
//! Straight-line and generic over [`Real`]: the branch comes from the model, and whether the
//! target is in reach is the sign of the returned `radicand`, which the `f64` caller checks
//! (when it is negative the coordinates are not finite).

use crate::math::{Real, dh_transform};
use crate::model::{Chain, ChainIgm, SerialModel};
use nalgebra::Vector3;

/// A closed-form chain solution: the chain's joint coordinates (actuated first) and the
/// radicand of its square root; the target is reachable when `radicand >= 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosedForm<T, const N: usize> {
    /// The joint coordinates (m, rad), angles not wrapped.
    pub q: [T; N],
    /// Non-negative exactly when the target is in reach.
    pub radicand: T,
}

/// The IGM of a P U S chain (paper eq. 11) and its passive angles (eq. 22).
///
/// Structure (checked by validation): joint 1 prismatic along z_i0, so the origin of F_1 is
/// `C = (a1 c_t1, a1 s_t1, d1 + l_i1)` in F_i0; joints 2–3 revolute with `a2 = d2 = d3 = 0`
/// and `alpha2 = ±90°`, so the attachment point D_i is the origin of F_3 at distance `|a3|`
/// (the rod `l`) from C. `target` is D_i in F_i0.
///
/// - eq. 11: with `w = D_i - C(l_i1 = 0)`, `l_i1 = w_z ∓ sqrt(l² - w_x² - w_y²)`; the minus
///   sign (`slider_below`) puts the slider below its platform point;
/// - eq. 22: `u = R_1^T (D_i - C) / l = (c3 c2, c3 s2, sigma s3)` with `sigma = sin alpha2`;
///   `c3 = ±sqrt(u_x² + u_y²)` (`passive_positive`: `c_i2 >= 0`), `theta3 = atan2(sigma u_z,
///   c3)`, `theta2 = atan2(u_y / c3, u_x / c3)`. For the AGEBOT wrist (`R_1 = I`, `sigma = 1`)
///   this is AGEBOT.md's `theta_i1 = atan2(cd_y, cd_x)`, `theta_i2 = atan2(cd_z, |cd_xy|)`.
///
/// Units: m for the slider, rad for the angles (DH offsets removed).
#[must_use]
pub fn prismatic_distance<T: Real>(
    chain: &SerialModel,
    target: &Vector3<T>,
    slider_below: bool,
    passive_positive: bool,
) -> ClosedForm<T, 3> {
    let radicand = prismatic_distance_radicand(chain, target);
    let q = prismatic_distance_with_root(
        chain,
        target,
        radicand.sqrt(),
        slider_below,
        passive_positive,
    );
    ClosedForm { q, radicand }
}

/// `w = D_i - C(l_i1 = 0)` of [`prismatic_distance`].
fn slider_offset<T: Real>(chain: &SerialModel, target: &Vector3<T>) -> Vector3<T> {
    let j1 = &chain.joints[0];
    let (st, ct) = j1.sin_cos_theta;
    let c = T::from_f64;
    target - Vector3::new(c(j1.dh.a * ct), c(j1.dh.a * st), c(j1.dh.d))
}

/// The radicand `l² - w_x² - w_y²` of eq. 11 (m²).
#[must_use]
pub fn prismatic_distance_radicand<T: Real>(chain: &SerialModel, target: &Vector3<T>) -> T {
    let w = slider_offset(chain, target);
    let rod = T::from_f64(chain.joints[2].dh.a);
    rod * rod - w.x * w.x - w.y * w.y
}

/// [`prismatic_distance`] with the square root of the radicand given (`root >= 0`), so that
/// the `f64` caller can put a target that rounding left just outside the reach on its boundary.
#[must_use]
pub fn prismatic_distance_with_root<T: Real>(
    chain: &SerialModel,
    target: &Vector3<T>,
    root: T,
    slider_below: bool,
    passive_positive: bool,
) -> [T; 3] {
    let (slider, rod_vector) = prismatic_distance_rod(chain, target, root, slider_below);
    let [q2, q3] = prismatic_distance_passive(chain, &rod_vector, passive_positive);
    [slider, q2, q3]
}

/// The passive joints (eq. 22) of [`prismatic_distance`] from the rod `D_i - C` in F_i0 (m):
/// the DGM knows the slider, so the rod is `(w_x, w_y, w_z - q1)` ([`prismatic_distance_rod`]
/// otherwise). DH offsets removed.
#[must_use]
pub fn prismatic_distance_passive<T: Real>(
    chain: &SerialModel,
    rod_vector: &Vector3<T>,
    passive_positive: bool,
) -> [T; 2] {
    let c = T::from_f64;
    let [j1, j2, j3] = [&chain.joints[0], &chain.joints[1], &chain.joints[2]];
    let (st, ct) = j1.sin_cos_theta;
    let (sa, ca) = j1.sin_cos_alpha;
    let rod = c(j3.dh.a);
    // The rotation of F_1 (constant): Rz(theta1) Rx(alpha1).
    let r1 = dh_transform(st, ct, 0.0, 0.0, sa, ca).rot.map(c);
    let u = r1.transpose() * rod_vector * (T::one() / rod);
    let branch = c(if passive_positive { 1.0 } else { -1.0 });
    let sigma = c(j2.sin_cos_alpha.0);
    let c3 = (u.x * u.x + u.y * u.y).sqrt() * branch;
    // `|u| = 1` (`root² = l² - w_x² - w_y²`): `(c3, sigma u_z)` is on the unit circle.
    let phi3 = (sigma * u.z).atan2_unit(c3);
    let phi2 = (u.y * branch).atan2(u.x * branch);
    [phi2 - c(j2.dh.theta), phi3 - c(j3.dh.theta)]
}

/// The slider coordinate of eq. 11 and the rod `D_i - C` (F_i0, m) of a P U S chain from the
/// square root of its radicand: `C` is at the slider, so the rod is `(w_x, w_y, w_z - l_i1)`,
/// and `w_z - l_i1` is `±root`, taken as such, not by the cancelling difference.
///
/// The rod is also the slider's derivative: moving `D_i` by `dD` (F_i0) moves the slider by
/// `rod . dD / rod_z` (differentiate `l_i1 = w_z ∓ sqrt(l² - w_x² - w_y²)`), which gives the
/// reduced DGM its Newton step ([`super::reduced_newton_step`]).
#[must_use]
pub fn prismatic_distance_rod<T: Real>(
    chain: &SerialModel,
    target: &Vector3<T>,
    root: T,
    slider_below: bool,
) -> (T, Vector3<T>) {
    let w = slider_offset(chain, target);
    let (slider, rise) = if slider_below {
        (w.z - root, root)
    } else {
        (w.z + root, -root)
    };
    (slider, Vector3::new(w.x, w.y, rise))
}

/// The rod `D_i - C` (F_i0, m) of a P U S chain with its slider at `slider` (the joint
/// coordinate, m): `w - (0, 0, slider)` ([`prismatic_distance`]'s `w`). The DGM's, which
/// knows the slider.
#[must_use]
pub fn prismatic_distance_rod_at<T: Real>(
    chain: &SerialModel,
    target: &Vector3<T>,
    slider: T,
) -> Vector3<T> {
    let w = slider_offset(chain, target);
    Vector3::new(w.x, w.y, w.z - slider)
}

/// The rod `D_i - C` (F_i0, m) of `chain` at its attachment point `target` from the square
/// root of its radicand ([`prismatic_distance_rod`] on the chain's branch); `None` for a chain
/// without the closed form of eq. 11.
#[must_use]
pub fn chain_rod<T: Real>(chain: &Chain, target: &Vector3<T>, root: T) -> Option<Vector3<T>> {
    match chain.igm {
        ChainIgm::PrismaticDistance { slider_below, .. } => {
            Some(prismatic_distance_rod(&chain.serial, target, root, slider_below).1)
        }
        ChainIgm::RevoluteDistance { .. }
        | ChainIgm::PlanarRr { .. }
        | ChainIgm::Numeric { .. } => None,
    }
}

/// The IGM of a planar R R chain: two revolute joints with axes along z_i0 (`alpha1 = alpha2
/// = 0`) and link lengths `a1`, `a2`; `target` is D_i in F_i0 (its z is ignored).
///
/// `cos phi2 = (x² + y² - a1² - a2²) / (2 a1 a2)`, `sin phi2 = ±sqrt(1 - cos²)`
/// (`elbow_positive`: `+`), `phi1 = atan2(y, x) - atan2(a2 s2, a1 + a2 c2)`; the joint
/// coordinates are `phi - theta_offset`. The radicand is `1 - cos² phi2`.
#[must_use]
pub fn planar_rr<T: Real>(
    chain: &SerialModel,
    target: &Vector3<T>,
    elbow_positive: bool,
) -> ClosedForm<T, 2> {
    let radicand = planar_rr_radicand(chain, target);
    let q = planar_rr_with_root(chain, target, radicand.sqrt(), elbow_positive);
    ClosedForm { q, radicand }
}

/// `cos phi2` of [`planar_rr`].
fn elbow_cosine<T: Real>(chain: &SerialModel, target: &Vector3<T>) -> T {
    let c = T::from_f64;
    let (a1, a2) = (c(chain.joints[0].dh.a), c(chain.joints[1].dh.a));
    (target.x * target.x + target.y * target.y - a1 * a1 - a2 * a2) / (c(2.0) * a1 * a2)
}

/// The radicand `1 - cos² phi2` of [`planar_rr`].
#[must_use]
pub fn planar_rr_radicand<T: Real>(chain: &SerialModel, target: &Vector3<T>) -> T {
    let c2 = elbow_cosine(chain, target);
    T::one() - c2 * c2
}

/// [`planar_rr`] with `|sin phi2|` given (`root >= 0`).
#[must_use]
pub fn planar_rr_with_root<T: Real>(
    chain: &SerialModel,
    target: &Vector3<T>,
    root: T,
    elbow_positive: bool,
) -> [T; 2] {
    let c = T::from_f64;
    let [j1, j2] = [&chain.joints[0], &chain.joints[1]];
    let (a1, a2) = (c(j1.dh.a), c(j2.dh.a));
    let c2 = elbow_cosine(chain, target);
    let s2 = root * c(if elbow_positive { 1.0 } else { -1.0 });
    // `root² = 1 - c2²`: `(c2, s2)` is on the unit circle.
    let phi2 = s2.atan2_unit(c2);
    let phi1 = target.y.atan2(target.x) - (a2 * s2).atan2(a1 + a2 * c2);
    [phi1 - c(j1.dh.theta), phi2 - c(j2.dh.theta)]
}

/// The constants of a P U S chain that decide which branch of eqs. 11 and 22 a configuration
/// is on (defined in `agebot-rt`: generated code of both kinds tests its start against them).
pub use agebot_rt::PrismaticDistanceBranch;

/// The branch constants of `chain` for the IGM branch `(slider_below, passive_positive)`.
#[must_use]
pub fn prismatic_distance_branch(
    chain: &SerialModel,
    slider_below: bool,
    passive_positive: bool,
) -> PrismaticDistanceBranch {
    let [j1, j2, j3] = [&chain.joints[0], &chain.joints[1], &chain.joints[2]];
    PrismaticDistanceBranch {
        theta_offsets: [j2.dh.theta, j3.dh.theta],
        sin_cos_alpha1: j1.sin_cos_alpha,
        sigma: j2.sin_cos_alpha.0,
        rod: j3.dh.a,
        slider_below,
        passive_positive,
    }
}
