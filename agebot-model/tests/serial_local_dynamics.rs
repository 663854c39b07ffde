//! The link-frame formulation of the serial dynamics that the code generator traces
//! (`local_mass_matrix`, `local_inverse_dynamics`, and the unrolled `ldlt_factor_solve`)
//! against the interpreter's base-frame algorithms, which share no code with them (other
//! frames, other recursions, another LDL^T): on every bundled serial part (`robots/*.yaml`) and
//! on seeded random robots mixing revolute and prismatic joints with general twists, full
//! inertia tensors, off-axis centres of gravity and a rotated base (so gravity is not along an
//! axis of F_0). Every comparison is to 1e-12 of the quantity's scale.

use agebot_model::model::{Robot, SerialModel};
use agebot_model::runtime::{
    SerialData, compute_inverse_dynamics, compute_mass_matrix, compute_nonlinear_effects,
    forward_dynamics, ldlt_factor_solve, local_inverse_dynamics, local_mass_matrix,
};

/// A seeded generator (SplitMix64), as in `serial_mass_matrix.rs`: the same cases every run.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in `[-r, r)`.
    fn sym(&mut self, r: f64) -> f64 {
        r * (2.0 * self.next() - 1.0)
    }
    fn vec(&mut self, n: usize, r: f64) -> Vec<f64> {
        (0..n).map(|_| self.sym(r)).collect()
    }
}

