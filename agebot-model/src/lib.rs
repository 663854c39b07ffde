//! Robot descriptions, validation and the reference kineto-static models of agebot.
//!
//! - [`Robot`] (the [`facade`]): load a robot, pick a part, evaluate it, as `agebot eval` does
//!   (docs/library.md);
//! - [`description`]: the YAML as written (serde types), parsed with located errors;
//! - [`model`]: the checked, immutable model ([`model::Robot`]);
//! - [`runtime`]: the interpreter, the reference every other number is checked against;
//! - [`math`]: frames and the scalar trait the algorithms are generic over;
//! - [`trajectory`] and [`scenario`]: reference motions and their YAML description.
//!
//! ```
//! use agebot_model::model::Robot;
//! use agebot_model::runtime::{SerialData, compute_gravity};
//!
//! let yaml = r#"
//! name: pendulum
//! serial:
//!   - name: arm
//!     gravity: [0, -9.81, 0]
//!     joints:
//!       - {name: theta1, type: revolute, a: 1.0, link: {mass: 2.0}}
//! "#;
//! let robot = Robot::from_str("pendulum.yaml", yaml)?;
//! let arm = robot.serial_part("arm").unwrap();
//! let mut data = SerialData::new(arm);
//! // Horizontal link: 2 kg * 9.81 m/s² * 1 m.
//! let tau = compute_gravity(arm, &mut data, &[0.0]);
//! assert!((tau[0] - 19.62).abs() < 1e-12);
//! # Ok::<(), agebot_model::description::LoadError>(())
//! ```

#![warn(missing_docs)]

#[doc(hidden)]
#[path = "private.rs"]
pub mod __private;
pub mod backend;
#[cfg(feature = "codegen")]
pub mod codegen;
#[cfg(feature = "numeric")]
pub mod comparison;
pub mod description;
pub mod diagnostics;
#[cfg(feature = "numeric")]
pub mod facade;
pub mod math;
pub mod model;
pub mod runtime;
pub mod scenario;
pub mod simulation;
pub mod suggest;
#[cfg(feature = "numeric")]
pub mod sweep;
pub mod trajectory;
pub mod urdf;

#[cfg(feature = "numeric")]
pub use facade::{
    Elbow, Error, Evaluation, ParallelEvaluation, ParallelPart, ParallelTick, Part, PartKind,
    Robot, SerialEvaluation, SerialPart, SerialTick, State, UrdfChain, WholeEvaluation, WholePart,
};

/// docs/library.md's Rust quick start, run as a doctest.
#[cfg(all(doctest, feature = "numeric"))]
#[doc = include_str!("../../docs/library.md")]
pub struct LibraryDoc;
