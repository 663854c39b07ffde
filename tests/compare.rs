//! `agebot compare` on the two bundled designs, and `agebot eval --part all`: the files are
//! written and readable, the Markdown shows the JSON's figures, and the figures agree with
//! values derived independently (hand sums of masses, the drives' carriers read off the
//! designs, the stiffness from the arm's analytic Jacobian, the wrist's constant forces of
//! AGEBOT.md).

mod common;

use agebot_model::runtime::{SerialData, compute_jacobian};
use common::{arm, run_agebot};
use nalgebra::{DMatrix, Matrix4};
use serde_json::Value;

fn compare(out: &std::path::Path) -> Value {
    let out = out.to_str().unwrap();
    let output = run_agebot(&[
        "compare",
        "robots/agebot.yaml",
        "robots/agebot-2scara.yaml",
        "--out",
        out,
        "--json",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("stdout is JSON")
}

/// The bundled pair's comparison, run once for every test of this file (it is the slowest
/// command of the suite): its output directory, kept while the tests run, and its JSON.
fn bundled_comparison() -> &'static (tempfile::TempDir, Value) {
    static RUN: std::sync::OnceLock<(tempfile::TempDir, Value)> = std::sync::OnceLock::new();
    RUN.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let report = compare(dir.path());
        (dir, report)
    })
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn compare_writes_a_report_whose_markdown_shows_the_json_figures() {
    let (dir, report) = bundled_comparison();
    let on_disk: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("comparison.json")).unwrap())
            .unwrap();
    assert_eq!(*report, on_disk);
    let md = std::fs::read_to_string(dir.path().join("comparison.md")).unwrap();
    let html = std::fs::read_to_string(dir.path().join("comparison.html")).unwrap();
    for d in report["designs"].as_array().unwrap() {
        let mass = format!("{:.1}", num(&d["moving_mass_kg"]));
        assert!(
            md.contains(&mass) && html.contains(&mass),
            "moving mass {mass}"
        );
        for a in d["actuators"].as_array().unwrap() {
            for s in a["scenarios"].as_object().unwrap().values() {
                for key in ["peak_static", "rms_static", "peak_total"] {
                    let shown = format!("| {:.1} |", num(&s[key]));
                    assert!(
                        md.contains(&shown),
                        "{}: {key} {shown} not in the Markdown",
                        a["name"]
                    );
                }
            }
        }
        let area = format!("{:.2}", num(&d["workspace"]["area_m2"]));
        assert!(md.contains(&area), "area {area}");
    }
    for c in report["claims"].as_array().unwrap() {
        let ratio = format!("{:.3}", num(&c["ratio"]));
        let verdict = format!("| {} |", c["verdict"].as_str().unwrap());
        assert_eq!(
            c["supported"].as_bool().unwrap(),
            c["verdict"] == "supported",
            "{c}"
        );
        let line = md
            .lines()
            .find(|l| l.starts_with(&format!("| {}", c["claim"].as_str().unwrap())))
            .expect("claim row");
        assert!(
            line.contains(&ratio) && line.contains(&verdict),
            "{line} vs {c}"
        );
    }
    // The figures: SVGs parse, PNGs have the size drawn.
    for name in [
        "workspace.svg",
        "statics-agebot-arm.svg",
        "statics-agebot-wrist.svg",
    ] {
        let svg = std::fs::read_to_string(dir.path().join(name)).unwrap();
        roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    for (name, size) in [
        ("workspace.png", (800, 800)),
        ("statics-agebot-arm.png", (1200, 700)),
    ] {
        let decoder = png::Decoder::new(std::fs::File::open(dir.path().join(name)).unwrap());
        let info = decoder.read_info().unwrap();
        assert_eq!((info.info().width, info.info().height), size, "{name}");
    }
}

