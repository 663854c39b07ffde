//! Lowering of the joint conventions to standard DH, at load time.
//!
//! A part may describe its joints in modified DH (Craig's convention) or as URDF does (a fixed
//! `origin`, then a motion about or along a unit `axis`). Every algorithm of the runtime and the
//! generated code works on standard DH rows; rather than teach each of them two more
//! conventions, the loader finds, for the same chain, a standard DH table, a constant base
//! transform before it and a constant transform from each DH frame F_k to the frame the
//! description gave link k in. The three describe the same motion of every body, so every
//! quantity agrees (the tests check it to 1e-12), and the generated code stays that of a DH
//! chain with two constant transforms folded in.
//!
//! The construction is the classical one that places DH frames on a chain given by its joint
//! axes (Spong, Hutchinson & Vidyasagar, *Robot Modeling and Control*, 2006, §3.3): z_{k-1}
//! along joint k's axis, x_k along the common normal from axis k to axis k+1, the origin of F_k
//! where that normal meets axis k+1. Where the normal is not unique (parallel axes) the one
//! through the previous origin is taken (d = 0); where the axes intersect, x_k = z_{k-1} x z_k;
//! where they coincide, F_k is F_{k-1} moved along the axis. The last frame F_n is F_{n-1}
//! turned by the last joint (a zero DH row): the flange is link n's frame, one constant
//! transform away.

use super::Dh;
use crate::math::Frame;
use nalgebra::{Matrix3, Vector3};

/// One joint as an origin and an axis, the form every convention reduces to. A revolute joint
/// turns about the axis through the joint frame's origin, a prismatic one slides along it;
/// the construction places the DH frames the same way for both.
#[derive(Clone, Copy, Debug)]
pub(super) struct AxisJoint {
    /// The joint frame in the previous link's frame, at zero joint value.
    pub origin: Frame<f64>,
    /// The motion's unit direction, in the joint frame.
    pub axis: Vector3<f64>,
}

/// A chain in standard DH, equivalent to the [`AxisJoint`]s it was made from.
#[derive(Clone, Debug)]
pub(super) struct Lowered {
    /// The DH base frame F_0 in the part's base frame.
    pub base: Frame<f64>,
    /// One standard DH row per joint (a revolute joint's `theta` and a prismatic joint's `d`
    /// hold the value at zero joint value, the offset).
    pub rows: Vec<Dh>,
    /// `link_frames[k]`: the frame the description gave link `k + 1` in (the joint frame),
    /// in the DH frame F_{k+1}.
    pub link_frames: Vec<Frame<f64>>,
}

/// Distances and sines below this are zero (m, or dimensionless): joint axes closer than 1e-12 m
/// intersect, directions within 1e-12 rad are parallel.
const TINY: f64 = 1e-12;

/// Modified DH as an origin and an axis (Craig, *Introduction to Robotics*, 3rd ed., eq. 3.6):
/// `T(i-1 -> i) = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)`, the motion about or along
/// z_i. A revolute joint's `theta` and a prismatic joint's `d` are its offset.
pub(super) fn modified_dh(row: &Dh) -> AxisJoint {
    let (sa, ca) = super::exact_sin_cos(row.alpha);
    let (st, ct) = super::exact_sin_cos(row.theta);
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, ca, -sa, 0.0, sa, ca);
    let rz = Matrix3::new(ct, -st, 0.0, st, ct, 0.0, 0.0, 0.0, 1.0);
    let rot = rx * rz;
    AxisJoint {
        origin: Frame {
            rot,
            pos: Vector3::new(row.a, 0.0, 0.0) + rot * Vector3::new(0.0, 0.0, row.d),
        },
        axis: Vector3::z(),
    }
}

/// The standard DH form of a chain of [`AxisJoint`]s (the construction of the module docs).
pub(super) fn lower(joints: &[AxisJoint]) -> Lowered {
    // The joint frames at zero joint values, in the part's base frame.
    let mut joint_frames = Vec::with_capacity(joints.len());
    let mut frame = Frame::identity();
    for j in joints {
        frame = frame.compose(&j.origin);
        joint_frames.push(frame);
    }
    let axis_point = |k: usize| joint_frames[k].pos;
    let axis_dir = |k: usize| (joint_frames[k].rot * joints[k].axis).normalize();

    let z0 = axis_dir(0);
    let mut dh_frames = vec![frame_from(z0, any_normal(&z0), axis_point(0))];
    let mut rows = Vec::with_capacity(joints.len());
    for k in 0..joints.len() {
        let prev = dh_frames[k];
        let next = if k + 1 < joints.len() {
            next_frame(&prev, axis_point(k + 1), axis_dir(k + 1))
        } else {
            prev
        };
        rows.push(row_between(&prev, &next));
        dh_frames.push(next);
    }
    let link_frames = joint_frames
        .iter()
        .zip(&dh_frames[1..])
        .map(|(joint, dh)| snap_frame(&inverse(dh).compose(joint)))
        .collect();
    Lowered {
        base: snap_frame(&dh_frames[0]),
        rows,
        link_frames,
    }
}

