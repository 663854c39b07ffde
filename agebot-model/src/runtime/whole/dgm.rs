//! The whole robot's DGM: actuators to a configuration.

use super::{Configuration, WholeError, Workspace};
use crate::model::{PartId, Robot};
use crate::runtime::parallel::{ParallelData, dgm as parallel_dgm};

/// The configuration for the actuator coordinates `q` (the whole robot's order,
/// [`Robot::actuated_names`]): serial parts take theirs as they are, each parallel part runs
/// its DGM ([`crate::runtime::parallel::dgm`]) from its platform coordinates in `seed` (default
/// its `home`), which selects the assembly mode. The result is placed in `ws`.
///
/// # Errors
/// [`WholeError::Input`] for `q` of the wrong length or non-finite; [`WholeError::Part`] when a
/// parallel part's DGM finds no assembly near the seed.
pub fn dgm(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    seed: Option<&Configuration>,
) -> Result<Configuration, WholeError> {
    let n = robot.actuated_names().len();
    if q.len() != n {
        return Err(WholeError::Input {
            reason: format!("the robot has {n} actuators, {} values were given", q.len()),
        });
    }
    if q.iter().any(|v| !v.is_finite()) {
        return Err(WholeError::Input {
            reason: "an actuator coordinate is not a finite number".into(),
        });
    }
    let mut config = seed
        .cloned()
        .unwrap_or_else(|| Configuration::reference(robot));
    let mut offset = 0;
    for &id in &robot.composition.order {
        match id {
            PartId::Serial(i) => {
                let nq = robot.serial[i].nq();
                config.serial[i] = q[offset..offset + nq].to_vec();
                offset += nq;
            }
            PartId::Parallel(i) => {
                let model = &robot.parallel[i];
                let m = model.dim();
                let mut data = ParallelData::new(model);
                let solution = parallel_dgm(
                    model,
                    &mut data,
                    &q[offset..offset + m],
                    Some(&config.parallel[i]),
                )
                .map_err(|source| WholeError::Part {
                    part: model.name.clone(),
                    source,
                })?;
                config.parallel[i] = solution.x;
                offset += m;
            }
        }
    }
    ws.place(robot, &config)?;
    Ok(config)
}
