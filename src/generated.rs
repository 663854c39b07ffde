//! The robots of `robots/` compiled in by `#[derive(Robot)]`, and the registry that lets
//! `agebot eval --backend generated` find them by the text of a description.
//!
//! A file is recognised by the hash of its content, so an edited file is refused rather than
//! answered by stale code.

use agebot_model::backend::{ParallelBackend, SerialBackend};

/// The AGEBOT arm, generated from `robots/agebot.yaml`.
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/agebot.yaml", part = "arm")]
pub struct AgebotArm;

/// The AGEBOT wrist (the paper's 3 x P U S spherical parallel wrist), generated from
/// `robots/agebot.yaml`.
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/agebot.yaml", part = "wrist")]
pub struct AgebotWrist;

/// The planar five-bar of `robots/five-bar.yaml` (a parallel part with a planar platform).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/five-bar.yaml", part = "five_bar")]
pub struct FiveBar;

/// The PUMA 560 arm of `robots/puma560.yaml` (6 revolute joints, spherical wrist).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/puma560.yaml", part = "arm")]
pub struct Puma560Arm;

/// The UR5 arm of `robots/ur5.yaml` (6 revolute joints, three parallel axes).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/ur5.yaml", part = "arm")]
pub struct Ur5Arm;

/// The UR5 as ROS's ur_description describes it, `robots/ur5.urdf`, imported from its URDF at
/// build time (base_link to tool0).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/ur5.urdf", tip = "tool0")]
pub struct Ur5UrdfArm;

/// The Franka Emika Panda of `robots/panda.yaml` (7 revolute joints, modified DH).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/panda.yaml", part = "arm")]
pub struct PandaArm;

/// The 6-P U S hexaglide of `robots/hexaglide.yaml` (a parallel part with a spatial platform).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/hexaglide.yaml", part = "platform")]
pub struct Hexaglide;

/// The rotary Delta of `robots/delta.yaml` (a translational platform, R U S arms).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/delta.yaml", part = "delta")]
pub struct Delta;

/// The linear Delta of `robots/linear-delta.yaml` (a translational platform, P U S arms).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/linear-delta.yaml", part = "delta")]
pub struct LinearDelta;

/// The 3-RRR of `robots/3rrr.yaml` (a rotating planar platform, R R legs).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/3rrr.yaml", part = "platform")]
pub struct ThreeRrr;

/// The carriage of the 2SCARA design (`robots/agebot-2scara.yaml`).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/agebot-2scara.yaml", part = "carriage")]
pub struct ScaraCarriage;

/// The 2SCARA design's planar five-bar, its two motors on the carriage.
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/agebot-2scara.yaml", part = "scara")]
pub struct ScaraFiveBar;

/// The 2SCARA design's last link, turned by the joint-4 drive at the five-bar's point.
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/agebot-2scara.yaml", part = "forearm")]
pub struct ScaraForearm;

/// The 2SCARA design's wrist (the same as the standard design's).
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/agebot-2scara.yaml", part = "wrist")]
pub struct ScaraWrist;

/// The whole standard AGEBOT (the wrist mounted on the arm): its exact hybrid statics.
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/agebot.yaml", part = "all")]
pub struct AgebotWhole;

/// The whole 2SCARA design: its exact hybrid statics.
#[derive(agebot_derive::Robot)]
#[robot(path = "robots/agebot-2scara.yaml", part = "all")]
pub struct ScaraWhole;

/// How to make the backend of a compiled-in part.
#[derive(Clone, Copy)]
pub enum Constructor {
    /// A serial part.
    Serial(fn() -> Box<dyn SerialBackend>),
    /// A parallel part.
    Parallel(fn() -> Box<dyn ParallelBackend>),
}

/// One compiled-in part.
pub struct Compiled {
    /// The description file, relative to the repository.
    pub file: &'static str,
    /// The part.
    pub part: &'static str,
    /// The hash of the file's text when it was compiled.
    pub source_hash: u64,
    /// The generated code behind the backend trait.
    pub backend: Constructor,
}

