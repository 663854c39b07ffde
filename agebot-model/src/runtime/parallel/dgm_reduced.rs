//! The reduced DGM of generated code: Newton on the actuated coordinates alone, for parts whose
//! chains all have the closed-form IGM of eq. 11 (the AGEBOT wrist).
//!
//! With every chain's IGM in closed form, the loop closure can be written on the platform
//! orientation alone: `f(R) = q_IGM(R) - q = 0`, m equations in m unknowns. Its Jacobian
//! with respect to the orientation's velocity coordinates (`R <- exp(S(w)) R` to first order,
//! as the loop-closure DGM's update) is `(J_e^b)^-1` (eq. 26; these coordinates need no
//! Euler-rate matrix), so a Newton step is `w = -J_e^b f`: from the IGM's rods and an `m x m`
//! adjugate ([`reduced_newton_step`]) instead of the `N x N` loop closure with the passive
//! joints and its LU. The orientation moves by [`cayley_retraction`], which has that first
//! order without trigonometry.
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
//! - at the solution it answers only when [`reduced_condition_bound_squared`], the square of
//!   an upper bound of the loop-closure Jacobian's condition number, says that number is at
//!   most half [`super::SINGULAR_CONDITION`]: the loop-closure DGM's singularity check passes
//!   there.
//!   (Within about `sqrt(DGM_TOLERANCE)` of a singularity the two solves can stop at different
//!   points that both meet the tolerance, and so decide differently; elsewhere they return the
//!   same solution to the tolerance.)
//!
//! When it declines, the caller runs the loop-closure DGM from the same start, which then
//! decides (a solution, or its error).

// The solver is in `agebot-rt`, shared with `no_std` generated code.
pub use agebot_rt::{ReducedEquations, ReducedStart, cayley_retraction, solve_reduced};

use super::ParallelData;
use super::igm_closed::chain_rod;
use crate::math::Real;
use crate::model::ParallelModel;
use nalgebra::Vector3;

/// Per chain the rod `n_i = D_i - C_i` in F_i0 ([`super::prismatic_distance_rod`]) and the row
/// `a_i = r_i x R_i0 n_i` (`r_i = R d_i`, F_b) that both [`reduced_newton_step`] and
/// [`reduced_condition_bound_squared`] use: computed alike, so a traced graph shares them.
fn rods<T: Real>(
    model: &ParallelModel,
    data: &ParallelData<T>,
    roots: &[T],
) -> [(Vector3<T>, Vector3<T>); 3] {
    let zero = Vector3::from_element(T::zero());
    let mut out = [(zero, zero); 3];
    for (i, chain) in model.chains.iter().enumerate().take(3) {
        if let Some(rod) = chain_rod(chain, &data.targets[i], roots[i]) {
            let rod_in_base = chain.base.rot.map(T::from_f64) * rod;
            out[i] = (rod, data.attach[i].cross(&rod_in_base));
        }
    }
    out
}

/// The columns of `adj A` for the rows `a_i`: `A^-1 = adj A / det A`, `det A = a_0 . c_0`.
fn adjugate_columns<T: Real>(rows: [Vector3<T>; 3]) -> [Vector3<T>; 3] {
    let [a0, a1, a2] = rows;
    [a1.cross(&a2), a2.cross(&a0), a0.cross(&a1)]
}

