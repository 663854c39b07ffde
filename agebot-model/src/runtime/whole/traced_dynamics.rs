//! The whole robot's exact dynamics over its configuration, generic over the scalar and
//! straight-line, so that the code generator traces the algorithm the interpreter runs
//! (`#[robot(part = "all")]`): the construction of [`super::actuator_dynamics`] with the
//! bodies' motion of [`super::motion`], written once more over [`Real`] because that module
//! works on a placed `f64` workspace.
//!
//! Three quantities over the configuration u (serial joints, platform coordinates; parts in
//! [`crate::model::Composition::order`]), from which the actuator-space dynamics follow by the
//! actuator map `A = dq/du` (module documentation of [`super::actuator_dynamics`]):
//! - [`actuator_map`]: `A` (n x n);
//! - [`configuration_mass_matrix`]: `M_u = sum_b J_b^T diag(m_b 1, I_b) J_b`;
//! - [`configuration_forces`]: `f_u = sum_b J_b^T L_b` at `(ud, udd)`, with the actuator
//!   accelerations `qdd = A udd + c(ud)` of the same motion;
//!
//! so that `tau = A^-T f_u`, `M_a = A^-T M_u A^-1` and `h_a = A^-T f_u(ud, -A^-1 c)`. Column j
//! of every body's Jacobian `J_b` is the body's velocity for `ud = e_j` (a motion pass with
//! constant unit rates, which the tracer folds).
//!
//! No checks: `c` must be a valid configuration (as [`super::hybrid_gravity`]), away from
//! actuator and platform singularities.

use super::statics::{Coordinates, PartData, PartModels, index, lift, place};
use crate::math::{Frame, Real};
use crate::model::{Body, JointKind, PartId, Robot, SerialModel, Site};
use crate::runtime::parallel::{compute_accelerations, platform_twist, platform_twist_dot};
use nalgebra::{Matrix3, Vector3};

/// A frame's motion (origin velocity and acceleration, angular velocity and acceleration), in
/// the world: [`super::motion::FrameMotion`] over [`Real`].
#[derive(Clone, Copy, Debug)]
struct Motion<T: Real> {
    v: Vector3<T>,
    w: Vector3<T>,
    a: Vector3<T>,
    w_dot: Vector3<T>,
}

impl<T: Real> Motion<T> {
    fn rest() -> Self {
        Self {
            v: Vector3::zeros(),
            w: Vector3::zeros(),
            a: Vector3::zeros(),
            w_dot: Vector3::zeros(),
        }
    }

    /// A point rigid with this frame at `r`: `v + w x r`, `a + w_dot x r + w x (w x r)`.
    fn shifted(&self, r: &Vector3<T>) -> Self {
        Self {
            v: self.v + self.w.cross(r),
            w: self.w,
            a: self.a + self.w_dot.cross(r) + self.w.cross(&self.w.cross(r)),
            w_dot: self.w_dot,
        }
    }

    /// A frame moving relative to this one (origin at `r`), with the Coriolis term
    /// `2 w x v_rel` and `w x w_rel`.
    fn carrying(&self, r: &Vector3<T>, relative: &Self) -> Self {
        let two = T::from_f64(2.0);
        Self {
            v: self.v + self.w.cross(r) + relative.v,
            w: self.w + relative.w,
            a: self.a
                + self.w_dot.cross(r)
                + self.w.cross(&self.w.cross(r))
                + self.w.cross(&relative.v) * two
                + relative.a,
            w_dot: self.w_dot + self.w.cross(&relative.w) + relative.w_dot,
        }
    }

    fn rotated(&self, rot: &Matrix3<T>) -> Self {
        Self {
            v: rot * self.v,
            w: rot * self.w,
            a: rot * self.a,
            w_dot: rot * self.w_dot,
        }
    }
}

