//! The samples of a simulation as CSV: one row per sample, units in the header.

use agebot_model::simulation::Simulation;
use std::path::Path;

/// The header: `t [s]`, the task coordinates, then per actuator its position, its static force
/// and its total force (`static theta1 [N m]`, `total theta1 [N m]`).
pub fn header(simulation: &Simulation) -> Vec<String> {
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
    header
}

/// Writes the CSV file.
pub fn write(simulation: &Simulation, path: &Path) -> Result<(), String> {
    let mut w = csv::Writer::from_path(path).map_err(|e| e.to_string())?;
    w.write_record(header(simulation))
        .map_err(|e| e.to_string())?;
    for s in &simulation.samples {
        let row = std::iter::once(s.motion.t)
            .chain(s.motion.x.iter().copied())
            .chain(s.q.iter().copied())
            .chain(s.static_forces.iter().copied())
            .chain(s.total_forces.iter().copied())
            .map(|v| v.to_string());
        w.write_record(row).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}
