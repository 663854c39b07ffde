//! The `libm` maths of `no_std` generated code agrees with `std`'s to rounding, the angle
//! wrap matches its `rem_euclid` definition, and a reach error carries its margin. (The
//! conversion into `agebot-model`'s error is exercised by the root package's backend tests:
//! generated std code reports its chain and DGM errors through it.)

use agebot_rt::math::Float;
use agebot_rt::{KinematicsError, planar_prrr_check_reach, wrap_angle};

/// Relative agreement of two results to a few ulp (both are finite here).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn libm_maths_is_std_maths_to_rounding() {
    let mut x = -40.0_f64;
    while x < 40.0 {
        // Called through the trait: `libm`, whatever std offers.
        let (s, c) = <f64 as Float>::sin_cos(x);
        assert!(close(s, x.sin()) && close(c, x.cos()), "{x}");
        assert!(close(<f64 as Float>::atan2(x, 0.7), x.atan2(0.7)), "{x}");
        assert!(close(<f64 as Float>::sqrt(x.abs()), x.abs().sqrt()), "{x}");
        assert!(close(<f64 as Float>::hypot(x, 3.0), x.hypot(3.0)), "{x}");
        let u = (x / 40.0).clamp(-1.0, 1.0);
        assert!(close(<f64 as Float>::asin(u), u.asin()), "{u}");
        x += 0.137;
    }
    assert!(<f64 as Float>::sqrt(-1.0).is_nan());
}

#[test]
fn wrap_angle_is_the_rem_euclid_wrap() {
    use std::f64::consts::{PI, TAU};
    for k in -2000..2000 {
        let a = f64::from(k) * 0.0123;
        let w = wrap_angle(a);
        assert!(w > -PI && w <= PI, "{a} -> {w}");
        let reference = {
            let r = a.rem_euclid(TAU);
            if r > PI { r - TAU } else { r }
        };
        // Inside (-pi, pi] the angle is returned as it is; outside, the definitions agree.
        assert!((w - reference).abs() < 1e-12, "{a}: {w} vs {reference}");
    }
}

#[test]
fn an_unreachable_target_is_an_error_with_its_margin() {
    // Links 0.67 and 0.44 reach 0.23 to 1.11 m; a wrist point 2 m away is 0.89 m out.
    let err = planar_prrr_check_reach(0.67, 0.44, 2.0, 0.0, 5.0).unwrap_err();
    let KinematicsError::UnreachableBy { margin, .. } = err else {
        panic!("{err:?}")
    };
    assert!((margin - 0.89).abs() < 1e-12, "{margin}");
    assert!(err.to_string().contains("0.890000 m beyond"), "{err}");
    // The figures, formatted only when displayed, as the interpreter states them.
    assert!(
        err.to_string()
            .contains("is 2.000000 m from joint 2, joints 2-3 reach 0.230000 to 1.110000 m"),
        "{err}"
    );
    assert_eq!(
        planar_prrr_check_reach(0.67, 0.44, 1.11, 0.0, 1.0 + 1e-13),
        Ok(1.0)
    );
}