/// Every serial part of every bundled robot (`robots/*.yaml`; the URDF UR5 is compiled in and
/// covered by `tests/backends_agree.rs`).
fn bundled_parts() -> Vec<(String, SerialModel)> {
    let dir = format!("{}/../robots", env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    files.sort();
    let mut out = Vec::new();
    for f in files {
        let robot = Robot::from_path(&f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        for part in robot.serial {
            out.push((
                format!("{}/{}", f.file_name().unwrap().to_string_lossy(), part.name),
                part,
            ));
        }
    }
    out
}

/// A random serial robot of `n` joints, loaded from YAML (so the validator accepts it): random
/// DH rows with non-zero twists, revolute and prismatic joints, positive definite inertia
/// tensors with products, off-axis centres of gravity, a payload, gravity off the axes and a
/// base frame rotated about every axis.
fn random_robot(rng: &mut Rng, n: usize) -> SerialModel {
    let mut last_error = String::new();
    for _ in 0..100 {
        match Robot::from_str("random.yaml", &random_yaml(rng, n)) {
            Ok(robot) => return robot.serial[0].clone(),
            // The validator refuses a task whose rows lose rank: draw another robot.
            Err(e) => last_error = e.to_string(),
        }
    }
    panic!("100 random robots refused; the last: {last_error}");
}

fn random_yaml(rng: &mut Rng, n: usize) -> String {
    let mut y = format!(
        "name: random\nserial:\n  - name: chain\n    gravity: [0.3, -9.81, 0.5]\n    base: {{xyz: [{}, {}, {}], rpy: [{}, {}, {}]}}\n    joints:\n",
        rng.sym(0.5),
        rng.sym(0.5),
        rng.sym(0.5),
        rng.sym(3.0),
        rng.sym(1.5),
        rng.sym(3.0),
    );
    for i in 0..n {
        let prismatic = rng.next() < 0.35;
        let fixed = if prismatic {
            format!("theta: {}", rng.sym(3.0))
        } else {
            format!("d: {}", rng.sym(0.5))
        };
        let (a, b, c) = (0.1 + rng.next(), 0.1 + rng.next(), 0.1 + rng.next());
        let (pxy, pxz, pyz) = (rng.sym(0.03), rng.sym(0.03), rng.sym(0.03));
        // Every third twist a right angle, as in real arms, so the folded constants are
        // exercised too.
        let alpha = if i % 3 == 1 {
            "1.5707963267948966".to_string()
        } else {
            rng.sym(3.0).to_string()
        };
        y += &format!(
            "      - {{name: q{}, type: {}, {fixed}, a: {}, alpha: {alpha}, offset: {}, link: {{mass: {}, cg: [{}, {}, {}], inertia: [[{}, {pxy}, {pxz}], [{pxy}, {}, {pyz}], [{pxz}, {pyz}, {}]]}}}}\n",
            i + 1,
            if prismatic { "prismatic" } else { "revolute" },
            rng.sym(0.8),
            rng.sym(0.5),
            0.2 + 15.0 * rng.next(),
            rng.sym(0.3),
            rng.sym(0.3),
            rng.sym(0.3),
            a + b,
            b + c,
            a + c,
        );
    }
    y += "    payload: {mass: 1.5, cg: [0.01, -0.02, 0.03], inertia: [[0.02, 0.001, 0], [0.001, 0.03, 0], [0, 0, 0.01]]}\n    task:\n";
    // As many task coordinates as joints, up to the flange position.
    for axis in ["x", "y", "z"].iter().take(n) {
        y += &format!("      - {{axis: {axis}}}\n");
    }
    y
}

/// The bundled parts and 60 random robots of 1 to 8 joints.
fn all_models() -> Vec<(String, SerialModel)> {
    let mut out = bundled_parts();
    let mut rng = Rng(1223);
    for k in 0..60 {
        let n = 1 + k % 8;
        out.push((
            format!("random robot {k} ({n} joints)"),
            random_robot(&mut rng, n),
        ));
    }
    out
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Cases per model.
const CASES: usize = 300;

#[test]
fn link_frame_mass_matrix_and_inverse_dynamics_equal_the_base_frame_ones() {
    let models = all_models();
    let mut rng = Rng(17);
    let (mut cases, mut worst_m, mut worst_tau) = (0usize, 0.0f64, 0.0f64);
    let mut with_base = 0;
    for (label, model) in &models {
        let n = model.nq();
        with_base += usize::from(model.base.is_some());
        let mut data = SerialData::new(model);
        for case in 0..CASES {
            let q = rng.vec(n, 3.2);
            // Large velocities in a quarter of the cases, so the velocity products dominate.
            let speed = if case % 4 == 0 { 20.0 } else { 2.0 };
            let (qd, qdd) = (rng.vec(n, speed), rng.vec(n, 5.0));
            let m_base = compute_mass_matrix(model, &mut data, &q).clone();
            let m_local = local_mass_matrix(model, &q);
            let scale = max_abs(m_base.as_slice()).max(1e-300);
            let e = max_abs_diff(m_local.as_slice(), m_base.as_slice()) / scale;
            assert!(e <= 1e-12, "{label}: M relative error {e:e} at q = {q:?}");
            assert_eq!(m_local, m_local.transpose(), "{label}: M not symmetric");
            worst_m = worst_m.max(e);
            let tau_base = compute_inverse_dynamics(model, &mut data, &q, &qd, &qdd).clone();
            let tau_local = local_inverse_dynamics(model, &q, &qd, &qdd);
            let scale = max_abs(tau_base.as_slice()).max(1.0);
            let e = max_abs_diff(tau_local.as_slice(), tau_base.as_slice()) / scale;
            assert!(
                e <= 1e-12,
                "{label}: tau relative error {e:e} at q = {q:?}, qd = {qd:?}"
            );
            worst_tau = worst_tau.max(e);
            let h_base = compute_nonlinear_effects(model, &mut data, &q, &qd).clone();
            let h_local = local_inverse_dynamics(model, &q, &qd, &vec![0.0; n]);
            let scale = max_abs(h_base.as_slice()).max(1.0);
            let e = max_abs_diff(h_local.as_slice(), h_base.as_slice()) / scale;
            assert!(e <= 1e-12, "{label}: h relative error {e:e}");
            worst_tau = worst_tau.max(e);
            cases += 1;
        }
    }
    assert!(models.len() >= 65, "{} models", models.len());
    assert!(with_base >= 60, "{with_base} models with a base frame");
    assert!(cases >= 65 * CASES, "{cases} cases");
    eprintln!(
        "link frames = base frame: {cases} cases over {} models; worst relative error M {worst_m:.1e}, tau and h {worst_tau:.1e}",
        models.len()
    );
}

/// The unrolled, unchecked `L D L^T` that generated `forward_dynamics` traces, against the
/// interpreter's `forward_dynamics` (checked factorisation, other loop order) on the same
/// states: `qdd` to 1e-9 of its scale (both solve the same `M`, so the difference is rounding
/// times `cond(M)`), and every pivot positive where the interpreter accepts `M`.
#[test]
fn unrolled_ldlt_solve_equals_the_interpreters_forward_dynamics() {
    let models = all_models();
    let mut rng = Rng(29);
    let (mut cases, mut worst) = (0usize, 0.0f64);
    for (label, model) in &models {
        let n = model.nq();
        let mut data = SerialData::new(model);
        for _ in 0..CASES {
            let (q, qd, tau) = (rng.vec(n, 3.2), rng.vec(n, 2.0), rng.vec(n, 50.0));
            let Ok(expected) = forward_dynamics(model, &mut data, &q, &qd, &tau) else {
                continue;
            };
            let expected = expected.clone();
            let m = compute_mass_matrix(model, &mut data, &q).clone();
            let h = compute_nonlinear_effects(model, &mut data, &q, &qd).clone();
            let rhs: Vec<f64> = (0..n).map(|k| tau[k] - h[k]).collect();
            let solve = ldlt_factor_solve(&m, &rhs);
            assert!(solve.pivots.iter().all(|d| *d > 0.0), "{label}");
            let scale = max_abs(expected.as_slice()).max(1.0);
            let e = max_abs_diff(&solve.x, expected.as_slice()) / scale;
            assert!(e <= 1e-9, "{label}: qdd relative error {e:e}");
            worst = worst.max(e);
            cases += 1;
        }
    }
    assert!(cases >= 60 * CASES, "{cases} cases");
    eprintln!("unrolled LDL^T = interpreter: {cases} cases; worst relative error {worst:.1e}");
}