/// F_k from F_{k-1} and the next joint's axis (point `p`, unit direction `z`).
fn next_frame(prev: &Frame<f64>, p: Vector3<f64>, z: Vector3<f64>) -> Frame<f64> {
    let (o, z_prev) = (prev.pos, prev.z_axis());
    let normal = z_prev.cross(&z);
    let r = p - o;
    if normal.norm() > TINY {
        // Skew or intersecting axes: the closest points `o + s z_prev` and `p + t z`; the new
        // origin is the latter, on the next axis.
        let b = z_prev.dot(&z);
        let (dp, dq) = (z_prev.dot(&r), z.dot(&r));
        let den = 1.0 - b * b;
        let s = (dp - b * dq) / den;
        let t = (b * dp - dq) / den;
        let foot = o + z_prev * s;
        let meet = p + z * t;
        // x along the common normal, from the cross product of the axes (normal to both to
        // round-off, however close the axes pass: the difference of the closest points loses
        // its direction to cancellation when they nearly meet), pointing from axis k to axis
        // k + 1 so that `a >= 0`.
        let n = normal.normalize();
        let x = if (meet - foot).dot(&n) < 0.0 { -n } else { n };
        frame_from(z, x, meet)
    } else {
        // Parallel axes: the normal through the previous origin (d = 0), or, on a common
        // axis, the previous x.
        let w = r - z_prev * z_prev.dot(&r);
        let x = if w.norm() > TINY {
            w.normalize()
        } else {
            prev.rot.column(0).into_owned()
        };
        // `z` may be `-z_prev`: the frame's z follows the joint's axis, x stays normal to both.
        frame_from(z, x, o + w)
    }
}

/// The standard DH row that takes `prev` to `next` (its x axis normal to `prev`'s z, its
/// origin on the plane of `prev`'s z and its own x, as the construction guarantees).
fn row_between(prev: &Frame<f64>, next: &Frame<f64>) -> Dh {
    let (x0, z0) = (prev.rot.column(0).into_owned(), prev.z_axis());
    let (x1, z1) = (next.rot.column(0).into_owned(), next.z_axis());
    let r = next.pos - prev.pos;
    let theta = x0.cross(&x1).dot(&z0).atan2(x0.dot(&x1));
    let alpha = z0.cross(&z1).dot(&x1).atan2(z0.dot(&z1));
    Dh {
        theta: snap(theta),
        d: snap(r.dot(&z0)),
        a: snap(r.dot(&x1)),
        alpha: snap(alpha),
    }
}

/// The right-handed frame with axes `z` and `x` (made normal to `z`) at `origin`.
fn frame_from(z: Vector3<f64>, x: Vector3<f64>, origin: Vector3<f64>) -> Frame<f64> {
    let x = (x - z * z.dot(&x)).normalize();
    let y = z.cross(&x);
    Frame {
        rot: Matrix3::from_columns(&[x, y, z]),
        pos: origin,
    }
}

/// A unit vector normal to `z`: the base frame's x made normal to it, or y when `z` is x.
fn any_normal(z: &Vector3<f64>) -> Vector3<f64> {
    let x = Vector3::x();
    if z.cross(&x).norm() > 1e-6 {
        x
    } else {
        Vector3::y()
    }
}

