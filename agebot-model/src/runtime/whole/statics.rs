//! The exact hybrid statics of the whole robot, generic over the scalar so that the code
//! generator traces the same algorithm.

#[cfg(feature = "numeric")]
use super::Workspace;
use crate::math::{Frame, Real};
use crate::model::{Body, ParallelModel, PartId, Robot, SerialModel, Site};
use crate::runtime::parallel::{
    LoadBody, ParallelData, PointLoad, compute_chain_jacobians, compute_closure_inverses,
    compute_gravity_in as parallel_gravity, compute_jacobian_inverse, compute_platform_pose,
    point_load_forces,
};
use crate::runtime::{
    SerialData, add_point_load, compute_gravity_in as serial_gravity, forward_kinematics,
};
use nalgebra::Vector3;

/// The parts' models as the whole robot uses them: a serial part whose payload a mounted part
/// replaces has it dropped. Gravity comes from the world, not from these models.
#[derive(Clone, Debug)]
pub struct PartModels {
    /// `robot.serial`, adjusted.
    pub serial: Vec<SerialModel>,
    /// `robot.parallel`.
    pub parallel: Vec<ParallelModel>,
    /// The world's gravity (the root parts'), m/s².
    pub gravity: Vector3<f64>,
}

impl PartModels {
    /// The models of `robot`'s parts for the whole robot.
    #[must_use]
    pub fn new(robot: &Robot) -> Self {
        let serial = robot
            .serial
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let mut model = p.clone();
                if robot.payload_replaced(PartId::Serial(i)) {
                    model.payload = Body::massless();
                }
                model
            })
            .collect();
        let gravity = match robot.composition.order.first() {
            Some(PartId::Serial(i)) => robot.serial[*i].gravity,
            Some(PartId::Parallel(i)) => robot.parallel[*i].gravity,
            None => Vector3::zeros(),
        };
        Self {
            serial,
            parallel: robot.parallel.clone(),
            gravity,
        }
    }
}

/// A configuration of the whole robot in any scalar: each serial part's joints, each parallel
/// part's platform coordinates and its chains' joints (actuated first), parts in file order.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinates<T> {
    /// Joint coordinates per serial part.
    pub serial: Vec<Vec<T>>,
    /// Platform coordinates X per parallel part.
    pub parallel: Vec<Vec<T>>,
    /// Per parallel part, per chain, its joint coordinates.
    pub chains: Vec<Vec<Vec<T>>>,
}

/// The mass of a part and everything mounted on it, with its first moment, in the world.
#[derive(Clone, Copy, Debug)]
struct Subtree<T: Real> {
    /// kg.
    mass: f64,
    /// `sum m c` over the bodies, kg m, in the world frame.
    moment: Vector3<T>,
}

impl<T: Real> Subtree<T> {
    fn empty() -> Self {
        Self {
            mass: 0.0,
            moment: Vector3::zeros(),
        }
    }

    fn add(&mut self, mass: f64, at: Vector3<T>) {
        self.mass += mass;
        self.moment += at * T::from_f64(mass);
    }

    fn centre(&self) -> Vector3<T> {
        if self.mass > 0.0 {
            self.moment * T::from_f64(1.0 / self.mass)
        } else {
            Vector3::zeros()
        }
    }
}

/// A placed part's workspace (frames; parallel: chain Jacobians and closure inverses).
pub(super) enum PartData<T: Real> {
    Serial(Box<SerialData<T>>),
    Parallel(Box<ParallelData<T>>),
}

