//! Tracing the reference algorithms of a parallel part into graphs, one per generated function.
//!
//! Every function runs the interpreter's generic layer (`runtime::parallel`) on [`Sym`]: the
//! platform pose, the closed-form chain IGMs, the chain Jacobians and their adjugate inverses,
//! the IIGM, `(J_e^b)^-1`, the five-step statics, the inverse dynamics, the energy and the
//! DGM's loop closure. The functions at a configuration take it as inputs `(x, chain_q)`; the
//! IGM, the tick and the reduced DGM split at the reach check (stage 1: the radicands; stage 2:
//! from their square roots, an input, on) within one graph, as the serial closed-form IGM
//! does. Besides its results, a function whose answer needs a regular matrix outputs that
//! matrix and its traced inverse, and a cheap bound of its condition number, so generated code
//! runs the interpreter's singularity check ([`crate::runtime::parallel::check_condition`])
//! only where the bound does not already prove it regular.

use super::graph::{Graph, NodeId};
use super::rewrite::rewritten;
use super::sym::{Sym, trace};
use crate::math::{Frame, Real};
use crate::model::{ChainIgm, ParallelModel, PlatformMotion};
use crate::runtime::parallel::{
    ParallelData, closure_jacobian, compute_accelerations, compute_chain_jacobians,
    compute_closure_inverses, compute_gravity, compute_inverse_dynamics, compute_jacobian_inverse,
    compute_platform_frame, compute_platform_pose, compute_velocities, determinant_small,
    has_rod_chains, inverse_small, loop_jacobian, loop_residual, planar_rr_radicand,
    planar_rr_with_root, platform_pose, potential_energy, prismatic_distance_radicand,
    prismatic_distance_with_root, reduced_condition_bound_squared, reduced_newton_step,
    revolute_distance_offset, revolute_distance_radicand, revolute_distance_with_root,
    rod_accelerations,
};
use nalgebra::{Matrix3, Vector3};

/// One input array of a generated function: `name[k]` or `name[r][c]`, entries numbered in
/// row-major order from `first`.
#[derive(Clone, Debug)]
pub struct InputGroup {
    /// The Rust place of the array (`x`, `state.chain_q`).
    pub name: &'static str,
    /// The number of the first entry.
    pub first: u32,
    /// Rows (entries of a vector).
    pub rows: usize,
    /// `Some(columns)` for `[[f64; columns]; rows]`, `None` for `[f64; rows]`.
    pub cols: Option<usize>,
    /// Per entry, the name its sine/cosine locals are made from (`leg1_theta1` gives
    /// `s_leg1_theta1`; any text: the schedule makes it a distinct identifier).
    pub hints: Vec<Option<String>>,
}

/// A traced function: its graph, its output nodes in the documented order, its inputs.
pub struct ParallelTraced {
    /// The expression graph.
    pub graph: Graph,
    /// Output nodes.
    pub outputs: Vec<NodeId>,
    /// The input arrays, in numbering order.
    pub inputs: Vec<InputGroup>,
    /// How many leading outputs are the reach check's radicands (stage 1, [`radicand_outputs`]
    /// per chain), which never read the input `roots`: a function that takes their square
    /// roots computes them in the same graph, so both stages share the platform pose.
    pub stage1: usize,
}

/// Allocates the inputs of a trace, group by group.
#[derive(Default)]
struct Inputs {
    next: u32,
    groups: Vec<InputGroup>,
}

impl Inputs {
    fn group(&mut self, name: &'static str, rows: usize, cols: Option<usize>) -> Vec<Sym> {
        let n = rows * cols.unwrap_or(1);
        let first = self.next;
        self.next += u32::try_from(n).unwrap_or(u32::MAX);
        self.groups.push(InputGroup {
            name,
            first,
            rows,
            cols,
            hints: vec![None; n],
        });
        Sym::inputs(first, n)
    }

    /// The platform coordinates X, named after them (`s_alpha`, `c_alpha`).
    fn x(&mut self, model: &ParallelModel, name: &'static str) -> Vec<Sym> {
        let x = self.group(name, model.dim(), None);
        self.name_last(
            model
                .motion
                .coordinate_names()
                .iter()
                .map(|n| n.to_string()),
        );
        x
    }

