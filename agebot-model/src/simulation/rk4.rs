//! The classical fourth-order Runge–Kutta step (Hairer, Nørsett & Wanner, *Solving Ordinary
//! Differential Equations I*, §II.1, the method of Table 1.2 left).
//!
//! Why RK4 and not a symplectic scheme: a controlled robot is not a Hamiltonian system (the
//! controller injects and removes energy), so a symplectic integrator's long-time energy
//! behaviour buys nothing there, while RK4's local error `O(h^5)` gives the tracking error to
//! the accuracy the closed-form oracle checks. For free motion RK4's energy drift is `O(h^4)`
//! per unit time, which at the default step is far below what the energy test asks.

/// The right-hand side `f(t, y)` of an ODE `y' = f(t, y)`, or why it has none at `(t, y)`.
pub type Rhs<'a, E> = &'a mut dyn FnMut(f64, &[f64]) -> Result<Vec<f64>, E>;

/// One step of size `h` from `(t, y)` of `y' = f(t, y)`:
/// `k1 = f(t, y)`, `k2 = f(t + h/2, y + h/2 k1)`, `k3 = f(t + h/2, y + h/2 k2)`,
/// `k4 = f(t + h, y + h k3)`, `y + h/6 (k1 + 2 k2 + 2 k3 + k4)`.
///
/// # Errors
/// The first error of `f`.
pub fn rk4_step<E>(t: f64, h: f64, y: &[f64], f: Rhs<'_, E>) -> Result<Vec<f64>, E> {
    let along =
        |k: &[f64], c: f64| -> Vec<f64> { y.iter().zip(k).map(|(y, k)| y + c * k).collect() };
    let k1 = f(t, y)?;
    let k2 = f(t + 0.5 * h, &along(&k1, 0.5 * h))?;
    let k3 = f(t + 0.5 * h, &along(&k2, 0.5 * h))?;
    let k4 = f(t + h, &along(&k3, h))?;
    Ok((0..y.len())
        .map(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::rk4_step;

    /// On `y' = y` one step is the Taylor polynomial of `e^h` of degree 4, exactly.
    #[test]
    fn one_step_on_the_exponential_is_its_taylor_polynomial_of_degree_4() {
        let h = 0.1;
        let y = rk4_step::<()>(0.0, h, &[1.0], &mut |_, y| Ok(vec![y[0]])).unwrap();
        let taylor = 1.0 + h + h * h / 2.0 + h.powi(3) / 6.0 + h.powi(4) / 24.0;
        assert!((y[0] - taylor).abs() < 1e-16, "{} vs {taylor}", y[0]);
    }

    /// On `y' = t^3` (a quadrature) RK4 is Simpson's rule, exact for a cubic.
    #[test]
    fn a_cubic_quadrature_is_exact() {
        let y = rk4_step::<()>(1.0, 0.5, &[0.0], &mut |t, _| Ok(vec![t.powi(3)])).unwrap();
        let exact = (1.5_f64.powi(4) - 1.0) / 4.0;
        assert!((y[0] - exact).abs() < 1e-15);
    }
}