#[test]
fn compare_figures_agree_with_independent_values() {
    let (_, report) = bundled_comparison();
    let (standard, scara) = (&report["designs"][0], &report["designs"][1]);
    // Hand sums of the YAML masses: links 282 + 106 + 52 + 84, wrist 3 x (1.5 + 2) + 5; the
    // 2SCARA's carriage 326.571, five-bar links 2 x 43.754 + 58.315 + 39.578, forearm 84, wrist.
    assert!((num(&standard["moving_mass_kg"]) - 539.5).abs() < 1e-9);
    let scara_mass = 326.571 + 2.0 * 43.754 + 58.315 + 39.578 + 84.0 + 15.5;
    assert!((num(&scara["moving_mass_kg"]) - scara_mass).abs() < 1e-9);
    // Drives: the standard arm's theta2 and theta3 ride on links 2 and 3, which turn; the
    // five-bar's two motors sit on the carriage, which only translates.
    let motion = |d: &Value| -> Vec<(String, String)> {
        d["actuators"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| {
                (
                    a["name"].as_str().unwrap().into(),
                    a["carrier_motion"].as_str().unwrap().into(),
                )
            })
            .collect()
    };
    let expect = |v: &[(String, String)], name: &str, m: &str| {
        assert!(v.contains(&(name.into(), m.into())), "{name} {m} in {v:?}")
    };
    let (ms, mc) = (motion(standard), motion(scara));
    expect(&ms, "arm.d1", "ground");
    expect(&ms, "arm.theta1", "translating");
    expect(&ms, "arm.theta2", "rotating");
    expect(&ms, "arm.theta3", "rotating");
    expect(&mc, "scara.left.q1", "translating");
    expect(&mc, "scara.right.q2", "translating");
    expect(&mc, "forearm.theta3", "rotating");
    assert_eq!(
        (
            num(&standard["rotary_gears_on_rotating_links"]),
            num(&scara["rotary_gears_on_rotating_links"])
        ),
        (2.0, 1.0)
    );
    // Without joint limits the standard arm's flange reaches the disc of radius
    // L2 + L3 + L4 = 1.95 m about the shoulder: pi 1.95² = 11.95 m², counted on a grid from below
    // (cells the samples missed) and above (cells the rim only touches).
    let area = num(&standard["workspace"]["area_m2"]);
    let disc = std::f64::consts::PI * 1.95 * 1.95;
    assert!(
        (area - disc).abs() < 0.02 * disc,
        "workspace {area} m² vs the disc's {disc}"
    );
    // The carriage carries no static load: the rail is horizontal; only dynamics move it, so
    // its dynamic share is undefined, and its total is the carriage's whole force.
    for d in [standard, scara] {
        let d1 = &d["actuators"][0]["scenarios"]["agebot-arm"];
        assert!(num(&d1["peak_static"]).abs() < 1e-9, "{d1}");
        assert!(
            d1["dynamic_share"].is_null() && num(&d1["peak_total"]) > 100.0,
            "{d1}"
        );
    }
    // In the wrist scenario the arm stands still: its totals are its statics up to the
    // wrist's small reactions.
    let theta1 = &standard["actuators"][1]["scenarios"]["agebot-wrist"];
    assert!(num(&theta1["dynamic_share"]) < 1e-3, "{theta1}");
    // The standard design's flange stiffness at the first sample (point A) from the arm's
    // analytic Jacobian: K = (P J K_q^-1 J^T P^T)^-1 on the position rows x, y, z.
    let point_a = format!("--x=-0.12,1.98,0,{}", 17f64.to_radians());
    let output = run_agebot(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        &point_a,
        "--json",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let eval: Value = serde_json::from_slice(&output.stdout).unwrap();
    let q: Vec<f64> = eval["q"].as_array().unwrap().iter().map(num).collect();
    let arm = arm();
    let mut data = SerialData::new(&arm);
    let j = compute_jacobian(&arm, &mut data, &q);
    let task = DMatrix::from_fn(4, 4, |r, c| j[([0, 1, 2, 5][r], c)]);
    let compliance =
        DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1e-8, 1e-5, 1e-5, 1e-5]));
    let cx = &task * compliance * task.transpose();
    let kt = cx.view((0, 0), (3, 3)).into_owned().try_inverse().unwrap();
    let expected = kt.symmetric_eigenvalues().min();
    let got = num(&standard["scenarios"][0]["stiffness_start_n_per_m"]);
    assert!(
        (got - expected).abs() < 1e-5 * expected,
        "stiffness {got} vs analytic {expected}"
    );
}

