//! The motion of every frame and rigid body of the whole robot, propagated through the mounts
//! analytically: velocities and accelerations from the configuration's rates, without
//! differences in time or configuration.
//!
//! The whole configuration u is every serial part's joint coordinates and every parallel
//! part's platform coordinates X (parts in [`crate::model::Composition::order`]); its rates
//! `ud`, `udd` are their time derivatives (for a spherical platform the Euler angle rates, not
//! the angular velocity: [`super::super::parallel::platform_twist`] turns them into it). One
//! forward pass down the composition tree, parents first:
//! - a root part's base is at rest; a mounted part's base is rigid with the body of its mount
//!   site, so it moves as that body (`v + w x r`, `a + w_dot x r + w x (w x r)`);
//! - a serial link adds its joint's motion (the outward recursion of Siciliano et al.
//!   eqs. 3.20–3.21 and 7.107–7.109, written in the world frame);
//! - a parallel part's platform moves relative to its base by its twist for `X, Xd, Xdd`
//!   (paper §II-C), carried by the moving base with the Coriolis term `2 w x v_rel`;
//! - a parallel part's chain joints follow from the platform by its IIGM (paper eqs. 23–25, the
//!   chains' `Jd` terms included), and its chain links by the serial recursion from the chain's
//!   base, rigid with the part's base.
//!
//! Every velocity is linear in `ud`, every acceleration affine in `udd` with a bias that is
//! quadratic in `ud`: a pass with `ud = e_j, udd = 0` gives column j of every Jacobian, a pass
//! with `udd = 0` the bias.

use super::{Configuration, Workspace};
use crate::math::Frame;
use crate::model::{Body, JointKind, PartId, Robot, SerialModel, Site};
use crate::runtime::parallel::{compute_accelerations, platform_twist, platform_twist_dot};
use nalgebra::{Matrix3, Vector3};

/// The velocity and acceleration of a frame: of its origin (`v`, `a`, m/s, m/s²) and its
/// rotation (`w`, `w_dot`, rad/s, rad/s²), in the frame the poses are given in.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameMotion {
    /// Velocity of the origin.
    pub v: Vector3<f64>,
    /// Angular velocity.
    pub w: Vector3<f64>,
    /// Acceleration of the origin.
    pub a: Vector3<f64>,
    /// Angular acceleration.
    pub w_dot: Vector3<f64>,
}

impl FrameMotion {
    /// The motion of a point rigid with this frame at `r` from its origin (or of a frame rigid
    /// with it whose origin is there): `v + w x r`, `a + w_dot x r + w x (w x r)`.
    #[must_use]
    pub fn shifted(&self, r: &Vector3<f64>) -> Self {
        Self {
            v: self.v + self.w.cross(r),
            w: self.w,
            a: self.a + self.w_dot.cross(r) + self.w.cross(&self.w.cross(r)),
            w_dot: self.w_dot,
        }
    }

    /// The motion of a frame that moves relative to this one, its origin at `r` from this
    /// origin, with `relative` its velocity and acceleration as seen in this frame (time
    /// derivatives taken in this frame, components in the same axes as `self`): the
    /// composition of motions with the Coriolis term `2 w x v_rel` and `w x w_rel`.
    #[must_use]
    pub fn carrying(&self, r: &Vector3<f64>, relative: &Self) -> Self {
        Self {
            v: self.v + self.w.cross(r) + relative.v,
            w: self.w + relative.w,
            a: self.a
                + self.w_dot.cross(r)
                + self.w.cross(&self.w.cross(r))
                + self.w.cross(&relative.v) * 2.0
                + relative.a,
            w_dot: self.w_dot + self.w.cross(&relative.w) + relative.w_dot,
        }
    }

    /// The same motion with its vectors turned by `rot` (into another frame's axes).
    #[must_use]
    pub fn rotated(&self, rot: &Matrix3<f64>) -> Self {
        Self {
            v: rot * self.v,
            w: rot * self.w,
            a: rot * self.a,
            w_dot: rot * self.w_dot,
        }
    }
}

