//! The command line's contract: `agebot check` and `agebot eval --json` (docs/eval-json.md).

mod common;

use common::run_agebot as agebot;
use common::run_json as json;
use serde_json::Value;

/// `json(args)` again with `--tau` (before the trailing `--json`), the values printed with
/// every digit (serde's shortest round-trip form).
fn json_with_tau(args: &[&str], tau: &[f64]) -> Value {
    let tau_arg = tau
        .iter()
        .map(|t| format!("{t:?}"))
        .collect::<Vec<_>>()
        .join(",");
    let mut with_tau = args.to_vec();
    with_tau.splice(args.len() - 1..args.len() - 1, ["--tau", tau_arg.as_str()]);
    json(&with_tau)
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn shape(v: &Value) -> (usize, usize) {
    let rows = v.as_array().unwrap();
    (rows.len(), rows[0].as_array().unwrap().len())
}

#[test]
fn check_summarises_a_valid_file() {
    let out = agebot(&["check", "robots/agebot.yaml"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("serial part `arm`: 4 joints"), "{text}");
    assert!(text.contains("539.000 kg"), "{text}");
}

#[test]
fn check_rejects_an_invalid_file_with_status_1_and_located_errors() {
    let dir = std::env::temp_dir().join(format!("agebot-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.yaml");
    std::fs::write(&path, "name: r\nserial:\n  - name: arm\n    gravity: [0, 0]\n    joints:\n      - {name: q, type: revolute, link: {mass: -1}}\n").unwrap();
    let out = agebot(&["check", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.yaml:4:"), "{err}");
    assert!(err.contains("bad.yaml:6:"), "{err}");
    assert!(err.contains("2 errors"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn usage_errors_exit_2_and_missing_files_exit_1() {
    assert_eq!(agebot(&["check"]).status.code(), Some(2));
    assert_eq!(agebot(&["frobnicate"]).status.code(), Some(2));
    let out = agebot(&["check", "robots/none.yaml"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("robots/none.yaml"));
    let out = agebot(&["check", "robots"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(!String::from_utf8_lossy(&out.stderr).contains("panicked"));
}

#[test]
fn eval_json_has_the_contract_keys_and_shapes() {
    let v = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--q",
        "-0.1,0.3,-0.5,0.2",
        "--json",
    ]);
    assert_eq!(v["part"], "arm");
    assert_eq!(v["kind"], "serial");
    assert_eq!(numbers(&v["q"]), [-0.1, 0.3, -0.5, 0.2]);
    assert_eq!(numbers(&v["qd"]), [0.0; 4]);
    assert_eq!(numbers(&v["qdd"]), [0.0; 4]);
    assert_eq!(shape(&v["pose"]), (4, 4));
    assert_eq!(numbers(&v["x"]).len(), 4);
    assert_eq!(shape(&v["jacobian"]), (6, 4));
    assert_eq!(shape(&v["jacobian_dot"]), (6, 4));
    assert_eq!(numbers(&v["gravity"]).len(), 4);
    assert!(v["potential_energy"].is_number());
    // At rest the inverse dynamics is the gravity compensation.
    assert!(common::max_abs_diff(&numbers(&v["inverse_dynamics"]), &numbers(&v["gravity"])) < 1e-9);
    // The values are the model's: x = [x, y, z, phi] by AGEBOT.md's closed form.
    let (t1, t12, t123) = (0.3f64, -0.2f64, 0.0f64);
    let x = numbers(&v["x"]);
    let expected = [
        -0.67 * t1.sin() - 0.44 * t12.sin() - 0.84 * t123.sin(),
        0.26 + 0.67 * t1.cos() + 0.44 * t12.cos() + 0.84 * t123.cos(),
        -0.1,
        0.0,
    ];
    assert!(common::max_abs_diff(&x, &expected) < 1e-12, "{x:?}");
}

#[test]
fn eval_accepts_negative_values_in_both_spellings() {
    let a = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--q",
        "-0.1,0.2,0.3,-0.4",
        "--qd=-1,0,0,0",
        "--json",
    ]);
    let b = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part=arm",
        "--q=-0.1,0.2,0.3,-0.4",
        "--qd",
        "-1,0,0,0",
        "--json",
    ]);
    assert_eq!(a, b);
    assert_eq!(numbers(&a["qd"]), [-1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn eval_from_task_coordinates_runs_the_igm_and_iigm() {
    let v = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--x",
        "0.5,1.2,0.3,0.1",
        "--xd",
        "0.1,0,0,0",
        "--json",
    ]);
    assert!(common::max_abs_diff(&numbers(&v["x"]), &[0.5, 1.2, 0.3, 0.1]) < 1e-12);
    assert!(common::max_abs_diff(&numbers(&v["xd"]), &[0.1, 0.0, 0.0, 0.0]) < 1e-12);
    let neg = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--x",
        "0.5,1.2,0.3,0.1",
        "--elbow",
        "negative",
        "--json",
    ]);
    assert!(numbers(&neg["q"])[2] < 0.0 && numbers(&v["q"])[2] > 0.0);
}

#[test]
fn eval_errors_go_to_stderr_with_status_1_and_no_json() {
    for args in [
        &[
            "eval",
            "robots/agebot.yaml",
            "--part",
            "arm",
            "--q",
            "1,2,3",
            "--json",
        ][..],
        &[
            "eval",
            "robots/agebot.yaml",
            "--part",
            "elbow",
            "--q",
            "0,0,0,0",
            "--json",
        ],
        &[
            "eval",
            "robots/agebot.yaml",
            "--part",
            "arm",
            "--x",
            "0,4,0,0",
            "--json",
        ],
        &[
            "eval",
            "robots/agebot.yaml",
            "--part",
            "arm",
            "--x",
            "0,2.21,0,0",
            "--xd",
            "1,0,0,0",
            "--json",
        ],
        &[
            "eval",
            "robots/missing.yaml",
            "--part",
            "arm",
            "--q",
            "0,0,0,0",
            "--json",
        ],
    ] {
        let out = agebot(args);
        assert_eq!(
            out.status.code(),
            Some(1),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(out.stdout.is_empty(), "{args:?}");
        assert!(!out.stderr.is_empty());
    }
    let out = agebot(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--x",
        "0,4,0,0",
        "--json",
    ]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("out of reach"));
    let out = agebot(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--x",
        "0,2.21,0,0",
        "--json",
    ]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("condition number"));
}

#[test]
fn eval_without_json_prints_a_readable_report() {
    let out = agebot(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--q",
        "0,0.1,0.2,0.3",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("jacobian:") && text.contains("gravity:"),
        "{text}"
    );
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(numbers).collect()
}

#[test]
fn eval_parallel_json_has_the_contract_keys_and_the_paper_values() {
    let v = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "wrist",
        "--x",
        "0,0,0",
        "--json",
    ]);
    assert_eq!(v["kind"], "parallel");
    for key in [
        "x",
        "xd",
        "xdd",
        "q",
        "qd",
        "qdd",
        "gravity",
        "inverse_dynamics",
    ] {
        assert_eq!(numbers(&v[key]).len(), 3, "{key}");
    }
    // At rest the inverse dynamics is the gravity compensation.
    assert!(
        common::max_abs_diff(&numbers(&v["inverse_dynamics"]), &numbers(&v["gravity"])) < 1e-12
    );
    assert_eq!(
        matrix(&v["passive"])
            .iter()
            .map(Vec::len)
            .collect::<Vec<_>>(),
        [2, 2, 2]
    );
    assert_eq!(shape(&v["jacobian_inverse"]), (3, 3));
    assert!(v["potential_energy"].is_number());
    // AGEBOT.md: l_i1 = BD_z - sqrt(l² - BD_x² - BD_y²) = 0.148332 at X = 0 (twist 60°), and the
    // constant gravity 9.81 (1.5 + 2/2) = 24.525 N with the paper's centres of gravity.
    for (q, g) in numbers(&v["q"]).iter().zip(numbers(&v["gravity"])) {
        assert!((q - 0.148332).abs() < 5e-7, "{q}");
        assert!((g - 24.525).abs() < 1e-9, "{g}");
    }
}

/// Virtual work through the command line only, on the off-centre wrist where gravity varies:
/// `tau . dq = dV` along each platform coordinate, with dq and dV from central differences
/// of the IGM's `q` and the `potential_energy` that eval prints.
#[test]
fn eval_parallel_gravity_agrees_with_the_energy() {
    let file = "tests/fixtures/agebot-wrist-offcentre.yaml";
    let x0 = [0.15, -0.1, 0.4];
    let at = |x: &[f64]| {
        let arg = format!(
            "--x={}",
            x.iter().map(f64::to_string).collect::<Vec<_>>().join(",")
        );
        json(&["eval", file, "--part", "wrist", &arg, "--json"])
    };
    let v = at(&x0);
    let tau = numbers(&v["gravity"]);
    assert!(
        tau.iter().any(|t| (t - tau[0]).abs() > 0.1),
        "the fixture must make the forces pose-dependent: {tau:?}"
    );
    let h = 1e-5;
    for k in 0..3 {
        let (mut xp, mut xm) = (x0, x0);
        xp[k] += h;
        xm[k] -= h;
        let (vp, vm) = (at(&xp), at(&xm));
        let dq: Vec<f64> = numbers(&vp["q"])
            .iter()
            .zip(numbers(&vm["q"]))
            .map(|(a, b)| a - b)
            .collect();
        let dv =
            vp["potential_energy"].as_f64().unwrap() - vm["potential_energy"].as_f64().unwrap();
        let work: f64 = tau.iter().zip(&dq).map(|(t, d)| t * d).sum();
        assert!(
            (work - dv).abs() <= 1e-6 * dv.abs().max(1e-3),
            "coordinate {k}: tau.dq = {work:e}, dV = {dv:e}"
        );
    }
}

#[test]
fn eval_parallel_dgm_returns_to_the_pose_the_igm_came_from() {
    let x = [0.2, -0.15, 0.1];
    let arg = format!("--x={}", x.map(|v| v.to_string()).join(","));
    let igm = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "wrist",
        &arg,
        "--json",
    ]);
    let q = numbers(&igm["q"]);
    let qarg = format!(
        "--q={}",
        q.iter()
            .map(|v| format!("{v:.17}"))
            .collect::<Vec<_>>()
            .join(",")
    );
    let dgm = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "wrist",
        &qarg,
        "--json",
    ]);
    assert!(
        common::max_abs_diff(&numbers(&dgm["x"]), &x) < 1e-10,
        "{}",
        dgm["x"]
    );
    assert!(dgm["converged_in"].as_u64().unwrap() <= 10);
    let modes = matrix(&dgm["assembly_modes"]);
    assert!(
        modes.iter().any(|m| common::max_abs_diff(m, &x) < 1e-8),
        "{modes:?}"
    );
    // Sliders far below the platform's reach: no assembly, an error and no JSON.
    let out = agebot(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "wrist",
        "--q",
        "-0.5,-0.5,-0.5",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
}

