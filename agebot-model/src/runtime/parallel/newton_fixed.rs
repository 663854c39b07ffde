//! The DGM's Newton iteration for generated code: on fixed-size arrays, no heap (the
//! implementation is `agebot_rt::dgm`, shared with `no_std` generated code).
//!
//! It is [`super::newton`]'s iteration without the damped fallback: the full Newton step,
//! halved while it does not decrease the residual, the same stall rule over
//! [`SLOW_WINDOW`] steps, the same tolerance, and the same singularity check of the solution.
//! From a seed near the solution (a controller's previous tick) both take the same steps;
//! far from it the interpreter's damped steps can still find a solution where this stops with
//! [`KinematicsError::NoConvergence`].

use crate::runtime::KinematicsError;

/// The solver lives in `agebot-rt` (`no_std` generated code calls it too); these are its types.
pub use agebot_rt::{FixedSolution, SmallLu, check_condition_fixed, newton_direction};

/// Newton on `r(s) = 0` from `start` ([`agebot_rt::solve_fixed`], with this crate's error):
/// `closure(s)` gives the residual and its Jacobian, `retract(s, delta)` the state moved by
/// `delta`; `platform` the number of platform columns (see [`newton_direction`]) and
/// `condition(J)` the exact condition number for the final check; `observe` sees the residual
/// norm before each step and at the end.
///
/// # Errors
/// [`KinematicsError::NoConvergence`] (no step decreases the residual, it stalls, or the limit
/// is reached); [`KinematicsError::Singular`] when the Jacobian at the solution has a
/// condition number above the singularity threshold.
#[inline]
pub fn solve_fixed<S, const N: usize>(
    start: S,
    closure: impl Fn(&S) -> ([f64; N], [[f64; N]; N]),
    retract: impl Fn(&S, &[f64; N]) -> S,
    platform_condition: (usize, impl Fn(&[[f64; N]; N]) -> f64),
    max_iterations: usize,
    observe: impl FnMut(f64),
) -> Result<FixedSolution<S>, KinematicsError> {
    agebot_rt::solve_fixed(
        start,
        closure,
        retract,
        platform_condition,
        max_iterations,
        observe,
    )
    .map_err(KinematicsError::from)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runtime::SINGULAR_CONDITION;
    use nalgebra::SMatrix;

    #[test]
    fn small_lu_solves_and_bounds_the_inverse() {
        let a = [
            [2.0, -1.0, 0.5, 0.0],
            [0.3, 1.5, -0.2, 4.0],
            [0.1, 0.4, 3.0, -1.0],
            [5.0, 0.0, 1.0, 1.0],
        ];
        let b = [1.0, -2.0, 0.5, 3.0];
        let x = SmallLu::new(a).expect("regular").solve(&b);
        let m = SMatrix::<f64, 4, 4>::from_fn(|r, c| a[r][c]);
        let expected = m
            .lu()
            .solve(&SMatrix::<f64, 4, 1>::from(b))
            .expect("regular");
        assert!((SMatrix::<f64, 4, 1>::from(x) - expected).norm() < 1e-14);
        // Eliminating the last columns first gives the same direction.
        for platform in 0..4 {
            let d = newton_direction(&b.map(|v| -v), &a, platform).expect("regular");
            assert!((SMatrix::<f64, 4, 1>::from(d) - expected).norm() < 1e-14);
        }
        let sv = m.singular_values();
        let inverse = 1.0 / sv.min();
        let bound = SmallLu::new(a).expect("regular").inverse_norm_bound();
        assert!(bound >= inverse * (1.0 - 1e-12), "{bound} < {inverse}");
        assert!(
            bound < 100.0 * inverse,
            "{bound} is too loose against {inverse}"
        );
        assert!(
            SmallLu::new([[1.0, 2.0], [2.0, 4.0]])
                .is_none_or(|lu| !lu.solve(&[1.0, 1.0])[1].is_finite())
        );
    }

    #[test]
    fn check_condition_fixed_decides_like_the_condition_number() {
        let mut decisions = [0, 0];
        for k in 0..40 {
            let eps = 10f64.powi(-k / 2);
            let a = [[1.0, 0.2, 0.1], [0.3, 1.0, 0.4], [1.3 + eps, 1.2, 0.5]];
            let dynamic = nalgebra::DMatrix::from_fn(3, 3, |r, c| a[r][c]);
            let c = super::super::condition_number(&dynamic);
            let checked = check_condition_fixed(&a, 1, |_| c);
            assert_eq!(checked.is_err(), c > SINGULAR_CONDITION, "eps {eps:e}");
            decisions[usize::from(checked.is_err())] += 1;
        }
        assert!(decisions[0] > 5 && decisions[1] > 5, "{decisions:?}");
    }
}
