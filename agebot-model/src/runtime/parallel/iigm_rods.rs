//! The actuated accelerations of P U S chains from their rods (paper eq. 25 without the chain
//! Jacobian's derivative), for generated code's controller tick.
//!
//! A P U S chain with the closed-form IGM of eq. 11 keeps its rod `n_i = D_i - C_i` (F_i0) at
//! the fixed length `l`, and its slider carries `C_i` along `z_i0`: `Ċ_i = q̇_i z_i0`. So
//! `n_i . (Ḋ_i - q̇_i z_i0) = 0` gives the velocity, and differentiating once more (`ṅ_i =
//! Ḋ_i - q̇_i z_i0`)
//!
//! `q̈_i = (n_i . D̈_i + |Ḋ_i - q̇_i z_i0|²) / n_iz`,
//!
//! with `Ḋ_i`, `D̈_i` the attachment point's velocity and acceleration (eq. 23) in F_i0. The
//! chain route ([`super::compute_accelerations`]: `Θdd_i = J_i^-1 (Ẍ_i - Jd_i Θd_i)`) gives
//! the same actuated rows, and the passive ones besides, for several times the operations;
//! the interpreter keeps it (its inverse dynamics needs the passive rows), so the agreement
//! of generated and interpreted code checks one against the other.

use super::igm_closed::chain_rod;
use super::{ParallelData, platform_twist, platform_twist_dot};
use crate::math::Real;
use crate::model::{ChainIgm, JointKind, ParallelModel};

/// True when every chain of `model` is a P U S chain with the closed-form IGM of eq. 11 whose
/// only actuated joint is its first, prismatic one: the parts [`rod_accelerations`] applies to.
#[must_use]
pub fn has_rod_chains(model: &ParallelModel) -> bool {
    model.chains.iter().all(|c| {
        matches!(c.igm, ChainIgm::PrismaticDistance { .. })
            && c.actuated == 1
            && c.serial.joints[0].kind == JointKind::Prismatic
    })
}

/// The actuated accelerations `qdd` (m/s², one per chain) at the configuration in `data`
/// (the platform pose and the chains' targets of the IGM), from the square roots of the
/// chains' radicands (eq. 11), the actuated velocities `qd` (eq. 24) and the platform's
/// `x`, `xd`, `xdd`: `q̈_i = (n_i . D̈_i + |Ḋ_i - q̇_i z_i0|²) / n_iz` (module documentation).
///
/// Preconditions: [`has_rod_chains`]; other chains give zero rows.
#[must_use]
pub fn rod_accelerations<T: Real>(
    model: &ParallelModel,
    data: &ParallelData<T>,
    roots: &[T],
    qd: &[T],
    motion: [&[T]; 3],
) -> Vec<T> {
    let [x, xd, xdd] = motion;
    let (v, omega) = platform_twist(&model.motion, x, xd);
    let (a, omega_dot) = platform_twist_dot(&model.motion, x, xd, xdd);
    model
        .chains
        .iter()
        .enumerate()
        .map(|(i, chain)| {
            let Some(rod) = chain_rod(chain, &data.targets[i], roots[i]) else {
                return T::zero();
            };
            let to_chain = chain.base.rot.transpose().map(T::from_f64);
            let r = data.attach[i];
            let velocity = to_chain * (v + omega.cross(&r));
            let acceleration = to_chain * (a + omega_dot.cross(&r) + omega.cross(&omega.cross(&r)));
            let mut relative = velocity;
            relative.z -= qd[i];
            (rod.dot(&acceleration) + relative.dot(&relative)) / rod.z
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Robot;
    use crate::runtime::parallel::{
        compute_accelerations, compute_configuration, prismatic_distance_radicand,
    };

    /// On the AGEBOT wrist and the hexaglide (a spatial platform: linear terms too), the rods
    /// give the chain route's actuated accelerations, over poses and motions across the
    /// workspace.
    #[test]
    fn rods_give_the_chain_routes_accelerations() {
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/");
        for (file, part) in [("agebot.yaml", "wrist"), ("hexaglide.yaml", "platform")] {
            let robot = Robot::from_path(format!("{root}{file}")).expect("valid");
            let model = robot.parallel_part(part).expect("the part");
            assert!(has_rod_chains(model), "{file}");
            let m = model.dim();
            let mut data = ParallelData::<f64>::new(model);
            let mut checked = 0;
            for k in 0..200 {
                let t = f64::from(k);
                let wave = |j: usize, s: f64| (0.37 * t + 1.3 * j as f64 + s).sin();
                let x: Vec<f64> = (0..m)
                    .map(|j| model.home[j] + 0.05 * wave(j, 0.0))
                    .collect();
                let xd: Vec<f64> = (0..m).map(|j| 0.8 * wave(j, 0.5)).collect();
                let xdd: Vec<f64> = (0..m).map(|j| 3.0 * wave(j, 1.1)).collect();
                if compute_configuration(model, &mut data, &x).is_err() {
                    continue;
                }
                let expected = compute_accelerations(model, &mut data, &x, &xd, &xdd).clone();
                let qd: Vec<f64> = data.qd().iter().copied().collect();
                let roots: Vec<f64> = model
                    .chains
                    .iter()
                    .zip(&data.targets)
                    .map(|(chain, target)| {
                        prismatic_distance_radicand(&chain.serial, target)
                            .max(0.0)
                            .sqrt()
                    })
                    .collect();
                let rods = rod_accelerations(model, &data, &roots, &qd, [&x, &xd, &xdd]);
                for (got, want) in rods.iter().zip(expected.iter()) {
                    assert!(
                        (got - want).abs() <= 1e-10 * (1.0 + want.abs()),
                        "{file} at {x:?}: {got} vs {want}"
                    );
                }
                checked += 1;
            }
            assert!(checked > 150, "{file}: {checked} configurations");
        }
    }
}