/// The last DH row placed so that the origin of F_n is the point `p` (given in F_n), and the
/// pose of the former F_n in the new one.
///
/// A parallel chain closes on its flange origin, but the chain's end D_i can be any point of
/// its last link (a modified-DH or URDF-style chain's last frame sits on its last joint's
/// axis, the rod beyond it). Standard DH can put F_n's origin at any point of link n: with
/// `T = Rz(theta) Tz(d) Tx(a) Rx(alpha)`, the point is `Rz(theta) Tz(d) w` with `w = Tx(a)
/// Rx(alpha) p` constant, so the row `theta + phi, d + w_z, rho, 0` (`w_xy = rho (cos phi, sin
/// phi)`) reaches it for every value of the joint, revolute or prismatic, and the joint's
/// coordinate keeps its meaning.
pub(super) fn end_at(row: &Dh, p: &Vector3<f64>) -> (Dh, Frame<f64>) {
    let (sa, ca) = super::exact_sin_cos(row.alpha);
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, ca, -sa, 0.0, sa, ca);
    let old = Frame {
        rot: rx,
        pos: Vector3::new(row.a, 0.0, 0.0),
    };
    let w = old.transform_point(p);
    let rho = w.x.hypot(w.y);
    let phi = if rho < TINY { 0.0 } else { w.y.atan2(w.x) };
    let (sp, cp) = super::exact_sin_cos(phi);
    let new = Frame {
        rot: Matrix3::new(cp, -sp, 0.0, sp, cp, 0.0, 0.0, 0.0, 1.0),
        pos: Vector3::new(w.x, w.y, w.z),
    };
    let row = Dh {
        theta: row.theta + phi,
        d: row.d + w.z,
        a: rho,
        alpha: 0.0,
    };
    (row, snap_frame(&inverse(&new).compose(&old)))
}

/// The inverse of a rigid transform.
fn inverse(f: &Frame<f64>) -> Frame<f64> {
    let rot = f.rot.transpose();
    Frame {
        rot,
        pos: -(rot * f.pos),
    }
}

/// Values within 1e-14 of 0 are 0: the construction's round-off is not a DH offset.
fn snap(v: f64) -> f64 {
    if v.abs() < 1e-14 { 0.0 } else { v }
}

/// [`snap`] on every entry, and rotation entries within 1e-14 of ±1 made exact, so that an
/// identity transform is recognised as one (and costs nothing in generated code).
fn snap_frame(f: &Frame<f64>) -> Frame<f64> {
    let unit = |v: f64| {
        let v = snap(v);
        if (v.abs() - 1.0).abs() < 1e-14 {
            v.signum()
        } else {
            v
        }
    };
    Frame {
        rot: f.rot.map(unit),
        pos: f.pos.map(snap),
    }
}