/// The outward recursion of a serial chain's frames (Siciliano et al. eqs. 7.107–7.109 in the
/// world), as [`super::motion::serial_motions`].
fn chain_motions<T: Real>(
    model: &SerialModel,
    frames: &[Frame<T>],
    first: Motion<T>,
    qd: &[T],
    qdd: &[T],
) -> Vec<Motion<T>> {
    let mut out = Vec::with_capacity(model.nq() + 1);
    out.push(first);
    for (k, joint) in model.joints.iter().enumerate() {
        let m = out[k];
        let z = frames[k].z_axis();
        let r = frames[k + 1].pos - frames[k].pos;
        let next = match joint.kind {
            JointKind::Revolute => {
                let w = m.w + z * qd[k];
                let w_dot = m.w_dot + z * qdd[k] + m.w.cross(&z) * qd[k];
                Motion {
                    v: m.v + w.cross(&r),
                    w,
                    a: m.a + w_dot.cross(&r) + w.cross(&w.cross(&r)),
                    w_dot,
                }
            }
            JointKind::Prismatic => m.carrying(
                &r,
                &Motion {
                    v: z * qd[k],
                    w: Vector3::zeros(),
                    a: z * qdd[k],
                    w_dot: Vector3::zeros(),
                },
            ),
        };
        out.push(next);
    }
    out
}

/// A moving body: its mass, world inertia about its centre of gravity, and the motion of its
/// centre of gravity and rotation.
struct Moving<T: Real> {
    mass: f64,
    inertia: Matrix3<T>,
    motion: Motion<T>,
}

/// Bodies without mass or inertia load nothing (as the interpreter leaves them out).
fn keep(body: &Body) -> bool {
    body.mass > 0.0 || body.inertia.norm() > 0.0
}

fn moving<T: Real>(body: &Body, frame: &Frame<T>, motion: &Motion<T>) -> Moving<T> {
    let cg = frame.transform_point(&body.cg.map(T::from_f64));
    let rot = frame.rot;
    Moving {
        mass: body.mass,
        inertia: rot * body.inertia.map(T::from_f64) * rot.transpose(),
        motion: motion.shifted(&(cg - frame.pos)),
    }
}

/// The whole robot placed once, for several motion passes.
struct Placed<T: Real> {
    bases: Vec<Frame<T>>,
    data: Vec<Option<PartData<T>>>,
}

/// One motion pass: every body's motion and the actuator rates for the configuration rates
/// `ud`, `udd` (order of the configuration's coordinates).
struct Pass<T: Real> {
    bodies: Vec<Moving<T>>,
    qd: Vec<T>,
    qdd: Vec<T>,
}

/// The motion of a part's frames, kept for the parts mounted on it.
enum PartMotion<T: Real> {
    Serial(Vec<Motion<T>>),
    Parallel {
        platform: Motion<T>,
        chains: Vec<Vec<Motion<T>>>,
    },
}

fn site_motion<T: Real>(motion: &PartMotion<T>, site: Site) -> Motion<T> {
    match (motion, site) {
        (PartMotion::Serial(frames), Site::SerialFrame(k)) => frames[k],
        (PartMotion::Parallel { platform, .. }, Site::Platform) => *platform,
        (PartMotion::Parallel { chains, .. }, Site::ChainFrame { chain, frame }) => {
            chains[chain][frame]
        }
        // Validation pairs sites with their kind of part.
        _ => Motion::rest(),
    }
}

/// The frame of a site of a placed part, in the world.
fn site_world<T: Real>(
    models: &PartModels,
    part: PartId,
    base: &Frame<T>,
    data: &Option<PartData<T>>,
    site: Site,
) -> Frame<T> {
    base.compose(&super::statics::site_frame(models, part, data, site))
}

