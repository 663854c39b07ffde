//! The samples of a simulation as CSV: one row per sample, units in the header.

use agebot_model::simulation::{Simulation, Tracking};
use std::path::Path;

/// The header: `t [s]`, the task coordinates, then per actuator its position, its static force
/// and its total force (`static theta1 [N m]`, `total theta1 [N m]`); with a controller, then
/// per actuator the tracking error and the applied force (`error theta1 [rad]`,
/// `applied theta1 [N m]`).
pub fn header(simulation: &Simulation, tracking: Option<&Tracking>) -> Vec<String> {
    let mut header = vec!["t [s]".to_string()];
    for (name, unit) in simulation
        .coordinates
        .iter()
        .zip(&simulation.coordinate_units)
    {
        header.push(format!("{name} [{unit}]"));
    }
    for a in &simulation.actuators {
        header.push(format!("q {} [{}]", a.name, a.position_unit));
    }
    for a in &simulation.actuators {
        header.push(format!("static {} [{}]", a.name, a.force_unit));
    }
    for a in &simulation.actuators {
        header.push(format!("total {} [{}]", a.name, a.force_unit));
    }
    if tracking.is_some() {
        for a in &simulation.actuators {
            header.push(format!("error {} [{}]", a.name, a.position_unit));
        }
        for a in &simulation.actuators {
            header.push(format!("applied {} [{}]", a.name, a.force_unit));
        }
    }
    header
}

/// Writes the CSV file. With a controller there is one row per sample of the torque-driven
/// run; the prescribed motion's columns of the rows after the motion (the hold) are those of
/// its last sample, at rest on the last point.
pub fn write(
    simulation: &Simulation,
    tracking: Option<&Tracking>,
    path: &Path,
) -> Result<(), String> {
    let mut w = csv::Writer::from_path(path).map_err(|e| e.to_string())?;
    w.write_record(header(simulation, tracking))
        .map_err(|e| e.to_string())?;
    let Some(tracking) = tracking else {
        for s in &simulation.samples {
            let row = std::iter::once(s.motion.t)
                .chain(s.motion.x.iter().copied())
                .chain(s.q.iter().copied())
                .chain(s.static_forces.iter().copied())
                .chain(s.total_forces.iter().copied())
                .map(|v| v.to_string());
            w.write_record(row).map_err(|e| e.to_string())?;
        }
        return w.flush().map_err(|e| e.to_string());
    };
    let last = simulation.samples.len().saturating_sub(1);
    for (i, t) in tracking.samples.iter().enumerate() {
        let Some(s) = simulation.samples.get(i.min(last)) else {
            break;
        };
        let row = std::iter::once(t.t)
            .chain(s.motion.x.iter().copied())
            .chain(s.q.iter().copied())
            .chain(s.static_forces.iter().copied())
            .chain(s.total_forces.iter().copied())
            .chain(t.error.iter().copied())
            .chain(t.torque.iter().copied())
            .map(|v| v.to_string());
        w.write_record(row).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}