/// The reduced DGM's Newton step `w = -J_e^b f` (eq. 26; rad, in F_b) at the platform
/// orientation in `data` ([`super::compute_platform_frame`]), from the square roots of the
/// chains' radicands (eq. 11) and the residual `f = q_IGM(R) - q` (m).
///
/// Row i of `(J_e^b)^-1` is the slider's rate for the platform's angular velocity: the
/// attachment point `r_i = R d_i` moves by `omega x r_i`, and the slider by
/// `n_i . dD / n_iz` with the rod `n_i` ([`super::prismatic_distance_rod`]), so the row is
/// `(r_i x R_i0 n_i)^T / n_iz`. The step solves `A w = -g` with the rows `a_i = r_i x R_i0 n_i`
/// and `g_i = n_iz f_i` (no division per chain), by Cramer's rule. It is the step of the
/// chain Jacobians' route (eqs. 24–26, [`super::compute_jacobian_inverse`]) in a fraction of its
/// operations.
///
/// Preconditions: a spherical platform whose chains all have the closed-form IGM of eq. 11
/// with the slider as the only actuated joint (`has_reduced_dgm` in code generation); other
/// chains count as zero rows, which makes the step infinite.
#[must_use]
pub fn reduced_newton_step<T: Real>(
    model: &ParallelModel,
    data: &ParallelData<T>,
    roots: &[T],
    residual: &[T],
) -> [T; 3] {
    let rods = rods(model, data, roots);
    let columns = adjugate_columns(rods.map(|(_, a)| a));
    let g: [T; 3] = std::array::from_fn(|i| rods[i].0.z * residual[i]);
    let scale = -(T::one() / rods[0].1.dot(&columns[0]));
    let w = (columns[0] * g[0] + columns[1] * g[1] + columns[2] * g[2]) * scale;
    [w.x, w.y, w.z]
}

