//! The serial dynamics in link frames: the formulation the code generator traces.
//!
//! The interpreter's [`super::compute_mass_matrix`] and [`super::compute_inverse_dynamics`] take
//! every quantity in the base frame: each body's inertia is rotated into F_0 at every call (`R I
//! R^T`, a full 3 x 3 product), and the lever arms `O_j x z_j` are full configuration-dependent
//! vectors. Traced, that is straight-line code with about as many products as the loops, so
//! unrolling bought little. Here, as in Pinocchio and RobCoGen (Featherstone, *Rigid Body Dynamics
//! Algorithms*, §5.3 and §6.2 with link-fixed coordinates, and chapter 2 for the spatial transforms
//! of motions, forces and inertias), every body quantity stays in its own DH frame F_k, where it is
//! a model constant:
//!
//! - a body's spatial inertia about the origin O_k of its frame (mass `m`, first moment `h = m c`,
//!   rotational inertia `I_o = I_c - m [c]x²`) is folded to numbers;
//! - joint `k`'s axis `z_{k-1}`, seen from F_k, is the constant `(0, sin alpha, cos alpha)`, and
//!   the offset `O_k - O_{k-1}` in F_k is `(a, d sin alpha, d cos alpha)`, constant for a revolute
//!   joint;
//! - the only configuration-dependent step between neighbouring frames is the rotation `R =
//!   Rz(theta) Rx(alpha)`, applied as two plane rotations: `Rz(theta)` costs four products on a
//!   vector, `Rx(alpha)` is a constant (a signed permutation for the usual right angles, which the
//!   graph folds).
//!
//! So a trace has a few products per joint where the base-frame one has dozens. The results equal
//! the base-frame algorithms' to rounding (tests compare them on every bundled part and on random
//! chains); the interpreter keeps the base-frame ones, which are the oracle. These functions
//! allocate their results (`DMatrix`, `DVector`): they exist to be traced.

use crate::math::Real;
use crate::model::{Body, Joint, JointKind, SerialModel};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

/// A symmetric 3 x 3 matrix by its six entries `xx, yy, zz, xy, xz, yz`: a rotational inertia,
/// whose three mirrored entries would otherwise be traced twice.
#[derive(Clone, Copy)]
struct Sym3<T>([T; 6]);

impl<T: Real> Sym3<T> {
    /// The slot of entry `(i, j)` in the six.
    const fn slot(i: usize, j: usize) -> usize {
        match (i, j) {
            (0, 0) => 0,
            (1, 1) => 1,
            (2, 2) => 2,
            (0, 1) | (1, 0) => 3,
            (0, 2) | (2, 0) => 4,
            _ => 5,
        }
    }

    fn at(&self, i: usize, j: usize) -> T {
        self.0[Self::slot(i, j)]
    }

    fn from_matrix(m: &Matrix3<f64>) -> Self {
        let c = T::from_f64;
        Self([
            c(m[(0, 0)]),
            c(m[(1, 1)]),
            c(m[(2, 2)]),
            c(m[(0, 1)]),
            c(m[(0, 2)]),
            c(m[(1, 2)]),
        ])
    }

    fn mul_vec(&self, v: &Vector3<T>) -> Vector3<T> {
        Vector3::from_fn(|i, _| self.at(i, 0) * v[0] + self.at(i, 1) * v[1] + self.at(i, 2) * v[2])
    }

    /// `B = P A P^T` for the rotation `P` by the angle `(s, c)` in the plane of axes `(p, q)`
    /// (`P e_p = c e_p + s e_q`, `P e_q = -s e_p + c e_q`), the third axis `t` unmoved: only
    /// the rows and columns `p`, `q` change.
    fn rotated(&self, (p, q, t): (usize, usize, usize), s: T, c: T) -> Self {
        let (app, aqq, apq) = (self.at(p, p), self.at(q, q), self.at(p, q));
        let mut b = self.0;
        // A block `a 1` in the plane (a body symmetric about the axis t, as many links and
        // payloads are given) is unchanged by the rotation, since `c² + s² = 1`, which a
        // trace cannot see. The test is node identity for `Sym`, exact equality for `f64`:
        // either way the block is exactly `a 1`, and skipping the formula changes only the
        // rounding.
        if !(apq == T::zero() && app == aqq) {
            let (cc, ss, cs) = (c * c, s * s, c * s);
            let two_cs_apq = cs * apq * T::from_f64(2.0);
            b[Self::slot(p, p)] = cc * app + ss * aqq - two_cs_apq;
            b[Self::slot(q, q)] = ss * app + cc * aqq + two_cs_apq;
            b[Self::slot(p, q)] = cs * (app - aqq) + (cc - ss) * apq;
        }
        let (apt, aqt) = (self.at(p, t), self.at(q, t));
        b[Self::slot(p, t)] = c * apt - s * aqt;
        b[Self::slot(q, t)] = s * apt + c * aqt;
        Self(b)
    }
}