/// The motion pass of [`super::motion::whole_motion`] over [`Real`].
fn pass<T: Real>(
    robot: &Robot,
    models: &PartModels,
    placed: &mut Placed<T>,
    c: &Coordinates<T>,
    ud: &[T],
    udd: &[T],
) -> Pass<T> {
    let n_parts = placed.bases.len();
    let mut motions: Vec<Option<PartMotion<T>>> = (0..n_parts).map(|_| None).collect();
    let mut out = Pass {
        bodies: Vec::new(),
        qd: Vec::new(),
        qdd: Vec::new(),
    };
    let mut next = 0;
    for &id in &robot.composition.order {
        let k = index(robot, id);
        let base = placed.bases[k];
        let base_motion = match robot.composition.mount_of(id) {
            Some(m) => {
                let p = index(robot, m.parent);
                let site = site_world(models, m.parent, &placed.bases[p], &placed.data[p], m.site);
                let parent = motions[p]
                    .as_ref()
                    .map_or_else(Motion::rest, |pm| site_motion(pm, m.site));
                parent.shifted(&(base.pos - site.pos))
            }
            None => Motion::rest(),
        };
        match (id, placed.data[k].as_mut()) {
            (PartId::Serial(i), Some(PartData::Serial(d))) => {
                let model = &models.serial[i];
                let n = model.nq();
                let (qd, qdd) = (&ud[next..next + n], &udd[next..next + n]);
                next += n;
                let frames: Vec<Frame<T>> = (0..=n).map(|f| base.compose(d.frame(f))).collect();
                let first = base_motion.shifted(&(frames[0].pos - base.pos));
                let m = chain_motions(model, &frames, first, qd, qdd);
                for (f, link) in model.links.iter().enumerate() {
                    if keep(link) {
                        out.bodies.push(moving(link, &frames[f + 1], &m[f + 1]));
                    }
                }
                if keep(&model.payload) {
                    out.bodies.push(moving(&model.payload, &frames[n], &m[n]));
                }
                out.qd.extend_from_slice(qd);
                out.qdd.extend_from_slice(qdd);
                motions[k] = Some(PartMotion::Serial(m));
            }
            (PartId::Parallel(i), Some(PartData::Parallel(d))) => {
                let model = &models.parallel[i];
                let n = model.dim();
                let (xd, xdd) = (&ud[next..next + n], &udd[next..next + n]);
                next += n;
                let x = &c.parallel[i];
                compute_accelerations(model, d, x, xd, xdd);
                out.qd.extend(d.qd().iter().copied());
                out.qdd.extend(d.qdd().iter().copied());
                let (v, w) = platform_twist(&model.motion, x, xd);
                let (a, w_dot) = platform_twist_dot(&model.motion, x, xd, xdd);
                let relative = Motion { v, w, a, w_dot }.rotated(&base.rot);
                let platform_frame = base.compose(d.platform());
                let platform = base_motion.carrying(&(platform_frame.pos - base.pos), &relative);
                let mut chains = Vec::with_capacity(model.chains.len());
                for (ci, chain) in model.chains.iter().enumerate() {
                    let chain_base = base.compose(&lift(&chain.base));
                    let frames: Vec<Frame<T>> = (0..=chain.nq())
                        .map(|f| chain_base.compose(d.chain(ci).frame(f)))
                        .collect();
                    let first = base_motion.shifted(&(frames[0].pos - base.pos));
                    let m = chain_motions(
                        &chain.serial,
                        &frames,
                        first,
                        d.chain_qd(ci),
                        d.chain_qdd(ci),
                    );
                    for (f, link) in chain.serial.links.iter().enumerate() {
                        if keep(link) {
                            out.bodies.push(moving(link, &frames[f + 1], &m[f + 1]));
                        }
                    }
                    chains.push(m);
                }
                if keep(&model.platform) {
                    out.bodies
                        .push(moving(&model.platform, &platform_frame, &platform));
                }
                motions[k] = Some(PartMotion::Parallel { platform, chains });
            }
            _ => unreachable!("every part was placed"),
        }
    }
    out
}

/// The number of configuration coordinates (serial joints and platform coordinates).
fn dimension(robot: &Robot, models: &PartModels) -> usize {
    robot
        .composition
        .order
        .iter()
        .map(|&id| match id {
            PartId::Serial(i) => models.serial[i].nq(),
            PartId::Parallel(i) => models.parallel[i].dim(),
        })
        .sum()
}

/// The unit passes `ud = e_j`, `udd = 0`: column j of every body's Jacobian and of `A`.
fn unit_passes<T: Real>(
    robot: &Robot,
    models: &PartModels,
    placed: &mut Placed<T>,
    c: &Coordinates<T>,
) -> Vec<Pass<T>> {
    let n = dimension(robot, models);
    let zero = vec![T::zero(); n];
    (0..n)
        .map(|j| {
            let unit: Vec<T> = (0..n)
                .map(|k| if k == j { T::one() } else { T::zero() })
                .collect();
            pass(robot, models, placed, c, &unit, &zero)
        })
        .collect()
}

