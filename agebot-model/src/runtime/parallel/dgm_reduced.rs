//! The reduced DGM of generated code: Newton on the actuated coordinates alone, for parts whose
//! chains all have the closed-form IGM of eq. 11 (the AGEBOT wrist).
//!
//! With every chain's IGM in closed form, the loop closure can be written on the platform
//! orientation alone: `f(R) = q_IGM(R) - q = 0`, m equations in m unknowns. Its Jacobian
//! with respect to the orientation's velocity coordinates (`R <- exp(S(w)) R` to first order,
//! as the loop-closure DGM's update) is `(J_e^b)^-1` (eq. 26; these coordinates need no
//! Euler-rate matrix), so a Newton step is `w = -J_e^b f`: the IGM, the chain Jacobians and an
//! `m x m` adjugate instead of the `N x N` loop closure with the passive joints and its LU.
//! The orientation moves by [`cayley_retraction`], which has that first order without
//! trigonometry.
//!
//! It answers what the loop-closure DGM ([`super::solve_fixed`]) would, or declines:
//! - the passive joints are the IGM's, on the description's branch, so the start must be on
//!   that branch in every chain ([`super::PrismaticDistanceBranch::contains`], checked by the
//!   caller): near it every solution is on it too;
//! - the actuated joint of eq. 11 is the chain's first, prismatic joint, which translates the
//!   whole chain along its axis: with the IGM's passive joints, chain i's loop-closure residual
//!   is `(q_IGM,i - q_i)` along that axis, so `|f|` *is* the loop-closure residual (m), and the
//!   tolerance [`DGM_TOLERANCE`] keeps its meaning;
//! - it is Newton's method inside its region of quadratic convergence (a controller's previous
//!   tick): it declines at the first step that does not halve the residual, when an iterate is
//!   out of reach, and at the iteration limit;
//! - at the solution it answers only when [`super::loop_condition_bound`], an upper bound of
//!   the loop-closure Jacobian's condition number, is at most half
//!   [`super::SINGULAR_CONDITION`]: the loop-closure DGM's singularity check passes there.
//!   (Within about `sqrt(DGM_TOLERANCE)` of a singularity the two solves can stop at different
//!   points that both meet the tolerance, and so decide differently; elsewhere they return the
//!   same solution to the tolerance.)
//!
//! When it declines, the caller runs the loop-closure DGM from the same start, which then
//! decides (a solution, or its error).

// The solver is in `agebot-rt`, shared with `no_std` generated code.
pub use agebot_rt::{ReducedEquations, cayley_retraction, solve_reduced};

#[cfg(test)]
mod tests {
    use super::*;

    /// `f(x) = x² - 2` from 1.5: Newton converges; from a far start it declines.
    #[test]
    fn cayley_retraction_is_a_rotation_moving_like_exp() {
        let r = nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 0.9).into_inner();
        let rows: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| r[(i, j)]));
        let w = [0.3, -0.5, 0.2];
        let c = nalgebra::Matrix3::from_fn(|i, j| cayley_retraction(&rows, &w)[i][j]);
        assert!((c.transpose() * c - nalgebra::Matrix3::identity()).amax() < 1e-15);
        assert!((c.determinant() - 1.0).abs() < 1e-15);
        // First order: (cay(h w) R - R) / h -> S(w) R.
        let h = 1e-7;
        let small = w.map(|v| h * v);
        let d = nalgebra::Matrix3::from_fn(|i, j| cayley_retraction(&rows, &small)[i][j]);
        let expected = nalgebra::Vector3::from(w).cross_matrix() * r;
        assert!(((d - r) / h - expected).amax() < 1e-6);
    }

    #[test]
    fn solve_reduced_converges_or_declines() {
        let equations = |x: &f64| {
            Some(ReducedEquations {
                residual: [x * x - 2.0],
                step: [-(x * x - 2.0) / (2.0 * x)],
                condition_bound: || 1.0,
                at: *x,
            })
        };
        let retract = |x: &f64, w: &[f64; 1]| x + w[0];
        let (solution, at) = solve_reduced(1.5, equations, retract, 10).expect("converges");
        assert!((solution.state - 2f64.sqrt()).abs() < 1e-15);
        assert_eq!(at, solution.state);
        assert!(solution.iterations <= 4, "{}", solution.iterations);
        assert!(solve_reduced(1.5, equations, retract, 1).is_none(), "limit");
        // From 0.01 the first step overshoots to about 100: the residual grows.
        assert!(solve_reduced(0.01, equations, retract, 10).is_none());
        let singular = |x: &f64| {
            equations(x).map(|e| ReducedEquations {
                residual: e.residual,
                step: e.step,
                condition_bound: || f64::NAN,
                at: e.at,
            })
        };
        assert!(solve_reduced(1.5, singular, retract, 10).is_none());
    }
}