/// The spatial inertia of a rigid body (or a composite of bodies) about the origin of the
/// frame it is expressed in (RBDA chapter 2): mass, first moment `h = m c`, rotational inertia
/// about the origin.
#[derive(Clone, Copy)]
struct Inertia<T> {
    m: T,
    h: Vector3<T>,
    i_o: Sym3<T>,
}

impl<T: Real> Inertia<T> {
    /// Bodies in one frame, summed in `f64` (Steiner's theorem: `I_o = I_c + m (|c|² 1 - c c^T)`),
    /// so that a trace holds ten constants.
    fn of_bodies(bodies: &[&Body]) -> Self {
        let (mut m, mut h, mut i_o) = (0.0, Vector3::zeros(), Matrix3::zeros());
        for b in bodies {
            m += b.mass;
            h += b.cg * b.mass;
            i_o += b.inertia
                + (Matrix3::identity() * b.cg.norm_squared() - b.cg * b.cg.transpose()) * b.mass;
        }
        Self {
            m: T::from_f64(m),
            h: h.map(T::from_f64),
            i_o: Sym3::from_matrix(&i_o),
        }
    }

    fn add(&mut self, other: &Self) {
        self.m += other.m;
        self.h += other.h;
        for (a, b) in self.i_o.0.iter_mut().zip(other.i_o.0) {
            *a += b;
        }
    }

    /// The same inertia about a point at `-r` (so the body's points are at `x + r` from it),
    /// axes unchanged: `h' = h + m r`,
    /// `I' = I + 2 (h . r) 1 - (h r^T + r h^T) + m (|r|² 1 - r r^T)` (the parallel-axis theorem
    /// for a shift `r`, expanded).
    /// `r` is a model constant for a revolute joint, mostly zeros, so most terms fold.
    fn shifted(&self, r: &Vector3<T>) -> Self {
        let two = T::from_f64(2.0);
        let mut i_o = self.i_o;
        for i in 0..3 {
            let mut add = T::zero();
            for k in (0..3).filter(|&k| k != i) {
                add += self.h[k] * r[k] * two + self.m * (r[k] * r[k]);
            }
            i_o.0[Sym3::<T>::slot(i, i)] += add;
        }
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let off = self.h[i] * r[j] + self.h[j] * r[i] + self.m * (r[i] * r[j]);
            i_o.0[Sym3::<T>::slot(i, j)] -= off;
        }
        Self {
            m: self.m,
            h: self.h + r * self.m,
            i_o,
        }
    }
}

/// The step from frame F_k to F_{k-1} of DH row `k`: `R = Rz(theta) Rx(alpha)` takes F_k's
/// coordinates to F_{k-1}'s, and `r = R^T (O_k - O_{k-1}) = (a, d sin alpha, d cos alpha)` is
/// the offset in F_k.
struct Step<T> {
    /// `(sin, cos)` of `theta` (of the joint variable for a revolute joint).
    theta: (T, T),
    /// `(sin, cos)` of the constant `alpha`.
    alpha: (T, T),
    r: Vector3<T>,
    /// The axis of the joint, `z_{k-1}`, in F_k: `(0, sin alpha, cos alpha)`.
    axis: Vector3<T>,
    kind: JointKind,
}

impl<T: Real> Step<T> {
    fn new(joint: &Joint, q: T) -> Self {
        let c = T::from_f64;
        let (sa, ca) = joint.sin_cos_alpha;
        let (theta, d) = match joint.kind {
            JointKind::Revolute => ((c(joint.dh.theta) + q).sin_cos(), c(joint.dh.d)),
            JointKind::Prismatic => {
                let (st, ct) = joint.sin_cos_theta;
                ((c(st), c(ct)), c(joint.dh.d) + q)
            }
        };
        Self {
            theta,
            alpha: (c(sa), c(ca)),
            r: Vector3::new(c(joint.dh.a), d * c(sa), d * c(ca)),
            axis: Vector3::new(T::zero(), c(sa), c(ca)),
            kind: joint.kind,
        }
    }

