//! `agebot eval --backend generated` on a compiled-in parallel part prints the generated
//! `mass_matrix` and `nonlinear_effects` (`ParallelBackend::actuator_dynamics`, issue 17 step
//! 3), which equal the interpreter's to rounding: 1e-12 relative to the largest entry (at
//! least 1), on the AGEBOT wrist and the five-bar, at rest and moving. The keys and their
//! presence are the interpreter's.

mod common;

use common::run_json as json;
use serde_json::Value;

fn flat(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(flat).collect(),
        Value::Number(n) => vec![n.as_f64().unwrap()],
        _ => panic!("not numbers: {v}"),
    }
}

#[test]
fn generated_actuator_dynamics_equal_the_interpreters_in_the_json() {
    let mut checked = 0;
    for (file, part, x, xd) in [
        (
            "robots/agebot.yaml",
            "wrist",
            "0.1,-0.15,0.2",
            "0.4,-0.7,0.9",
        ),
        ("robots/five-bar.yaml", "five_bar", "0.03,0.36", "0.2,-0.1"),
    ] {
        for rates in [None, Some(xd)] {
            let eval = |backend: &str| {
                let mut a = vec!["eval", file, "--part", part, "--backend", backend, "--x", x];
                if let Some(v) = rates {
                    a.extend(["--xd", v]);
                }
                a.push("--json");
                json(&a)
            };
            let (g, i) = (eval("generated"), eval("interpreted"));
            assert_eq!(g["backend"], "generated");
            for key in ["mass_matrix", "nonlinear_effects", "coriolis_matrix"] {
                let (a, b) = (flat(&g[key]), flat(&i[key]));
                assert_eq!(a.len(), b.len(), "{file} {key}");
                let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                let diff = a
                    .iter()
                    .zip(&b)
                    .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
                assert!(diff <= 1e-12 * scale, "{file} {key}: {a:?} vs {b:?}");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 4);
}