/// The whole robot's actuator forces that hold it still against gravity, in the order of
/// [`Robot::actuated_names`] (N for prismatic, N m for revolute actuators), at `c`.
///
/// Each part holds its own weight, felt in its base frame (the world's gravity turned by its
/// mount: [`crate::runtime::compute_gravity_in`], or eqs. 27–34 for a parallel part), and, for
/// every part mounted on it, the weight of that part's whole subtree at its current
/// configuration. Why a single force is exact: the subtree is at rest, so the mount transmits
/// exactly its total weight `M g`, and a force whose line passes through the subtree's centre
/// of gravity `c` has the same moment about every point as the weights of its bodies. The
/// part's joints hold it by the transposed Jacobian of `c` on the mount's body (eq. 18 for a
/// serial part; eqs. 30–34 with the load's chain or platform for a parallel one). Summed, this
/// is `dV/dq` of the whole robot ([`super::potential_energy`]), which the tests check by
/// finite differences.
///
/// No checks: `c` must be a valid configuration (the chains' joints close the loops, the
/// platforms are not singular), as [`Workspace::place`] establishes.
///
/// # Panics
/// If `c` does not match the robot's parts.
#[must_use]
pub fn hybrid_gravity<T: Real>(robot: &Robot, models: &PartModels, c: &Coordinates<T>) -> Vec<T> {
    let (bases, mut data) = place(robot, models, c);
    let subtrees = subtrees(robot, models, &bases, &data);
    let g_world = models.gravity.map(T::from_f64);
    let mut out = Vec::new();
    for &id in &robot.composition.order {
        let k = index(robot, id);
        let base = bases[k];
        let to_local = base.rot.transpose();
        let g_local = to_local * g_world;
        // The loads of the parts mounted on this one, in its base frame: the force its joints
        // apply, `-M g`, at the subtree's centre of gravity.
        let loads: Vec<(Site, Vector3<T>, Vector3<T>)> = robot
            .composition
            .children(id)
            .map(|m| {
                let s = &subtrees[index(robot, m.part)];
                let point = to_local * (s.centre() - base.pos);
                (m.site, point, g_local * T::from_f64(-s.mass))
            })
            .collect();
        match (id, data[k].as_mut()) {
            (PartId::Serial(i), Some(PartData::Serial(d))) => {
                let model = &models.serial[i];
                let mut tau: Vec<T> = serial_gravity(model, d, &c.serial[i], g_local)
                    .iter()
                    .copied()
                    .collect();
                for (site, point, force) in &loads {
                    if let Site::SerialFrame(f) = site {
                        add_point_load(model, d, *f, point, force, &mut tau);
                    }
                }
                out.extend(tau);
            }
            (PartId::Parallel(i), Some(PartData::Parallel(d))) => {
                let model = &models.parallel[i];
                let own: Vec<T> = parallel_gravity(model, d, g_local)
                    .iter()
                    .copied()
                    .collect();
                let point_loads: Vec<PointLoad<T>> = loads
                    .iter()
                    .filter_map(|(site, point, force)| {
                        let body = match *site {
                            Site::Platform => LoadBody::Platform,
                            Site::ChainFrame { chain, frame } => {
                                LoadBody::ChainLink { chain, frame }
                            }
                            Site::SerialFrame(_) => return None,
                        };
                        Some(PointLoad {
                            body,
                            point: *point,
                            force: *force,
                        })
                    })
                    .collect();
                let held = point_load_forces(model, d, &point_loads);
                out.extend(own.iter().zip(&held).map(|(a, b)| *a + *b));
            }
            _ => unreachable!("every part was placed above"),
        }
    }
    out
}

/// Every part placed at `c`, indexed as [`index`] (file order, serial parts first): its base
/// frame in the world and its workspace (serial: forward kinematics; parallel: platform pose,
/// chain Jacobians, closure inverses and `(J_e^b)^-1`), parents placed first. Straight-line.
#[allow(clippy::type_complexity)]
pub(super) fn place<T: Real>(
    robot: &Robot,
    models: &PartModels,
    c: &Coordinates<T>,
) -> (Vec<Frame<T>>, Vec<Option<PartData<T>>>) {
    let n_parts = robot.serial.len() + robot.parallel.len();
    let mut bases: Vec<Frame<T>> = vec![Frame::identity(); n_parts];
    let mut data: Vec<Option<PartData<T>>> = (0..n_parts).map(|_| None).collect();
    for &id in &robot.composition.order {
        let base = match robot.composition.mount_of(id) {
            Some(m) => {
                let parent = bases[index(robot, m.parent)];
                let site = site_frame(models, m.parent, &data[index(robot, m.parent)], m.site);
                parent.compose(&site).compose(&lift(&m.transform))
            }
            None => Frame::identity(),
        };
        bases[index(robot, id)] = base;
        data[index(robot, id)] = Some(match id {
            PartId::Serial(i) => {
                let model = &models.serial[i];
                let mut d = SerialData::new(model);
                forward_kinematics(model, &mut d, &c.serial[i]);
                PartData::Serial(Box::new(d))
            }
            PartId::Parallel(i) => {
                let model = &models.parallel[i];
                let mut d = ParallelData::new(model);
                compute_platform_pose(model, &mut d, &c.parallel[i]);
                d.q.clone_from(&c.chains[i]);
                compute_chain_jacobians(model, &mut d);
                compute_closure_inverses(model, &mut d);
                compute_jacobian_inverse(model, &mut d);
                PartData::Parallel(Box::new(d))
            }
        });
    }
    (bases, data)
}