    /// Every chain's joint coordinates (K rows of C), named `chain_joint`.
    fn chain_q(&mut self, model: &ParallelModel, name: &'static str) -> Vec<Vec<Sym>> {
        let c = model.motion.closure_dim();
        let flat = self.group(name, model.chains.len(), Some(c));
        self.name_last(model.chains.iter().flat_map(|chain| {
            chain
                .serial
                .joints
                .iter()
                .map(move |j| format!("{}_{}", chain.name, j.name))
        }));
        flat.chunks(c).map(<[Sym]>::to_vec).collect()
    }

    fn name_last(&mut self, names: impl Iterator<Item = String>) {
        if let Some(g) = self.groups.last_mut() {
            for (h, n) in g.hints.iter_mut().zip(names) {
                *h = Some(n);
            }
        }
    }
}

fn traced(f: impl FnOnce(&mut Inputs) -> Vec<Sym>) -> ParallelTraced {
    staged(|inputs| (Vec::new(), f(inputs)))
}

/// [`traced`] for a function in two stages: `f` returns the radicands (stage 1) and the
/// outputs computed from their roots (stage 2).
fn staged(f: impl FnOnce(&mut Inputs) -> (Vec<Sym>, Vec<Sym>)) -> ParallelTraced {
    let (graph, ((stage1, stage2), inputs)) = trace(|| {
        let mut inputs = Inputs::default();
        let out = f(&mut inputs);
        (out, inputs.groups)
    });
    let n = stage1.len();
    let outputs: Vec<NodeId> = stage1.into_iter().chain(stage2).map(|s| s.0).collect();
    let (graph, outputs) = rewritten(&graph, &outputs);
    ParallelTraced {
        graph,
        outputs,
        inputs,
        stage1: n,
    }
}

/// True when every chain has a closed-form IGM (the generated IGM and tick need one).
#[must_use]
pub fn has_closed_form_igm(model: &ParallelModel) -> bool {
    model
        .chains
        .iter()
        .all(|c| !matches!(c.igm, ChainIgm::Numeric { .. }))
}

/// The stage-1 outputs of chain `chain`'s IGM: `[radicand]` (eq. 11), planar R R `[radicand,
/// target_x, target_y]`, the Delta arm `[radicand, w_x, w_y, w_z]` (the target for the reach
/// message and the actuator-axis check); none if numeric.
#[must_use]
pub fn radicand_outputs(igm: &ChainIgm) -> usize {
    match igm {
        ChainIgm::PrismaticDistance { .. } => 1,
        ChainIgm::PlanarRr { .. } => 3,
        ChainIgm::RevoluteDistance { .. } => 4,
        ChainIgm::Numeric { .. } => 0,
    }
}

fn radicands(model: &ParallelModel, data: &ParallelData<Sym>) -> Vec<Sym> {
    let mut out = Vec::new();
    for (i, chain) in model.chains.iter().enumerate() {
        let target = &data.targets[i];
        match chain.igm {
            ChainIgm::PrismaticDistance { .. } => {
                out.push(prismatic_distance_radicand(&chain.serial, target));
            }
            ChainIgm::PlanarRr { .. } => {
                out.extend([
                    planar_rr_radicand(&chain.serial, target),
                    target.x,
                    target.y,
                ]);
            }
            ChainIgm::RevoluteDistance { .. } => {
                let w = revolute_distance_offset(&chain.serial, target);
                out.extend([
                    revolute_distance_radicand(&chain.serial, target),
                    w.x,
                    w.y,
                    w.z,
                ]);
            }
            ChainIgm::Numeric { .. } => {}
        }
    }
    out
}

