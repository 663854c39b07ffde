//! The exact hybrid statics of the whole robot.

use super::Workspace;
use crate::math::Frame;
use crate::model::{PartId, Robot, Site};
use crate::runtime::add_point_load;
use crate::runtime::compute_gravity as serial_gravity;
use crate::runtime::parallel::{
    LoadBody, PointLoad, compute_gravity as parallel_gravity, point_load_forces,
};
use nalgebra::Vector3;

/// The mass of a part and everything mounted on it, with its first moment, in the world.
#[derive(Clone, Copy, Debug, Default)]
struct Subtree {
    /// kg.
    mass: f64,
    /// `sum m c` over the bodies, kg m, in the world frame.
    moment: Vector3<f64>,
}

impl Subtree {
    fn add(&mut self, mass: f64, at: Vector3<f64>) {
        self.mass += mass;
        self.moment += at * mass;
    }

    fn centre(&self) -> Vector3<f64> {
        if self.mass > 0.0 {
            self.moment / self.mass
        } else {
            Vector3::zeros()
        }
    }
}

/// The whole robot's actuator forces that hold it still against gravity, in the order of
/// [`Robot::actuated_names`] (N for prismatic, N m for revolute actuators), at the last
/// [`Workspace::place`].
///
/// Each part holds its own weight, felt in its base frame (the world's gravity turned by its
/// mount: [`crate::runtime::compute_gravity`], or eqs. 27–34 for a parallel part), and, for
/// every part mounted on it, the weight of that part's whole subtree at its current
/// configuration. Why a single force is exact: the subtree is at rest, so the mount transmits
/// exactly its total weight `M g`, and a force whose line passes through the subtree's centre
/// of gravity `c` has the same moment about every point as the weights of its bodies. The
/// part's joints hold it by the transposed Jacobian of `c` on the mount's body (eq. 18 for a
/// serial part; eqs. 30–34 with the load's chain or platform for a parallel one). Summed, this
/// is `dV/dq` of the whole robot ([`super::potential_energy`]), which the tests check by
/// finite differences.
#[must_use]
pub fn gravity(robot: &Robot, ws: &mut Workspace) -> Vec<f64> {
    let subtrees = subtrees(robot, ws);
    let g_world = ws.gravity;
    let mut out = Vec::new();
    for &id in &robot.composition.order {
        let base = ws.base_frame(id);
        let g_local = base.rot.transpose() * g_world;
        // The loads of the parts mounted on this one, in its base frame: the force its joints
        // apply, `-M g`, at the subtree's centre of gravity.
        let loads: Vec<(Site, Vector3<f64>, Vector3<f64>)> = robot
            .composition
            .children(id)
            .map(|m| {
                let s = subtrees[index(robot, m.part)];
                let point = inverse_point(&base, &s.centre());
                (m.site, point, g_local * -s.mass)
            })
            .collect();
        match id {
            PartId::Serial(i) => {
                let slot = &mut ws.serial[i];
                let mut tau: Vec<f64> = serial_gravity(&slot.model, &mut slot.data, &slot.q)
                    .iter()
                    .copied()
                    .collect();
                for (site, point, force) in &loads {
                    if let Site::SerialFrame(k) = site {
                        add_point_load(&slot.model, &slot.data, *k, point, force, &mut tau);
                    }
                }
                out.extend(tau);
            }
            PartId::Parallel(i) => {
                let slot = &mut ws.parallel[i];
                let own: Vec<f64> = parallel_gravity(&slot.model, &mut slot.data)
                    .iter()
                    .copied()
                    .collect();
                let point_loads: Vec<PointLoad> = loads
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
                let held = point_load_forces(&slot.model, &slot.data, &point_loads);
                out.extend(own.iter().zip(&held).map(|(a, b)| a + b));
            }
        }
    }
    out
}

/// A point of the world in the frame `frame` (`t_world_frame`).
fn inverse_point(frame: &Frame<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    frame.rot.transpose() * (p - frame.pos)
}

/// Index of a part in file order (serial parts first), for per-part tables.
fn index(robot: &Robot, id: PartId) -> usize {
    match id {
        PartId::Serial(i) => i,
        PartId::Parallel(i) => robot.serial.len() + i,
    }
}

/// Every part's subtree (the part and all mounted on it, recursively), children first.
fn subtrees(robot: &Robot, ws: &Workspace) -> Vec<Subtree> {
    let mut out = vec![Subtree::default(); robot.serial.len() + robot.parallel.len()];
    for &id in robot.composition.order.iter().rev() {
        let mut s = own_bodies(ws, id);
        for m in robot.composition.children(id) {
            let child = out[index(robot, m.part)];
            s.mass += child.mass;
            s.moment += child.moment;
        }
        out[index(robot, id)] = s;
    }
    out
}

/// The moving bodies of one part (with the payload it keeps), in the world.
fn own_bodies(ws: &Workspace, id: PartId) -> Subtree {
    let mut s = Subtree::default();
    match id {
        PartId::Serial(i) => {
            let slot = &ws.serial[i];
            let bodies = slot
                .model
                .links
                .iter()
                .chain(std::iter::once(&slot.model.payload));
            for (k, body) in bodies.enumerate() {
                s.add(
                    body.mass,
                    slot.base.transform_point(slot.data.centre_of_gravity(k)),
                );
            }
        }
        PartId::Parallel(i) => {
            let slot = &ws.parallel[i];
            for (c, chain) in slot.model.chains.iter().enumerate() {
                let t = slot.base.compose(&chain.base);
                let data = slot.data.chain(c);
                for (k, body) in chain.serial.links.iter().enumerate() {
                    s.add(body.mass, t.transform_point(data.centre_of_gravity(k)));
                }
            }
            let platform = slot.base.compose(slot.data.platform());
            s.add(
                slot.model.platform.mass,
                platform.transform_point(&slot.model.platform.cg),
            );
        }
    }
    s
}
