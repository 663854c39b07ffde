//! The Christoffel-symbol Coriolis matrix of a mechanical system from its velocity terms alone,
//! by polarisation: for systems (a parallel part in its actuators, the whole robot) whose mass
//! matrix has no cheap derivative.

use nalgebra::{DMatrix, DVector};

/// The Coriolis matrix `C(q, qd)` with entries `c_ij = sum_k c_ijk qd_k`, the Christoffel
/// symbols of the first kind `c_ijk = ½ (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i)` (Siciliano et
/// al., *Robotics: Modelling, Planning and Control*, eqs. 7.44–7.45), computed from the
/// nonlinear effects `h(v)` (n values at the system's configuration, moving with the velocities
/// `v`, zero acceleration) alone.
///
/// Why this is exact and not a finite difference. The velocity part of the nonlinear effects is
/// the quadratic form `h(v) - h(0) = B(v, v)` with the symmetric bilinear form
/// `B(u, v)_i = sum_jk c_ijk u_j v_k` (eq. 7.43: `c_ijk = c_ikj`), so by polarisation
///
/// `C e_j = B(e_j, qd) = (h(qd + s e_j) - h(qd - s e_j)) / (4 s)`
///
/// for every `s != 0`, to rounding. The scale is `s = max(|qd|, 1)` (1 m/s or 1 rad/s at
/// least): gravity cancels in the difference, and its rounding `eps |g| / s` stays below
/// `eps |g|` however slowly the system moves. `C qd = h(qd) - h(0)` and `Mdot - 2C` is skew
/// (eq. 7.48) hold as for any Lagrangian system; at `qd = 0`, `C = 0` exactly.
///
/// `2 n` evaluations of `h`.
///
/// # Errors
/// The first error of `h`.
pub fn christoffel_coriolis<E>(
    qd: &DVector<f64>,
    mut h: impl FnMut(&DVector<f64>) -> Result<DVector<f64>, E>,
) -> Result<DMatrix<f64>, E> {
    let n = qd.len();
    let mut c = DMatrix::zeros(n, n);
    if qd.iter().all(|v| *v == 0.0) {
        return Ok(c);
    }
    let s = qd.norm().max(1.0);
    for j in 0..n {
        let mut plus = qd.clone();
        plus[j] += s;
        let mut minus = qd.clone();
        minus[j] -= s;
        let column = (h(&plus)? - h(&minus)?) / (4.0 * s);
        c.set_column(j, &column);
    }
    Ok(c)
}
