//! A scenario through the facade: the motion's static and total actuator forces, as `agebot
//! simulate` computes them (paper Figs. 4–5), returned rather than written to files.

use super::{Error, Robot};
use crate::backend::{InterpretedParallel, InterpretedSerial};
use crate::scenario::Scenario;
use crate::simulation::{Simulation, simulate_parallel, simulate_serial, simulate_whole};
use std::path::Path;

impl Robot {
    /// Runs the scenario file at `path` on this robot with the interpreter: every sample's
    /// task coordinates, actuator positions, rates and accelerations, static and total
    /// actuator forces ([`Simulation`]; units and frames as `agebot simulate`'s CSV,
    /// docs/scenario-format.md). A scenario of a serial or parallel part runs on that part; one
    /// of a task group of the whole robot moves every part on its mount.
    ///
    /// # Errors
    /// [`Error::Load`] when the scenario cannot be read or does not fit the robot (each problem
    /// at its `file:line:column`); [`Error::Request`] when a sample cannot be evaluated (an
    /// unreachable or singular point), naming the time and the segment, as `agebot simulate`.
    pub fn simulate(&self, path: impl AsRef<Path>) -> Result<Simulation, Error> {
        let scenario = Scenario::from_path(path, self.model())?;
        self.simulate_scenario(&scenario)
    }

    /// [`Robot::simulate`] of a scenario already loaded (for this robot).
    ///
    /// # Errors
    /// As [`Robot::simulate`], [`Error::Request`] for a scenario of a part the robot has not.
    pub fn simulate_scenario(&self, scenario: &Scenario) -> Result<Simulation, Error> {
        let model = self.model();
        let mut quiet = |_: usize, _: usize| {};
        let result = if let Some(part) = model.serial_part(&scenario.part) {
            simulate_serial(
                part,
                &mut InterpretedSerial::new(part),
                scenario,
                &mut quiet,
            )
        } else if let Some(part) = model.parallel_part(&scenario.part) {
            simulate_parallel(
                part,
                &mut InterpretedParallel::new(part),
                scenario,
                &mut quiet,
            )
        } else if model
            .composition
            .task
            .iter()
            .any(|g| g.name == scenario.part)
        {
            simulate_whole(model, scenario, &mut quiet)
        } else {
            return Err(Error::request(
                self.file(),
                format!(
                    "scenario `{}` is for part `{}`, which robot `{}` has not",
                    scenario.name,
                    scenario.part,
                    self.name()
                ),
            ));
        };
        result.map_err(|e| Error::request(self.file(), e.to_string()))
    }
}