#[test]
fn eval_part_all_gives_the_whole_robot() {
    // phi = 0: the last link points up, so the wrist stands upright on it and its legs carry
    // the constant 24.525 N of AGEBOT.md's finding.
    let output = run_agebot(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "all",
        "--x=-0.5,1.9,0.3,0,0.1,-0.2,0.3",
        "--json",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let v: Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(v["kind"], "robot");
    let x: Vec<f64> = v["x"].as_array().unwrap().iter().map(num).collect();
    for (a, b) in x.iter().zip([-0.5, 1.9, 0.3, 0.0, 0.1, -0.2, 0.3]) {
        assert!((a - b).abs() < 1e-9, "{x:?}");
    }
    let g: Vec<f64> = v["gravity"].as_array().unwrap().iter().map(num).collect();
    for leg in &g[4..] {
        assert!((leg - 24.525).abs() < 1e-9, "{g:?}");
    }
    let base = &v["parts"]["wrist"]["base_pose"];
    let m = Matrix4::from_fn(|r, c| num(&base[r][c]));
    assert!((m[(1, 2)] - 1.0).abs() < 1e-12, "z_b is up: {m}");
    // On the 2SCARA, the task through --x, then its actuators through --q (the DGM), give
    // the same task back.
    let task = "--x=-0.5,1.9,0.3,0.4,0.1,-0.2,0.3";
    let there = run_agebot(&[
        "eval",
        "robots/agebot-2scara.yaml",
        "--part",
        "all",
        task,
        "--json",
    ]);
    assert!(
        there.status.success(),
        "{}",
        String::from_utf8_lossy(&there.stderr)
    );
    let there: Value = serde_json::from_slice(&there.stdout).unwrap();
    let q: Vec<String> = there["q"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| num(x).to_string())
        .collect();
    let back = run_agebot(&[
        "eval",
        "robots/agebot-2scara.yaml",
        "--part",
        "all",
        &format!("--q={}", q.join(",")),
        "--json",
    ]);
    assert!(
        back.status.success(),
        "{}",
        String::from_utf8_lossy(&back.stderr)
    );
    let back: Value = serde_json::from_slice(&back.stdout).unwrap();
    for (a, b) in back["x"]
        .as_array()
        .unwrap()
        .iter()
        .zip(there["x"].as_array().unwrap())
    {
        assert!((num(a) - num(b)).abs() < 1e-9, "{back} vs {there}");
    }
    // The whole IIGM: the 2SCARA's actuator velocities for a task velocity, checked against
    // the arm's own: the standard robot's arm block is the arm's IIGM (J of eq. 16).
    let iigm = run_agebot(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "all",
        "--x=-0.5,1.9,0.3,0.4,0,0,0",
        "--xd=0.1,-0.2,0.05,0.3,0,0,0",
        "--json",
    ]);
    assert!(
        iigm.status.success(),
        "{}",
        String::from_utf8_lossy(&iigm.stderr)
    );
    let iigm: Value = serde_json::from_slice(&iigm.stdout).unwrap();
    let arm = run_agebot(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "arm",
        "--x=-0.5,1.9,0.3,0.4",
        "--xd=0.1,-0.2,0.05,0.3",
        "--json",
    ]);
    let arm: Value = serde_json::from_slice(&arm.stdout).unwrap();
    for k in 0..4 {
        assert!(
            (num(&iigm["qd"][k]) - num(&arm["qd"][k])).abs() < 1e-7,
            "{} vs {}",
            iigm["qd"],
            arm["qd"]
        );
    }
    let bad = run_agebot(&[
        "eval",
        "robots/agebot.yaml",
        "--part",
        "all",
        "--backend",
        "generated",
        "--q",
        "0,0,0,0,0,0,0",
    ]);
    assert!(
        !bad.status.success()
            && String::from_utf8_lossy(&bad.stderr).contains("evaluated by the interpreter")
    );
}

