//! `agebot eval --part all`: the whole robot, every part mounted on its parent
//! (docs/robot-format.md "Composition"), from its whole task (`--x`, every task group's
//! coordinates in turn) or its actuators (`--q`, every part's in the order of
//! `actuated_names`), and with `--xd` the whole IIGM. The per-part contract is unchanged; this
//! adds `kind: "robot"`.

use super::expect_len;
use super::output::{Object, rows, vector};
use crate::cli::{Backend, EvalArgs};
use crate::report::Failure;
use agebot_model::model::{JointKind, PartId, Robot};
use agebot_model::runtime::whole::{
    Workspace, actuator_dynamics, dgm, forward_dynamics, gravity, igm, potential_energy,
    task_jacobian, task_motion, task_values,
};
use serde_json::Value;

/// For every whole-robot task coordinate (groups in turn), whether it is an angle.
fn task_angles(robot: &Robot) -> Vec<bool> {
    robot
        .composition
        .task
        .iter()
        .flat_map(|g| robot.task_angles(g))
        .collect()
}

/// The whole robot's dynamics over every actuator at the evaluated state (the configuration,
/// moving with `--xd` when given, else at rest): `mass_matrix`, `nonlinear_effects`, and with
/// `--tau` `forward_dynamics`. Where they are undefined (an actuator or Euler-angle
/// singularity) the first two are left out, and `--tau` is refused.
fn insert_dynamics(
    robot: &Robot,
    args: &EvalArgs,
    ws: &mut Workspace,
    config: &agebot_model::runtime::whole::Configuration,
    out: &mut Object,
) -> Result<(), Failure> {
    let n = robot.actuated_names().len();
    // `evaluate` checked --tau's length.
    let ud = match (&args.x, &args.xd) {
        // The configuration's rates for the task's: xdd does not enter them.
        (Some(x), Some(xd)) => {
            let zero = vec![0.0; xd.0.len()];
            task_motion(robot, ws, [&x.0, &xd.0, &zero], Some(config)).map(|(_, ud, _)| ud)
        }
        _ => Ok(vec![0.0; n]),
    };
    let dynamics = ud.and_then(|ud| actuator_dynamics(robot, ws, config, &ud).map(|d| (ud, d)));
    // Leave the workspace at the configuration for the keys after these.
    ws.place(robot, config)
        .map_err(|e| Failure::Request(e.to_string()))?;
    if let Some(tau) = &args.tau {
        let (ud, _) = dynamics
            .as_ref()
            .map_err(|e| Failure::Request(format!("no forward dynamics here: {e}")))?;
        let f = forward_dynamics(robot, ws, config, ud, &tau.0)
            .map_err(|e| Failure::Request(format!("no forward dynamics here: {e}")))?;
        ws.place(robot, config)
            .map_err(|e| Failure::Request(e.to_string()))?;
        out.insert("forward_dynamics".into(), vector(f.qdd.iter()));
    }
    if let Ok((_, d)) = &dynamics {
        out.insert("mass_matrix".into(), rows(&d.mass_matrix));
        out.insert(
            "nonlinear_effects".into(),
            vector(d.nonlinear_effects.iter()),
        );
    }
    Ok(())
}

/// The reserved `--part` value for the whole robot.
pub const ALL: &str = "all";

