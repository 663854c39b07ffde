//! The reachable workspace of a task group's frame, in the x–y plane of the world.

use crate::math::Frame;
use crate::model::{JointKind, PartId, PlatformMotion, Robot, Site, TaskSource};
use crate::runtime::whole::{Configuration, Workspace};
use std::collections::HashSet;

/// Cells per side of the grid the reached points are counted on.
pub const GRID: usize = 120;

/// The positions the frame reaches, as occupied cells of a grid over the x–y plane.
#[derive(Clone, Debug, PartialEq)]
pub struct Workspace2d {
    /// The task group whose frame is measured.
    pub group: String,
    /// The grid's lower-left corner, m.
    pub origin: [f64; 2],
    /// The side of a cell, m.
    pub cell: f64,
    /// The occupied cells, `(column, row)`, sorted.
    pub cells: Vec<(usize, usize)>,
    /// Their total area, m².
    pub area: f64,
    /// Configurations drawn, and how many were valid (reachable, not singular).
    pub drawn: usize,
    /// How many of them were valid.
    pub valid: usize,
}

/// Samples `draws` configurations uniformly (revolute joints over their `limits: position`
/// range, or over a turn without one; prismatic joints at zero: they move the frame out of the
/// plane; planar platforms over their chains' reach around `home`; spherical ones within 45°
/// of `home`), keeps those every part accepts (the parallel IGMs reach and are not singular),
/// and counts the grid cells that the frame of group `group` falls in (a `GRID`-cell grid over
/// the points' extent). A parallel part's configuration is kept only where its actuators are
/// within their position limits (the samples are platform poses, so the limits filter them);
/// the counted area converges from below as `draws` grows.
///
/// # Errors
/// An unknown group, or no valid configuration at all.
pub fn workspace(robot: &Robot, group: &str, draws: usize) -> Result<Workspace2d, String> {
    let Some(g) = robot.composition.task.iter().find(|g| g.name == group) else {
        return Err(format!(
            "robot `{}` has no task group `{group}`",
            robot.name
        ));
    };
    let frame_of = |ws: &Workspace| -> Frame<f64> {
        match &g.source {
            TaskSource::Part(PartId::Serial(i)) => ws.serial_frame(*i, robot.serial[*i].nq()),
            TaskSource::Part(id @ PartId::Parallel(_)) => ws.site_frame(*id, Site::Platform),
            TaskSource::Frame { part, site, .. } => ws.site_frame(*part, *site),
        }
    };
    let mut rng = 0x2545_f491_4f6c_dd1d_u64;
    let mut unit = move || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        #[allow(clippy::cast_precision_loss, reason = "a uniform sample in [-1, 1)")]
        let u = (rng >> 11) as f64 / (1u64 << 53) as f64;
        2.0 * u - 1.0
    };
    let mut ws = Workspace::new(robot);
    // Per actuator (in `Workspace::actuators` order): its joint where it drives a platform.
    let platform_actuators: Vec<Option<&crate::model::Joint>> = robot
        .composition
        .order
        .iter()
        .flat_map(|&id| match id {
            PartId::Serial(i) => vec![None; robot.serial[i].nq()],
            PartId::Parallel(i) => robot.parallel[i]
                .chains
                .iter()
                .flat_map(|c| c.serial.joints[..c.actuated].iter().map(Some))
                .collect(),
        })
        .collect();
    let mut points = Vec::new();
    for _ in 0..draws {
        let mut c = Configuration::reference(robot);
        for (i, p) in robot.serial.iter().enumerate() {
            for (k, j) in p.joints.iter().enumerate() {
                c.serial[i][k] = match (j.kind, j.limits.position) {
                    // Within the joint's position limits where it has them.
                    (JointKind::Revolute, Some((lower, upper))) => {
                        lower + (upper - lower) * 0.5 * (unit() + 1.0)
                    }
                    (JointKind::Revolute, None) => std::f64::consts::PI * unit(),
                    (JointKind::Prismatic, _) => 0.0,
                };
            }
        }
        for (i, p) in robot.parallel.iter().enumerate() {
            let spread = match p.motion {
                PlatformMotion::Planar | PlatformMotion::Translational { .. } => p
                    .chains
                    .iter()
                    .map(|ch| ch.serial.reach())
                    .fold(0.0, f64::max),
                PlatformMotion::Spherical { .. } => std::f64::consts::FRAC_PI_4,
                // Metres and radians alike: a small box about home, where a Gough–Stewart
                // platform or a hexaglide still assembles.
                PlatformMotion::Spatial => 0.05,
                // The origin over the chains' reach, the turn below (radians, not metres).
                PlatformMotion::PlanarRotating => p
                    .chains
                    .iter()
                    .map(|ch| ch.serial.reach())
                    .fold(0.0, f64::max),
            };
            for (k, v) in c.parallel[i].iter_mut().enumerate() {
                let spread = if matches!(p.motion, PlatformMotion::PlanarRotating) && k == 2 {
                    std::f64::consts::FRAC_PI_4
                } else {
                    spread
                };
                *v += spread * unit();
            }
        }
        let within_limits = |ws: &Workspace| {
            ws.actuators(robot)
                .iter()
                .zip(&platform_actuators)
                // A revolute actuator's wrapped angle counts a turn up or down as the same.
                .all(|(q, j)| {
                    j.is_none_or(|j| {
                        let l = &j.limits;
                        l.admits_position(l.turned_into_limits(*q, j.kind))
                    })
                })
        };
        if ws.place(robot, &c).is_ok() && within_limits(&ws) {
            let f = frame_of(&ws);
            points.push([f.pos.x, f.pos.y]);
        }
    }
    if points.is_empty() {
        return Err(format!(
            "no valid configuration of robot `{}` was found",
            robot.name
        ));
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &points {
        for a in 0..2 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    #[allow(clippy::cast_precision_loss, reason = "a small grid size")]
    let cell = ((hi[0] - lo[0]).max(hi[1] - lo[1]) / GRID as f64).max(1e-9);
    let mut cells: HashSet<(usize, usize)> = HashSet::new();
    for p in &points {
        #[allow(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "non-negative cell indices within the grid"
        )]
        let index = |a: usize| (((p[a] - lo[a]) / cell).floor() as usize).min(GRID - 1);
        cells.insert((index(0), index(1)));
    }
    let mut cells: Vec<_> = cells.into_iter().collect();
    cells.sort_unstable();
    #[allow(clippy::cast_precision_loss, reason = "cell counts are small")]
    let area = cells.len() as f64 * cell * cell;
    Ok(Workspace2d {
        group: group.to_string(),
        origin: lo,
        cell,
        cells,
        area,
        drawn: draws,
        valid: points.len(),
    })
}