/// `agebot compare FIRST SECOND --json [flags]` into `out`, or its failure's stderr.
fn compare_files(
    first: &str,
    second: &str,
    out: &std::path::Path,
    flags: &[&str],
) -> Result<Value, String> {
    let mut args = vec![
        "compare",
        first,
        second,
        "--out",
        out.to_str().unwrap(),
        "--json",
    ];
    args.extend(flags);
    let output = run_agebot(&args);
    if output.status.success() {
        Ok(serde_json::from_slice(&output.stdout).expect("stdout is JSON"))
    } else {
        assert_eq!(
            output.status.code(),
            Some(1),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        Err(String::from_utf8_lossy(&output.stderr).into_owned())
    }
}

/// Two descriptions of the same kinematics, one length written 1e-12 m longer: their
/// stiffness and torques differ by numerical error (about 1e-10 relative), which once
/// decided "higher rigidity: supported". No claim is decided below the threshold; at a
/// threshold of 0 the same figures are decided, so the verdict comes from the threshold.
#[test]
fn designs_that_differ_by_numerical_error_show_no_difference() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(common::repo_path("robots/agebot.yaml")).unwrap();
    let nudged = text.replace(
        "        a: 0.67            # L2",
        "        a: 0.670000000001  # L2",
    );
    assert_ne!(nudged, text, "the nudge applies");
    let second = dir.path().join("nudged.yaml");
    std::fs::write(&second, nudged).unwrap();
    let second = second.to_str().unwrap();
    // The bundled pair's settings (comparisons/agebot-2scara.yaml) for these two designs.
    let settings = ["--comparison", "comparisons/agebot-2scara.yaml"];
    let report = compare_files(
        "robots/agebot.yaml",
        second,
        &dir.path().join("out"),
        &settings,
    )
    .unwrap();
    assert_eq!(report["assumptions"]["verdict_threshold"], 0.01);
    let claims = report["claims"].as_array().unwrap();
    assert_eq!(claims.len(), 4);
    let md = std::fs::read_to_string(dir.path().join("out/comparison.md")).unwrap();
    for c in claims {
        assert!(num(&c["relative_difference"]).abs() < 1e-9, "{c}");
        assert_eq!(c["verdict"], "no difference", "{c}");
        assert_eq!(c["supported"], false, "{c}");
        assert_eq!(c["statement"], "agebot and agebot within 1.0 %", "{c}");
        let row = md
            .lines()
            .find(|l| l.starts_with(&format!("| {} |", c["claim"].as_str().unwrap())))
            .expect("claim row");
        assert!(row.contains("| no difference |"), "{row}");
    }
    let exact = compare_files(
        "robots/agebot.yaml",
        second,
        &dir.path().join("exact"),
        &[&settings[..], &["--verdict-threshold", "0"]].concat(),
    )
    .unwrap();
    let rigidity = &exact["claims"][1];
    assert_eq!(rigidity["claim"], "higher rigidity");
    assert_ne!(rigidity["verdict"], "no difference", "{rigidity}");
}

/// The bundled pair reads as docs/design-comparison.md says, with the differences spelt out
/// for the two designs.
#[test]
fn the_bundled_pair_reads_as_the_papers_claims() {
    let dir = tempfile::tempdir().unwrap();
    let report = compare(dir.path());
    let verdicts: Vec<(&str, &str)> = report["claims"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (c["claim"].as_str().unwrap(), c["verdict"].as_str().unwrap()))
        .collect();
    assert_eq!(
        verdicts,
        [
            ("lower mass", "not supported"),
            ("higher rigidity", "supported"),
            ("cheaper gears (fewer on moving links)", "supported"),
            ("cheaper gears (smaller torques)", "supported"),
        ]
    );
    assert_eq!(
        report["claims"][0]["statement"],
        "agebot-2scara: 13.3 % higher than agebot"
    );
    assert_eq!(
        report["claims"][2]["statement"],
        "agebot-2scara: 50.0 % fewer than agebot"
    );
}