/// [`super::loop_condition_bound_squared`], the square of an upper bound of the loop-closure
/// Jacobian's condition number, at the configuration of [`reduced_newton_step`] from the rods
/// alone: no chain Jacobian, no passive angle, no square root.
///
/// That bound is made of Frobenius norms of the closure inverses `J_i^-1 = [G_i; H_i]`, of the
/// platform blocks `P_i` and the passive columns `Jp_i` of the loop-closure Jacobian, and of
/// `J_e^b`. For a P U S chain every one is the rod's:
/// - the closure Jacobian is `J_i = [z_0, z_1 x n_i, z_2 x n_i]` in F_i0 (the slider's axis
///   `z_0 = e_z`, the U joint's axes; `z_2 = ±(z_1 x n_i) / |z_1 x n_i|`, so `|z_2 x n_i| = l`),
///   with `det J_i = ± n_iz |z_1 x n_i|`;
/// - `G_i = n_i^T / n_iz` (orthogonal to the passive columns), `|G_i|² = l² / n_iz²`;
/// - the rows of `H_i` are `(z_2 x n_i) x z_0` and `z_0 x (z_1 x n_i)` over `det J_i`;
/// - `|P_i|_F² = 2 |r_i|²`, `|Jp_i|_F² = |z_1 x n_i|² + l²`, and `J_e^b = A^-1 diag(n_iz)`
///   with the rows `a_i` of the step.
///
/// So it is that bound (the chain Jacobians' route) to rounding. Preconditions: those of
/// [`reduced_newton_step`].
#[must_use]
pub fn reduced_condition_bound_squared<T: Real>(
    model: &ParallelModel,
    data: &ParallelData<T>,
    roots: &[T],
) -> T {
    let c = T::from_f64;
    let rods = rods(model, data, roots);
    let columns = adjugate_columns(rods.map(|(_, a)| a));
    let inverse_det = T::one() / rods[0].1.dot(&columns[0]);
    let zero = T::zero;
    let (mut m2, mut g2, mut h2, mut hp2, mut a2) = (zero(), zero(), zero(), zero(), zero());
    for (i, chain) in model.chains.iter().enumerate().take(3) {
        let (rod, _) = rods[i];
        let j1 = &chain.serial.joints[0];
        let ((st, ct), (sa, ca)) = (j1.sin_cos_theta, j1.sin_cos_alpha);
        // The U joint's first axis z_1 in F_i0: the third column of Rz(theta1) Rx(alpha1).
        let z1 = Vector3::new(c(st * sa), c(-ct * sa), c(ca));
        let l2 = c(chain.serial.joints[2].dh.a.powi(2));
        let z1n = z1.cross(&rod);
        let cross2 = z1n.dot(&z1n);
        let rise2 = rod.z * rod.z;
        let p2 = c(2.0) * data.attach[i].dot(&data.attach[i]);
        let jp2 = cross2 + l2;
        // `(z_2 x n)_z |z_1 x n|` (up to its sign): `z_2 = ±(z_1 x n) / |z_1 x n|`.
        let z2n_z = rod.z * z1.dot(&rod) - l2 * z1.z;
        let hi2 =
            ((l2 + cross2 - z1n.z * z1n.z) * cross2 - z2n_z * z2n_z) / (rise2 * cross2 * cross2);
        m2 += p2 + jp2;
        g2 += l2 / rise2;
        h2 += hi2;
        hp2 += hi2 * p2;
        a2 += columns[i].dot(&columns[i]) * rise2;
    }
    let t2 = a2 * inverse_det * inverse_det * g2;
    m2 * (t2 + c(2.0) * (h2 + hp2 * t2))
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

    /// The paper's wrist and one of other geometry: the U joint's first axis tilted (alpha1 =
    /// 30°), the other branches of eqs. 11 and 22, the attachment points off the platform's
    /// plane and another twist.
    fn wrists() -> Vec<crate::model::Robot> {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/agebot.yaml");
        let text = std::fs::read_to_string(path).expect("robots/agebot.yaml");
        let other = text
            .replace(
                "- name: l\n            type: prismatic",
                "- name: l\n            type: prismatic\n            alpha: 30deg",
            )
            .replace(
                "branch: below, passive: positive",
                "branch: above, passive: negative",
            )
            .replace(
                "attach: [0.05835856520968738, 0, 0]",
                "attach: [0.06, 0.01, 0.02]",
            )
            .replace("twist: 60deg", "twist: 45deg");
        assert_ne!(text, other);
        [text, other]
            .iter()
            .map(|t| crate::model::Robot::from_str("wrist.yaml", t).expect("a valid wrist"))
            .collect()
    }

    /// Every regular configuration of `wrists` at 60 poses: the part, its data, and the roots
    /// of the chains' radicands (eq. 11).
    fn configurations(mut check: impl FnMut(&ParallelModel, &ParallelData<f64>, &[f64], &[f64])) {
        use super::super::{compute_configuration, prismatic_distance_radicand};
        for robot in wrists() {
            let model = robot.parallel_part("wrist").expect("the wrist");
            let mut data = ParallelData::new(model);
            let mut checked = 0;
            for k in 0..60 {
                let t = f64::from(k);
                let x = [
                    0.3 * (0.7 * t).sin(),
                    0.3 * (1.3 * t).cos(),
                    0.5 * (0.4 * t).sin(),
                ];
                if compute_configuration(model, &mut data, &x).is_err() {
                    continue;
                }
                let roots: Vec<f64> = (model.chains.iter().enumerate())
                    .map(|(i, c)| prismatic_distance_radicand(&c.serial, &data.targets[i]).sqrt())
                    .collect();
                check(model, &data, &x, &roots);
                checked += 1;
            }
            assert!(checked > 40, "{checked} regular poses");
        }
    }

    /// The rods' step is eq. 26's: `-((J_e^b)^-1)^-1 f` with `(J_e^b)^-1` from the chain
    /// Jacobians and closure inverses (eqs. 24–26, checked against finite differences of the
    /// IGM in `tests/parallel_oracles.rs`).
    #[test]
    fn rod_step_is_the_newton_step_of_eq_26() {
        configurations(|model, data, x, roots| {
            let f = [1e-3 * (7.0 * x[0]).sin(), -2e-3 * x[1].cos(), 5e-4];
            let step = reduced_newton_step(model, data, roots, &f);
            let je = data
                .jacobian_inverse
                .clone()
                .try_inverse()
                .expect("regular");
            let expected = -(je * nalgebra::DVector::from_column_slice(&f));
            let scale = expected.amax();
            for (got, want) in step.iter().zip(expected.iter()) {
                assert!(
                    (got - want).abs() <= 1e-12 * scale,
                    "{step:?} vs {expected} at {x:?}"
                );
            }
        });
    }

    /// The rods' condition bound is the chain Jacobians' (another route to the same terms) and
    /// bounds the loop-closure Jacobian's condition number (exact, by SVD) from above, loosely
    /// only by a modest factor, so away from singularities the reduced solve answers.
    #[test]
    fn rod_condition_bound_bounds_the_loop_closure_condition_number() {
        use super::super::{condition_number, loop_jacobian};
        let (mut loosest, mut tightest) = (1.0f64, f64::INFINITY);
        configurations(|model, data, x, roots| {
            let chains: Vec<Vec<f64>> = (0..model.chains.len())
                .map(|i| data.chain_q(i).to_vec())
                .collect();
            let mut scratch = ParallelData::new(model);
            let exact = condition_number(&loop_jacobian(
                model,
                &mut scratch,
                data.platform(),
                &chains,
            ));
            let bound = reduced_condition_bound_squared(model, data, roots).sqrt();
            assert!(
                bound >= exact * (1.0 - 1e-12),
                "bound {bound} below {exact} at {x:?}"
            );
            loosest = loosest.max(bound / exact);
            tightest = tightest.min(bound / exact);
            let generic = super::super::loop_condition_bound_squared(model, data).sqrt();
            assert!(
                (bound - generic).abs() <= 1e-12 * generic,
                "{bound} vs {generic} at {x:?}"
            );
        });
        println!("{tightest:.1} <= bound / condition number <= {loosest:.1}");
        assert!(loosest < 100.0, "{loosest}");
    }

    #[test]
    fn solve_reduced_converges_or_declines() {
        let evaluations = std::cell::Cell::new(0);
        let equations = |x: &f64| {
            evaluations.set(evaluations.get() + 1);
            Some(ReducedEquations {
                residual: [x * x - 2.0],
                step: [-(x * x - 2.0) / (2.0 * x)],
                at_solution: {
                    let slope = 2.0 * x;
                    move || (1.0, slope)
                },
                at: *x,
            })
        };
        let retract = |x: &f64, w: &[f64; 1]| x + w[0];
        let (solution, at, slope) =
            solve_reduced(1.5, None, equations, retract, 10).expect("converges");
        assert!((solution.state - 2f64.sqrt()).abs() < 1e-15);
        assert_eq!(at, solution.state);
        assert_eq!(
            slope,
            2.0 * solution.state,
            "the last evaluation's linearisation"
        );
        assert!(solution.iterations <= 4, "{}", solution.iterations);
        let fresh = evaluations.replace(0);
        // The residual and step at the start given: the same iterates, one evaluation less.
        let first = Some(([1.5 * 1.5 - 2.0], [-(1.5 * 1.5 - 2.0) / 3.0]));
        let (cached, ..) = solve_reduced(1.5, first, equations, retract, 10).expect("converges");
        assert_eq!(cached, solution);
        assert_eq!(evaluations.replace(0), fresh - 1);
        // A start that already meets the tolerance is evaluated: its bound decides.
        let root = 2f64.sqrt();
        let at_root = Some(([root * root - 2.0], [0.0]));
        let (still, ..) = solve_reduced(root, at_root, equations, retract, 10).expect("solved");
        assert_eq!((still.iterations, evaluations.get()), (0, 1));
        assert!(
            solve_reduced(1.5, None, equations, retract, 1).is_none(),
            "limit"
        );
        // From 0.01 the first step overshoots to about 100: the residual grows.
        assert!(solve_reduced(0.01, None, equations, retract, 10).is_none());
        let singular = |x: &f64| {
            equations(x).map(|e| ReducedEquations {
                residual: e.residual,
                step: e.step,
                at_solution: || (f64::NAN, 0.0),
                at: e.at,
            })
        };
        assert!(solve_reduced(1.5, None, singular, retract, 10).is_none());
    }
}
