//! Mass properties of rigid bodies: moved into another frame, and lumped together.
//!
//! A link that hangs off the imported chain (a finger, a sensor, the gripper beyond the tip)
//! and every link fixed to a moving one move as one rigid body with it: their mass, centre of
//! gravity and inertia are combined into the carrier link's by the parallel-axis (Steiner)
//! theorem, J. J. Craig, *Introduction to Robotics: Mechanics and Control*, 3rd ed. (2005),
//! §6.3, eq. (6.25) and its tensor form (6.26): about a point displaced by `d` from the centre
//! of gravity, `I = I_c + m (dᵀd 1 - d dᵀ)`. An inertia given in rotated axes becomes
//! `R I Rᵀ` in the carrier's axes (the similarity transform of the inertia tensor, Craig
//! §6.3).

use crate::math::Frame;
use nalgebra::{Matrix3, Vector3};

/// The mass properties of a body, in the frame of the link that carries it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass, kg, `>= 0`.
    pub mass: f64,
    /// Centre of gravity in the link frame, m.
    pub cg: Vector3<f64>,
    /// Inertia about the centre of gravity, in the link frame's axes, kg m².
    pub inertia: Matrix3<f64>,
}

impl MassProperties {
    /// No mass and no inertia.
    #[must_use]
    pub fn zero() -> Self {
        Self {
            mass: 0.0,
            cg: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }
    }

    /// True when there is neither mass nor inertia (nothing to write).
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.mass == 0.0 && self.inertia == Matrix3::zeros()
    }

    /// The same body seen from a frame in which this body's frame sits at `t_carrier_body`:
    /// the centre of gravity is moved as a point, the inertia rotated, `R I Rᵀ`.
    #[must_use]
    pub fn expressed_in(&self, t_carrier_body: &Frame<f64>) -> Self {
        let r = t_carrier_body.rot;
        Self {
            mass: self.mass,
            cg: t_carrier_body.transform_point(&self.cg),
            inertia: r * self.inertia * r.transpose(),
        }
    }

    /// The rigid union of `self` and `other`, both in the same frame (Craig eq. 6.26 moves
    /// each inertia to the common centre of gravity). Without mass the centre of gravity is
    /// undefined: the origin is chosen, and the inertias (massless bodies' rotational inertia,
    /// which does not depend on a point) add.
    #[must_use]
    pub fn combined(&self, other: &Self) -> Self {
        // A body without mass or inertia (a frame link) changes nothing, exactly: through the
        // formula, a point mass would gain an inertia of rounding (m c / m != c in the last
        // bit), slightly indefinite in rounding.
        if other.is_zero() {
            return *self;
        }
        if self.is_zero() {
            return *other;
        }
        let mass = self.mass + other.mass;
        if mass == 0.0 {
            return Self {
                mass,
                cg: Vector3::zeros(),
                inertia: self.inertia + other.inertia,
            };
        }
        let cg = (self.cg * self.mass + other.cg * other.mass) / mass;
        let steiner = |b: &Self| {
            let d = b.cg - cg;
            (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * b.mass
        };
        Self {
            mass,
            cg,
            inertia: self.inertia + steiner(self) + other.inertia + steiner(other),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A frame link (no mass, no inertia) leaves a point mass exactly as it is: no inertia of
    /// rounding appears.
    #[test]
    fn a_frame_link_leaves_a_point_mass_unchanged() {
        let point = MassProperties {
            mass: 326.571,
            cg: Vector3::new(-0.013648000000000004, 0.175039, 0.0),
            inertia: Matrix3::zeros(),
        };
        assert_eq!(MassProperties::zero().combined(&point), point);
        assert_eq!(point.combined(&MassProperties::zero()), point);
    }

    /// Two point masses 1 kg at x = ±1: about their centre, I = diag(0, 2, 2) (the textbook
    /// dumbbell, sum of m r² about y and z).
    #[test]
    fn two_point_masses_give_the_dumbbell_inertia() {
        let point = |x: f64| MassProperties {
            mass: 1.0,
            cg: Vector3::new(x, 0.0, 0.0),
            inertia: Matrix3::zeros(),
        };
        let both = point(1.0).combined(&point(-1.0));
        assert_eq!(both.mass, 2.0);
        assert_eq!(both.cg, Vector3::zeros());
        assert_eq!(
            both.inertia,
            Matrix3::from_diagonal(&Vector3::new(0.0, 2.0, 2.0))
        );
    }

    /// A uniform rod (m, L) along x as two halves: each half (m/2, L/2) has m L² / 96 about its
    /// centre; together m L² / 12, the closed form of a rod about its centre.
    #[test]
    fn two_half_rods_give_the_rod() {
        let (m, l): (f64, f64) = (3.0, 0.8);
        let half = |x: f64| MassProperties {
            mass: m / 2.0,
            cg: Vector3::new(x, 0.0, 0.0),
            inertia: Matrix3::from_diagonal(&Vector3::new(
                0.0,
                m / 2.0 * (l / 2.0).powi(2) / 12.0,
                m / 2.0 * (l / 2.0).powi(2) / 12.0,
            )),
        };
        let rod = half(l / 4.0).combined(&half(-l / 4.0));
        let expected = m * l * l / 12.0;
        assert!((rod.inertia[(1, 1)] - expected).abs() < 1e-15);
        assert!((rod.inertia[(2, 2)] - expected).abs() < 1e-15);
        assert_eq!(rod.inertia[(0, 0)], 0.0);
    }

    /// A body turned by 90° about z: its x and y moments swap; its cg moves with the frame.
    #[test]
    fn a_rotated_frame_swaps_the_moments() {
        let body = MassProperties {
            mass: 2.0,
            cg: Vector3::new(0.1, 0.0, 0.0),
            inertia: Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0)),
        };
        let t = Frame {
            rot: Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0),
            pos: Vector3::new(0.0, 0.0, 0.5),
        };
        let moved = body.expressed_in(&t);
        assert_eq!(moved.cg, Vector3::new(0.0, 0.1, 0.5));
        assert_eq!(
            moved.inertia,
            Matrix3::from_diagonal(&Vector3::new(2.0, 1.0, 3.0))
        );
    }
}
