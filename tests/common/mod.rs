//! Fixtures and independent numerical oracles shared by the integration tests.
#![allow(dead_code, reason = "each test binary uses a different subset")]

use agebot_model::backend::SerialBackend;
use agebot_model::model::{Robot, SerialModel};
use nalgebra::{DMatrix, Matrix3, Vector3};
use std::path::PathBuf;

/// Runs the `agebot` binary from the repository's root.
pub fn run_agebot(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_agebot"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the agebot binary runs")
}

/// Runs `agebot` with `args` (an `eval ... --json` request), asserts that it succeeded, and
/// parses its standard output as one JSON object.
pub fn run_json(args: &[&str]) -> serde_json::Value {
    let out = run_agebot(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON object")
}

/// A file of the repository.
pub fn repo_path(relative: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(relative)
}

/// The bundled AGEBOT description.
pub fn agebot() -> Robot {
    Robot::from_path(repo_path("robots/agebot.yaml")).expect("robots/agebot.yaml is valid")
}

/// The AGEBOT arm.
pub fn arm() -> SerialModel {
    agebot().serial_part("arm").expect("the arm part").clone()
}

/// A bundled description by its path in the repository: YAML, or a URDF file imported with
/// its default chain (as `agebot eval FILE.urdf` and `#[robot(path = "FILE.urdf")]` do).
pub fn load_bundled(file: &str) -> Robot {
    let path = repo_path(file);
    if !agebot_model::urdf::import::is_urdf_path(&path) {
        return Robot::from_path(&path).unwrap_or_else(|e| panic!("{e}"));
    }
    let text = std::fs::read_to_string(&path).unwrap();
    let options = agebot_model::urdf::import::ImportOptions::default();
    let yaml = agebot_model::urdf::import::to_yaml(file, &text, &options)
        .unwrap_or_else(|e| panic!("{e}"));
    Robot::from_str(&format!("{file} (imported)"), &yaml).unwrap_or_else(|e| panic!("{e}"))
}

/// One serial part compiled into `agebot::generated::COMPILED`: the tests that take their
/// robots from here run on every bundled robot, with nothing specific to any of them.
pub struct CompiledSerial {
    /// `file` part `part`, for messages.
    pub label: String,
    /// The interpreter's model, loaded from the same file.
    pub model: SerialModel,
    /// Makes the generated code's backend (a unit struct: free to make per case).
    pub generated: fn() -> Box<dyn SerialBackend>,
}

/// Every compiled-in serial part (the AGEBOT arm, the PUMA 560, ...).
pub fn compiled_serial_parts() -> Vec<CompiledSerial> {
    agebot::generated::COMPILED
        .iter()
        .filter_map(|c| match c.backend {
            agebot::generated::Constructor::Serial(make) => Some(CompiledSerial {
                label: format!("{} part {}", c.file, c.part),
                model: load_bundled(c.file)
                    .serial_part(c.part)
                    .unwrap_or_else(|| panic!("{} has no serial part {}", c.file, c.part))
                    .clone(),
                generated: make,
            }),
            agebot::generated::Constructor::Parallel(_) => None,
        })
        .collect()
}

/// Runs `test` on `cases` seeded random `(q, qd, qdd)` of `n` joints (`q` in `[-3, 3]`, the
/// others in `[-2, 2]`), reporting a failure with its shrunk case and `label`.
pub fn for_random_motions(
    label: &str,
    n: usize,
    cases: u32,
    test: impl Fn(&[f64], &[f64], &[f64]) -> Result<(), proptest::test_runner::TestCaseError>,
) {
    use proptest::prelude::*;
    let config = ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    };
    let mut runner = proptest::test_runner::TestRunner::new_with_rng(
        config,
        proptest::test_runner::TestRng::deterministic_rng(
            proptest::test_runner::RngAlgorithm::ChaCha,
        ),
    );
    let v = |r: f64| prop::collection::vec(-r..r, n);
    runner
        .run(&(v(3.0), v(2.0), v(2.0)), |(q, qd, qdd)| {
            test(&q, &qd, &qdd)
        })
        .unwrap_or_else(|e| panic!("{label}: {e}"));
}

/// Step of the central differences: balances truncation (h²) and round-off (eps/h).
pub const H: f64 = 1e-6;

/// `vee` of a skew-symmetric matrix.
fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    ) * 0.5
}