/// Every chain's joint coordinates from the square roots of its radicand (eqs. 11, 22, with
/// the branch of the model); angles not wrapped. Needs the pose in `data`.
fn chain_joints(model: &ParallelModel, data: &ParallelData<Sym>, roots: &[Sym]) -> Vec<Vec<Sym>> {
    model
        .chains
        .iter()
        .enumerate()
        .map(|(i, chain)| {
            let (target, root) = (&data.targets[i], roots[i]);
            match chain.igm {
                ChainIgm::PrismaticDistance {
                    slider_below,
                    passive_positive,
                } => prismatic_distance_with_root(
                    &chain.serial,
                    target,
                    root,
                    slider_below,
                    passive_positive,
                )
                .to_vec(),
                ChainIgm::PlanarRr { elbow_positive } => {
                    planar_rr_with_root(&chain.serial, target, root, elbow_positive).to_vec()
                }
                ChainIgm::RevoluteDistance {
                    knee_positive,
                    passive_positive,
                } => revolute_distance_with_root(
                    &chain.serial,
                    target,
                    root,
                    knee_positive,
                    passive_positive,
                )
                .to_vec(),
                // Not emitted: callers check `has_closed_form_igm`.
                ChainIgm::Numeric { .. } => vec![Sym::from_f64(0.0); chain.nq()],
            }
        })
        .collect()
}

/// The IGM in its two stages: inputs `x`, `roots` (one per chain); outputs the radicands
/// (stage 1: per chain [`radicand_outputs`]), then every chain's joint coordinates from the
/// roots (K x C, row-major).
#[must_use]
pub fn igm(model: &ParallelModel) -> ParallelTraced {
    staged(|inputs| {
        let x = inputs.x(model, "x");
        let roots = inputs.group("roots", model.chains.len(), None);
        let mut data = ParallelData::<Sym>::new(model);
        compute_platform_pose(model, &mut data, &x);
        (
            radicands(model, &data),
            chain_joints(model, &data, &roots).concat(),
        )
    })
}

/// The workspace at the configuration `(x, chain_q)` with the chain Jacobians and their
/// inverses, as [`crate::runtime::parallel::prepare_chains`] leaves it (without the checks).
fn configured(model: &ParallelModel, x: &[Sym], chain_q: Vec<Vec<Sym>>) -> ParallelData<Sym> {
    configured_at(model, platform_pose(&model.motion, x), chain_q)
}

/// [`configured`] at the platform pose `platform`.
fn configured_at(
    model: &ParallelModel,
    platform: Frame<Sym>,
    chain_q: Vec<Vec<Sym>>,
) -> ParallelData<Sym> {
    let mut data = ParallelData::<Sym>::new(model);
    compute_platform_frame(model, &mut data, platform);
    data.q = chain_q;
    compute_chain_jacobians(model, &mut data);
    compute_closure_inverses(model, &mut data);
    data
}

fn at_configuration(inputs: &mut Inputs, model: &ParallelModel) -> (Vec<Sym>, ParallelData<Sym>) {
    let x = inputs.x(model, "x");
    let chain_q = inputs.chain_q(model, "chain_q");
    let data = configured(model, &x, chain_q);
    (x, data)
}

fn flat(m: &nalgebra::DMatrix<Sym>) -> Vec<Sym> {
    (0..m.nrows())
        .flat_map(|r| (0..m.ncols()).map(move |c| m[(r, c)]))
        .collect()
}

/// Per chain its closure Jacobian (C x C) and the traced inverse (C x C), row-major:
/// `2 K C²` outputs for the chain singularity checks.
fn chain_checks(model: &ParallelModel, data: &ParallelData<Sym>) -> Vec<Sym> {
    (0..model.chains.len())
        .flat_map(|i| {
            let mut out = flat(&closure_jacobian(model, data, i));
            out.extend(flat(&data.closure_inverse[i]));
            out
        })
        .collect()
}

/// `(J_e^b)^-1` and its inverse, row-major (`2 M²` outputs, the platform check). Needs
/// `compute_jacobian_inverse` first.
fn platform_check(data: &ParallelData<Sym>) -> Vec<Sym> {
    let mut out = flat(&data.jacobian_inverse);
    out.extend(flat(&inverse_small(&data.jacobian_inverse)));
    out
}

