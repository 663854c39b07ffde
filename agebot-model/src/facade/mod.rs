//! The library's front door: load a robot, pick a part, evaluate it at a state.
//!
//! One shape for every part, serial, parallel or the whole robot (`all`): [`Robot::from_path`] (YAML, or a URDF file
//! imported as `agebot import` does), [`Robot::part`] giving a [`Part`] whose
//! [`Part::evaluate`] takes a [`State`] and returns an [`Evaluation`] whose fields carry the
//! names of the `agebot eval --json` contract's keys (docs/eval-json.md), and whose
//! [`Evaluation::to_json`] is exactly the object `agebot eval --json` prints (the command line
//! builds its output through this module). Errors are one type, [`Error`], whose message is
//! the command line's.
//!
//! ```
//! use agebot_model::{Robot, State};
//!
//! let robot = Robot::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.yaml"))?;
//! let mut arm = robot.part("arm")?;
//! let q = [0.1, -0.2, 0.3, -0.4, 0.5, -0.6];
//! let e = arm.evaluate(&State::joints(&q))?;
//! let e = e.serial().expect("the PUMA's arm is a serial part");
//! // At rest, the inverse dynamics is the gravity torque.
//! assert_eq!(e.inverse_dynamics.as_slice(), e.gravity.as_slice());
//! # Ok::<(), agebot_model::Error>(())
//! ```
//!
//! A part handle keeps its backend's workspace (the interpreter's `SerialData`, as
//! Pinocchio's `Data`) from one evaluation to the next. [`Part::evaluate`] returns every key of
//! the contract as owned values (vectors and matrices the size of the part, the joints' names),
//! so it allocates; a controller's loop calls [`SerialPart::tick`] or [`ParallelPart::tick`]
//! instead, which lend the tick's quantities from the workspace and allocate nothing after the
//! handle is made (see docs/library.md).

mod error;
pub mod json;
mod limits;
mod parallel;
mod part;
mod request;
mod robot;
mod serial;
mod simulate;
mod state;
mod tick;
mod whole;

pub use error::Error;
pub use limits::{LimitViolation, limit_violations};
pub use parallel::{ParallelEvaluation, ParallelPart};
pub use part::{Evaluation, Part, PartKind};
pub use request::expect_len;
pub use robot::{Robot, UrdfChain, part_list, unknown_part};
pub use serial::{SerialEvaluation, SerialPart};
pub use state::{Elbow, State};
pub use tick::{ParallelTick, SerialTick};
pub use whole::{ALL, PartPlacement, WholeEvaluation, WholePart};