fn flatten(v: &Value, out: &mut Vec<f64>) {
    match v {
        Value::Number(n) => out.push(n.as_f64().unwrap()),
        Value::Array(items) => items.iter().for_each(|i| flatten(i, out)),
        _ => {}
    }
}

/// `--backend generated` prints the interpreter's JSON (same keys, numbers to 1e-12) for the
/// compiled-in files, and refuses a file whose text differs from what was compiled.
#[test]
fn eval_generated_backend_matches_the_interpreter_and_refuses_edited_files() {
    let cases: [&[&str]; 3] = [
        &[
            "eval",
            "robots/agebot.yaml",
            "--part",
            "arm",
            "--q=-0.1,0.3,-0.5,0.2",
            "--qd",
            "0.1,0.2,0.3,0.4",
            "--json",
        ],
        &[
            "eval",
            "robots/agebot.yaml",
            "--part",
            "wrist",
            "--x",
            "0.1,-0.2,0.3",
            "--xd",
            "0.5,0,0",
            "--xdd",
            "0.2,-1,0.4",
            "--json",
        ],
        &[
            "eval",
            "robots/agebot.yaml",
            "--part",
            "wrist",
            "--q",
            "0.15,0.14,0.16",
            "--json",
        ],
    ];
    for args in cases {
        let with = |backend: &str| json(&[args, &["--backend", backend]].concat());
        let (i, g) = (with("interpreted"), with("generated"));
        assert_eq!(g["backend"], "generated");
        for (key, value) in i.as_object().unwrap() {
            if key == "backend" {
                continue;
            }
            let (mut a, mut b) = (Vec::new(), Vec::new());
            flatten(value, &mut a);
            flatten(&g[key], &mut b);
            assert_eq!(a.len(), b.len(), "{key}");
            let scale = a.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            assert!(
                common::max_abs_diff(&a, &b) <= 1e-12 * scale,
                "{key}: {value} vs {}",
                g[key]
            );
        }
    }
    let dir = std::env::temp_dir().join(format!("agebot-stale-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let edited = dir.join("agebot.yaml");
    let text = std::fs::read_to_string(common::repo_path("robots/agebot.yaml")).unwrap();
    std::fs::write(&edited, text + "\n# an edit after the build\n").unwrap();
    let out = agebot(&[
        "eval",
        edited.to_str().unwrap(),
        "--part",
        "arm",
        "--q",
        "0,0,0,0",
        "--backend",
        "generated",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("`robots/agebot.yaml`") && err.contains("--backend interpreted"),
        "{err}"
    );
}

/// The stderr of a refused `agebot eval`, with its exit status.
fn refused(args: &[&str]) -> (i32, String) {
    let out = agebot(args);
    assert!(!out.status.success(), "accepted: {args:?}");
    assert!(out.stdout.is_empty());
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Angles on the command line take the units a description accepts (`90deg`, `90°`,
/// `1.57rad`) where the coordinate is an angle: the same JSON as the radians. A length with an
/// angle unit, and a rate with any unit, are refused, naming the value and its coordinate.
#[test]
fn eval_vectors_take_angle_units_where_the_coordinate_is_an_angle() {
    let degrees = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--q",
        "0.3,90deg,-30 deg,45°",
        "--json",
    ]);
    let radians = format!(
        "0.3,{},{},{}",
        90f64.to_radians(),
        (-30f64).to_radians(),
        45f64.to_radians()
    );
    let plain = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--q",
        &radians,
        "--json",
    ]);
    assert_eq!(degrees, plain);
    // The task's phi (an angle) and the wrist's Euler angles, in degrees.
    let x = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--x=-0.5,1.9,0.3,20deg",
        "--json",
    ]);
    assert!(
        (numbers(&x["x"])[3] - 20f64.to_radians()).abs() < 1e-12,
        "{}",
        x["x"]
    );
    let wrist = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "wrist",
        "--x",
        "5deg,-10deg,0.2rad",
        "--json",
    ]);
    assert!((numbers(&wrist["x"])[1] + 10f64.to_radians()).abs() < 1e-15);
    let whole = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "all",
        "--x=-0.5,1.9,0.3,0,5deg,-10deg,0.3",
        "--json",
    ]);
    assert!(
        (numbers(&whole["x"])[4] - 5f64.to_radians()).abs() < 1e-9,
        "{}",
        whole["x"]
    );
    // Lengths: the carriage d1, the arm's x, the five-bar's platform point, a wrist slider.
    for (args, message) in [
        (
            vec!["--part", "arm", "--q", "10deg,0,0,0"],
            "--q value 1 (`10deg`): `d1` is a length (m); it cannot have an angle unit",
        ),
        (
            vec!["--part", "arm", "--x=1deg,1.9,0.3,0"],
            "--x value 1 (`1deg`): `x` is a length (m); it cannot have an angle unit",
        ),
        (
            vec!["--part", "wrist", "--q", "0.15,1deg,0.16"],
            "--q value 2 (`1deg`): `leg2.l` is a length (m); it cannot have an angle unit",
        ),
        (
            vec!["--part", "all", "--q", "1deg,0,0,0,0.1,0.1,0.1"],
            "--q value 1 (`1deg`): `arm.d1` is a length (m); it cannot have an angle unit",
        ),
        (
            vec!["--part", "arm", "--q", "0,0,0,0", "--qd", "0,90deg,0,0"],
            "--qd value 2 (`90deg`): --qd takes plain numbers in SI units",
        ),
    ] {
        let mut all = vec!["eval", "robots/agebot.yaml"];
        all.extend(args);
        let (code, stderr) = refused(&all);
        assert_eq!(code, 1, "{stderr}");
        assert!(stderr.contains(message), "{all:?}: {stderr}");
    }
    let (code, stderr) = refused(&["eval", "robots/five-bar.yaml", "--x", "2deg,0.38"]);
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("`x` is a length (m)"), "{stderr}");
}

