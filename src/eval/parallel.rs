//! `agebot eval` for a parallel part: from the platform pose (`--x`, IGM and IIGM) or from the
//! actuator positions (`--q`, the DGM from `--seed` and every assembly mode), through the
//! library's facade (agebot-model `facade`, which says which keys are always the
//! interpreter's).

use super::output::Object;
use crate::cli::EvalArgs;
use crate::report::Failure;
use agebot_model::ParallelPart;
use agebot_model::model::JointKind;

/// Evaluates a parallel part.
pub fn evaluate(mut part: ParallelPart<'_>, args: &EvalArgs) -> Result<Object, Failure> {
    let model = part.model();
    let m = model.dim();
    // Angle units are checked here, where the flags are; a vector of the wrong length is left
    // to the library, whose message names its length.
    let platform = |k: usize| {
        (
            model.motion.coordinate_names()[k].to_string(),
            model.motion.is_angle(k),
        )
    };
    if let Some(q) = &args.q
        && q.0.len() == m
    {
        let actuated: Vec<(String, bool)> = model
            .chains
            .iter()
            .flat_map(|c| {
                c.serial.joints[..c.actuated].iter().map(move |j| {
                    (
                        format!("{}.{}", c.name, j.name),
                        j.kind == JointKind::Revolute,
                    )
                })
            })
            .collect();
        q.check_units("q", |k| actuated[k].clone())
            .map_err(Failure::Request)?;
    }
    for (flag, values) in [("seed", &args.seed), ("x", &args.x)] {
        if let Some(v) = values
            && v.0.len() == m
        {
            v.check_units(flag, platform).map_err(Failure::Request)?;
        }
    }
    Ok(part.evaluate(&super::state(args))?.to_json())
}
