//! Oracles for the whole robot's dynamics that share none of its motion propagation: the
//! finite-difference inverse dynamics it replaced (poses from the whole IGM differenced in time
//! and over the configuration), and the bodies' kinetic energy from differenced poses.

#![allow(dead_code, reason = "each test binary uses part of this module")]

use agebot_model::math::Frame;
use agebot_model::model::{Body, PartId, Robot, Site};
use agebot_model::runtime::parallel::wrap_angle;
use agebot_model::runtime::whole::{Configuration, WholeError, Workspace, igm};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

/// The time step of the central differences along the motion, s (as the replaced algorithm).
pub const TIME_STEP: f64 = 1e-3;

/// A robot file of the repository.
pub fn robot(file: &str) -> Robot {
    Robot::from_path(format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// A differenced angle that jumps by a turn crossed the wrap.
fn wrap_small(d: f64) -> f64 {
    if d.abs() > std::f64::consts::PI {
        wrap_angle(d)
    } else {
        d
    }
}

/// Every moving body of the whole robot with its link frame in the world, at the last
/// placement: serial links and the payloads that stay, chain links, platforms.
pub fn bodies(robot: &Robot, ws: &Workspace) -> Vec<(Body, Frame<f64>)> {
    let mut out = Vec::new();
    for &id in &robot.composition.order {
        match id {
            PartId::Serial(i) => {
                let model = &robot.serial[i];
                for (k, link) in model.links.iter().enumerate() {
                    out.push((link.clone(), ws.serial_frame(i, k + 1)));
                }
                if !robot.payload_replaced(id) {
                    out.push((model.payload.clone(), ws.serial_frame(i, model.nq())));
                }
            }
            PartId::Parallel(i) => {
                let model = &robot.parallel[i];
                for (c, chain) in model.chains.iter().enumerate() {
                    for (k, link) in chain.serial.links.iter().enumerate() {
                        out.push((link.clone(), ws.chain_frame(i, c, k + 1)));
                    }
                }
                out.push((model.platform.clone(), ws.site_frame(id, Site::Platform)));
            }
        }
    }
    out.retain(|(b, _)| b.mass > 0.0 || b.inertia.norm() > 0.0);
    out
}

fn vee_skew(m: &Matrix3<f64>) -> Vector3<f64> {
    let s = (m - m.transpose()) * 0.5;
    Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
}

/// A body with its centre of gravity and rotation in the world.
pub type BodyPose = (Body, Vector3<f64>, Matrix3<f64>);

/// The bodies' centres of gravity and rotations at a configuration.
pub fn body_poses(
    robot: &Robot,
    ws: &mut Workspace,
    c: &Configuration,
) -> Result<Vec<BodyPose>, WholeError> {
    ws.place(robot, c)?;
    Ok(bodies(robot, ws)
        .into_iter()
        .map(|(b, f)| {
            let cg = f.transform_point(&b.cg);
            (b, cg, f.rot)
        })
        .collect())
}

/// The configuration's coordinates in composition order.
pub fn coordinates(robot: &Robot, c: &Configuration) -> Vec<(PartId, usize)> {
    robot
        .composition
        .order
        .iter()
        .flat_map(|&p| (0..c.part(p).len()).map(move |k| (p, k)))
        .collect()
}

/// `c + s v` with `v` in the order of [`coordinates`].
pub fn moved(robot: &Robot, c: &Configuration, v: &[f64], s: f64) -> Configuration {
    let mut out = c.clone();
    for (&(p, k), x) in coordinates(robot, c).iter().zip(v) {
        out.part_mut(p)[k] += s * x;
    }
    out
}

/// The replaced algorithm: the whole robot's inverse dynamics at time `t` of the task motion
/// `x_at`, with the bodies' accelerations by central differences in time (poses from the whole
/// IGM at `t - h`, `t`, `t + h`) and their Jacobians by central differences over the
/// configuration. Returns the actuator forces, the actuator velocities and the configuration.
pub fn fd_inverse_dynamics(
    robot: &Robot,
    ws: &mut Workspace,
    x_at: &dyn Fn(f64) -> Vec<f64>,
    t: f64,
    seed: Option<&Configuration>,
) -> Result<(Vec<f64>, Vec<f64>, Configuration), WholeError> {
    let h = TIME_STEP;
    let c0 = igm(robot, ws, &x_at(t), seed)?;
    let cm = igm(robot, ws, &x_at(t - h), Some(&c0))?;
    let qm = ws.actuators(robot);
    let cp = igm(robot, ws, &x_at(t + h), Some(&c0))?;
    let qp = ws.actuators(robot);
    let minus = body_poses(robot, ws, &cm)?;
    let plus = body_poses(robot, ws, &cp)?;
    let here = body_poses(robot, ws, &c0)?;
    let coords = coordinates(robot, &c0);
    let n = coords.len();
    let nb = here.len();
    let mut jc = vec![DMatrix::<f64>::zeros(3, n); nb];
    let mut jw = vec![DMatrix::<f64>::zeros(3, n); nb];
    let mut dq = DMatrix::<f64>::zeros(n, n);
    for (col, &(part, k)) in coords.iter().enumerate() {
        let step = 1e-6 * (1.0 + c0.part(part)[k].abs());
        let shifted = |d: f64| {
            let mut c = c0.clone();
            c.part_mut(part)[k] += d;
            c
        };
        let bp = body_poses(robot, ws, &shifted(step))?;
        let ap = ws.actuators(robot);
        let bm = body_poses(robot, ws, &shifted(-step))?;
        let am = ws.actuators(robot);
        for r in 0..n {
            dq[(r, col)] = wrap_small(ap[r] - am[r]) / (2.0 * step);
        }
        for b in 0..nb {
            let v = (bp[b].1 - bm[b].1) / (2.0 * step);
            let w = vee_skew(&((bp[b].2 - bm[b].2) / (2.0 * step) * here[b].2.transpose()));
            jc[b].set_column(col, &v);
            jw[b].set_column(col, &w);
        }
    }
    ws.place(robot, &c0)?;
    let du_dq = dq.try_inverse().expect("a regular actuator map");
    let g = ws.gravity();
    let mut tau = DVector::<f64>::zeros(n);
    for b in 0..nb {
        let (body, c, r) = &here[b];
        let a = (plus[b].1 - c * 2.0 + minus[b].1) / (h * h);
        let w = vee_skew(&((plus[b].2 - minus[b].2) / (2.0 * h) * r.transpose()));
        let w_dot = vee_skew(&((plus[b].2 - r * 2.0 + minus[b].2) / (h * h) * r.transpose()));
        let inertia = r * body.inertia * r.transpose();
        let force = (a - g) * body.mass;
        let moment = inertia * w_dot + w.cross(&(inertia * w));
        tau += (&jc[b] * &du_dq).transpose() * force + (&jw[b] * &du_dq).transpose() * moment;
    }
    let qd: Vec<f64> = qp
        .iter()
        .zip(&qm)
        .map(|(p, m)| wrap_small(p - m) / (2.0 * h))
        .collect();
    Ok((tau.iter().copied().collect(), qd, c0))
}

/// The bodies' kinetic energy at `c` moving with the configuration rates `ud`, from central
/// differences of their poses at `c ± h ud` (placements only, no dynamics code); and the
/// actuator velocities from the same differences.
pub fn fd_kinetic_energy(
    robot: &Robot,
    ws: &mut Workspace,
    c: &Configuration,
    ud: &[f64],
) -> (f64, Vec<f64>) {
    let h = 1e-6;
    let plus = body_poses(robot, ws, &moved(robot, c, ud, h)).unwrap();
    let qp = ws.actuators(robot);
    let minus = body_poses(robot, ws, &moved(robot, c, ud, -h)).unwrap();
    let qm = ws.actuators(robot);
    let here = body_poses(robot, ws, c).unwrap();
    let mut t = 0.0;
    for ((p, m), (body, _, r)) in plus.iter().zip(&minus).zip(&here) {
        let v = (p.1 - m.1) / (2.0 * h);
        let w = vee_skew(&((p.2 - m.2) / (2.0 * h) * r.transpose()));
        let inertia = r * body.inertia * r.transpose();
        t += 0.5 * (body.mass * v.norm_squared() + w.dot(&(inertia * w)));
    }
    let qd = qp
        .iter()
        .zip(&qm)
        .map(|(p, m)| wrap_small(p - m) / (2.0 * h))
        .collect();
    (t, qd)
}

/// A xorshift generator (no dependency), uniform in `[-1, 1)`.
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed | 1)
    }
    /// Uniform in `[-1, 1)`.
    pub fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    /// `n` values uniform in `[-s, s)`.
    pub fn units(&mut self, n: usize, s: f64) -> Vec<f64> {
        (0..n).map(|_| s * self.unit()).collect()
    }
}

/// The largest `|a - b|` over the largest `|b|` (at least `floor`).
pub fn relative_error(a: &[f64], b: &[f64], floor: f64) -> f64 {
    let scale = b.iter().fold(floor, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}