    /// `R v`: F_k coordinates to F_{k-1}'s.
    fn to_parent(&self, v: &Vector3<T>) -> Vector3<T> {
        let ((st, ct), (sa, ca)) = (self.theta, self.alpha);
        let x = Vector3::new(v[0], ca * v[1] - sa * v[2], sa * v[1] + ca * v[2]);
        Vector3::new(ct * x[0] - st * x[1], st * x[0] + ct * x[1], x[2])
    }

    /// `R^T v`: F_{k-1} coordinates to F_k's.
    fn to_child(&self, v: &Vector3<T>) -> Vector3<T> {
        let ((st, ct), (sa, ca)) = (self.theta, self.alpha);
        let z = Vector3::new(ct * v[0] + st * v[1], ct * v[1] - st * v[0], v[2]);
        Vector3::new(z[0], ca * z[1] + sa * z[2], ca * z[2] - sa * z[1])
    }

    /// A force `(n, f)` on the bodies from F_k on, moment about O_k, in F_k: the same force
    /// about O_{k-1} in F_{k-1} (the force transform `X^*` of RBDA chapter 2):
    /// `f' = R f`,
    /// `n' = R (n + r x f)`.
    fn force_to_parent(&self, n: &Vector3<T>, f: &Vector3<T>) -> (Vector3<T>, Vector3<T>) {
        (self.to_parent(&(n + self.r.cross(f))), self.to_parent(f))
    }

    /// An inertia about O_k in F_k as the same inertia about O_{k-1} in F_{k-1}:
    /// shifted by `r`, then rotated by `Rx(alpha)` and `Rz(theta)` (`R I R^T`, `R h`).
    fn inertia_to_parent(&self, inertia: &Inertia<T>) -> Inertia<T> {
        let shifted = inertia.shifted(&self.r);
        let ((st, ct), (sa, ca)) = (self.theta, self.alpha);
        Inertia {
            m: shifted.m,
            h: self.to_parent(&shifted.h),
            i_o: shifted
                .i_o
                .rotated((1, 2, 0), sa, ca)
                .rotated((0, 1, 2), st, ct),
        }
    }
}

fn steps<T: Real>(model: &SerialModel, q: &[T]) -> Vec<Step<T>> {
    assert_eq!(q.len(), model.nq(), "q needs {} entries", model.nq());
    model
        .joints
        .iter()
        .zip(q)
        .map(|(joint, &q)| Step::new(joint, q))
        .collect()
}

/// The spatial inertia of each link in its own frame F_{k+1}, the payload merged into the last.
fn link_inertias<T: Real>(model: &SerialModel) -> Vec<Inertia<T>> {
    let n = model.nq();
    (0..n)
        .map(|k| {
            if k + 1 == n {
                Inertia::of_bodies(&[&model.links[k], &model.payload])
            } else {
                Inertia::of_bodies(&[&model.links[k]])
            }
        })
        .collect()
}

/// The joint-space mass matrix `M(q)` (nq x nq) by the composite rigid body algorithm in link
/// frames (RBDA §6.2, Table 6.2): the composite of bodies `j..` is carried from F_{j+1} to F_j
/// (`I^c_{j-1} = I_{j-1} + X^* I^c_j X`), where joint `j`'s motion is the unit twist
/// about `z_j` through `O_j`; its momentum `F = I^c S_j` gives `M_jj = S_j . F`, and carried
/// inward frame by frame, `M_ij = S_i . F`, which in F_i is one component of `F`.
/// Equal to [`super::compute_mass_matrix`] to rounding; exactly symmetric.
///
/// Units as there (kg, kg m, kg m²). `q`: nq entries (rad, m).
///
/// # Panics
/// If `q` has other than nq entries.
#[must_use]
pub fn local_mass_matrix<T: Real>(model: &SerialModel, q: &[T]) -> DMatrix<T> {
    let n = model.nq();
    let steps = steps(model, q);
    let links = link_inertias::<T>(model);
    let mut m = DMatrix::from_element(n, n, T::zero());
    let Some(last) = links.last() else {
        return m;
    };
    // The composite of bodies j.. in F_{j+1}, about O_{j+1}.
    let mut composite = *last;
    for j in (0..n).rev() {
        let step = &steps[j];
        let c = step.inertia_to_parent(&composite);
        // The momentum of the composite moving with joint j's unit motion, about O_j in F_j.
        let (mut moment, mut force) = match step.kind {
            // w = z, v(O_j) = 0: L = I z, P = z x h.
            JointKind::Revolute => (
                Vector3::new(c.i_o.at(0, 2), c.i_o.at(1, 2), c.i_o.at(2, 2)),
                Vector3::new(-c.h[1], c.h[0], T::zero()),
            ),
            // w = 0, v = z: L = h x z, P = m z.
            JointKind::Prismatic => (
                Vector3::new(c.h[1], -c.h[0], T::zero()),
                Vector3::new(T::zero(), T::zero(), c.m),
            ),
        };
        for i in (0..=j).rev() {
            if i < j {
                (moment, force) = steps[i].force_to_parent(&moment, &force);
            }
            // Joint i's motion in F_i: the unit twist about (or along) z through O_i.
            let m_ij = match steps[i].kind {
                JointKind::Revolute => moment[2],
                JointKind::Prismatic => force[2],
            };
            m[(i, j)] = m_ij;
            m[(j, i)] = m_ij;
        }
        if j > 0 {
            composite = c;
            composite.add(&links[j - 1]);
        }
    }
    m
}

