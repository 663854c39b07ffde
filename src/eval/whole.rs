//! `agebot eval --part all`: the whole robot, every part mounted on its parent
//! (docs/robot-format.md "Composition"), from its whole task (`--x`, every task group's
//! coordinates in turn) or its actuators (`--q`, every part's in the order of
//! `actuated_names`), and with `--xd` the whole IIGM, through the library's facade
//! (agebot-model `facade::WholePart`). The per-part contract is unchanged; this adds `kind:
//! "robot"`.

use super::output::Object;
use crate::cli::{Backend, EvalArgs};
use crate::report::Failure;
use agebot_model::WholePart;
use agebot_model::model::JointKind;

/// Evaluates the whole robot with the interpreter.
pub fn evaluate(mut whole: WholePart<'_>, args: &EvalArgs) -> Result<Object, Failure> {
    if args.backend == Backend::Generated {
        return Err(Failure::Request(
            "the whole robot (--part all) is evaluated by the interpreter: generated code is per part; use --backend interpreted, or --part PART --backend generated".into(),
        ));
    }
    // Angle units are checked here, where the flags are; a vector of the wrong length is left
    // to the library, whose message names its length.
    if let Some(x) = &args.x {
        let (names, angles) = (whole.task_names(), whole.task_angles());
        if x.0.len() == names.len() {
            x.check_units("x", |k| (names[k].clone(), angles[k]))
                .map_err(Failure::Request)?;
        }
    }
    if let Some(q) = &args.q
        && args.x.is_none()
    {
        let (names, kinds) = (whole.actuated_names(), whole.model().actuated_kinds());
        if q.0.len() == names.len() {
            q.check_units("q", |k| (names[k].clone(), kinds[k] == JointKind::Revolute))
                .map_err(Failure::Request)?;
        }
    }
    Ok(whole.evaluate(&super::state(args))?.to_json())
}
