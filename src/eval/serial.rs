//! `agebot eval` for a serial part: the flags as a library state, whose evaluation is the
//! JSON object (agebot-model `facade`).

use super::output::Object;
use crate::cli::EvalArgs;
use crate::report::Failure;
use agebot_model::SerialPart;
use agebot_model::model::JointKind;

/// Evaluates a serial part: the contract's keys, then the added ones.
pub fn evaluate(mut part: SerialPart<'_>, args: &EvalArgs) -> Result<Object, Failure> {
    let model = part.model();
    // An angle unit is checked against its coordinate here, where the flags are; a vector of
    // the wrong length is left to the library, whose message names its length.
    let joint = |k: usize| {
        let j = &model.joints[k];
        (j.name.clone(), j.kind == JointKind::Revolute)
    };
    let task = |k: usize| (model.task[k].name.clone(), model.task[k].axis.is_rotation());
    if let Some(x) = &args.x
        && x.0.len() == model.task.len()
    {
        x.check_units("x", task).map_err(Failure::Request)?;
    }
    for (flag, values) in [("q", &args.q), ("seed", &args.seed)] {
        if let Some(v) = values
            && v.0.len() == model.nq()
        {
            v.check_units(flag, joint).map_err(Failure::Request)?;
        }
    }
    Ok(part.evaluate(&super::state(args))?.to_json())
}