/// Inverse dynamics `tau = M(q) qdd + C(q, qd) qd + g(q)` by the recursive Newton–Euler algorithm
/// in link frames (RBDA §5.3, Table 5.1, with the classical accelerations of the frame origins as
/// in Craig's iterative Newton–Euler formulation, *Introduction to Robotics* §6.5, and gravity as
/// the base's acceleration `-g`): outward, the angular velocity and acceleration and the origin's
/// acceleration are rotated into each F_k and the joint's motion added along the constant axis;
/// each body needs the force `f = m a + dw x h + w x (w x h)` and the moment about its origin `n =
/// I_o dw + w x (I_o w) + h x a` (the Newton–Euler equations about a point of the body, not its
/// centre of gravity); inward, the forces are carried to the parent frame and `tau_k` is the
/// component along the joint's axis. Equal to [`super::compute_inverse_dynamics`] to rounding; with
/// `qdd = 0` it is the nonlinear effects `h(q, qd)`.
///
/// Units: N or N m by joint kind. `q`, `qd`, `qdd`: nq entries.
///
/// # Panics If a slice has other than nq entries.
#[must_use]
pub fn local_inverse_dynamics<T: Real>(
    model: &SerialModel,
    q: &[T],
    qd: &[T],
    qdd: &[T],
) -> DVector<T> {
    let n = model.nq();
    assert!(
        qd.len() == n && qdd.len() == n,
        "qd and qdd need {n} entries each"
    );
    let steps = steps(model, q);
    let links = link_inertias::<T>(model);
    // Gravity in the first DH frame: the part's reference frame rotated by its base.
    let g = model
        .base
        .as_ref()
        .map_or(model.gravity, |b| b.rot.transpose() * model.gravity);
    let mut w = Vector3::<T>::zeros();
    let mut dw = Vector3::<T>::zeros();
    let mut a = -g.map(T::from_f64);
    let mut body_forces = Vec::with_capacity(n);
    for (k, step) in steps.iter().enumerate() {
        let z = step.axis;
        let (w_parent, dw_parent, a_parent) =
            (step.to_child(&w), step.to_child(&dw), step.to_child(&a));
        let r = step.r;
        match step.kind {
            JointKind::Revolute => {
                w = w_parent + z * qd[k];
                dw = dw_parent + z * qdd[k] + w_parent.cross(&(z * qd[k]));
                a = a_parent + dw.cross(&r) + w.cross(&w.cross(&r));
            }
            JointKind::Prismatic => {
                w = w_parent;
                dw = dw_parent;
                a = a_parent
                    + dw.cross(&r)
                    + w.cross(&w.cross(&r))
                    + w.cross(&(z * qd[k])) * T::from_f64(2.0)
                    + z * qdd[k];
            }
        }
        let body = &links[k];
        let force = a * body.m + dw.cross(&body.h) + w.cross(&w.cross(&body.h));
        let moment = body.i_o.mul_vec(&dw) + w.cross(&body.i_o.mul_vec(&w)) + body.h.cross(&a);
        body_forces.push((moment, force));
    }
    let mut tau = DVector::from_element(n, T::zero());
    let mut carried = (Vector3::<T>::zeros(), Vector3::<T>::zeros());
    for k in (0..n).rev() {
        let (moment, force) = (carried.0 + body_forces[k].0, carried.1 + body_forces[k].1);
        carried = steps[k].force_to_parent(&moment, &force);
        tau[k] = match steps[k].kind {
            JointKind::Revolute => carried.0[2],
            JointKind::Prismatic => carried.1[2],
        };
    }
    tau
}