/// The 6 x n Jacobian by central differences of the DGM only: the linear rows from the flange
/// position, the angular rows from `dR/dq_j R^T = S(w_j)`.
pub fn jacobian_by_differences(backend: &mut dyn SerialBackend, q: &[f64]) -> DMatrix<f64> {
    let mut pose = |q: &[f64]| backend.pose(q).expect("q has the part's joints");
    let r0: Matrix3<f64> = pose(q).fixed_view::<3, 3>(0, 0).into_owned();
    let mut j = DMatrix::zeros(6, q.len());
    for c in 0..q.len() {
        let mut qp = q.to_vec();
        let mut qm = q.to_vec();
        qp[c] += H;
        qm[c] -= H;
        let (fp, fm) = (pose(&qp), pose(&qm));
        let d = (fp - fm) / (2.0 * H);
        let w = vee(&(d.fixed_view::<3, 3>(0, 0) * r0.transpose()));
        for r in 0..3 {
            j[(r, c)] = d[(r, 3)];
            j[(r + 3, c)] = w[r];
        }
    }
    j
}

/// The gradient of the potential energy by central differences.
pub fn energy_gradient(backend: &mut dyn SerialBackend, q: &[f64]) -> Vec<f64> {
    (0..q.len())
        .map(|c| {
            let mut qp = q.to_vec();
            let mut qm = q.to_vec();
            qp[c] += H;
            qm[c] -= H;
            let mut energy = |q: &[f64]| {
                backend
                    .potential_energy(q)
                    .expect("q has the part's joints")
            };
            (energy(&qp) - energy(&qm)) / (2.0 * H)
        })
        .collect()
}

/// Largest absolute difference between two equally long sequences.
pub fn max_abs_diff<'a>(
    a: impl IntoIterator<Item = &'a f64>,
    b: impl IntoIterator<Item = &'a f64>,
) -> f64 {
    a.into_iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Difference of two angles, wrapped to (-pi, pi].
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

/// One joint of a random serial robot.
#[derive(Clone, Debug)]
pub struct RandomJoint {
    pub prismatic: bool,
    pub theta: f64,
    pub d: f64,
    pub a: f64,
    pub alpha: f64,
    pub offset: f64,
    pub mass: f64,
    pub cg: [f64; 3],
    /// Principal moments (kg m²) and one product of inertia: symmetric positive definite.
    pub inertia: [f64; 4],
}

/// The YAML text of a random serial robot (random DH rows, P and R joints, non-zero alpha),
/// so the loader is exercised too. Task: the flange position (x, y, z) when n >= 3.
pub fn random_robot_yaml(joints: &[RandomJoint], gravity: [f64; 3]) -> String {
    let mut y = format!(
        "name: random\nserial:\n  - name: chain\n    gravity: [{}, {}, {}]\n    joints:\n",
        gravity[0], gravity[1], gravity[2]
    );
    for (i, j) in joints.iter().enumerate() {
        let fixed = if j.prismatic {
            format!("theta: {}", j.theta)
        } else {
            format!("d: {}", j.d)
        };
        y += &format!(
            "      - {{name: q{}, type: {}, {fixed}, a: {}, alpha: {}, offset: {}, link: {{mass: {}, cg: [{}, {}, {}], inertia: [[{}, {p}, 0], [{p}, {}, 0], [0, 0, {}]]}}}}\n",
            i + 1,
            if j.prismatic { "prismatic" } else { "revolute" },
            j.a,
            j.alpha,
            j.offset,
            j.mass,
            j.cg[0],
            j.cg[1],
            j.cg[2],
            j.inertia[0],
            j.inertia[1],
            j.inertia[2],
            p = j.inertia[3],
        );
    }
    y += "    payload: {mass: 1.5, cg: [0.01, -0.02, 0.03]}\n";
    y
}

/// A proptest strategy for random serial robots of 2 to 6 joints.
pub fn random_joints() -> impl proptest::strategy::Strategy<Value = Vec<RandomJoint>> {
    use proptest::prelude::*;
    let inertia = (prop::array::uniform3(0.05..0.5f64), -0.02..0.02f64)
        .prop_map(|(m, p)| [m[0], m[1], m[2], p]);
    let geometry = (
        any::<bool>(),
        -3.0..3.0f64,
        -0.5..0.5f64,
        -0.8..0.8f64,
        -3.0..3.0f64,
        -0.5..0.5f64,
    );
    let mass = (0.1..20.0f64, prop::array::uniform3(-0.3..0.3f64), inertia);
    let joint = (geometry, mass).prop_map(
        |((prismatic, theta, d, a, alpha, offset), (mass, cg, inertia))| RandomJoint {
            prismatic,
            theta,
            d,
            a,
            alpha,
            offset,
            mass,
            cg,
            inertia,
        },
    );
    prop::collection::vec(joint, 2..=6)
}