/// `--elbow` picks a branch of a closed-form IGM; a numeric IGM (the PUMA 560's) would ignore
/// it without a word, so it is refused, and the message says what steers a numeric IGM.
#[test]
fn elbow_is_refused_for_a_numeric_igm() {
    let (code, stderr) = refused(&[
        "eval",
        "robots/puma560.yaml",
        "--x",
        "0.4,0.1,0.3,0,0,0",
        "--elbow",
        "negative",
    ]);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains(
            "--elbow selects a branch of a closed-form IGM; part `arm` has a numeric IGM"
        ) && stderr.contains("give --seed"),
        "{stderr}"
    );
    // The closed form still takes it: both branches of the AGEBOT arm.
    let up = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--x=-0.5,1.9,0.3,0.4",
        "--elbow",
        "positive",
        "--json",
    ]);
    let down = json(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--x=-0.5,1.9,0.3,0.4",
        "--elbow",
        "negative",
        "--json",
    ]);
    let (a, b) = (numbers(&up["q"])[2], numbers(&down["q"])[2]);
    assert!(a.sin() > 0.0 && b.sin() < 0.0, "{a} {b}");
}

/// `check` warns on stderr about values that look like a unit slip (a UR5 written in
/// millimetres with gravity in cm/s²), saying what it assumed, and changes nothing else: exit
/// status 0 and the summary of the file as read. The bundled robots get no warning.
#[test]
fn check_warns_about_implausible_units_without_changing_the_result() {
    let dir = tempfile::tempdir().unwrap();
    let ur5 = dir.path().join("ur5-mm.yaml");
    std::fs::write(
        &ur5,
        "name: ur5-mm
serial:
  - name: arm
    gravity: [0, 0, -981]
    joints:
      - {name: q1, type: revolute, d: 89.159, alpha: 90deg, link: {mass: 3.7}}
      - {name: q2, type: revolute, a: -425, link: {mass: 8.393}}
      - {name: q3, type: revolute, a: -392.25, link: {mass: 2.33}}
      - {name: q4, type: revolute, d: 109.15, alpha: 90deg, link: {mass: 1.219}}
      - {name: q5, type: revolute, d: 94.65, alpha: -90deg, link: {mass: 1.219}}
      - {name: q6, type: revolute, d: 82.3, link: {mass: 0.1879}}
",
    )
    .unwrap();
    let path = ur5.to_str().unwrap();
    let out = agebot(&["check", path]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert!(
        stdout.starts_with(&format!("{path}: valid robot description `ur5-mm`")),
        "{stdout}"
    );
    assert!(!stdout.contains("warning"), "{stdout}");
    let warnings: Vec<&str> = stderr.lines().collect();
    assert_eq!(warnings.len(), 7, "{stderr}");
    assert!(
        warnings
            .iter()
            .all(|w| w.starts_with(&format!("warning: {path}: part `arm`"))),
        "{stderr}"
    );
    assert!(
        stderr.contains("|gravity| = 981 m/s², not the Earth's 9.81; gravity is read as m/s²: it looks like cm/s²; in m/s² it is 9.8100"),
        "{stderr}"
    );
    assert!(
        stderr.contains("joint `q2`: `a` = -425 m is long for a manipulator (above 20 m); lengths are read as metres: if it is in millimetres, write -0.425"),
        "{stderr}"
    );
    // The numbers are the file's, as written: eval answers in those units.
    let eval = json(&["eval", path, "--q", "0,0,0,0,0,0", "--json"]);
    assert!(
        (numbers(&eval["pose"][0])[3] - (-425.0 - 392.25)).abs() < 1e-9,
        "{}",
        eval["pose"]
    );
    for robot in [
        "agebot",
        "agebot-2scara",
        "five-bar",
        "hexaglide",
        "puma560",
        "rus-wrist",
    ] {
        let out = agebot(&["check", &format!("robots/{robot}.yaml")]);
        assert!(out.status.success());
        assert!(
            out.stderr.is_empty(),
            "{robot}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// The equations of motion through the contract (issue 17): `mass_matrix` (symmetric),
/// `nonlinear_effects` and `coriolis_matrix` close `inverse_dynamics = M qdd + h` and
/// `h - gravity = C qd`, and `--tau` set to the inverse dynamics' torques gives back `qdd` as
/// `forward_dynamics`; for the PUMA 560 (6R) and the AGEBOT arm (a prismatic carriage), on
/// both backends, which agree. The physics itself is tested in
/// agebot-model/tests/serial_mass_matrix.rs; this checks the keys' shapes, order and wiring.
#[test]
fn eval_json_has_the_serial_dynamics_keys() {
    let mut checked = 0;
    for (file, part, q, qd, qdd) in [
        (
            "robots/puma560.yaml",
            "arm",
            "0.3,-0.6,0.4,0.9,-0.7,1.2",
            "0.5,-0.4,0.8,-1.1,0.6,0.9",
            "1.0,-0.5,0.3,2.0,-1.5,0.7",
        ),
        (
            "robots/agebot.yaml",
            "arm",
            "-0.1,0.3,-0.5,0.2",
            "0.4,-0.7,0.9,0.5",
            "0.2,1.1,-0.6,0.8",
        ),
    ] {
        let mut answers = Vec::new();
        for backend in ["interpreted", "generated"] {
            let args = [
                "eval",
                file,
                "--part",
                part,
                "--backend",
                backend,
                "--q",
                q,
                "--qd",
                qd,
                "--qdd",
                qdd,
                "--json",
            ];
            let v = json(&args);
            let n = numbers(&v["q"]).len();
            let m = matrix(&v["mass_matrix"]);
            let c = matrix(&v["coriolis_matrix"]);
            let h = numbers(&v["nonlinear_effects"]);
            assert_eq!(
                (m.len(), m[0].len(), c.len(), c[0].len(), h.len()),
                (n, n, n, n, n)
            );
            let (qd_v, qdd_v) = (numbers(&v["qd"]), numbers(&v["qdd"]));
            let (tau, g) = (numbers(&v["inverse_dynamics"]), numbers(&v["gravity"]));
            let scale = tau.iter().chain(&h).fold(1.0f64, |a, x| a.max(x.abs()));
            for i in 0..n {
                for (j, row) in m.iter().enumerate() {
                    assert_eq!(m[i][j], row[i], "{file}: M symmetric");
                }
                let mqdd_h: f64 = (0..n).map(|j| m[i][j] * qdd_v[j]).sum::<f64>() + h[i];
                assert!(
                    (mqdd_h - tau[i]).abs() <= 1e-10 * scale,
                    "{file} {backend}: M qdd + h vs tau, row {i}"
                );
                let cqd: f64 = (0..n).map(|j| c[i][j] * qd_v[j]).sum();
                assert!(
                    (cqd - (h[i] - g[i])).abs() <= 1e-10 * scale,
                    "{file} {backend}: C qd vs h - g, row {i}"
                );
            }
            assert!(v.get("forward_dynamics").is_none(), "only with --tau");
            // Back through the forward dynamics with the inverse dynamics' torques, printed
            // with every digit (serde's shortest round-trip form).
            let w = json_with_tau(&args, &tau);
            let back = numbers(&w["forward_dynamics"]);
            assert!(
                common::max_abs_diff(&back, &qdd_v) < 1e-9,
                "{file} {backend}: {back:?} vs {qdd_v:?}"
            );
            answers.push((m, h, c, back));
            checked += 1;
        }
        let (a, b) = (&answers[0], &answers[1]);
        let flat = |m: &Vec<Vec<f64>>| m.iter().flatten().copied().collect::<Vec<f64>>();
        assert!(
            common::max_abs_diff(&flat(&a.0), &flat(&b.0)) < 1e-9,
            "{file}: M of the backends"
        );
        assert!(
            common::max_abs_diff(&a.1, &b.1) < 1e-9,
            "{file}: h of the backends"
        );
        assert!(
            common::max_abs_diff(&flat(&a.2), &flat(&b.2)) < 1e-9,
            "{file}: C of the backends"
        );
        assert!(
            common::max_abs_diff(&a.3, &b.3) < 1e-9,
            "{file}: qdd of the backends"
        );
    }
    assert_eq!(checked, 4);
}

/// `--tau` is refused with the usual message for a wrong number of values (serial and
/// parallel parts, the whole robot), with exit status 1 (never a panic); a chain that moves no
/// mass names the singular joint.
#[test]
fn eval_tau_is_refused_where_there_is_no_forward_dynamics() {
    let (code, err) = refused(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "wrist",
        "--x",
        "0,0,0",
        "--tau",
        "1,2",
        "--json",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("--tau has 2 values, the part has 3 actuated joints"),
        "{err}"
    );
    let (code, err) = refused(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "all",
        "--q",
        "0,0,0,0,0.1,0.1,0.1",
        "--tau",
        "1,2,3,4,5,6",
        "--json",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("--tau has 6 values, the part has 7 actuator forces"),
        "{err}"
    );
    let (code, err) = refused(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--q",
        "0,0,0,0",
        "--tau",
        "1,2,3",
        "--json",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("--tau has 3 values, the part has 4 joints"),
        "{err}"
    );
    let (code, err) = refused(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--q",
        "0,0,0,0",
        "--tau",
        "1,2,3,1Nm",
        "--json",
    ]);
    assert!(err.contains("tau"), "{code}: {err}");
    // Massless: every mass and the payload zero (the validator accepts a massless chain;
    // forward dynamics cannot).
    let yaml = "name: ghost\nserial:\n  - name: chain\n    gravity: [0, 0, -9.81]\n    joints:\n      - {name: q1, type: revolute, a: 0.5}\n      - {name: q2, type: revolute, a: 0.4}\n    task:\n      - {axis: x}\n      - {axis: y}\n";
    let dir = std::env::temp_dir().join(format!("agebot-ghost-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ghost.yaml");
    std::fs::write(&path, yaml).unwrap();
    let path = path.to_string_lossy().into_owned();
    let ok = json(&["eval", &path, "--q", "0.1,0.2", "--json"]);
    assert!(
        matrix(&ok["mass_matrix"])
            .iter()
            .flatten()
            .all(|x| *x == 0.0)
    );
    let (code, err) = refused(&["eval", &path, "--q", "0.1,0.2", "--tau", "1,1", "--json"]);
    assert_eq!(code, 1);
    assert!(
        err.contains("the mass matrix is singular: joint 1 carries no inertia"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// The parallel parts' equations of motion through the contract (issue 17): `mass_matrix`
/// (m x m, symmetric to rounding) and `nonlinear_effects` close `inverse_dynamics = M_a qdd +
/// h_a`, `h_a` is `gravity` at rest, and `--tau` set to the inverse dynamics' forces gives
/// back `qdd` as `forward_dynamics` and `xdd` as `forward_dynamics_xdd`; for the AGEBOT
/// wrist (both backends), the five-bar and the hexaglide. The physics is tested in
/// agebot-model/tests/parallel_mass_matrix.rs; this checks the keys' shapes, order and wiring.
#[test]
fn eval_json_has_the_parallel_dynamics_keys() {
    let mut checked = 0;
    for (file, part, x, xd, xdd, backends) in [
        (
            "robots/agebot.yaml",
            "wrist",
            "0.1,-0.15,0.2",
            "0.4,-0.7,0.9",
            "2.0,1.5,-3.0",
            &["interpreted", "generated"][..],
        ),
        (
            "robots/five-bar.yaml",
            "five_bar",
            "0.03,0.36",
            "0.2,-0.1",
            "1.5,0.8",
            &["interpreted", "generated"][..],
        ),
        (
            "robots/hexaglide.yaml",
            "platform",
            "0.01,-0.02,0.41,0.05,-0.04,0.1",
            "0.1,0.05,-0.08,0.3,-0.2,0.4",
            "0.5,-0.4,0.3,1.0,0.8,-1.2",
            &["interpreted"][..],
        ),
    ] {
        for &backend in backends {
            let args = [
                "eval",
                file,
                "--part",
                part,
                "--backend",
                backend,
                "--x",
                x,
                "--xd",
                xd,
                "--xdd",
                xdd,
                "--json",
            ];
            let v = json(&args);
            let n = numbers(&v["q"]).len();
            let m = matrix(&v["mass_matrix"]);
            let h = numbers(&v["nonlinear_effects"]);
            assert_eq!((m.len(), m[0].len(), h.len()), (n, n, n), "{file}");
            let qdd = numbers(&v["qdd"]);
            let tau = numbers(&v["inverse_dynamics"]);
            let scale = tau.iter().chain(&h).fold(1.0f64, |a, x| a.max(x.abs()));
            let m_scale = m.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
            for i in 0..n {
                for (j, row) in m.iter().enumerate() {
                    assert!(
                        (m[i][j] - row[i]).abs() <= 1e-12 * m_scale,
                        "{file}: M_a symmetric"
                    );
                }
                let mqdd_h: f64 = (0..n).map(|j| m[i][j] * qdd[j]).sum::<f64>() + h[i];
                assert!(
                    (mqdd_h - tau[i]).abs() <= 1e-10 * scale,
                    "{file} {backend}: M_a qdd + h_a vs tau, row {i}"
                );
            }
            assert!(v.get("forward_dynamics").is_none(), "only with --tau");
            assert!(v.get("forward_dynamics_xdd").is_none(), "only with --tau");
            // At rest h_a is the gravity compensation.
            let mut at_rest = args.to_vec();
            at_rest.drain(8..12);
            let r = json(&at_rest);
            assert!(
                common::max_abs_diff(&numbers(&r["nonlinear_effects"]), &numbers(&r["gravity"]))
                    < 1e-12 * scale,
                "{file} {backend}: h_a at rest vs gravity"
            );
            let w = json_with_tau(&args, &tau);
            let back = numbers(&w["forward_dynamics"]);
            assert!(
                common::max_abs_diff(&back, &qdd) < 1e-9,
                "{file} {backend}: {back:?} vs {qdd:?}"
            );
            let back_x = numbers(&w["forward_dynamics_xdd"]);
            assert!(
                common::max_abs_diff(&back_x, &numbers(&v["xdd"])) < 1e-9,
                "{file} {backend}: {back_x:?} vs {xdd}"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 5);
}