/// A one-coordinate task group (a slider's height) moved by a scenario: the workspace
/// figure's path once read its second coordinate, a panic. Now refused, like any group whose
/// first coordinates are not its frame's world x and y (the wrist's angles).
#[test]
fn a_workspace_group_without_world_x_and_y_is_refused_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let robot = dir.path().join("slider.yaml");
    std::fs::write(
        &robot,
        "name: slider\nserial:\n  - name: slider\n    gravity: [0, 0, -9.81]\n    joints:\n      - {name: d1, type: prismatic, link: {mass: 3}}\n    task: [{axis: z}]\n",
    )
    .unwrap();
    let scenario = dir.path().join("lift.yaml");
    std::fs::write(
        &scenario,
        "name: lift\npart: slider\nsample_rate: 100\nlimits: {velocity: 1, acceleration: 1}\npoints:\n  - {name: A, at: [0]}\n  - {name: B, at: [0.5]}\n",
    )
    .unwrap();
    let robot = robot.to_str().unwrap();
    let scenario = scenario.to_str().unwrap();
    let err = compare_files(
        robot,
        robot,
        &dir.path().join("out"),
        &[
            "--scenario",
            scenario,
            "--payload",
            "1",
            "--workspace-group",
            "slider",
        ],
    )
    .unwrap_err();
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        err.contains("task group `slider` of robot `slider` has the coordinates [z]")
            && err.contains("--workspace-group needs a group whose first two coordinates are its frame's x and y"),
        "{err}"
    );
    let err = compare_files(
        "robots/agebot.yaml",
        "robots/agebot-2scara.yaml",
        &dir.path().join("out"),
        &["--workspace-group", "wrist"],
    )
    .unwrap_err();
    assert!(
        err.contains("has the coordinates [alpha, beta, gamma]"),
        "{err}"
    );
}

/// comparison.json's keys, in order, at every level: the report is built from typed results
/// (src/compare/results.rs) whose field names are these keys, so a renamed field would change
/// the file other tools read. The lists are the keys the JSON had when it was built by hand.
#[test]
fn the_json_keys_are_the_ones_it_always_had() {
    let (_, report) = bundled_comparison();
    let keys = |v: &Value| -> Vec<String> {
        v.as_object()
            .unwrap_or_else(|| panic!("an object: {v}"))
            .keys()
            .cloned()
            .collect()
    };
    assert_eq!(keys(report), ["designs", "assumptions", "claims", "files"]);
    let mut forces_seen = 0;
    for d in report["designs"].as_array().unwrap() {
        assert_eq!(
            keys(d),
            [
                "file",
                "robot",
                "moving_mass_kg",
                "payload_kg",
                "payload_to_moving_mass",
                "rotary_gears",
                "rotary_gears_on_rotating_links",
                "largest_rotary_peak_static_n_m",
                "actuators",
                "scenarios",
                "workspace"
            ]
        );
        for a in d["actuators"].as_array().unwrap() {
            assert_eq!(
                keys(a),
                [
                    "name",
                    "kind",
                    "unit",
                    "carried_by",
                    "carrier_motion",
                    "scenarios"
                ]
            );
            assert_eq!(keys(&a["scenarios"]), ["agebot-arm", "agebot-wrist"]);
            for f in a["scenarios"].as_object().unwrap().values() {
                // The bundled pair states no effort limits (tests/joint_limits.rs has them).
                assert_eq!(
                    keys(f),
                    [
                        "peak_static",
                        "rms_static",
                        "peak_total",
                        "rms_total",
                        "dynamic_share"
                    ]
                );
                forces_seen += 1;
            }
        }
        for s in d["scenarios"].as_array().unwrap() {
            assert_eq!(
                keys(s),
                [
                    "name",
                    "group",
                    "samples",
                    "condition_max",
                    "condition_mean",
                    "stiffness_min_n_per_m",
                    "stiffness_start_n_per_m",
                    "parallel"
                ]
            );
            for p in s["parallel"].as_array().unwrap() {
                assert_eq!(keys(p), ["part", "sigma_min", "sigma_max"]);
            }
        }
        assert_eq!(
            keys(&d["workspace"]),
            ["group", "area_m2", "cell_m", "draws", "valid"]
        );
    }
    // 7 actuators in each design, 2 scenarios.
    assert_eq!(forces_seen, 2 * 7 * 2);
    assert_eq!(
        keys(&report["assumptions"]),
        [
            "payload_kg",
            "gear_stiffness_n_m_per_rad",
            "axis_stiffness_n_per_m",
            "links",
            "statics",
            "dynamics",
            "quality_stride",
            "verdict_threshold"
        ]
    );
    for c in report["claims"].as_array().unwrap() {
        assert_eq!(
            keys(c),
            [
                "claim",
                "supported",
                "verdict",
                "statement",
                "first",
                "second",
                "ratio",
                "relative_difference",
                "threshold",
                "measure"
            ]
        );
    }
    assert_eq!(
        keys(&report["files"]),
        ["markdown", "html", "workspace", "statics"]
    );
}
