//! The fixed-size DGM solvers of generated code: no heap, no panic.
//!
//! [`solve_fixed`] is the interpreter's Newton iteration on the loop closure without the
//! damped fallback: the full Newton step, halved while it does not decrease the residual, the
//! same stall rule over [`SLOW_WINDOW`] steps, the same tolerance, and the same singularity
//! check of the solution. From a seed near the solution (a controller's previous tick) both
//! take the same steps; far from it the interpreter's damped steps can still find a solution
//! where this stops with [`KinematicsError::NoConvergence`].
//!
//! [`solve_reduced`] is Newton on the actuated coordinates alone, for parts whose chains all
//! have the closed-form IGM of eq. 11 (see `agebot_model::runtime::parallel` for why it
//! answers what the loop-closure DGM would, or declines).

// Unused where `std` is in the build: its inherent `f64` methods then win over the trait's.
#[allow(unused_imports)]
use crate::math::Float as _;
use crate::{KinematicsError, SINGULAR_CONDITION, atan2};

/// The DGM stops when every loop closes within this distance (Euclidean norm over all
/// closure rows, m).
pub const DGM_TOLERANCE: f64 = 1e-12;
/// Most Newton steps of the DGM from a pose seed.
pub const DGM_MAX_ITERATIONS: usize = 50;
/// A Newton iteration has stalled when its residual has not halved over this many steps.
pub const SLOW_WINDOW: usize = 8;
/// Why a DGM stops without a solution (shared by the interpreter and the generated DGM).
pub const DGM_STALLED: &str = "the loop-closure residual stopped decreasing (no assembly near the seed, or none for these actuator positions)";
/// Why a DGM stops at its iteration limit.
pub const DGM_LIMIT: &str = "the loops did not close within the iteration limit";

/// The Euclidean norm of a residual without overflow: a target 1e200 m away has a residual of
/// 1e200, not infinity, so an error can report it. `f64::MAX` when an entry is not finite, so
/// that such a state never counts as a decrease in a solver and an error still shows a number.
#[must_use]
#[inline]
pub fn residual_norm(r: &[f64]) -> f64 {
    let squares: f64 = r.iter().map(|v| v * v).sum();
    if squares.is_finite() && squares >= f64::MIN_POSITIVE {
        return squares.sqrt(); // the usual case, at the usual cost
    }
    if r.iter().any(|v| !v.is_finite()) {
        return f64::MAX;
    }
    let scale = r.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if scale == 0.0 {
        return 0.0;
    }
    scale
        * r.iter()
            .map(|v| (v / scale) * (v / scale))
            .sum::<f64>()
            .sqrt()
}

/// The end of a successful [`solve_fixed`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedSolution<S> {
    /// The solution.
    pub state: S,
    /// Newton steps taken.
    pub iterations: usize,
    /// The residual norm at the solution (m).
    pub residual: f64,
}

/// LU factorization with partial pivoting of a small square matrix, `P A = L U` (Doolittle;
/// the pivot is the first entry of largest magnitude in its column, as in nalgebra's LU).
///
/// Written out on arrays because nalgebra's generic LU costs about 0.5 µs at 9 x 9, more than
/// the rest of a DGM step; the algorithm is the interpreter's, so the steps agree to rounding.
#[derive(Clone, Copy, Debug)]
pub struct SmallLu<const N: usize> {
    /// `L` below the diagonal (unit diagonal implied), `U` on and above it.
    lu: [[f64; N]; N],
    /// Row `i` of `P A` is row `perm[i]` of `A`.
    perm: [usize; N],
}

impl<const N: usize> SmallLu<N> {
    /// Factors `a`; `None` when a pivot is zero or not finite (`a` singular or not finite).
    #[must_use]
    #[inline]
    pub fn new(mut a: [[f64; N]; N]) -> Option<Self> {
        let mut perm: [usize; N] = core::array::from_fn(|i| i);
        for k in 0..N {
            let (mut p, mut max) = (k, a[k][k].abs());
            for (i, row) in a.iter().enumerate().skip(k + 1) {
                if row[k].abs() > max {
                    (p, max) = (i, row[k].abs());
                }
            }
            if max == 0.0 || !max.is_finite() {
                return None;
            }
            if p != k {
                a.swap(k, p);
                perm.swap(k, p);
            }
            let inverse = 1.0 / a[k][k];
            let (top, bottom) = a.split_at_mut(k + 1);
            let pivot = &top[k];
            for row in bottom {
                let f = row[k] * inverse;
                row[k] = f;
                // Rows of other chains have structural zeros here: skipping them makes the
                // elimination of a chain-by-chain matrix cost only its blocks.
                if f != 0.0 {
                    for j in k + 1..N {
                        row[j] -= f * pivot[j];
                    }
                }
            }
        }
        Some(Self { lu: a, perm })
    }