/// The whole robot's static actuator forces at the last [`Workspace::place`]:
/// [`hybrid_gravity`] at its configuration.
#[cfg(feature = "numeric")]
#[must_use]
pub fn gravity(robot: &Robot, ws: &mut Workspace) -> Vec<f64> {
    let c = ws.coordinates();
    hybrid_gravity(robot, &ws.models, &c)
}

pub(super) fn lift<T: Real>(f: &Frame<f64>) -> Frame<T> {
    Frame {
        rot: f.rot.map(T::from_f64),
        pos: f.pos.map(T::from_f64),
    }
}

/// A site of a placed part, in the part's base frame.
pub(super) fn site_frame<T: Real>(
    models: &PartModels,
    part: PartId,
    data: &Option<PartData<T>>,
    site: Site,
) -> Frame<T> {
    match (part, data, site) {
        (_, Some(PartData::Serial(d)), Site::SerialFrame(k)) => *d.frame(k),
        (_, Some(PartData::Parallel(d)), Site::Platform) => *d.platform(),
        (PartId::Parallel(i), Some(PartData::Parallel(d)), Site::ChainFrame { chain, frame }) => {
            let base = lift(&models.parallel[i].chains[chain].base);
            base.compose(d.chain(chain).frame(frame))
        }
        // Validation pairs sites with their kind of part, and parents are placed first.
        _ => Frame::identity(),
    }
}

/// Index of a part in file order (serial parts first), for per-part tables.
pub(super) fn index(robot: &Robot, id: PartId) -> usize {
    match id {
        PartId::Serial(i) => i,
        PartId::Parallel(i) => robot.serial.len() + i,
    }
}

/// Every part's subtree (the part and all mounted on it, recursively), children first.
fn subtrees<T: Real>(
    robot: &Robot,
    models: &PartModels,
    bases: &[Frame<T>],
    data: &[Option<PartData<T>>],
) -> Vec<Subtree<T>> {
    let mut out: Vec<Subtree<T>> = (0..bases.len()).map(|_| Subtree::empty()).collect();
    for &id in robot.composition.order.iter().rev() {
        let k = index(robot, id);
        let mut s = own_bodies(models, id, &bases[k], &data[k]);
        for m in robot.composition.children(id) {
            let child = out[index(robot, m.part)];
            s.mass += child.mass;
            s.moment += child.moment;
        }
        out[k] = s;
    }
    out
}

/// The moving bodies of one part (with the payload it keeps), in the world.
fn own_bodies<T: Real>(
    models: &PartModels,
    id: PartId,
    base: &Frame<T>,
    data: &Option<PartData<T>>,
) -> Subtree<T> {
    let mut s = Subtree::empty();
    match (id, data) {
        (PartId::Serial(i), Some(PartData::Serial(d))) => {
            let model = &models.serial[i];
            let bodies = model.links.iter().chain(std::iter::once(&model.payload));
            for (k, body) in bodies.enumerate() {
                s.add(body.mass, base.transform_point(d.centre_of_gravity(k)));
            }
        }
        (PartId::Parallel(i), Some(PartData::Parallel(d))) => {
            let model = &models.parallel[i];
            for (c, chain) in model.chains.iter().enumerate() {
                let t = base.compose(&lift(&chain.base));
                let chain_data = d.chain(c);
                for (k, body) in chain.serial.links.iter().enumerate() {
                    s.add(
                        body.mass,
                        t.transform_point(chain_data.centre_of_gravity(k)),
                    );
                }
            }
            let platform = base.compose(d.platform());
            s.add(
                model.platform.mass,
                platform.transform_point(&model.platform.cg.map(T::from_f64)),
            );
        }
        _ => {}
    }
    s
}
