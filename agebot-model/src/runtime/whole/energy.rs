//! The whole robot's potential energy.

use super::Workspace;
use crate::model::{PartId, Robot};
use crate::runtime::parallel::potential_energy as parallel_energy;
use crate::runtime::potential_energy as serial_energy;

/// The gravitational potential energy of the whole robot at the last [`Workspace::place`],
/// `V = -sum m g . c` over every moving body in the world frame, J (zero with every mass at
/// the world origin). Each part's energy in its own base frame, with the gravity it feels
/// there, differs from its world energy by `-M g . p_base` (its mass `M` lifted to its base
/// origin), which is added. [`super::gravity`] is its gradient over the actuators.
#[must_use]
pub fn potential_energy(robot: &Robot, ws: &mut Workspace) -> f64 {
    let g = ws.gravity;
    let mut v = 0.0;
    for &id in &robot.composition.order {
        match id {
            PartId::Serial(i) => {
                let slot = &mut ws.serial[i];
                let q = slot.q.clone();
                let mass = slot.model.moving_mass();
                v += serial_energy(&slot.model, &mut slot.data, &q) - mass * g.dot(&slot.base.pos);
            }
            PartId::Parallel(i) => {
                let slot = &mut ws.parallel[i];
                let mass = slot.model.moving_mass();
                v += parallel_energy(&slot.model, &mut slot.data) - mass * g.dot(&slot.base.pos);
            }
        }
    }
    v
}