/// Every compiled-in part.
pub const COMPILED: &[Compiled] = &[
    Compiled {
        file: "robots/agebot.yaml",
        part: AgebotArm::PART,
        source_hash: AgebotArm::SOURCE_HASH,
        backend: Constructor::Serial(|| Box::new(AgebotArm)),
    },
    Compiled {
        file: "robots/agebot.yaml",
        part: AgebotWrist::PART,
        source_hash: AgebotWrist::SOURCE_HASH,
        backend: Constructor::Parallel(|| Box::new(AgebotWrist)),
    },
    Compiled {
        file: "robots/five-bar.yaml",
        part: FiveBar::PART,
        source_hash: FiveBar::SOURCE_HASH,
        backend: Constructor::Parallel(|| Box::new(FiveBar)),
    },
    Compiled {
        file: "robots/puma560.yaml",
        part: Puma560Arm::PART,
        source_hash: Puma560Arm::SOURCE_HASH,
        backend: Constructor::Serial(|| Box::new(Puma560Arm)),
    },
    Compiled {
        file: "robots/ur5.yaml",
        part: Ur5Arm::PART,
        source_hash: Ur5Arm::SOURCE_HASH,
        backend: Constructor::Serial(|| Box::new(Ur5Arm)),
    },
    Compiled {
        file: "robots/ur5.urdf",
        part: Ur5UrdfArm::PART,
        source_hash: Ur5UrdfArm::SOURCE_HASH,
        backend: Constructor::Serial(|| Box::new(Ur5UrdfArm)),
    },
    Compiled {
        file: "robots/panda.yaml",
        part: PandaArm::PART,
        source_hash: PandaArm::SOURCE_HASH,
        backend: Constructor::Serial(|| Box::new(PandaArm)),
    },
    Compiled {
        file: "robots/hexaglide.yaml",
        part: Hexaglide::PART,
        source_hash: Hexaglide::SOURCE_HASH,
        backend: Constructor::Parallel(|| Box::new(Hexaglide)),
    },
    Compiled {
        file: "robots/delta.yaml",
        part: Delta::PART,
        source_hash: Delta::SOURCE_HASH,
        backend: Constructor::Parallel(|| Box::new(Delta)),
    },
    Compiled {
        file: "robots/linear-delta.yaml",
        part: LinearDelta::PART,
        source_hash: LinearDelta::SOURCE_HASH,
        backend: Constructor::Parallel(|| Box::new(LinearDelta)),
    },
    Compiled {
        file: "robots/3rrr.yaml",
        part: ThreeRrr::PART,
        source_hash: ThreeRrr::SOURCE_HASH,
        backend: Constructor::Parallel(|| Box::new(ThreeRrr)),
    },
    Compiled {
        file: "robots/agebot-2scara.yaml",
        part: ScaraCarriage::PART,
        source_hash: ScaraCarriage::SOURCE_HASH,
        backend: Constructor::Serial(|| Box::new(ScaraCarriage)),
    },
    Compiled {
        file: "robots/agebot-2scara.yaml",
        part: ScaraFiveBar::PART,
        source_hash: ScaraFiveBar::SOURCE_HASH,
        backend: Constructor::Parallel(|| Box::new(ScaraFiveBar)),
    },
    Compiled {
        file: "robots/agebot-2scara.yaml",
        part: ScaraForearm::PART,
        source_hash: ScaraForearm::SOURCE_HASH,
        backend: Constructor::Serial(|| Box::new(ScaraForearm)),
    },
    Compiled {
        file: "robots/agebot-2scara.yaml",
        part: ScaraWrist::PART,
        source_hash: ScaraWrist::SOURCE_HASH,
        backend: Constructor::Parallel(|| Box::new(ScaraWrist)),
    },
];

fn find(hash: u64, part: &str) -> Option<Constructor> {
    COMPILED
        .iter()
        .find(|c| c.source_hash == hash && c.part == part)
        .map(|c| c.backend)
}

/// The generated backend for serial part `part` of a description whose text hashes to `hash`.
pub fn serial_backend(hash: u64, part: &str) -> Option<Box<dyn SerialBackend>> {
    match find(hash, part)? {
        Constructor::Serial(make) => Some(make()),
        Constructor::Parallel(_) => None,
    }
}

/// The generated backend for parallel part `part` of a description whose text hashes to `hash`.
pub fn parallel_backend(hash: u64, part: &str) -> Option<Box<dyn ParallelBackend>> {
    match find(hash, part)? {
        Constructor::Parallel(make) => Some(make()),
        Constructor::Serial(_) => None,
    }
}

/// A sentence listing the compiled-in files and parts, for error messages.
pub fn compiled_list() -> String {
    COMPILED
        .iter()
        .map(|c| format!("`{}` (part `{}`)", c.file, c.part))
        .collect::<Vec<_>>()
        .join(", ")
}
