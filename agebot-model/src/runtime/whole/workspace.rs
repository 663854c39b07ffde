//! The whole robot placed in the world at a configuration.

use super::WholeError;
use super::statics::{Coordinates, PartModels};
use crate::math::Frame;
use crate::model::{ParallelModel, PartId, Robot, SerialModel, Site};
use crate::runtime::parallel::{ParallelData, compute_configuration};
use crate::runtime::{SerialData, forward_kinematics};
use nalgebra::Vector3;

/// A configuration of the whole robot: each part's own coordinates, parts in file order
/// (`serial[i]` are the joint coordinates of `robot.serial[i]`, `parallel[i]` the platform
/// coordinates X of `robot.parallel[i]`).
#[derive(Clone, Debug, PartialEq)]
pub struct Configuration {
    /// Joint coordinates of each serial part (rad or m).
    pub serial: Vec<Vec<f64>>,
    /// Platform coordinates of each parallel part.
    pub parallel: Vec<Vec<f64>>,
}

impl Configuration {
    /// The reference configuration: serial joints at zero, platforms at their `home`.
    #[must_use]
    pub fn reference(robot: &Robot) -> Self {
        Self {
            serial: robot.serial.iter().map(|p| vec![0.0; p.nq()]).collect(),
            parallel: robot.parallel.iter().map(|p| p.home.clone()).collect(),
        }
    }

    /// The coordinates of one part.
    #[must_use]
    pub fn part(&self, id: PartId) -> &[f64] {
        match id {
            PartId::Serial(i) => &self.serial[i],
            PartId::Parallel(i) => &self.parallel[i],
        }
    }

    /// The coordinates of one part, to change.
    pub fn part_mut(&mut self, id: PartId) -> &mut Vec<f64> {
        match id {
            PartId::Serial(i) => &mut self.serial[i],
            PartId::Parallel(i) => &mut self.parallel[i],
        }
    }
}

pub(super) struct SerialSlot {
    /// The part's model with the payload a mounted part replaces dropped and, after
    /// [`Workspace::place`], the gravity it feels in its base frame.
    pub model: SerialModel,
    pub data: SerialData<f64>,
    /// `t_world_base`.
    pub base: Frame<f64>,
    pub q: Vec<f64>,
}

pub(super) struct ParallelSlot {
    /// The part's model with the gravity it feels (its chains' too), after a placement.
    pub model: ParallelModel,
    pub data: ParallelData<f64>,
    pub base: Frame<f64>,
    pub x: Vec<f64>,
}

/// Scratch space for the whole robot, allocated once per robot (the parts' own `Data` and
/// model copies whose gravity follows the configuration).
pub struct Workspace {
    pub(super) serial: Vec<SerialSlot>,
    pub(super) parallel: Vec<ParallelSlot>,
    /// The roots' gravity, in the world frame, m/s².
    pub(super) gravity: Vector3<f64>,
    /// The parts' models as the whole robot uses them.
    pub(super) models: PartModels,
}