/// An upper bound of `cond_2(A)²` on the traced entries of `a` (n x n) and of its traced
/// inverse, as cheap as the trace allows (zeros and ones of the structure fold away):
/// - up to 3 x 3, `|A|_F^(2n) / det(A)²`, from the determinant that the adjugate inverse
///   already computed ([`determinant_small`]; hash-consing shares it): with the singular values
///   `s_1 >= ... >= s_n`, `cond_2 = s_1 / s_n = s_1 (s_1 ... s_(n-1)) / |det| <= s_1^n / |det|`
///   and `s_1 <= |A|_F`;
/// - beyond, `|A|_F² |A^-1|_F²`, the first bound of
///   [`crate::runtime::parallel::check_condition`].
///
/// Either way a bound at most [`crate::runtime::parallel::REGULAR_BOUND_SQUARED`] puts the
/// condition number at most half the threshold, where the interpreter's check passes (by its
/// own bound or by its SVD), so generated code calls that check only past the bound; a singular
/// matrix gives an infinite or NaN bound, which always calls it.
fn condition_bound_squared(a: &nalgebra::DMatrix<Sym>, inverse: &nalgebra::DMatrix<Sym>) -> Sym {
    let norm2 = |m: &nalgebra::DMatrix<Sym>| m.iter().fold(Sym::from_f64(0.0), |s, v| s + *v * *v);
    let a2 = norm2(a);
    match determinant_small(a) {
        Some(det) => (1..a.nrows()).fold(a2, |p, _| p * a2) / (det * det),
        None => a2 * norm2(inverse),
    }
}

/// The cheap bounds of the singularity checks, traced so that generated code runs the
/// interpreter's check only when a bound does not already prove the matrix regular: one per
/// chain, then, with `platform`, one for `(J_e^b)^-1` (after `compute_jacobian_inverse`).
/// They come after every other output, so the layouts before them stay as they were.
fn check_bounds(model: &ParallelModel, data: &ParallelData<Sym>, platform: bool) -> Vec<Sym> {
    let mut out: Vec<Sym> = (0..model.chains.len())
        .map(|i| {
            condition_bound_squared(&closure_jacobian(model, data, i), &data.closure_inverse[i])
        })
        .collect();
    if platform {
        out.push(condition_bound_squared(
            &data.jacobian_inverse,
            &inverse_small(&data.jacobian_inverse),
        ));
    }
    out
}

/// Appends to `out` what the generated singularity checks read, in the layout they expect:
/// the chain checks, with `platform` the platform check, then the bounds of both
/// ([`chain_checks`], [`platform_check`], [`check_bounds`]). One function, so no traced
/// function can forget a part.
fn append_checks(
    mut out: Vec<Sym>,
    model: &ParallelModel,
    data: &ParallelData<Sym>,
    platform: bool,
) -> Vec<Sym> {
    out.extend(chain_checks(model, data));
    if platform {
        out.extend(platform_check(data));
    }
    out.extend(check_bounds(model, data, platform));
    out
}

/// IIGM velocities: inputs `x`, `chain_q`, `xd`; outputs `qd` (M), then the chain checks and
/// their bounds.
#[must_use]
pub fn velocities(model: &ParallelModel) -> ParallelTraced {
    traced(|inputs| {
        let (x, mut data) = at_configuration(inputs, model);
        let xd = inputs.group("xd", model.dim(), None);
        let out: Vec<Sym> = compute_velocities(model, &mut data, &x, &xd)
            .iter()
            .copied()
            .collect();
        append_checks(out, model, &data, false)
    })
}

/// IIGM accelerations: inputs `x`, `chain_q`, `xd`, `xdd`; outputs `qdd` (M), chain checks
/// and their bounds.
#[must_use]
pub fn accelerations(model: &ParallelModel) -> ParallelTraced {
    traced(|inputs| {
        let (x, mut data) = at_configuration(inputs, model);
        let xd = inputs.group("xd", model.dim(), None);
        let xdd = inputs.group("xdd", model.dim(), None);
        let out: Vec<Sym> = compute_accelerations(model, &mut data, &x, &xd, &xdd)
            .iter()
            .copied()
            .collect();
        append_checks(out, model, &data, false)
    })
}

/// `(J_e^b)^-1`: inputs `x`, `chain_q`; outputs M² (row-major), chain and platform checks,
/// their bounds.
#[must_use]
pub fn jacobian_inverse(model: &ParallelModel) -> ParallelTraced {
    traced(|inputs| {
        let (_, mut data) = at_configuration(inputs, model);
        let out = flat(compute_jacobian_inverse(model, &mut data));
        append_checks(out, model, &data, true)
    })
}

