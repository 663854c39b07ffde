//! The result types of the generated functions: fixed-size, `Copy`, no heap.

/// The results of one controller tick of a serial part: what a controller needs per cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SerialTick<const N: usize> {
    /// The flange pose `t_0_n`, rows of the 4x4 homogeneous matrix.
    pub pose: [[f64; 4]; 4],
    /// The geometric Jacobian, 6 rows of N.
    pub jacobian: [[f64; N]; 6],
    /// Its time derivative.
    pub jacobian_dot: [[f64; N]; 6],
    /// Gravity compensation.
    pub gravity: [f64; N],
}

/// The IGM of a parallel part in generated code: `M` actuated coordinates, `K` chains of `C`
/// joints (C = the closure rows: 3 spherical, 2 planar).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParallelIgm<const M: usize, const K: usize, const C: usize> {
    /// The actuated coordinates q, chain by chain (the wrist `[l11, l21, l31]`, m).
    pub q: [f64; M],
    /// Every chain's joint coordinates, actuated first, angles in `(-pi, pi]`: the passive
    /// ones of chain i are `chain_q[i][ACTUATED[i]..]` (the wrist `[l_i1, theta_i1, theta_i2]`).
    pub chain_q: [[f64; C]; K],
}

/// One controller tick of a parallel part: IGM, IIGM and gravity at one pose and motion.
///
/// It holds what a controller needs each cycle. The passive joint coordinates are left out on
/// purpose: the Jacobians need only their sines and cosines, which the closed forms give as
/// ratios, so the tick computes no `atan2` for them (`igm` gives them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParallelTick<const M: usize> {
    /// The actuated coordinates (IGM, eq. 11), revolute angles in `(-pi, pi]`.
    pub q: [f64; M],
    /// Actuated velocities (eq. 24).
    pub qd: [f64; M],
    /// Actuated accelerations (eq. 25).
    pub qdd: [f64; M],
    /// `(J_e^b)^-1` (eq. 26), rows of the actuated joints.
    pub jacobian_inverse: [[f64; M]; M],
    /// Gravity compensation of the actuators (eqs. 27–34), N or N m.
    pub gravity: [f64; M],
}

/// The unknowns of the generated DGM: the platform pose `t_b_e` and every chain's joint
/// coordinates (the actuated ones are overwritten by `q`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DgmState<const K: usize, const C: usize> {
    /// `R_e^b`, rows (identity for a planar platform).
    pub rotation: [[f64; 3]; 3],
    /// `O_e` in F_b, m (the fixed centre of a spherical platform).
    pub position: [f64; 3],
    /// Every chain's joint coordinates, actuated first.
    pub chain_q: [[f64; C]; K],
    /// The reduced equations linearised at `rotation`, when the reduced DGM
    /// (`dgm_from_reduced`) produced this state: the next `dgm_from` from it then takes its
    /// first Newton step without evaluating them again. `None` from `dgm_start` and the
    /// loop-closure solve; always safe to set to `None`, and to be set so when `rotation` is
    /// changed by hand. (A stale one only misdirects the first step: the solve then declines to
    /// the loop closure or converges anyway, and what it returns is always checked by an
    /// evaluation at the returned state.)
    pub reduced: Option<ReducedStart<K>>,
}

/// The reduced DGM's equations `f(R) = q_IGM(R) - q` linearised at a solution `R`, for
/// `M = K` actuated sliders: what the next solve from `R` needs for its first step, whatever
/// its new `q`.
///
/// The Newton step (eq. 26) is linear in the residual, `w = -J_e^b f = N f`, and `q_IGM(R)`
/// does not depend on `q`: so at the previous tick's solution both are known, and a tick's
/// solve evaluates the equations only at its iterates (two instead of three from a pose
/// 1 mrad away).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReducedStart<const M: usize> {
    /// `q_IGM(R)`: the actuated coordinates of the IGM at the orientation (m).
    pub q: [f64; M],
    /// `N = -J_e^b` by rows (rad/m): the step is `N (q_IGM(R) - q)`.
    pub step: [[f64; M]; M],
}

impl<const M: usize> ReducedStart<M> {
    /// The residual `q_IGM(R) - q` and the Newton step `N (q_IGM(R) - q)` for actuated
    /// coordinates `q`.
    #[must_use]
    #[inline]
    pub fn equations_at(&self, q: &[f64; M]) -> ([f64; M], [f64; M]) {
        let residual: [f64; M] = core::array::from_fn(|i| self.q[i] - q[i]);
        let step =
            core::array::from_fn(|i| self.step[i].iter().zip(&residual).map(|(n, f)| n * f).sum());
        (residual, step)
    }
}

/// A DGM solution of generated code: one assembly mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParallelDgm<const M: usize, const K: usize, const C: usize> {
    /// The platform coordinates (spherical: XYZ Euler angles with `beta` in `[-pi/2, pi/2]`).
    pub x: [f64; M],
    /// Every chain's joint coordinates, actuated first, revolute angles in `(-pi, pi]`.
    pub chain_q: [[f64; C]; K],
    /// The converged state: pass it to the next tick's `dgm_from` (passive angles not wrapped).
    pub state: DgmState<K, C>,
    /// Newton steps taken.
    pub iterations: usize,
    /// The loop-closure residual at the solution, m.
    pub residual: f64,
}

/// Every assembly mode of a parallel part for one set of actuated coordinates, from a closed
/// form (the Delta's three spheres: at most two), without a heap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AssemblyModes<const M: usize, const K: usize, const C: usize, const N: usize> {
    /// The modes; only the first `count` are solutions (the rest repeat the first, or are
    /// zeros when there is none).
    pub modes: [ParallelDgm<M, K, C>; N],
    /// How many modes there are (0 when the chains cannot be assembled).
    pub count: usize,
}

impl<const M: usize, const K: usize, const C: usize, const N: usize> AssemblyModes<M, K, C, N> {
    /// The solutions, sorted as the interpreter's (lexicographically by `x`).
    #[must_use]
    pub fn as_slice(&self) -> &[ParallelDgm<M, K, C>] {
        &self.modes[..self.count.min(N)]
    }
}
