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

use super::dgm::DGM_TOLERANCE;
use super::newton_fixed::{FixedSolution, finite_norm};
use crate::runtime::SINGULAR_CONDITION;

/// The reduced equations at one platform orientation, as generated code evaluates them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReducedEquations<const M: usize, P, B> {
    /// `f = q_IGM(R) - q` (m).
    pub residual: [f64; M],
    /// The Newton step `w = -J_e^b f` (rad, in F_b).
    pub step: [f64; M],
    /// Gives [`super::loop_condition_bound`] at the configuration (infinite or NaN when
    /// singular): called once, at the solution only, so the iterates before it do not pay for
    /// it (generated code: the rest of the same straight-line body).
    pub condition_bound: B,
    /// What the caller needs again at the solution (generated code: the IGM's square roots).
    pub at: P,
}

/// Newton on the reduced equations from `start`: `equations(s)` evaluates them (`None` when a
/// chain is out of reach), `retract(s, w)` moves the state by a step. Returns the solution and
/// the payload of its last evaluation, or `None` when the caller must run the loop-closure
/// DGM instead (see the module documentation); it never returns a non-finite solution.
pub fn solve_reduced<S, P, B: FnOnce() -> f64, const M: usize>(
    start: S,
    equations: impl Fn(&S) -> Option<ReducedEquations<M, P, B>>,
    retract: impl Fn(&S, &[f64; M]) -> S,
    max_iterations: usize,
) -> Option<(FixedSolution<S>, P)> {
    let mut state = start;
    let mut e = equations(&state)?;
    let mut norm = finite_norm(&e.residual);
    let mut iterations = 0;
    while norm >= DGM_TOLERANCE {
        if iterations == max_iterations {
            return None;
        }
        let next = retract(&state, &e.step);
        let next_e = equations(&next)?;
        let next_norm = finite_norm(&next_e.residual);
        // A non-finite residual is `f64::MAX` here (`finite_norm`), never NaN.
        if next_norm >= 0.5 * norm {
            return None;
        }
        (state, e, norm) = (next, next_e, next_norm);
        iterations += 1;
    }
    ((e.condition_bound)() <= 0.5 * SINGULAR_CONDITION).then_some((
        FixedSolution {
            state,
            iterations,
            residual: norm,
        },
        e.at,
    ))
}

/// The reduced DGM's update of the platform orientation, `R <- cay(w) R` with the Cayley
/// transform `cay(w) = I + 2 / (1 + |g|²) (S(g) + S(g)²)`, `g = w / 2` (`w` in F_b, rad; `R`
/// by rows). Like `exp(S(w))` (the loop-closure DGM's update) it is a rotation to rounding and
/// moves `R` by `S(w) R` to first order, so Newton keeps its quadratic convergence; it needs
/// no trigonometry. (Its angle is `2 atan(|w| / 2)`, short of `|w|` by `|w|³ / 12`, a
/// difference of second order that the next step absorbs.)
#[must_use]
#[inline]
pub fn cayley_retraction(r: &[[f64; 3]; 3], w: &[f64; 3]) -> [[f64; 3]; 3] {
    let [x, y, z] = w.map(|v| 0.5 * v);
    let k = 2.0 / (1.0 + x * x + y * y + z * z);
    // S(g) + S(g)² = S(g) + g g^T - |g|² I.
    let (xx, yy, zz, xy, xz, yz) = (x * x, y * y, z * z, x * y, x * z, y * z);
    let c = [
        [1.0 - k * (yy + zz), k * (xy - z), k * (xz + y)],
        [k * (xy + z), 1.0 - k * (xx + zz), k * (yz - x)],
        [k * (xz - y), k * (yz + x), 1.0 - k * (xx + yy)],
    ];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| c[i][0] * r[0][j] + c[i][1] * r[1][j] + c[i][2] * r[2][j])
    })
}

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
