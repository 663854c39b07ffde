//! The intersection of three spheres (trilateration): the closed-form DGM of a Delta robot,
//! whose platform origin lies on one sphere per arm (centred at the arm's elbow shifted by the
//! platform's attachment vector, of the rod's radius). One implementation for the interpreter
//! (`agebot_model::runtime::parallel::dgm_three_spheres`) and generated code of both kinds.
//!
//! In the frame of the centres (`e_x` from the first towards the second, `e_y` towards the
//! third in their plane, `e_z = e_x x e_y`), with `d = |p2 - p1|`, `i = e_x . (p3 - p1)` and
//! `j = e_y . (p3 - p1)`, subtracting the spheres' equations pairwise gives
//! `x = (r1² - r2² + d²) / (2 d)`, `y = (r1² - r3² + i² + j² - 2 i x) / (2 j)` and
//! `z = ±sqrt(r1² - x² - y²)`: two roots, mirror images through the centres' plane (the
//! Delta's two assembly modes; Williams, "The Delta parallel robot: kinematics solutions",
//! 2016, eqs. 17–22).

use crate::error::KinematicsError;
// Unused where `std` is in the build: its inherent `f64` methods then win over the trait's.
#[allow(unused_imports)]
use crate::math::Float as _;

/// The points where three spheres meet, in F_b (m), sorted as the interpreter sorts assembly
/// modes (lexicographically by x, then y, then z): two when they cross, one when they touch
/// (the platform at a parallel singularity: every rod in the centres' plane), none when they
/// do not meet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereRoots {
    /// The roots; only the first `count` are meaningful (the rest repeat the first, or are 0).
    pub points: [[f64; 3]; 2],
    /// How many roots there are: 0, 1 or 2.
    pub count: usize,
    /// Per root the rods' length error `sqrt(sum_i (|o - p_i| - r_i)²)` (m, each term to first
    /// order, `(|o - p_i|² - r_i²) / (2 r_i)`): rounding, the loop-closure residual of a mode
    /// whose rods point from the elbows to the root.
    pub residuals: [f64; 2],
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn scaled(a: &[f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Lexicographic order of two points, `total_cmp` per coordinate.
fn before(a: &[f64; 3], b: &[f64; 3]) -> bool {
    a.iter()
        .zip(b)
        .map(|(u, v)| u.total_cmp(v))
        .find(|o| o.is_ne())
        .is_some_and(core::cmp::Ordering::is_lt)
}

/// The intersection of the spheres of centres `centres` (F_b, m) and radii `radii` (m, > 0)
/// (module documentation).
///
/// A negative `r1² - x² - y²` within rounding (`1e-12` of the largest radius squared) is the
/// tangent case, one root, not none.
///
/// # Errors
/// [`KinematicsError::Singular`] (condition number infinite) when two centres coincide or the
/// three are collinear (within `1e-12` of the largest radius): the roots are then not
/// isolated.
pub fn three_sphere_roots(
    centres: &[[f64; 3]; 3],
    radii: &[f64; 3],
) -> Result<SphereRoots, KinematicsError> {
    let [p1, p2, p3] = centres;
    let [r1, r2, r3] = *radii;
    let scale = r1.max(r2).max(r3);
    let singular = KinematicsError::Singular {
        condition: f64::INFINITY,
    };
    let along = sub(p2, p1);
    let d = dot(&along, &along).sqrt();
    if d <= 1e-12 * scale {
        return Err(singular);
    }
    let ex = scaled(&along, 1.0 / d);
    let third = sub(p3, p1);
    let i = dot(&ex, &third);
    let across = sub(&third, &scaled(&ex, i));
    let j = dot(&across, &across).sqrt();
    if j <= 1e-12 * scale {
        return Err(singular);
    }
    let ey = scaled(&across, 1.0 / j);
    let ez = cross(&ex, &ey);
    let x = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    let y = (r1 * r1 - r3 * r3 + i * i + j * j - 2.0 * i * x) / (2.0 * j);
    let h2 = r1 * r1 - x * x - y * y;
    let h = if h2 >= 0.0 {
        h2.sqrt()
    } else if h2 >= -1e-12 * scale * scale {
        0.0
    } else {
        return Ok(SphereRoots {
            points: [[0.0; 3]; 2],
            count: 0,
            residuals: [0.0; 2],
        });
    };
    let foot: [f64; 3] = core::array::from_fn(|k| p1[k] + x * ex[k] + y * ey[k]);
    // `|v| - r = (|v|² - r²) / (|v| + r)`, and `|v| + r = 2 r` to the relative order of the
    // error itself (rounding): the rods' length error without a square root per rod.
    let residual = |o: &[f64; 3]| {
        centres
            .iter()
            .zip(radii)
            .map(|(p, r)| {
                let v = sub(o, p);
                let e = (dot(&v, &v) - r * r) / (2.0 * r);
                e * e
            })
            .sum::<f64>()
            .sqrt()
    };
    if h == 0.0 {
        let e = residual(&foot);
        return Ok(SphereRoots {
            points: [foot; 2],
            count: 1,
            residuals: [e; 2],
        });
    }
    let below: [f64; 3] = core::array::from_fn(|k| foot[k] - h * ez[k]);
    let above: [f64; 3] = core::array::from_fn(|k| foot[k] + h * ez[k]);
    let points = if before(&above, &below) {
        [above, below]
    } else {
        [below, above]
    };
    Ok(SphereRoots {
        points,
        count: 2,
        residuals: points.map(|o| residual(&o)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three unit spheres about the vertices of a triangle in z = 0 meet at its circumcentre
    /// lifted by `sqrt(1 - R²)`, `R` the circumradius: by hand for a right triangle.
    #[test]
    fn right_triangle() {
        // Legs 1 along x and y: the circumcentre is the hypotenuse's middle, R² = 1/2.
        let roots = three_sphere_roots(
            &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            &[1.0; 3],
        )
        .expect("regular");
        assert_eq!(roots.count, 2);
        let h = 0.5f64.sqrt();
        for (p, z) in roots.points.iter().zip([-h, h]) {
            for (a, b) in p.iter().zip([0.5, 0.5, z]) {
                assert!((a - b).abs() < 1e-15, "{p:?}");
            }
        }
    }

    #[test]
    fn apart_touching_and_collinear() {
        let c = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, 1.0, 0.0]];
        assert_eq!(three_sphere_roots(&c, &[0.5; 3]).map(|r| r.count), Ok(0));
        // Radius 1: the first two touch at (1, 0, 0) only, which the third passes through.
        let r = three_sphere_roots(&c, &[1.0; 3]).expect("regular");
        assert_eq!(r.count, 1);
        assert!(
            r.points[0]
                .iter()
                .zip([1.0, 0.0, 0.0])
                .all(|(a, b)| (a - b).abs() < 1e-12)
        );
        let line = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        assert!(matches!(
            three_sphere_roots(&line, &[1.0; 3]),
            Err(KinematicsError::Singular { condition }) if condition.is_infinite()
        ));
    }
}