    /// The solution `x` of `A x = b`.
    #[must_use]
    #[inline]
    #[allow(
        clippy::needless_range_loop,
        reason = "the substitutions read a row of the factors and the solution by one index"
    )]
    pub fn solve(&self, b: &[f64; N]) -> [f64; N] {
        let mut x = [0.0; N];
        for i in 0..N {
            let mut s = b[self.perm[i]];
            for j in 0..i {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s;
        }
        for i in (0..N).rev() {
            let mut s = x[i];
            for j in i + 1..N {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s / self.lu[i][i];
        }
        x
    }

    /// An upper bound of `|A^-1|_2` (`A^-1 = U^-1 L^-1 P`) in four triangular solves:
    /// `|T^-1|_2 <= sqrt(|T^-1|_1 |T^-1|_inf)`, and the inverse of a triangular `T` is bounded
    /// entrywise by that of its comparison matrix (`|t_ii|` on the diagonal, `-|t_ij|` off
    /// it), whose row and column sums one solve each gives. Cheaper than an inverse by a
    /// factor N; loose only for ill-conditioned factors, where the exact SVD decides anyway.
    #[must_use]
    pub fn inverse_norm_bound(&self) -> f64 {
        let lu = &self.lu;
        let (mut u_inf, mut u_one, mut l_inf, mut l_one) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        let (mut x, mut y) = ([0.0; N], [0.0; N]);
        for i in (0..N).rev() {
            let mut s = 1.0;
            for j in i + 1..N {
                s += lu[i][j].abs() * x[j];
            }
            x[i] = s / lu[i][i].abs();
            u_inf = u_inf.max(x[i]);
        }
        for j in 0..N {
            let mut s = 1.0;
            for i in 0..j {
                s += lu[i][j].abs() * y[i];
            }
            y[j] = s / lu[j][j].abs();
            u_one = u_one.max(y[j]);
        }
        for i in 0..N {
            let mut s = 1.0;
            for j in 0..i {
                s += lu[i][j].abs() * x[j];
            }
            x[i] = s;
            l_inf = l_inf.max(s);
        }
        for j in (0..N).rev() {
            let mut s = 1.0;
            for i in j + 1..N {
                s += lu[i][j].abs() * y[i];
            }
            y[j] = s;
            l_one = l_one.max(s);
        }
        (u_inf * u_one * l_inf * l_one).sqrt()
    }
}

/// `j` with its columns `first..N` moved before `0..first`.
fn passive_first<const N: usize>(j: &[[f64; N]; N], first: usize) -> [[f64; N]; N] {
    core::array::from_fn(|r| core::array::from_fn(|c| j[r][(c + first) % N]))
}

/// The Newton direction `delta` with `J delta = -r` by LU with partial pivoting; `None` when
/// `J` is singular or the direction is not finite.
///
/// `platform` is the number of platform columns, which come first in the loop closure. They
/// are eliminated last: each passive column then has entries in its own chain's rows only, so
/// the pivots stay in that chain and the elimination (skipping zeros) costs three small blocks
/// and an `M x M` system instead of a dense `N x N` one. The solution is the interpreter's up
/// to rounding.
#[must_use]
#[inline]
pub fn newton_direction<const N: usize>(
    r: &[f64; N],
    j: &[[f64; N]; N],
    platform: usize,
) -> Option<[f64; N]> {
    let first = platform.min(N);
    let permuted = SmallLu::new(passive_first(j, first))?.solve(&r.map(|v| -v));
    let delta: [f64; N] = core::array::from_fn(|c| permuted[(c + N - first) % N]);
    delta.iter().all(|v| v.is_finite()).then_some(delta)
}

/// The interpreter's singularity decision (`condition > SINGULAR_CONDITION`) for the DGM's
/// Jacobian: cheap when `|J|_F` times [`SmallLu::inverse_norm_bound`], an upper bound of the
/// condition number, is at most half the threshold; otherwise `condition(j)` (the exact SVD,
/// given by the caller on its static size) decides. `platform` as in [`newton_direction`] (the
/// condition number does not depend on the column order).
///
/// # Errors
/// The condition number when it exceeds the threshold.
pub fn check_condition_fixed<const N: usize>(
    j: &[[f64; N]; N],
    platform: usize,
    condition: impl Fn(&[[f64; N]; N]) -> f64,
) -> Result<(), f64> {
    let norm = j.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
    let bound = SmallLu::new(passive_first(j, platform.min(N)))
        .map_or(f64::INFINITY, |lu| norm * lu.inverse_norm_bound());
    if bound <= 0.5 * SINGULAR_CONDITION {
        return Ok(());
    }
    let c = condition(j);
    if c > SINGULAR_CONDITION {
        Err(c)
    } else {
        Ok(())
    }
}

/// Newton on `r(s) = 0` from `start`: `closure(s)` gives the residual and its Jacobian,
/// `retract(s, delta)` the state moved by `delta`; `platform` the number of platform columns
/// (see [`newton_direction`]) and `condition(J)` the exact condition number (the
/// interpreter's SVD) for the final check. Stops when `|r| <` [`DGM_TOLERANCE`] or after
/// `max_iterations` steps; `observe` sees the residual norm before each step and at the end
/// (the interpreter's `DgmSolution::residuals`).
///
/// # Errors
/// [`KinematicsError::NoConvergence`] with the interpreter's reasons (no step decreases the
/// residual, it stalls, or the limit is reached); [`KinematicsError::Singular`] when the
/// Jacobian at the solution has a condition number above the singularity threshold.
pub fn solve_fixed<S, const N: usize>(
    start: S,
    closure: impl Fn(&S) -> ([f64; N], [[f64; N]; N]),
    retract: impl Fn(&S, &[f64; N]) -> S,
    (platform, condition): (usize, impl Fn(&[[f64; N]; N]) -> f64),
    max_iterations: usize,
    mut observe: impl FnMut(f64),
) -> Result<FixedSolution<S>, KinematicsError> {
    let mut state = start;
    let (mut r, mut j) = closure(&state);
    let mut norm = finite_norm(&r);
    observe(norm);
    // The last SLOW_WINDOW + 1 norms, for the stall rule; norm k of the run at k % len.
    let mut history = [norm; SLOW_WINDOW + 1];
    let mut count = 1;
    let failed = |stalled: bool, iterations: usize, residual: f64| {
        Err(KinematicsError::NoConvergence {
            reason: if stalled { DGM_STALLED } else { DGM_LIMIT },
            iterations,
            residual,
        })
    };
    let mut iterations = max_iterations;
    for iteration in 0..max_iterations {
        if norm < DGM_TOLERANCE {
            iterations = iteration;
            break;
        }
        let Some((next, next_r, next_j)) =
            descend(&state, (&r, &j, platform), norm, &closure, &retract)
        else {
            return failed(true, iteration, norm);
        };
        (state, r, j) = (next, next_r, next_j);
        norm = finite_norm(&r);
        observe(norm);
        history[count % (SLOW_WINDOW + 1)] = norm;
        count += 1;
        if norm >= DGM_TOLERANCE
            && count > SLOW_WINDOW
            && norm > 0.5 * history[(count - 1 - SLOW_WINDOW) % (SLOW_WINDOW + 1)]
        {
            return failed(true, iteration + 1, norm);
        }
    }
    if norm >= DGM_TOLERANCE {
        return failed(false, max_iterations, norm);
    }
    check_condition_fixed(&j, platform, condition)
        .map_err(|condition| KinematicsError::Singular { condition })?;
    Ok(FixedSolution {
        state,
        iterations,
        residual: norm,
    })
}

/// One step that decreases `|r|`: the Newton step, halved up to 12 times.
#[allow(
    clippy::type_complexity,
    reason = "the state with its residual and Jacobian"
)]
fn descend<S, const N: usize>(
    state: &S,
    (r, j, platform): (&[f64; N], &[[f64; N]; N], usize),
    norm: f64,
    closure: &impl Fn(&S) -> ([f64; N], [[f64; N]; N]),
    retract: &impl Fn(&S, &[f64; N]) -> S,
) -> Option<(S, [f64; N], [[f64; N]; N])> {
    let delta = newton_direction(r, j, platform)?;
    let mut t = 1.0;
    for _ in 0..12 {
        let trial = retract(state, &delta.map(|d| d * t));
        let (tr, tj) = closure(&trial);
        if finite_norm(&tr) < norm {
            return Some((trial, tr, tj));
        }
        t *= 0.5;
    }
    None
}