/// Gravity compensation: inputs `x`, `chain_q`; outputs M, chain and platform checks, their
/// bounds.
#[must_use]
pub fn gravity(model: &ParallelModel) -> ParallelTraced {
    traced(|inputs| {
        let (_, mut data) = at_configuration(inputs, model);
        compute_jacobian_inverse(model, &mut data);
        let out: Vec<Sym> = compute_gravity(model, &mut data).iter().copied().collect();
        append_checks(out, model, &data, true)
    })
}

/// Inverse dynamics: inputs `x`, `chain_q`, `xd`, `xdd`; outputs M, chain and platform checks,
/// their bounds.
#[must_use]
pub fn inverse_dynamics(model: &ParallelModel) -> ParallelTraced {
    traced(|inputs| {
        let (x, mut data) = at_configuration(inputs, model);
        let xd = inputs.group("xd", model.dim(), None);
        let xdd = inputs.group("xdd", model.dim(), None);
        compute_jacobian_inverse(model, &mut data);
        let out: Vec<Sym> = compute_inverse_dynamics(model, &mut data, &x, &xd, &xdd)
            .iter()
            .copied()
            .collect();
        append_checks(out, model, &data, true)
    })
}

/// Potential energy: inputs `x`, `chain_q`; 1 output.
#[must_use]
pub fn energy(model: &ParallelModel) -> ParallelTraced {
    traced(|inputs| {
        let x = inputs.x(model, "x");
        let chain_q = inputs.chain_q(model, "chain_q");
        let mut data = ParallelData::<Sym>::new(model);
        compute_platform_pose(model, &mut data, &x);
        data.q = chain_q;
        vec![potential_energy(model, &mut data)]
    })
}

/// The controller tick: inputs `x`, `roots`, `xd`, `xdd`; outputs the radicands (stage 1, as
/// [`igm`]), then the actuated coordinates `q` (M, angles not wrapped), `qd` (M), `qdd` (M),
/// `(J_e^b)^-1` (M²), gravity (M), then the chain and platform checks and their bounds
/// (`check_bounds`). One graph, so the IGM,
/// IIGM and statics share their subexpressions; the passive angles are not outputs, so only
/// their sines and cosines are computed (see `super::rewrite`).
#[must_use]
pub fn tick(model: &ParallelModel) -> ParallelTraced {
    staged(|inputs| {
        let x = inputs.x(model, "x");
        let roots = inputs.group("roots", model.chains.len(), None);
        let xd = inputs.group("xd", model.dim(), None);
        let xdd = inputs.group("xdd", model.dim(), None);
        let mut data = ParallelData::<Sym>::new(model);
        compute_platform_pose(model, &mut data, &x);
        let stage1 = radicands(model, &data);
        let chain_q = chain_joints(model, &data, &roots);
        let mut data = configured(model, &x, chain_q.clone());
        // P U S chains: the accelerations from their rods, without the chains' Jd.
        let qdd: Vec<Sym> = if has_rod_chains(model) {
            let qd: Vec<Sym> = compute_velocities(model, &mut data, &x, &xd)
                .iter()
                .copied()
                .collect();
            rod_accelerations(model, &data, &roots, &qd, [&x, &xd, &xdd])
        } else {
            compute_accelerations(model, &mut data, &x, &xd, &xdd)
                .iter()
                .copied()
                .collect()
        };
        let mut out: Vec<Sym> = model
            .chains
            .iter()
            .zip(&chain_q)
            .flat_map(|(chain, q)| q[..chain.actuated].to_vec())
            .collect();
        out.extend(data.qd().iter().copied());
        out.extend(qdd);
        out.extend(flat(compute_jacobian_inverse(model, &mut data)));
        out.extend(compute_gravity(model, &mut data).iter().copied());
        (stage1, append_checks(out, model, &data, true))
    })
}