/// `true` when `f` is exactly the identity (after [`snap_frame`]).
pub(super) fn is_identity(f: &Frame<f64>) -> bool {
    f.rot == Matrix3::identity() && f.pos == Vector3::zeros()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::dh_transform;
    use crate::model::JointKind;

    /// The lowered chain's frames, at joint values `q`, in the part's base frame.
    fn dh_chain(l: &Lowered, kinds: &[JointKind], q: &[f64]) -> Vec<Frame<f64>> {
        let mut f = l.base;
        let mut out = Vec::new();
        for ((row, kind), (qk, link)) in l.rows.iter().zip(kinds).zip(q.iter().zip(&l.link_frames))
        {
            let (theta, d) = match kind {
                JointKind::Revolute => (row.theta + qk, row.d),
                JointKind::Prismatic => (row.theta, row.d + qk),
            };
            let (st, ct) = theta.sin_cos();
            let (sa, ca) = row.alpha.sin_cos();
            f = f.compose(&dh_transform(st, ct, d, row.a, sa, ca));
            out.push(f.compose(link));
        }
        out
    }

    /// The joint frames moved by `q` directly: origin, then the motion about/along the axis
    /// (Rodrigues' formula), an oracle that shares nothing with the construction.
    fn axis_chain(joints: &[(JointKind, AxisJoint)], q: &[f64]) -> Vec<Frame<f64>> {
        let mut f = Frame::identity();
        let mut out = Vec::new();
        for ((kind, j), qk) in joints.iter().zip(q) {
            f = f.compose(&j.origin);
            let motion = match kind {
                JointKind::Revolute => Frame {
                    rot: *nalgebra::Rotation3::from_axis_angle(
                        &nalgebra::Unit::new_normalize(j.axis),
                        *qk,
                    )
                    .matrix(),
                    pos: Vector3::zeros(),
                },
                JointKind::Prismatic => Frame {
                    rot: Matrix3::identity(),
                    pos: j.axis * *qk,
                },
            };
            f = f.compose(&motion);
            out.push(f);
        }
        out
    }

    fn rpy(r: f64, p: f64, y: f64) -> Matrix3<f64> {
        *nalgebra::Rotation3::from_euler_angles(r, p, y).matrix()
    }

    fn assert_same(a: &[Frame<f64>], b: &[Frame<f64>], what: &str) {
        for (k, (fa, fb)) in a.iter().zip(b).enumerate() {
            let err = (fa.rot - fb.rot)
                .abs()
                .max()
                .max((fa.pos - fb.pos).abs().max());
            assert!(err < 1e-12, "{what}: frame {k} differs by {err:e}");
        }
    }

    #[test]
    fn skew_parallel_intersecting_and_coincident_axes_give_the_same_motion() {
        use JointKind::{Prismatic, Revolute};
        let j = |kind, xyz: [f64; 3], r: [f64; 3], axis: [f64; 3]| {
            let joint = AxisJoint {
                origin: Frame {
                    rot: rpy(r[0], r[1], r[2]),
                    pos: Vector3::from(xyz),
                },
                axis: Vector3::from(axis).normalize(),
            };
            (kind, joint)
        };
        let chains: Vec<(&str, Vec<(JointKind, AxisJoint)>)> = vec![
            (
                "skew",
                vec![
                    j(
                        Revolute,
                        [0.1, -0.2, 0.3],
                        [0.3, -0.2, 0.5],
                        [0.2, 0.3, 0.9],
                    ),
                    j(
                        Revolute,
                        [0.4, 0.1, -0.1],
                        [1.0, 0.4, -0.3],
                        [1.0, 0.0, 0.0],
                    ),
                    j(
                        Prismatic,
                        [0.0, 0.3, 0.2],
                        [-0.5, 0.2, 0.1],
                        [0.0, 1.0, 1.0],
                    ),
                    j(Revolute, [0.2, 0.0, 0.1], [0.1, 1.2, 0.0], [0.0, 0.0, -1.0]),
                ],
            ),
            (
                "parallel",
                vec![
                    j(Revolute, [0.0, 0.0, 0.2], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
                    j(Revolute, [0.4, 0.1, 0.0], [0.0, 0.0, 0.7], [0.0, 0.0, 1.0]),
                    j(
                        Revolute,
                        [0.3, 0.0, 0.05],
                        [0.0, 0.0, 0.0],
                        [0.0, 0.0, -1.0],
                    ),
                ],
            ),
            (
                "intersecting and coincident",
                vec![
                    j(Revolute, [0.0, 0.0, 0.3], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
                    j(Revolute, [0.0, 0.0, 0.1], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
                    j(Revolute, [0.0, 0.0, 0.0], [0.0, 0.0, 0.2], [0.0, 1.0, 0.0]),
                    j(Prismatic, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
                ],
            ),
        ];
        let mut checked = 0;
        for (name, joints) in &chains {
            let axes: Vec<AxisJoint> = joints.iter().map(|(_, j)| *j).collect();
            let lowered = lower(&axes);
            let kinds: Vec<JointKind> = joints.iter().map(|(k, _)| *k).collect();
            for case in 0..20 {
                let q: Vec<f64> = (0..joints.len())
                    .map(|k| ((case * 7 + k * 3) as f64 * 0.731).sin() * 2.0)
                    .collect();
                assert_same(
                    &dh_chain(&lowered, &kinds, &q),
                    &axis_chain(joints, &q),
                    name,
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 60);
    }

    #[test]
    fn modified_dh_rows_move_as_craigs_transform() {
        // Craig eq. 3.6 written out by hand for one row, against the origin-and-axis form.
        let row = Dh {
            theta: 0.3,
            d: 0.2,
            a: 0.5,
            alpha: -0.7,
        };
        let j = (JointKind::Revolute, modified_dh(&row));
        let q = 0.4;
        let (ca, sa) = (row.alpha.cos(), row.alpha.sin());
        let (ct, st) = ((row.theta + q).cos(), (row.theta + q).sin());
        let craig = nalgebra::Matrix4::new(
            ct,
            -st,
            0.0,
            row.a, //
            st * ca,
            ct * ca,
            -sa,
            -sa * row.d, //
            st * sa,
            ct * sa,
            ca,
            ca * row.d, //
            0.0,
            0.0,
            0.0,
            1.0,
        );
        let moved = axis_chain(&[j], &[q])[0].to_homogeneous();
        assert!((moved - craig).abs().max() < 1e-15);
    }

    /// A parallel chain's end D_i, its bodies and its link frames, lowered with
    /// [`super::super::build_convention::chain_to_dh`], move as the description says: random
    /// chains in the three conventions, each at random joint values, against the description's
    /// own transforms (Rodrigues' formula; DH rows multiplied out for `dh`).
    #[test]
    fn a_lowered_chain_keeps_its_end_bodies_and_frames_for_every_joint_value() {
        use super::super::build_convention::chain_to_dh;
        use super::super::{Body, Joint};
        use crate::description::JointConvention;
        let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut rand = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut checked = 0;
        for case in 0..60 {
            let convention = [
                JointConvention::Urdf,
                JointConvention::ModifiedDh,
                JointConvention::Dh,
            ][case % 3];
            let n = 2 + case % 3;
            let mut kinds = Vec::new();
            let mut rows = Vec::new();
            let mut axes = Vec::new();
            let mut links = Vec::new();
            for _ in 0..n {
                let kind = if rand() > 0.4 {
                    JointKind::Prismatic
                } else {
                    JointKind::Revolute
                };
                let row = Dh {
                    theta: rand() * 3.0,
                    d: rand() * 0.3,
                    a: rand() * 0.3,
                    alpha: rand() * 3.0,
                };
                axes.push(match convention {
                    JointConvention::Urdf => AxisJoint {
                        origin: Frame {
                            rot: rpy(rand() * 3.0, rand() * 1.5, rand() * 3.0),
                            pos: Vector3::new(rand(), rand(), rand()) * 0.3,
                        },
                        axis: Vector3::new(rand(), rand(), rand()).normalize(),
                    },
                    _ => modified_dh(&row),
                });
                let turn = rpy(rand() * 3.0, rand() * 1.5, rand() * 3.0);
                links.push(Body {
                    mass: 1.0 + rand().abs(),
                    cg: Vector3::new(rand(), rand(), rand()) * 0.2,
                    inertia: turn
                        * Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 2.5))
                        * turn.transpose()
                        * 1e-2,
                });
                kinds.push(kind);
                rows.push(row);
            }
            let joints: Vec<Joint> = rows
                .iter()
                .zip(&kinds)
                .enumerate()
                .map(|(k, (row, kind))| Joint::new(format!("j{k}"), *kind, *row))
                .collect();
            let end = Vector3::new(rand(), rand(), rand()) * 0.3;
            let dh = chain_to_dh(convention, joints, links.clone(), &axes, Some(end));
            let lowered = Lowered {
                base: dh.base,
                rows: dh.joints.iter().map(|j| j.dh).collect(),
                link_frames: if dh.link_frames.is_empty() {
                    vec![Frame::identity(); n]
                } else {
                    dh.link_frames.clone()
                },
            };
            for _ in 0..5 {
                let q: Vec<f64> = (0..n).map(|_| rand() * 2.0).collect();
                let described = match convention {
                    JointConvention::Dh => {
                        let plain = Lowered {
                            base: Frame::identity(),
                            rows: rows.clone(),
                            link_frames: vec![Frame::identity(); n],
                        };
                        dh_chain(&plain, &kinds, &q)
                    }
                    _ => {
                        let joints: Vec<(JointKind, AxisJoint)> =
                            kinds.iter().copied().zip(axes.iter().copied()).collect();
                        axis_chain(&joints, &q)
                    }
                };
                // `dh_chain` gives each DH frame times its link frame: the described frames.
                let as_described = dh_chain(&lowered, &kinds, &q);
                assert_same(&as_described, &described, "link frames");
                let mut flange = lowered.base;
                for (k, (row, kind)) in lowered.rows.iter().zip(&kinds).enumerate() {
                    let (theta, d) = match kind {
                        JointKind::Revolute => (row.theta + q[k], row.d),
                        JointKind::Prismatic => (row.theta, row.d + q[k]),
                    };
                    let (st, ct) = theta.sin_cos();
                    let (sa, ca) = row.alpha.sin_cos();
                    flange = flange.compose(&dh_transform(st, ct, d, row.a, sa, ca));
                    let (body, link) = (&dh.links[k], &links[k]);
                    let cg_error = (flange.transform_point(&body.cg)
                        - described[k].transform_point(&link.cg))
                    .norm();
                    let inertia_error = (flange.rot * body.inertia * flange.rot.transpose()
                        - described[k].rot * link.inertia * described[k].rot.transpose())
                    .abs()
                    .max();
                    assert!(
                        cg_error < 1e-12 && inertia_error < 1e-14,
                        "case {case}, body {k}: cg {cg_error:e} m, inertia {inertia_error:e}"
                    );
                }
                let end_error = (flange.pos - described[n - 1].transform_point(&end)).norm();
                assert!(
                    end_error < 1e-12,
                    "case {case}: the end is {end_error:e} m off"
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 300);
    }
}
