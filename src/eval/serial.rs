//! `agebot eval` for a serial part.

use super::expect_len;
use super::output::{Object, rows, vector};
use crate::cli::{Elbow, EvalArgs};
use crate::report::Failure;
use agebot_model::model::SerialModel;
use agebot_model::runtime::{
    self, SerialData, compute_gravity, compute_jacobian, compute_jacobian_dot,
    compute_joint_forces, forward_kinematics, potential_energy, task_coordinates,
};
use serde_json::Value;

/// Evaluates a serial part: from `--q/--qd/--qdd`, or from `--x/--xd/--xdd` through the IGM
/// and IIGM (paper eqs. 5–8, 14, 15).
pub fn evaluate(part: &SerialModel, args: &EvalArgs) -> Result<Object, Failure> {
    let n = part.nq();
    let m = part.task.len();
    let mut data = SerialData::new(part);
    let rejected =
        |e: runtime::KinematicsError| Failure::Request(format!("part `{}`: {e}", part.name));
    let (q, qd, qdd) = if let Some(x) = &args.x {
        expect_len("x", &x.0, m, "task coordinates")?;
        let zeros = vec![0.0; m];
        let xd = args.xd.as_ref().map_or(&zeros, |v| &v.0);
        let xdd = args.xdd.as_ref().map_or(&zeros, |v| &v.0);
        expect_len("xd", xd, m, "task coordinates")?;
        expect_len("xdd", xdd, m, "task coordinates")?;
        if let Some(seed) = &args.seed {
            expect_len("seed", &seed.0, n, "joints")?;
        }
        let elbow = args.elbow.map(|e| e == Elbow::Positive);
        let seed = args.seed.as_ref().map(|s| s.0.as_slice());
        let q = runtime::igm(part, &mut data, &x.0, elbow, seed).map_err(rejected)?;
        let qd: Vec<f64> = runtime::task_velocities(part, &mut data, &q, xd)
            .map_err(rejected)?
            .iter()
            .copied()
            .collect();
        let qdd: Vec<f64> = runtime::task_accelerations(part, &mut data, &q, &qd, xdd)
            .map_err(rejected)?
            .iter()
            .copied()
            .collect();
        (q, qd, qdd)
    } else {
        let q = args
            .q
            .as_ref()
            .ok_or_else(|| Failure::Request(format!("give the joint coordinates of part `{}` with --q ({n} values) or its task coordinates with --x", part.name)))?;
        expect_len("q", &q.0, n, "joints")?;
        let zeros = vec![0.0; n];
        let qd = args.qd.as_ref().map_or(&zeros, |v| &v.0);
        let qdd = args.qdd.as_ref().map_or(&zeros, |v| &v.0);
        expect_len("qd", qd, n, "joints")?;
        expect_len("qdd", qdd, n, "joints")?;
        (q.0.clone(), qd.clone(), qdd.clone())
    };
    let mut out = Object::new();
    out.insert("part".into(), part.name.clone().into());
    out.insert("kind".into(), "serial".into());
    out.insert("q".into(), vector(&q));
    out.insert("qd".into(), vector(&qd));
    out.insert("qdd".into(), vector(&qdd));
    let pose = *forward_kinematics(part, &mut data, &q);
    out.insert("pose".into(), rows(&pose.to_homogeneous()));
    let mut x = vec![0.0; m];
    task_coordinates(part, &pose, &mut x);
    out.insert("x".into(), vector(&x));
    let jacobian = compute_jacobian(part, &mut data, &q).clone();
    out.insert("jacobian".into(), rows(&jacobian));
    let jacobian_dot = compute_jacobian_dot(part, &mut data, &q, &qd).clone();
    out.insert("jacobian_dot".into(), rows(&jacobian_dot));
    out.insert(
        "gravity".into(),
        vector(compute_gravity(part, &mut data, &q).iter()),
    );
    out.insert(
        "potential_energy".into(),
        potential_energy(part, &mut data, &q).into(),
    );
    // Additions to the contract (never renamed): names, DIGM on the task rows, conditioning.
    out.insert(
        "joint_names".into(),
        Value::Array(part.joints.iter().map(|j| j.name.clone().into()).collect()),
    );
    out.insert(
        "task_names".into(),
        Value::Array(part.task.iter().map(|t| t.name.clone().into()).collect()),
    );
    let rows_of_task = part.task_rows();
    let xd: Vec<f64> = rows_of_task
        .iter()
        .map(|&r| (0..n).map(|c| jacobian[(r, c)] * qd[c]).sum())
        .collect();
    let xdd: Vec<f64> = rows_of_task
        .iter()
        .map(|&r| {
            (0..n)
                .map(|c| jacobian[(r, c)] * qdd[c] + jacobian_dot[(r, c)] * qd[c])
                .sum()
        })
        .collect();
    out.insert("xd".into(), vector(&xd));
    out.insert("xdd".into(), vector(&xdd));
    if m > 0 {
        let condition = runtime::condition_number(&runtime::task_jacobian(part, &jacobian));
        // JSON has no infinity: a rank-deficient task Jacobian is reported as
        // `task_singular: true` and no condition number.
        out.insert(
            "task_singular".into(),
            (condition.is_nan() || condition > runtime::SINGULAR_CONDITION).into(),
        );
        if condition.is_finite() {
            out.insert("task_condition_number".into(), condition.into());
        }
    }
    if let Some(w) = &args.wrench {
        expect_len(
            "wrench",
            &w.0,
            6,
            "wrench components (f_x, f_y, f_z, m_x, m_y, m_z)",
        )?;
        let wrench = [w.0[0], w.0[1], w.0[2], w.0[3], w.0[4], w.0[5]];
        out.insert(
            "joint_forces".into(),
            vector(compute_joint_forces(part, &mut data, &q, &wrench).iter()),
        );
    }
    Ok(out)
}
