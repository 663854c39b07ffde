//! Which body carries each actuator's drive, and how that body moves.

use crate::math::Frame;
use crate::model::{PartId, Robot, Site};
use crate::runtime::whole::Workspace;

/// How the body that carries a drive moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum CarrierMotion {
    /// It is the ground (a root part's base).
    Ground,
    /// It moves without turning (a carriage).
    Translating,
    /// It turns: the drive's mass and reaction load the joints below it.
    Rotating,
}

impl CarrierMotion {
    /// The word printed in reports.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Ground => "ground",
            Self::Translating => "translating",
            Self::Rotating => "rotating",
        }
    }
}

/// An actuator's carrier.
#[derive(Clone, Debug, PartialEq)]
pub struct Carrier {
    /// The actuator (`arm.theta2`).
    pub actuator: String,
    /// The body its stator is fixed to (`arm.d1` for the link joint `d1` moves, `base` for
    /// a part's base frame, `ground`).
    pub body: String,
    /// How that body moved over the placements seen.
    pub motion: CarrierMotion,
}

/// The frame of the body that carries each actuator (the frame whose z axis is the actuated
/// joint's axis, fixed to the link before it), at the current placement of `ws`.
#[must_use]
pub fn carrier_frames(robot: &Robot, ws: &Workspace) -> Vec<(String, String, Frame<f64>)> {
    let mut out = Vec::new();
    for &id in &robot.composition.order {
        let mounted = robot.composition.mount_of(id);
        let base_body = || match mounted {
            Some(m) => site_name(robot, m.parent, m.site),
            None => "ground".to_string(),
        };
        match id {
            PartId::Serial(i) => {
                let p = &robot.serial[i];
                for (j, joint) in p.joints.iter().enumerate() {
                    let body = if j == 0 {
                        base_body()
                    } else {
                        format!("{}.{}", p.name, p.joints[j - 1].name)
                    };
                    let frame = ws.serial_frame(i, j);
                    out.push((format!("{}.{}", p.name, joint.name), body, frame));
                }
            }
            PartId::Parallel(i) => {
                let p = &robot.parallel[i];
                for (c, chain) in p.chains.iter().enumerate() {
                    for j in 0..chain.actuated {
                        let body = if j == 0 {
                            base_body()
                        } else {
                            format!(
                                "{}.{}.{}",
                                p.name,
                                chain.name,
                                chain.serial.joints[j - 1].name
                            )
                        };
                        let frame = ws.chain_frame(i, c, j);
                        let name =
                            format!("{}.{}.{}", p.name, chain.name, chain.serial.joints[j].name);
                        out.push((name, body, frame));
                    }
                }
            }
        }
    }
    out
}

/// Classifies each actuator's carrier from its frames at several placements (`frames[s][k]`:
/// placement `s`, actuator `k`): a body whose pose never changes is the ground, one whose
/// orientation never changes translates, any other rotates.
#[must_use]
pub fn carriers(names: &[(String, String)], frames: &[Vec<Frame<f64>>]) -> Vec<Carrier> {
    names
        .iter()
        .enumerate()
        .map(|(k, (actuator, body))| {
            let first = frames.first().map(|f| f[k]);
            let (mut turned, mut moved) = (0.0_f64, 0.0_f64);
            if let Some(first) = first {
                for f in frames {
                    turned = turned.max((f[k].rot - first.rot).amax());
                    moved = moved.max((f[k].pos - first.pos).amax());
                }
            }
            let motion = if turned > 1e-9 {
                CarrierMotion::Rotating
            } else if moved > 1e-9 {
                CarrierMotion::Translating
            } else {
                CarrierMotion::Ground
            };
            Carrier {
                actuator: actuator.clone(),
                body: body.clone(),
                motion,
            }
        })
        .collect()
}

/// `arm.flange`, `arm.theta2`, `scara.platform`, `scara.left.p1`: a site as `mounts[].on`
/// spells it.
#[must_use]
pub fn site_name(robot: &Robot, part: PartId, site: Site) -> String {
    let name = robot.part_name(part);
    match (part, site) {
        (PartId::Serial(i), Site::SerialFrame(k)) => {
            let p = &robot.serial[i];
            if k == p.nq() {
                format!("{name}.flange")
            } else {
                format!("{name}.{}", p.joints[k - 1].name)
            }
        }
        (PartId::Parallel(i), Site::ChainFrame { chain, frame }) => {
            let c = &robot.parallel[i].chains[chain];
            format!("{name}.{}.{}", c.name, c.serial.joints[frame - 1].name)
        }
        _ => format!("{name}.platform"),
    }
}
