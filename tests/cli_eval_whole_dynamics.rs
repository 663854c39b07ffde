//! `agebot eval --part all`'s dynamics keys (docs/eval-json.md): `mass_matrix`,
//! `nonlinear_effects` and, with `--tau`, `forward_dynamics`, over every actuator.
//! - for a robot of one part they are the part's own keys (`--part PART`), which another
//!   algorithm computes (CRBA and RNEA for a serial part, the parallel part's unit-acceleration
//!   construction);
//! - at rest `nonlinear_effects` is `gravity`; `mass_matrix` is symmetric positive definite;
//! - `--tau` set to `nonlinear_effects` gives zero acceleration, and `--tau = h + M e_k`
//!   gives `e_k` (the forward dynamics inverts the equations of motion the keys state).

mod common;

use common::run_json as json;
use serde_json::Value;

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(numbers).collect()
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|t| format!("{t:?}"))
        .collect::<Vec<_>>()
        .join(",")
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

/// A robot of one part: `--part all` and `--part PART` give the same dynamics.
#[test]
fn for_one_part_the_whole_robots_dynamics_are_the_parts() {
    for (file, part, state) in [
        (
            "robots/puma560.yaml",
            "arm",
            ["--x", "0.4,0.2,0.3,0.1,0.2,0.3"],
        ),
        ("robots/five-bar.yaml", "five_bar", ["--x", "0,0.2"]),
        ("robots/rus-wrist.yaml", "wrist", ["--x", "0.05,-0.04,0.1"]),
    ] {
        let mut args = vec!["eval", file, "--part", "all"];
        args.extend(state);
        let n = json(&[args.clone(), vec!["--json"]].concat())["q"]
            .as_array()
            .unwrap()
            .len();
        let xd = list(&(0..n).map(|k| 0.1 * (k as f64 + 1.0)).collect::<Vec<_>>());
        let tau = list(&(0..n).map(|k| 3.0 - k as f64).collect::<Vec<_>>());
        let with = |part: &str| {
            let mut a = vec!["eval", file, "--part", part];
            a.extend(state);
            a.extend(["--xd", &xd, "--tau", &tau, "--json"]);
            json(&a)
        };
        // A serial part's --xd is its task twist; for the PUMA's orientation rows that is the
        // angular velocity, not the chart rates the whole robot takes: compare at rest there.
        let (whole, own) = if part == "arm" {
            let rest = |p: &str| {
                let mut a = vec!["eval", file, "--part", p];
                a.extend(state);
                a.extend(["--tau", &tau, "--json"]);
                json(&a)
            };
            (rest("all"), rest(part))
        } else {
            (with("all"), with(part))
        };
        for key in ["nonlinear_effects", "forward_dynamics"] {
            let (a, b) = (numbers(&whole[key]), numbers(&own[key]));
            let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            assert!(
                max_diff(&a, &b) < 1e-9 * scale,
                "{file} {key}: {a:?} vs {b:?}"
            );
        }
        let (a, b) = (matrix(&whole["mass_matrix"]), matrix(&own["mass_matrix"]));
        let (a, b) = (a.concat(), b.concat());
        let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        assert!(
            max_diff(&a, &b) < 1e-9 * scale,
            "{file} mass_matrix: {a:?} vs {b:?}"
        );
    }
}

/// The whole AGEBOT and its 2SCARA variant: shapes, symmetry, the statics at rest, and the
/// forward dynamics against the equations of motion the keys state.
#[test]
fn the_whole_robots_equations_of_motion_hold_in_the_json() {
    for file in ["robots/agebot.yaml", "robots/agebot-2scara.yaml"] {
        let x = "-0.5,1.7,0.2,0.6,0.2,-0.1,0.3";
        let rest = json(&["eval", file, "--part", "all", "--x", x, "--json"]);
        let n = rest["actuated_names"].as_array().unwrap().len();
        assert_eq!(n, 7);
        let m = matrix(&rest["mass_matrix"]);
        assert_eq!((m.len(), m[0].len()), (n, n));
        let scale = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        for (i, row) in m.iter().enumerate() {
            assert!(row[i] > 0.0, "{file}: M[{i}][{i}] = {}", row[i]);
            for (j, v) in row.iter().enumerate() {
                assert!((v - m[j][i]).abs() < 1e-12 * scale, "{file}: M asymmetric");
            }
        }
        let g = numbers(&rest["gravity"]);
        let h = numbers(&rest["nonlinear_effects"]);
        assert!(max_diff(&h, &g) < 1e-10 * g.iter().fold(1.0f64, |a, v| a.max(v.abs())));
        // Moving: h differs from the statics, and tau = h + M e_k accelerates actuator k alone.
        let xd = "0.1,0.2,0.1,0.3,0.2,0.1,0.1";
        let moving = json(&[
            "eval", file, "--part", "all", "--x", x, "--xd", xd, "--json",
        ]);
        let h = numbers(&moving["nonlinear_effects"]);
        assert!(max_diff(&h, &g) > 1e-3, "{file}: no velocity terms");
        for k in [0, 3, 5] {
            let tau: Vec<f64> = (0..n).map(|i| h[i] + m[i][k]).collect();
            let t = list(&tau);
            let f = json(&[
                "eval", file, "--part", "all", "--x", x, "--xd", xd, "--tau", &t, "--json",
            ]);
            let qdd = numbers(&f["forward_dynamics"]);
            let unit: Vec<f64> = (0..n).map(|i| f64::from(u8::from(i == k))).collect();
            assert!(max_diff(&qdd, &unit) < 1e-8, "{file}: e_{k} gave {qdd:?}");
            // The keys of the state are unchanged by --tau.
            assert_eq!(f["mass_matrix"], moving["mass_matrix"]);
            assert_eq!(f["qd"], moving["qd"]);
        }
    }
}