/// The Euclidean norm of `r` without overflow ([`residual_norm`]: `f64::MAX` when it is not
/// finite).
fn finite_norm<const N: usize>(r: &[f64; N]) -> f64 {
    residual_norm(r)
}

/// The reduced equations at one platform orientation, as generated code evaluates them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReducedEquations<const M: usize, P, B> {
    /// `f = q_IGM(R) - q` (m).
    pub residual: [f64; M],
    /// The Newton step `w = -J_e^b f` (rad, in F_b).
    pub step: [f64; M],
    /// What only the solution needs, called once, there, so the iterates before it do not
    /// pay for it (generated code: the rest of the same straight-line body): the square of an
    /// upper bound of the loop-closure Jacobian's condition number at the configuration
    /// (infinite or NaN when singular; squared, so that it needs no square root), and the
    /// linearisation to keep in the solution's state ([`crate::ReducedStart`]).
    pub at_solution: B,
    /// What the caller needs again at the solution (generated code: the IGM's square roots).
    pub at: P,
}

/// Newton on the reduced equations from `start`: `equations(s)` evaluates them (`None` when a
/// chain is out of reach), `retract(s, w)` moves the state by a step, and `first`, when
/// known, is the residual and the step at `start` (from the previous solution's
/// [`crate::ReducedStart`]), so that the equations are evaluated at the iterates only.
/// Returns the solution with the payload and the linearisation of its last evaluation, or
/// `None` when the caller must run the loop-closure DGM instead (see the module
/// documentation); it never returns a non-finite solution.
pub fn solve_reduced<S, P, L, B: FnOnce() -> (f64, L), const M: usize>(
    start: S,
    first: Option<([f64; M], [f64; M])>,
    equations: impl Fn(&S) -> Option<ReducedEquations<M, P, B>>,
    retract: impl Fn(&S, &[f64; M]) -> S,
    max_iterations: usize,
) -> Option<(FixedSolution<S>, P, L)> {
    // Squared norms: the tests need no square root (the residual halves when its square falls
    // to a quarter); the solution's residual is the norm of its last evaluation, which is
    // always one of `equations` (a start that meets the tolerance is evaluated).
    let tolerance_squared = DGM_TOLERANCE * DGM_TOLERANCE;
    let mut state = start;
    let (mut residual, mut step, mut last) =
        match first.filter(|(f, _)| squared_norm(f) >= tolerance_squared) {
            Some((f, w)) => (f, w, None),
            None => {
                let e = equations(&state)?;
                (e.residual, e.step, Some(e))
            }
        };
    let mut squared = squared_norm(&residual);
    let mut iterations = 0;
    while squared >= tolerance_squared {
        if iterations == max_iterations {
            return None;
        }
        let next = retract(&state, &step);
        let next_e = equations(&next)?;
        let next_squared = squared_norm(&next_e.residual);
        // A non-finite residual is `f64::MAX` here (`squared_norm`), never NaN.
        if next_squared >= 0.25 * squared {
            return None;
        }
        (state, residual, step, squared) = (next, next_e.residual, next_e.step, next_squared);
        last = Some(next_e);
        iterations += 1;
    }
    let e = last?;
    let (bound_squared, linearisation) = (e.at_solution)();
    (bound_squared <= 0.25 * SINGULAR_CONDITION * SINGULAR_CONDITION).then_some((
        FixedSolution {
            state,
            iterations,
            residual: residual_norm(&residual),
        },
        e.at,
        linearisation,
    ))
}

