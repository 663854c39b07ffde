//! Mass properties of a rigid body.

use nalgebra::{Matrix3, Vector3};

/// Mass, centre of gravity and inertia of a body, in the frame of the link that carries it.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// Mass in kg, `>= 0`.
    pub mass: f64,
    /// Centre of gravity in the link frame F_i, m.
    pub cg: Vector3<f64>,
    /// Inertia about the centre of gravity, axes of F_i, kg m²; symmetric positive
    /// semi-definite (zero when the description gives none: only dynamics needs it).
    pub inertia: Matrix3<f64>,
}

impl Body {
    /// A massless body.
    #[must_use]
    pub fn massless() -> Self {
        Self {
            mass: 0.0,
            cg: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }
    }

    /// True when the body has neither mass nor inertia. A body with `mass: 0` and an inertia
    /// is not massless: it resists angular acceleration (the PUMA 560's link 1, whose mass the
    /// model folds into the base, turns with 0.35 kg m² about the waist).
    #[must_use]
    pub fn is_massless(&self) -> bool {
        self.mass == 0.0 && self.inertia == Matrix3::zeros()
    }

    /// A point mass at `cg`.
    #[must_use]
    pub fn point(mass: f64, cg: Vector3<f64>) -> Self {
        Self {
            mass,
            cg,
            inertia: Matrix3::zeros(),
        }
    }
}

/// The smallest principal moment of a symmetric inertia when it is negative beyond rounding
/// (below `-1e-12` of the largest entry), else `None`.
///
/// Positive semi-definite is the rule, not positive definite: a thin rod's inertia
/// (`diag(0, I, I)`) and a lumped pair of point masses are rank-deficient and physical, and URDF
/// files carry them; a negative moment (a sign error in a product of inertia) is not.
#[must_use]
pub fn negative_principal_moment(inertia: &Matrix3<f64>) -> Option<f64> {
    let scale = inertia.abs().max();
    let smallest = inertia.symmetric_eigen().eigenvalues.min();
    (smallest.is_nan() || smallest < -1e-12 * scale).then_some(smallest)
}

#[cfg(test)]
mod tests {
    use super::negative_principal_moment;
    use nalgebra::{Matrix3, Rotation3, Vector3};

    #[test]
    fn rank_deficient_inertias_are_physical_and_negative_moments_are_not() {
        let turn = *Rotation3::from_euler_angles(0.3, -1.1, 2.0).matrix();
        let turned =
            |d: [f64; 3]| turn * Matrix3::from_diagonal(&Vector3::from(d)) * turn.transpose();
        // A thin rod, two point masses on a line, a point mass, rounding of a point mass.
        for ok in [
            turned([0.0, 2e-3, 2e-3]),
            turned([0.0, 0.0, 0.0]),
            turned([1e-20, 1.0, 1.0]) - Matrix3::from_diagonal_element(2e-20),
        ] {
            assert_eq!(negative_principal_moment(&ok), None, "{ok}");
        }
        let bad = turned([-1e-6, 2e-3, 2e-3]);
        let smallest = negative_principal_moment(&bad).expect("refused");
        assert!(
            (smallest + 1e-6).abs() < 1e-15,
            "smallest moment {smallest:e}"
        );
        assert!(negative_principal_moment(&Matrix3::from_element(f64::NAN)).is_some());
    }
}
