//! The reach checks between the straight-line stages of generated closed-form IGMs, and the
//! IGM branch of a P U S chain.

use crate::{KinematicsError, Reach};
// Unused where `std` is in the build: its inherent `f64` methods then win over the trait's.
#[allow(unused_imports)]
use crate::math::Float as _;
use core::f64::consts::{FRAC_PI_2, PI};

/// The square root of a closed form's radicand, or `None` when the target is out of reach. A
/// radicand within `1e-12 * scale` below zero is rounding on the boundary (a stretched leg):
/// the root is 0 there, and the configuration is reported as a chain singularity later.
/// (`scale` is `rod²` for [`prismatic_distance_root`], 1 for [`planar_rr_root`].)
#[must_use]
#[inline]
pub fn boundary_root(radicand: f64, scale: f64) -> Option<f64> {
    if radicand >= 0.0 {
        Some(radicand.sqrt())
    } else if radicand >= -1e-12 * scale {
        Some(0.0)
    } else {
        None
    }
}

/// The reach check of the prismatic-distance chain (eq. 11): the root of `radicand`, or how
/// far (m) the attachment point is beyond the rod `rod` (m).
///
/// # Errors
/// [`KinematicsError::ChainUnreachableBy`] naming the chain, with the margin in m.
#[inline]
pub fn prismatic_distance_root(
    chain: &'static str,
    rod: f64,
    radicand: f64,
) -> Result<f64, KinematicsError> {
    boundary_root(radicand, rod * rod).ok_or_else(|| {
        let (figures, margin) = rod_reach(rod, radicand);
        KinematicsError::ChainUnreachableBy {
            chain,
            figures,
            margin,
        }
    })
}

/// The reach check of the planar R R chain: `|sin phi2|` from the radicand `1 - cos² phi2`, or
/// how far out of reach `target` (m, in the chain's base frame) is for links `a1`, `a2` (m).
///
/// # Errors
/// [`KinematicsError::ChainUnreachableBy`] naming the chain, with the margin in m.
#[inline]
pub fn planar_rr_root(
    chain: &'static str,
    a1: f64,
    a2: f64,
    radicand: f64,
    target: [f64; 2],
) -> Result<f64, KinematicsError> {
    boundary_root(radicand, 1.0).ok_or_else(|| {
        let (figures, margin) = links_reach(a1, a2, target);
        KinematicsError::ChainUnreachableBy {
            chain,
            figures,
            margin,
        }
    })
}

/// The reach check of a Delta arm (the R U S chain): the root of its radicand `rho² - C²`
/// (m², `runtime::parallel::revolute_distance`), or how far (m) the attachment point `target`
/// (in the chain's base frame, the joint-1 offset `d1` removed) is out of reach of the upper
/// arm `a1` (m) and the rod `rod` (m). A point on the actuator axis (`rho = 0`) leaves the arm
/// angle undetermined: a chain singularity, reported with an infinite condition number.
///
/// # Errors
/// [`KinematicsError::ChainUnreachableBy`] naming the chain, with the margin in m;
/// [`KinematicsError::ChainSingular`] on the actuator axis.
#[inline]
pub fn revolute_distance_root(
    chain: &'static str,
    a1: f64,
    rod: f64,
    radicand: f64,
    target: [f64; 3],
) -> Result<f64, KinematicsError> {
    let scale = (a1.abs() + rod.abs()) * (a1.abs() + rod.abs());
    let root = boundary_root(radicand, scale).ok_or_else(|| {
        let (figures, margin) = elbow_reach(a1, rod, target);
        KinematicsError::ChainUnreachableBy {
            chain,
            figures,
            margin,
        }
    })?;
    if target[0] * target[0] + target[1] * target[1] <= 1e-24 * scale {
        return Err(KinematicsError::ChainSingular {
            chain,
            condition: f64::INFINITY,
        });
    }
    Ok(root)
}

/// The figures and the margin (m) of a Delta arm's attachment point `target` (m, in the
/// chain's base frame, `d1` removed) out of reach of the upper arm `a1` and the rod `rod` (m):
/// its distances to the elbow's circle (radius `|a1|` about z) are `hypot(rho -+ |a1|, z)`.
#[must_use]
pub fn elbow_reach(a1: f64, rod: f64, target: [f64; 3]) -> (Reach, f64) {
    let (a1, rod) = (a1.abs(), rod.abs());
    let rho = target[0].hypot(target[1]);
    let near = (rho - a1).hypot(target[2]);
    let far = (rho + a1).hypot(target[2]);
    let margin = annulus_margin(rod, near, far);
    (
        Reach::Elbow { near, far, rod },
        if margin.is_finite() { margin } else { f64::MAX },
    )
}

/// The figures and the margin (m) of a planar R R chain's target out of reach.
#[must_use]
pub fn links_reach(a1: f64, a2: f64, target: [f64; 2]) -> (Reach, f64) {
    let (a1, a2) = (a1.abs(), a2.abs());
    let (reach, near, far) = (target[0].hypot(target[1]), (a1 - a2).abs(), a1 + a2);
    (
        Reach::Links { reach, near, far },
        annulus_margin(reach, near, far),
    )
}