/// The DGM's loop closure: inputs `q` (M), the platform of the state (`state.rotation` for a
/// spherical platform, `state.position` for a planar one, both for a spatial or a rotating
/// planar one) and
/// `state.chain_q` (its actuated
/// entries are not read: `q` replaces them); outputs the residual (N = K C) and its Jacobian
/// (N², row-major), traced together so they share the chains' forward kinematics.
#[must_use]
pub fn loop_closure(model: &ParallelModel) -> ParallelTraced {
    traced(|inputs| {
        let q = inputs.group("q", model.dim(), None);
        let platform = match &model.motion {
            PlatformMotion::Spherical { centre } => {
                rotation_frame(inputs, centre, "state.rotation")
            }
            PlatformMotion::Planar => {
                let p = inputs.group("state.position", 3, None);
                Frame {
                    rot: Matrix3::identity(),
                    pos: Vector3::new(p[0], p[1], Sym::from_f64(0.0)),
                }
            }
            // The orientation is the constant of the description, not an input.
            PlatformMotion::Translational { rotation } => {
                let p = inputs.group("state.position", 3, None);
                Frame {
                    rot: rotation.map(Sym::from_f64),
                    pos: Vector3::new(p[0], p[1], p[2]),
                }
            }
            PlatformMotion::Spatial => {
                let r = inputs.group("state.rotation", 3, Some(3));
                let p = inputs.group("state.position", 3, None);
                Frame {
                    rot: Matrix3::from_row_slice(&r),
                    pos: Vector3::new(p[0], p[1], p[2]),
                }
            }
            // The rotation as the state holds it (a turn about z, retracted on the left);
            // O_e stays in the plane.
            PlatformMotion::PlanarRotating => {
                let r = inputs.group("state.rotation", 3, Some(3));
                let p = inputs.group("state.position", 3, None);
                Frame {
                    rot: Matrix3::from_row_slice(&r),
                    pos: Vector3::new(p[0], p[1], Sym::from_f64(0.0)),
                }
            }
        };
        let mut chains = inputs.chain_q(model, "state.chain_q");
        let mut row = 0;
        for (chain, c) in model.chains.iter().zip(&mut chains) {
            c[..chain.actuated].copy_from_slice(&q[row..row + chain.actuated]);
            row += chain.actuated;
        }
        let mut data = ParallelData::<Sym>::new(model);
        let mut out: Vec<Sym> = loop_residual(model, &mut data, &platform, &chains)
            .iter()
            .copied()
            .collect();
        out.extend(flat(&loop_jacobian(model, &mut data, &platform, &chains)));
        out
    })
}

/// The platform pose of a DGM seed: inputs `x`; outputs `R_e^b` (9, row-major) and `O_e` (3).
#[must_use]
pub fn seed_pose(model: &ParallelModel) -> ParallelTraced {
    traced(|inputs| {
        let x = inputs.x(model, "x");
        let f = platform_pose(&model.motion, &x);
        let mut out: Vec<Sym> = (0..3)
            .flat_map(|r| (0..3).map(move |c| (r, c)))
            .map(|(r, c)| f.rot[(r, c)])
            .collect();
        out.extend(f.pos.iter().copied());
        out
    })
}

/// A spherical platform's pose with its rotation an input (`name`, rows) about `centre`.
fn rotation_frame(inputs: &mut Inputs, centre: &Vector3<f64>, name: &'static str) -> Frame<Sym> {
    let r = inputs.group(name, 3, Some(3));
    Frame {
        rot: Matrix3::from_row_slice(&r),
        pos: centre.map(Sym::from_f64),
    }
}

/// True when the generated `dgm_from` has the reduced solve
/// ([`crate::runtime::parallel::solve_reduced`]): a spherical platform whose chains all have
/// the closed-form IGM of eq. 11, with the slider (the first joint) as the only actuated one.
#[must_use]
pub fn has_reduced_dgm(model: &ParallelModel) -> bool {
    matches!(model.motion, PlatformMotion::Spherical { .. }) && has_rod_chains(model)
}

/// The platform pose of the reduced DGM: the spherical centre, rotation input `rotation`.
fn reduced_frame(inputs: &mut Inputs, model: &ParallelModel) -> Frame<Sym> {
    let centre = match &model.motion {
        PlatformMotion::Spherical { centre } => *centre,
        // Not emitted: callers check `has_reduced_dgm`.
        PlatformMotion::Planar
        | PlatformMotion::PlanarRotating
        | PlatformMotion::Spatial
        | PlatformMotion::Translational { .. } => Vector3::zeros(),
    };
    rotation_frame(inputs, &centre, "rotation")
}