/// The motion of frames `F_0 .. F_n` of a serial chain whose frame poses are `frames` (any
/// common reference frame), `F_0` moving with `first`, for joint rates `qd`, `qdd`: joint k
/// turns about (or slides along) the z axis of `F_{k-1}` (DH), so `w_k = w_{k-1} + z qd_k`,
/// `w_dot_k = w_dot_{k-1} + z qdd_k + w_{k-1} x z qd_k` for a revolute joint and the origin
/// follows as a point of link k (Siciliano et al. eqs. 7.107–7.109).
#[must_use]
pub fn serial_motions(
    model: &SerialModel,
    frames: &[Frame<f64>],
    first: FrameMotion,
    qd: &[f64],
    qdd: &[f64],
) -> Vec<FrameMotion> {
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
                FrameMotion {
                    v: m.v + w.cross(&r),
                    w,
                    a: m.a + w_dot.cross(&r) + w.cross(&w.cross(&r)),
                    w_dot,
                }
            }
            JointKind::Prismatic => m.carrying(
                &r,
                &FrameMotion {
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

/// A rigid body's state in the world at one instant.
#[derive(Clone, Debug)]
pub struct BodyState {
    /// The body (mass, centre of gravity and inertia in its link frame).
    pub body: Body,
    /// The link frame's rotation in the world.
    pub rot: Matrix3<f64>,
    /// The motion of its centre of gravity (`v`, `a`) and its rotation (`w`, `w_dot`).
    pub motion: FrameMotion,
}

/// Every frame's and body's motion of the whole robot at one instant, world frame.
#[derive(Clone, Debug, Default)]
pub struct WholeMotion {
    /// Per serial part (file order), frames `F_0 ..= F_nq`.
    pub serial: Vec<Vec<FrameMotion>>,
    /// Per parallel part, the platform frame's.
    pub platform: Vec<FrameMotion>,
    /// Per parallel part, per chain, its frames `F_0 ..= F_nq` (world).
    pub chains: Vec<Vec<Vec<FrameMotion>>>,
    /// Every moving body (massless ones left out), in the order of the parts.
    pub bodies: Vec<BodyState>,
    /// The actuator velocities, the whole robot's order.
    pub qd: Vec<f64>,
    /// The actuator accelerations.
    pub qdd: Vec<f64>,
}

impl WholeMotion {
    /// The motion of a site's frame (a mount's `on`, a task group's `frame`).
    #[must_use]
    pub fn site(&self, part: PartId, site: Site) -> FrameMotion {
        match (part, site) {
            (PartId::Serial(i), Site::SerialFrame(k)) => self.serial[i][k],
            (PartId::Parallel(i), Site::Platform) => self.platform[i],
            (PartId::Parallel(i), Site::ChainFrame { chain, frame }) => {
                self.chains[i][chain][frame]
            }
            // Validation pairs sites with their kind of part.
            _ => FrameMotion::default(),
        }
    }
}

fn keep(body: &Body) -> bool {
    body.mass > 0.0 || body.inertia.norm() > 0.0
}

fn body_state(body: &Body, frame: &Frame<f64>, motion: &FrameMotion) -> BodyState {
    let cg = frame.transform_point(&body.cg);
    BodyState {
        body: body.clone(),
        rot: frame.rot,
        motion: motion.shifted(&(cg - frame.pos)),
    }
}

/// The motion of the whole robot, placed in `ws` at its configuration, moving with the rates
/// `ud`, `udd` of its coordinates (same shape as the configuration). Runs every parallel part's
/// IIGM (eqs. 23–25) at its placed configuration, which the placement has checked.
///
/// # Panics
/// If `ud` or `udd` does not have the configuration's shape (a programming error: callers
/// build them from the configuration).
#[must_use]
pub fn whole_motion(
    robot: &Robot,
    ws: &mut Workspace,
    ud: &Configuration,
    udd: &Configuration,
) -> WholeMotion {
    let mut out = WholeMotion {
        serial: vec![Vec::new(); ws.serial.len()],
        platform: vec![FrameMotion::default(); ws.parallel.len()],
        chains: vec![Vec::new(); ws.parallel.len()],
        ..WholeMotion::default()
    };
    for &id in &robot.composition.order {
        let base = ws.base_frame(id);
        let base_motion = match robot.composition.mount_of(id) {
            Some(m) => {
                let site = ws.site_frame(m.parent, m.site);
                out.site(m.parent, m.site).shifted(&(base.pos - site.pos))
            }
            None => FrameMotion::default(),
        };
        match id {
            PartId::Serial(i) => {
                let frames: Vec<Frame<f64>> = (0..=ws.serial[i].model.nq())
                    .map(|k| ws.serial_frame(i, k))
                    .collect();
                let slot = &ws.serial[i];
                let first = base_motion.shifted(&(frames[0].pos - base.pos));
                let motions =
                    serial_motions(&slot.model, &frames, first, &ud.serial[i], &udd.serial[i]);
                for (k, link) in slot.model.links.iter().enumerate() {
                    if keep(link) {
                        out.bodies
                            .push(body_state(link, &frames[k + 1], &motions[k + 1]));
                    }
                }
                let n = slot.model.nq();
                if keep(&slot.model.payload) {
                    out.bodies
                        .push(body_state(&slot.model.payload, &frames[n], &motions[n]));
                }
                out.qd.extend_from_slice(&ud.serial[i]);
                out.qdd.extend_from_slice(&udd.serial[i]);
                out.serial[i] = motions;
            }
            PartId::Parallel(i) => {
                let slot = &mut ws.parallel[i];
                let (xd, xdd) = (&ud.parallel[i], &udd.parallel[i]);
                compute_accelerations(&slot.model, &mut slot.data, &slot.x, xd, xdd);
                out.qd.extend(slot.data.qd().iter().copied());
                out.qdd.extend(slot.data.qdd().iter().copied());
                // The platform relative to the base (F_b components), carried by the base.
                let (v, w) = platform_twist(&slot.model.motion, &slot.x, xd);
                let (a, w_dot) = platform_twist_dot(&slot.model.motion, &slot.x, xd, xdd);
                let relative = FrameMotion { v, w, a, w_dot }.rotated(&base.rot);
                let platform = base.compose(slot.data.platform());
                out.platform[i] = base_motion.carrying(&(platform.pos - base.pos), &relative);
                let ws_ref = &*ws;
                let slot = &ws_ref.parallel[i];
                for (c, chain) in slot.model.chains.iter().enumerate() {
                    let frames: Vec<Frame<f64>> = (0..=chain.nq())
                        .map(|k| ws_ref.chain_frame(i, c, k))
                        .collect();
                    let first = base_motion.shifted(&(frames[0].pos - base.pos));
                    let motions = serial_motions(
                        &chain.serial,
                        &frames,
                        first,
                        slot.data.chain_qd(c),
                        slot.data.chain_qdd(c),
                    );
                    for (k, link) in chain.serial.links.iter().enumerate() {
                        if keep(link) {
                            out.bodies
                                .push(body_state(link, &frames[k + 1], &motions[k + 1]));
                        }
                    }
                    out.chains[i].push(motions);
                }
                if keep(&slot.model.platform) {
                    out.bodies.push(body_state(
                        &slot.model.platform,
                        &platform,
                        &out.platform[i],
                    ));
                }
            }
        }
    }
    out
}

/// The whole configuration's coordinates in order (parts in
/// [`crate::model::Composition::order`], each part's coordinates in turn): the columns of every
/// Jacobian over u.
#[must_use]
pub fn coordinates(robot: &Robot, config: &Configuration) -> Vec<(PartId, usize)> {
    robot
        .composition
        .order
        .iter()
        .flat_map(|&p| (0..config.part(p).len()).map(move |k| (p, k)))
        .collect()
}

/// Rates of `config`'s shape, zero.
#[must_use]
pub fn zero_rates(config: &Configuration) -> Configuration {
    Configuration {
        serial: config.serial.iter().map(|v| vec![0.0; v.len()]).collect(),
        parallel: config.parallel.iter().map(|v| vec![0.0; v.len()]).collect(),
    }
}

/// Rates of `config`'s shape from a vector in the order of [`coordinates`].
#[must_use]
pub fn rates_from(robot: &Robot, config: &Configuration, values: &[f64]) -> Configuration {
    let mut out = zero_rates(config);
    for (&(part, k), v) in coordinates(robot, config).iter().zip(values) {
        out.part_mut(part)[k] = *v;
    }
    out
}

/// The values of rates, in the order of [`coordinates`].
#[must_use]
pub fn rates_vector(robot: &Robot, rates: &Configuration) -> Vec<f64> {
    robot
        .composition
        .order
        .iter()
        .flat_map(|&p| rates.part(p).iter().copied())
        .collect()
}

/// The motion of a serial part's frames relative to its own base (F_0's reference, base
/// components), for its task coordinates: the base held still.
#[must_use]
pub(super) fn serial_relative_motions(
    ws: &Workspace,
    i: usize,
    qd: &[f64],
    qdd: &[f64],
) -> Vec<FrameMotion> {
    let slot = &ws.serial[i];
    let frames: Vec<Frame<f64>> = (0..=slot.model.nq()).map(|k| *slot.data.frame(k)).collect();
    serial_motions(&slot.model, &frames, FrameMotion::default(), qd, qdd)
}
