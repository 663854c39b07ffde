//! `agebot eval`'s `coriolis_matrix` key for parallel parts and for `--part all`
//! (docs/eval-json.md, issue 17): its shape, and the two properties it states, from the JSON
//! alone:
//! - `coriolis_matrix . qd = nonlinear_effects - nonlinear_effects at rest`;
//! - `Mdot - 2C` is skew, with `Mdot` from five-point central differences of `mass_matrix`
//!   along the motion (`--x` moved by `t --xd`),
//!
//! both to 1e-9 relative to the largest entry compared (at least 1); and for a robot of one
//! parallel part, `--part all` gives the part's own matrix. The physics over many states is
//! agebot-model/tests/actuator_coriolis_matrix.rs; this checks the wiring and the keys.

mod common;

use common::run_json as json;
use serde_json::Value;

const TOLERANCE: f64 = 1e-9;

/// Time step of the differences (s); see agebot-model/tests/actuator_coriolis_matrix.rs.
const H: f64 = 1e-4;

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(numbers)
        .collect()
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|t| format!("{t:?}"))
        .collect::<Vec<_>>()
        .join(",")
}

fn parse(v: &str) -> Vec<f64> {
    v.split(',').map(|t| t.parse().unwrap()).collect()
}

/// The two residuals of one state: `|C qd - (h - h0)|` and `|S + S^T|`, `S = Mdot - 2C`, each
/// over the largest entry compared (at least 1).
#[allow(
    clippy::needless_range_loop,
    reason = "the skew check reads entries (i, j) and (j, i) of two matrices"
)]
fn residuals(selection: &[&str], x: &str, xd: &str) -> (f64, f64) {
    let eval = |extra: &[&str]| {
        let mut a = vec!["eval"];
        a.extend(selection);
        a.extend(extra);
        a.push("--json");
        json(&a)
    };
    let moving = eval(&["--x", x, "--xd", xd]);
    let rest = eval(&["--x", x]);
    let c = matrix(&moving["coriolis_matrix"]);
    let qd = numbers(&moving["qd"]);
    let n = qd.len();
    assert_eq!((c.len(), c[0].len()), (n, n), "{selection:?}: shape");
    let (h, h0) = (
        numbers(&moving["nonlinear_effects"]),
        numbers(&rest["nonlinear_effects"]),
    );
    let velocity: Vec<f64> = h.iter().zip(&h0).map(|(a, b)| a - b).collect();
    let scale = velocity.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    let closed = (0..n)
        .map(|i| ((0..n).map(|j| c[i][j] * qd[j]).sum::<f64>() - velocity[i]).abs())
        .fold(0.0, f64::max)
        / scale;
    // At rest C is zero.
    let c0 = matrix(&rest["coriolis_matrix"]);
    assert!(
        c0.iter().flatten().all(|v| *v == 0.0),
        "{selection:?}: C at rest {c0:?}"
    );
    let (x0, rates) = (parse(x), parse(xd));
    let m_at = |t: f64| {
        let xt: Vec<f64> = x0.iter().zip(&rates).map(|(a, v)| a + t * v).collect();
        matrix(&eval(&["--x", &list(&xt)])["mass_matrix"])
    };
    let (m2, m1, p1, p2) = (m_at(-2.0 * H), m_at(-H), m_at(H), m_at(2.0 * H));
    let mdot =
        |i: usize, j: usize| (m2[i][j] - 8.0 * m1[i][j] + 8.0 * p1[i][j] - p2[i][j]) / (12.0 * H);
    let mut skew: f64 = 0.0;
    let mut size: f64 = 1.0;
    for i in 0..n {
        for j in 0..n {
            let s_ij = mdot(i, j) - 2.0 * c[i][j];
            let s_ji = mdot(j, i) - 2.0 * c[j][i];
            skew = skew.max((s_ij + s_ji).abs());
            size = size.max(mdot(i, j).abs()).max(c[i][j].abs());
        }
    }
    (closed, skew / size)
}

#[test]
fn parallel_parts_coriolis_matrix_closes_the_velocity_terms_and_is_skew_with_mdot() {
    let mut checked = 0;
    for (file, part, x, xd) in [
        (
            "robots/agebot.yaml",
            "wrist",
            "0.1,-0.15,0.2",
            "0.4,-0.7,0.9",
        ),
        ("robots/five-bar.yaml", "five_bar", "0.03,0.36", "0.2,-0.1"),
        (
            "robots/hexaglide.yaml",
            "platform",
            "0.01,-0.02,0.41,0.05,-0.04,0.1",
            "0.1,0.05,-0.08,0.3,-0.2,0.4",
        ),
        (
            "robots/3rrr.yaml",
            "platform",
            "0.01,-0.02,0.03",
            "0.05,0.04,-0.3",
        ),
    ] {
        let (closed, skew) = residuals(&[file, "--part", part], x, xd);
        assert!(closed < TOLERANCE, "{file}: C qd vs h - h0: {closed:.1e}");
        assert!(skew < TOLERANCE, "{file}: Mdot - 2C not skew: {skew:.1e}");
        checked += 1;
    }
    assert_eq!(checked, 4);
}

#[test]
fn the_whole_robots_coriolis_matrix_closes_the_velocity_terms_and_is_skew_with_mdot() {
    for file in ["robots/agebot.yaml", "robots/agebot-2scara.yaml"] {
        let (closed, skew) = residuals(
            &[file, "--part", "all"],
            "-0.5,1.7,0.2,0.6,0.2,-0.1,0.3",
            "0.1,0.2,0.1,0.3,0.2,0.1,0.1",
        );
        assert!(closed < TOLERANCE, "{file}: C qd vs h - h0: {closed:.1e}");
        assert!(skew < TOLERANCE, "{file}: Mdot - 2C not skew: {skew:.1e}");
    }
}

/// For a robot of one parallel part both are the Christoffel-symbol matrix of the same `M_a`.
#[test]
fn for_one_parallel_part_the_whole_robots_coriolis_matrix_is_the_parts() {
    let state = ["--x", "0,0.2", "--xd", "0.2,-0.1", "--json"];
    let whole = json(
        &[
            &["eval", "robots/five-bar.yaml", "--part", "all"][..],
            &state,
        ]
        .concat(),
    );
    let own = json(
        &[
            &["eval", "robots/five-bar.yaml", "--part", "five_bar"][..],
            &state,
        ]
        .concat(),
    );
    let (a, b) = (
        matrix(&whole["coriolis_matrix"]).concat(),
        matrix(&own["coriolis_matrix"]).concat(),
    );
    let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    let diff = a
        .iter()
        .zip(&b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(diff < 1e-9 * scale, "{a:?} vs {b:?}");
}