/// The reduced DGM's equations: inputs `q`, `rotation`, `roots`; outputs per chain the
/// radicand of eq. 11 (stage 1), then from their roots the residual `q_IGM(R) - q` (M), the
/// Newton step `-J_e^b (q_IGM(R) - q)` (M), and for the solution the squared condition bound
/// (1), `q_IGM(R)` (M) and the step's matrix `N = -J_e^b` by rows (M x M), all from the
/// chains' rods ([`reduced_newton_step`], [`reduced_condition_bound_squared`]): no passive
/// angle, no chain Jacobian. The step is linear in the residual, so column j of `N` is the
/// step of the unit residual `e_j`: the same trace, whose zeros fold away.
#[must_use]
pub fn reduced_equations(model: &ParallelModel) -> ParallelTraced {
    staged(|inputs| {
        let q = inputs.group("q", model.dim(), None);
        let platform = reduced_frame(inputs, model);
        let roots = inputs.group("roots", model.chains.len(), None);
        let mut data = ParallelData::<Sym>::new(model);
        compute_platform_frame(model, &mut data, platform);
        let stage1 = radicands(model, &data);
        let chain_q = chain_joints(model, &data, &roots);
        let actuated: Vec<Sym> = model
            .chains
            .iter()
            .zip(&chain_q)
            .flat_map(|(chain, c)| c[..chain.actuated].to_vec())
            .collect();
        let residual: Vec<Sym> = actuated.iter().zip(&q).map(|(a, b)| *a - *b).collect();
        let step = reduced_newton_step(model, &data, &roots, &residual);
        let m = residual.len();
        let columns: Vec<[Sym; 3]> = (0..m)
            .map(|j| {
                let unit: Vec<Sym> = (0..m)
                    .map(|i| Sym::from_f64(if i == j { 1.0 } else { 0.0 }))
                    .collect();
                reduced_newton_step(model, &data, &roots, &unit)
            })
            .collect();
        let mut out = residual;
        out.extend(step);
        out.push(reduced_condition_bound_squared(model, &data, &roots));
        out.extend(actuated);
        out.extend((0..3).flat_map(|i| columns.iter().map(move |c| c[i])));
        (stage1, out)
    })
}

/// The IGM's joint coordinates at the reduced DGM's solution: inputs `rotation`, `roots`;
/// outputs every chain's joints (K x C, row-major, angles not wrapped).
#[must_use]
pub fn reduced_joints(model: &ParallelModel) -> ParallelTraced {
    traced(|inputs| {
        let platform = reduced_frame(inputs, model);
        let roots = inputs.group("roots", model.chains.len(), None);
        let mut data = ParallelData::<Sym>::new(model);
        compute_platform_frame(model, &mut data, platform);
        chain_joints(model, &data, &roots).concat()
    })
}

/// The Delta's closed-form DGM ([`crate::runtime::parallel::dgm_three_spheres`]): inputs `q`
/// (M) and `modes` (the two roots of the trilateration, rows of `O_e`); outputs the three
/// sphere centres (9, rows; phase 1, from `q` alone), then per mode every chain's joints (2 K
/// C, row-major: `q_i`, then the passive joints along the rod, not wrapped). The elbows'
/// `sin_cos(q_i)` are shared by the centres and the passive joints.
#[must_use]
pub fn three_sphere_dgm(model: &ParallelModel) -> ParallelTraced {
    use crate::runtime::parallel::{passive_at, sphere_centres};
    traced(|inputs| {
        let q = inputs.group("q", model.dim(), None);
        let names: Vec<String> = model
            .chains
            .iter()
            .map(|c| format!("{}_{}", c.name, c.serial.joints[0].name))
            .collect();
        inputs.name_last(names.into_iter());
        let modes = inputs.group("modes", 2, Some(3));
        let mut out: Vec<Sym> = sphere_centres(model, &q)
            .iter()
            .flat_map(|c| [c.x, c.y, c.z])
            .collect();
        let mut data = ParallelData::<Sym>::new(model);
        for o in modes.chunks(3) {
            compute_platform_pose(model, &mut data, o);
            for (i, chain) in model.chains.iter().enumerate() {
                let c = model.motion.closure_dim();
                let mut joints = vec![Sym::from_f64(0.0); c];
                joints[0] = q[i];
                if let Some(p) = passive_at(model, &data, i, q[i]) {
                    joints[1..3].copy_from_slice(&p);
                }
                debug_assert_eq!(chain.nq(), 3);
                out.extend(joints);
            }
        }
        out
    })
}