/// The squared Euclidean norm of `r`, `f64::MAX` when it is not finite (then it never counts
/// as a decrease). A square that underflows to zero is of a residual far below the tolerance.
fn squared_norm<const N: usize>(r: &[f64; N]) -> f64 {
    let squares: f64 = r.iter().map(|v| v * v).sum();
    if squares.is_finite() {
        squares
    } else {
        f64::MAX
    }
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
    core::array::from_fn(|i| {
        core::array::from_fn(|j| c[i][0] * r[0][j] + c[i][1] * r[1][j] + c[i][2] * r[2][j])
    })
}

/// The DGM's update of the platform orientation, `R <- exp(S(w)) R` (`w` in F_b, rad; `R` by
/// rows): on the rotation itself, so Euler-angle gimbal lock does not stall the iteration.
#[must_use]
#[inline]
pub fn retract_rotation(rotation: &[[f64; 3]; 3], w: [f64; 3]) -> [[f64; 3]; 3] {
    let r =
        nalgebra::Rotation3::new(nalgebra::Vector3::from(w)).into_inner() * crate::matrix(rotation);
    crate::rows(&r)
}

/// The turn `phi` of a rotation about z given by rows, `R = Rz(phi)`: `atan2(R[1][0],
/// R[0][0])` in `(-pi, pi]` (a rotating planar platform's third coordinate).
#[must_use]
#[inline]
pub fn planar_angle(r: &[[f64; 3]; 3]) -> f64 {
    atan2(r[1][0], r[0][0])
}

/// The XYZ Euler angles of a rotation given by rows, `R = Rx(alpha) Ry(beta) Rz(gamma)` with
/// `beta = asin(R[0][2])` in `[-pi/2, pi/2]`, `alpha = atan2(-R[1][2], R[2][2])`,
/// `gamma = atan2(-R[0][1], R[0][0])`.
#[must_use]
#[inline]
pub fn euler_coordinates(r: &[[f64; 3]; 3]) -> [f64; 3] {
    // `libm` in every build, as generated code's `atan2` (`crate::atan2`).
    let beta = libm::asin(r[0][2].clamp(-1.0, 1.0));
    [atan2(-r[1][2], r[2][2]), beta, atan2(-r[0][1], r[0][0])]
}