/// Evaluates the whole robot with the interpreter.
pub fn evaluate(robot: &Robot, args: &EvalArgs) -> Result<Object, Failure> {
    if args.backend == Backend::Generated {
        return Err(Failure::Request(
            "the whole robot (--part all) is evaluated by the interpreter: generated code is per part; use --backend interpreted, or --part PART --backend generated".into(),
        ));
    }
    for (flag, given) in [
        ("qd", args.qd.is_some()),
        ("qdd", args.qdd.is_some()),
        ("xdd", args.xdd.is_some()),
        ("elbow", args.elbow.is_some()),
        ("seed", args.seed.is_some()),
        ("wrench", args.wrench.is_some()),
    ] {
        if given {
            return Err(Failure::Request(format!(
                "--{flag} does not apply to --part all: the whole robot is evaluated from --x (its task, with --xd for the IIGM and the velocity terms) or --q (its actuators, at rest), with --tau for the forward dynamics"
            )));
        }
    }
    let actuated = robot.actuated_names();
    if let Some(tau) = &args.tau {
        expect_len(
            "tau",
            &tau.0,
            actuated.len(),
            "actuator forces (every part's)",
        )?;
    }
    let task_names: Vec<String> = robot
        .composition
        .task
        .iter()
        .flat_map(|g| g.names.iter().map(move |n| format!("{}.{n}", g.name)))
        .collect();
    let mut ws = Workspace::new(robot);
    let rejected = |e: agebot_model::runtime::whole::WholeError| Failure::Request(e.to_string());
    if args.xd.is_some() && args.x.is_none() {
        return Err(Failure::Request(
            "--xd needs --x for --part all: the whole robot's IIGM starts from its task".into(),
        ));
    }
    let config = match (&args.x, &args.q) {
        (Some(x), _) => {
            expect_len(
                "x",
                &x.0,
                task_names.len(),
                "task coordinates (every task group's)",
            )?;
            let angles = task_angles(robot);
            x.check_units("x", |k| (task_names[k].clone(), angles[k]))
                .map_err(Failure::Request)?;
            igm(robot, &mut ws, &x.0, None).map_err(rejected)?
        }
        (None, Some(q)) => {
            expect_len("q", &q.0, actuated.len(), "actuators (every part's)")?;
            let kinds = robot.actuated_kinds();
            q.check_units("q", |k| {
                (actuated[k].clone(), kinds[k] == JointKind::Revolute)
            })
            .map_err(Failure::Request)?;
            dgm(robot, &mut ws, &q.0, None).map_err(rejected)?
        }
        (None, None) => {
            return Err(Failure::Request(format!(
                "give the whole robot's task with --x ({} values: {}) or its actuators with --q ({} values: {})",
                task_names.len(),
                task_names.join(", "),
                actuated.len(),
                actuated.join(", ")
            )));
        }
    };
    let mut out = Object::new();
    out.insert("part".into(), ALL.into());
    out.insert("kind".into(), "robot".into());
    out.insert("backend".into(), "interpreted".into());
    out.insert("actuated_names".into(), actuated.clone().into());
    let q = ws.actuators(robot);
    out.insert("q".into(), vector(&q));
    out.insert("task_names".into(), task_names.clone().into());
    out.insert("x".into(), vector(&task_values(robot, &ws)));
    let tau = gravity(robot, &mut ws);
    out.insert("gravity".into(), vector(&tau));
    let mut whole_qd: Option<Vec<f64>> = None;
    if let Some(xd) = &args.xd {
        // The whole IIGM: qd = J^-1 xd with the task Jacobian over the actuators.
        expect_len(
            "xd",
            &xd.0,
            task_names.len(),
            "task coordinates (every task group's)",
        )?;
        let j = task_jacobian(robot, &mut ws, &config).map_err(rejected)?;
        let qd = j.clone()
            .lu()
            .solve(&nalgebra::DVector::from_column_slice(&xd.0))
            .ok_or_else(|| Failure::Request("the whole robot's task Jacobian is singular here: no actuator velocities give --xd".into()))?;
        out.insert("xd".into(), vector(&xd.0));
        out.insert("qd".into(), vector(qd.iter()));
        out.insert("task_jacobian".into(), rows(&j));
        whole_qd = Some(qd.iter().copied().collect());
    }
    insert_dynamics(robot, args, &mut ws, &config, &mut out)?;
    // At rest the actuator forces are the statics: the effort limits are checked against them.
    super::limits::insert_limit_report(
        &mut out,
        &robot.actuated_joints(),
        &actuated,
        [Some(&q), whole_qd.as_deref(), None, Some(&tau)],
    );
    out.insert(
        "potential_energy".into(),
        potential_energy(robot, &mut ws).into(),
    );
    out.insert("moving_mass".into(), robot.moving_mass().into());
    let mut parts = Object::new();
    for &id in &robot.composition.order {
        let mut p = Object::new();
        let (kind, key) = match id {
            PartId::Serial(_) => ("serial", "q"),
            PartId::Parallel(_) => ("parallel", "x"),
        };
        p.insert("kind".into(), kind.into());
        p.insert(key.into(), vector(config.part(id)));
        if let PartId::Parallel(i) = id {
            let passive: Vec<Value> = ws.passive(i).iter().map(vector).collect();
            p.insert("passive".into(), Value::Array(passive));
        }
        p.insert(
            "base_pose".into(),
            rows(&ws.base_frame(id).to_homogeneous()),
        );
        p.insert("gravity_in_base".into(), vector(ws.part_gravity(id).iter()));
        parts.insert(robot.part_name(id).to_string(), Value::Object(p));
    }
    out.insert("parts".into(), Value::Object(parts));
    Ok(out)
}