/// The figures and the margin (m) of a P U S chain's attachment point out of reach of its rod
/// `rod` (m), from the radicand `rod² - w_x² - w_y²` of eq. 11 (m²). When `w_x² + w_y²`
/// overflows (a platform 1e300 m away) the point is at least `sqrt(f64::MAX)` from the axis:
/// the margin is that bound, not infinite.
#[must_use]
pub fn rod_reach(rod: f64, radicand: f64) -> (Reach, f64) {
    let distance_squared = rod * rod - radicand;
    if distance_squared.is_finite() {
        let distance = distance_squared.sqrt();
        (Reach::Rod { distance, rod }, distance - rod)
    } else {
        let figures = Reach::Rod {
            distance: f64::INFINITY,
            rod,
        };
        (figures, f64::MAX.sqrt() - rod)
    }
}

/// The reach check of the planar P R R R IGM: `cos theta2` in [-1, 1] (snapped onto the
/// boundary within 1e-12: a stretched or folded arm is on it), or how far the wrist point
/// `(wx, wy)` is out of the reach of links `l2`, `l3` (m).
///
/// # Errors
/// [`KinematicsError::UnreachableBy`] with the margin in m.
pub fn planar_prrr_check_reach(
    l2: f64,
    l3: f64,
    wx: f64,
    wy: f64,
    c2: f64,
) -> Result<f64, KinematicsError> {
    if c2.abs() <= 1.0 + 1e-12 {
        // Within 1e-12 of the boundary the rounding of |w| would otherwise turn theta2 = 0
        // into sqrt(eps) = 1e-8 rad and hide the singularity from the IIGM.
        return Ok(if c2.abs() > 1.0 - 1e-12 {
            c2.signum()
        } else {
            c2
        });
    }
    let (reach, near, far) = (wx.hypot(wy), (l2 - l3).abs(), l2 + l3);
    let margin = annulus_margin(reach, near, far);
    Err(KinematicsError::UnreachableBy {
        figures: Reach::Wrist { reach, near, far },
        margin: if margin.is_finite() { margin } else { f64::MAX },
    })
}

/// How far `reach` is outside the annulus `[near, far]`.
fn annulus_margin(reach: f64, near: f64, far: f64) -> f64 {
    if reach > far {
        reach - far
    } else {
        near - reach
    }
}

/// The constants of a P U S chain that decide which branch of eqs. 11 and 22 a configuration
/// is on, so that generated code can tell without the model (see [`Self::contains`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrismaticDistanceBranch {
    /// The DH `theta` offsets of joints 2 and 3 (rad).
    pub theta_offsets: [f64; 2],
    /// `sin alpha1`, `cos alpha1` of joint 1.
    pub sin_cos_alpha1: (f64, f64),
    /// `sigma = sin alpha2` (±1).
    pub sigma: f64,
    /// The rod `a3` (m, signed as in the description).
    pub rod: f64,
    /// The slider branch of eq. 11 (`slider_below` of the model).
    pub slider_below: bool,
    /// The passive branch of eq. 22 (`c_i2 >= 0`).
    pub passive_positive: bool,
}

impl PrismaticDistanceBranch {
    /// Whether the chain's joint coordinates `q` (slider, two passive angles) are on this
    /// branch: what the closed-form IGM returns near them. With `phi = q + offset`, the rod
    /// direction in F_1 is `u = (c3 c2, c3 s2, sigma s3)` (eq. 22), so the passive branch is the
    /// sign of `c3` and the slider branch the sign of the rod's component along the slider,
    /// `rod (R_1 u)_z = rod (s_alpha1 c3 s2 + c_alpha1 sigma s3)` (eq. 11: `+root` below).
    /// A configuration on neither (`c3 = 0`, a horizontal rod) is on no branch.
    #[must_use]
    #[inline]
    pub fn contains(&self, q: &[f64; 3]) -> bool {
        let phi3 = crate::wrap_angle(q[2] + self.theta_offsets[1]);
        let c3_sign = if phi3.abs() < FRAC_PI_2 {
            1.0
        } else if phi3.abs() > FRAC_PI_2 {
            -1.0
        } else {
            return false;
        };
        if (c3_sign > 0.0) != self.passive_positive {
            return false;
        }
        let (sa, ca) = self.sin_cos_alpha1;
        // Without a tilt of the slider (alpha1 = 0, the AGEBOT wrist) the sign of s3 is read
        // off the wrapped angle, without a sine.
        let along = if sa == 0.0 {
            let s3_sign = if phi3 > 0.0 && phi3 < PI {
                1.0
            } else if phi3 < 0.0 {
                -1.0
            } else {
                0.0
            };
            ca * self.sigma * s3_sign
        } else {
            let (s3, c3) = phi3.sin_cos();
            let s2 = (q[1] + self.theta_offsets[0]).sin();
            sa * c3 * s2 + ca * self.sigma * s3
        } * self.rod;
        if self.slider_below {
            along > 0.0
        } else {
            along < 0.0
        }
    }
}