fn placed<T: Real>(robot: &Robot, models: &PartModels, c: &Coordinates<T>) -> Placed<T> {
    let (bases, data) = place(robot, models, c);
    Placed { bases, data }
}

/// The actuator map `A = dq/du` (n x n, rows the actuators in the order of
/// [`Robot::actuated_names`], columns the configuration's coordinates): identity blocks for
/// serial parts, `(J_e^b)^-1 E(X)` for a parallel part (paper eq. 26 with the Euler rate matrix).
#[must_use]
pub fn actuator_map<T: Real>(
    robot: &Robot,
    models: &PartModels,
    c: &Coordinates<T>,
) -> Vec<Vec<T>> {
    let mut placed = placed(robot, models, c);
    let units = unit_passes(robot, models, &mut placed, c);
    let n = units.len();
    (0..n)
        .map(|r| units.iter().map(|u| u.qd[r]).collect())
        .collect()
}

/// The mass matrix over the configuration, `M_u = sum_b J_b^T diag(m_b 1, I_b) J_b` (n x n,
/// rows and columns in the order of the configuration's coordinates), so that the kinetic
/// energy is `½ ud^T M_u ud`.
#[must_use]
pub fn configuration_mass_matrix<T: Real>(
    robot: &Robot,
    models: &PartModels,
    c: &Coordinates<T>,
) -> Vec<Vec<T>> {
    let mut placed = placed(robot, models, c);
    let units = unit_passes(robot, models, &mut placed, c);
    let n = units.len();
    let mut m = vec![vec![T::zero(); n]; n];
    for (b, body) in units
        .first()
        .map_or(&[][..], |u| &u.bodies[..])
        .iter()
        .enumerate()
    {
        let mass = T::from_f64(body.mass);
        for i in 0..n {
            let (vi, wi) = (units[i].bodies[b].motion.v, units[i].bodies[b].motion.w);
            for j in i..n {
                let (vj, wj) = (units[j].bodies[b].motion.v, units[j].bodies[b].motion.w);
                let entry = vi.dot(&vj) * mass + wi.dot(&(body.inertia * wj));
                m[i][j] += entry;
            }
        }
    }
    // Symmetric by construction: the lower triangle mirrors the upper one.
    (0..n)
        .map(|i| (0..n).map(|j| m[i.min(j)][i.max(j)]).collect())
        .collect()
}

/// The generalized forces over the configuration `f_u = sum_b J_b^T L_b` (n; N or N m per
/// coordinate) of the motion `(ud, udd)`, with `L_b = (m_b (a_b - g), I_b w_dot_b + w_b x I_b
/// w_b)` (gravity `models.gravity`), and the actuator accelerations `qdd` of that motion (the
/// order of [`Robot::actuated_names`]). `tau = A^-T f_u` is the whole robot's inverse dynamics.
#[must_use]
pub fn configuration_forces<T: Real>(
    robot: &Robot,
    models: &PartModels,
    c: &Coordinates<T>,
    ud: &[T],
    udd: &[T],
) -> (Vec<T>, Vec<T>) {
    let mut placed = placed(robot, models, c);
    let units = unit_passes(robot, models, &mut placed, c);
    let actual = pass(robot, models, &mut placed, c, ud, udd);
    let g = models.gravity.map(T::from_f64);
    let loads: Vec<(Vector3<T>, Vector3<T>)> = actual
        .bodies
        .iter()
        .map(|b| {
            let m = &b.motion;
            let force = (m.a - g) * T::from_f64(b.mass);
            let moment = b.inertia * m.w_dot + m.w.cross(&(b.inertia * m.w));
            (force, moment)
        })
        .collect();
    let forces = units
        .iter()
        .map(|u| {
            u.bodies
                .iter()
                .zip(&loads)
                .fold(T::zero(), |acc, (b, (f, n))| {
                    acc + b.motion.v.dot(f) + b.motion.w.dot(n)
                })
        })
        .collect();
    (forces, actual.qdd)
}