impl Workspace {
    /// Scratch space for `robot`.
    #[must_use]
    pub fn new(robot: &Robot) -> Self {
        let serial = robot
            .serial
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let mut model = p.clone();
                if robot.payload_replaced(PartId::Serial(i)) {
                    model.payload = crate::model::Body::massless();
                }
                SerialSlot {
                    data: SerialData::new(&model),
                    model,
                    base: Frame::identity(),
                    q: vec![0.0; p.nq()],
                }
            })
            .collect();
        let parallel = robot
            .parallel
            .iter()
            .map(|p| ParallelSlot {
                model: p.clone(),
                data: ParallelData::new(p),
                base: Frame::identity(),
                x: p.home.clone(),
            })
            .collect();
        let models = PartModels::new(robot);
        Self {
            serial,
            parallel,
            gravity: models.gravity,
            models,
        }
    }

    /// The configuration of the last placement, with every chain's joints.
    #[must_use]
    pub fn coordinates(&self) -> Coordinates<f64> {
        Coordinates {
            serial: self.serial.iter().map(|s| s.q.clone()).collect(),
            parallel: self.parallel.iter().map(|p| p.x.clone()).collect(),
            chains: self
                .parallel
                .iter()
                .map(|p| {
                    (0..p.model.chains.len())
                        .map(|c| p.data.chain_q(c).to_vec())
                        .collect()
                })
                .collect(),
        }
    }

    /// Places every part at `config`, parents first: its base frame in the world, the gravity
    /// it feels there, its forward kinematics (serial) or IGM with the singularity checks
    /// (parallel, [`compute_configuration`]).
    ///
    /// # Errors
    /// [`WholeError::Input`] for coordinates of the wrong number or non-finite;
    /// [`WholeError::Part`] when a parallel part's configuration fails (unreachable, singular).
    pub fn place(&mut self, robot: &Robot, config: &Configuration) -> Result<(), WholeError> {
        check_lengths(robot, config)?;
        for &id in &robot.composition.order {
            let base = match robot.composition.mount_of(id) {
                Some(m) => self.site_frame(m.parent, m.site).compose(&m.transform),
                None => Frame::identity(),
            };
            let g = base.rot.transpose() * self.gravity;
            match id {
                PartId::Serial(i) => {
                    let slot = &mut self.serial[i];
                    slot.base = base;
                    slot.model.gravity = g;
                    slot.q.clone_from(&config.serial[i]);
                    forward_kinematics(&slot.model, &mut slot.data, &slot.q);
                }
                PartId::Parallel(i) => {
                    let slot = &mut self.parallel[i];
                    slot.base = base;
                    slot.model.gravity = g;
                    for c in &mut slot.model.chains {
                        c.serial.gravity = c.base.rot.transpose() * g;
                    }
                    slot.x.clone_from(&config.parallel[i]);
                    compute_configuration(&slot.model, &mut slot.data, &slot.x).map_err(
                        |source| WholeError::Part {
                            part: slot.model.name.clone(),
                            source,
                        },
                    )?;
                }
            }
        }
        Ok(())
    }

    /// `t_world_site`: the pose of a part's frame in the world, from the last placement.
    #[must_use]
    pub fn site_frame(&self, part: PartId, site: Site) -> Frame<f64> {
        match (part, site) {
            (PartId::Serial(i), Site::SerialFrame(k)) => {
                let s = &self.serial[i];
                s.base.compose(s.data.frame(k))
            }
            (PartId::Parallel(i), Site::Platform) => {
                let p = &self.parallel[i];
                p.base.compose(p.data.platform())
            }
            (PartId::Parallel(i), Site::ChainFrame { chain, frame }) => {
                let p = &self.parallel[i];
                let c = &p.model.chains[chain];
                p.base
                    .compose(&c.base)
                    .compose(p.data.chain(chain).frame(frame))
            }
            // Validation pairs sites with their kind of part.
            _ => Frame::identity(),
        }
    }

    /// `t_world_k`: frame `F_k` (`0..=nq`) of serial part `i` in the world, from the last
    /// placement.
    #[must_use]
    pub fn serial_frame(&self, i: usize, k: usize) -> Frame<f64> {
        let s = &self.serial[i];
        s.base.compose(s.data.frame(k))
    }

    /// Frame `F_k` (`0..=nq`) of chain `c` of parallel part `i` in the world, from the last
    /// placement.
    #[must_use]
    pub fn chain_frame(&self, i: usize, c: usize, k: usize) -> Frame<f64> {
        let p = &self.parallel[i];
        p.base
            .compose(&p.model.chains[c].base)
            .compose(p.data.chain(c).frame(k))
    }

    /// `t_world_base` of a part, from the last placement.
    #[must_use]
    pub fn base_frame(&self, part: PartId) -> Frame<f64> {
        match part {
            PartId::Serial(i) => self.serial[i].base,
            PartId::Parallel(i) => self.parallel[i].base,
        }
    }

    /// The gravity a part feels in its base frame, from the last placement, m/s².
    #[must_use]
    pub fn part_gravity(&self, part: PartId) -> Vector3<f64> {
        match part {
            PartId::Serial(i) => self.serial[i].model.gravity,
            PartId::Parallel(i) => self.parallel[i].model.gravity,
        }
    }

    /// The world's gravity (the root parts'), m/s².
    #[must_use]
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// The actuator coordinates of the last placement, in the whole robot's order.
    #[must_use]
    pub fn actuators(&self, robot: &Robot) -> Vec<f64> {
        let mut q = Vec::new();
        for &id in &robot.composition.order {
            match id {
                PartId::Serial(i) => q.extend_from_slice(&self.serial[i].q),
                PartId::Parallel(i) => q.extend(self.parallel[i].data.q().iter().copied()),
            }
        }
        q
    }

    /// The passive joint coordinates of parallel part `i`, chain by chain, from the last
    /// placement.
    #[must_use]
    pub fn passive(&self, i: usize) -> Vec<Vec<f64>> {
        let p = &self.parallel[i];
        p.model
            .chains
            .iter()
            .enumerate()
            .map(|(c, chain)| p.data.chain_q(c)[chain.actuated..].to_vec())
            .collect()
    }

    /// `(J_e^b)^-1` of parallel part `i` (rows: actuators, columns: platform velocity
    /// coordinates), from the last placement.
    #[must_use]
    pub fn jacobian_inverse(&self, i: usize) -> &nalgebra::DMatrix<f64> {
        self.parallel[i].data.jacobian_inverse()
    }
}

fn check_lengths(robot: &Robot, config: &Configuration) -> Result<(), WholeError> {
    let serial = robot.serial.iter().map(|p| (&p.name, p.nq()));
    let parallel = robot.parallel.iter().map(|p| (&p.name, p.dim()));
    let given = config.serial.iter().chain(&config.parallel);
    if config.serial.len() != robot.serial.len() || config.parallel.len() != robot.parallel.len() {
        return Err(WholeError::Input {
            reason: "the configuration does not match the robot's parts".into(),
        });
    }
    for ((name, n), v) in serial.chain(parallel).zip(given) {
        if v.len() != n {
            return Err(WholeError::Input {
                reason: format!("part `{name}` has {n} coordinates, {} were given", v.len()),
            });
        }
        if v.iter().any(|x| !x.is_finite()) {
            return Err(WholeError::Input {
                reason: format!("part `{name}`: a coordinate is not a finite number"),
            });
        }
    }
    Ok(())
}
