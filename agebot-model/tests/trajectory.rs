//! Line motions and their bang-bang profile against their definition: every point reached at
//! rest, the limits respected, the samples consistent with their own derivatives (finite
//! differences), the motion on the straight segments, time-optimal (the peak speed is the limit
//! or sqrt(L a) on a short segment); the wrist's direction targets against nalgebra's rotations.

use agebot_model::trajectory::{BangBang, Limits, LinePath, euler_for_direction, platform_z_axis};
use proptest::prelude::*;

fn points(dim: usize) -> impl Strategy<Value = Vec<Vec<f64>>> {
    proptest::collection::vec(proptest::collection::vec(-2.0..2.0f64, dim), 2..7)
}

fn limits() -> impl Strategy<Value = Limits> {
    (0.1..3.0f64, 0.1..5.0f64).prop_map(|(v, a)| Limits::new(v, a).unwrap())
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn every_point_is_reached_at_rest(pts in (1usize..6).prop_flat_map(points), l in limits()) {
        let path = LinePath::new(pts.clone(), l).unwrap();
        for (k, p) in pts.iter().enumerate() {
            let s = path.sample(path.arrival(k));
            for (a, b) in s.x.iter().zip(p) {
                prop_assert!((a - b).abs() < 1e-9, "point {k}: {:?} vs {p:?}", s.x);
            }
            prop_assert!(norm(&s.xd) < 1e-9, "not at rest at point {k}: {:?}", s.xd);
        }
        let end = path.sample(path.duration() + 1.0);
        prop_assert_eq!(&end.x, pts.last().unwrap());
    }

    #[test]
    fn limits_hold_and_samples_are_consistent(pts in points(3), l in limits()) {
        let path = LinePath::new(pts.clone(), l).unwrap();
        let h = 1e-6;
        for s in path.samples(200.0) {
            prop_assert!(norm(&s.xd) <= l.velocity * (1.0 + 1e-12));
            prop_assert!(norm(&s.xdd) <= l.acceleration * (1.0 + 1e-12));
            // On the segment: x - P_k is parallel to P_(k+1) - P_k and no longer.
            let (from, to) = (&pts[s.segment], &pts[s.segment + 1]);
            let along: Vec<f64> = s.x.iter().zip(from).map(|(x, f)| x - f).collect();
            let seg: Vec<f64> = to.iter().zip(from).map(|(t, f)| t - f).collect();
            prop_assert!(norm(&along) <= norm(&seg) + 1e-12);
            let cross = norm(&along) * norm(&seg) - along.iter().zip(&seg).map(|(a, b)| a * b).sum::<f64>();
            prop_assert!(cross.abs() < 1e-9, "off the segment at t = {}", s.t);
            // Derivatives by central differences, away from the phase switches (where the
            // acceleration jumps).
            let (before, after) = (path.sample(s.t - h), path.sample(s.t + h));
            let smooth = before.xdd == after.xdd && s.t > h && s.t < path.duration() - h;
            if smooth {
                for k in 0..3 {
                    prop_assert!(((after.x[k] - before.x[k]) / (2.0 * h) - s.xd[k]).abs() < 1e-6);
                    prop_assert!(((after.xd[k] - before.xd[k]) / (2.0 * h) - s.xdd[k]).abs() < 1e-6);
                }
            }
        }
    }

    #[test]
    fn the_profile_is_time_optimal(distance in 0.0..5.0f64, l in limits()) {
        let p = BangBang::new(distance, l);
        // The peak speed is the limit, or the speed reached by accelerating over half the
        // distance: v² = 2 a (L / 2).
        let expected_peak = l.velocity.min((l.acceleration * distance).sqrt());
        prop_assert!((p.peak_velocity() - expected_peak).abs() < 1e-12);
        let (s, sd, _) = p.at(p.duration());
        prop_assert!((s - distance).abs() < 1e-12 && sd == 0.0);
        let (s, _, _) = p.at(p.duration() / 2.0);
        prop_assert!((s - distance / 2.0).abs() < 1e-9, "not symmetric: {s}");
    }

    #[test]
    fn directions_give_the_platform_z_axis(
        d in proptest::array::uniform3(-1.0..1.0f64).prop_filter("direction", |d| norm(d) > 0.1 && d[2] > 0.05),
        gamma in -3.0..3.0f64,
    ) {
        let x = euler_for_direction(d, gamma).unwrap();
        prop_assert_eq!(x[2], gamma);
        let z = platform_z_axis(x);
        for k in 0..3 {
            prop_assert!((z[k] - d[k] / norm(&d)).abs() < 1e-12, "{z:?} vs {d:?}");
        }
    }
}

#[test]
fn a_zero_direction_and_bad_motions_are_refused() {
    assert!(euler_for_direction([0.0, 0.0, 0.0], 0.0).is_err());
    assert!(euler_for_direction([f64::NAN, 0.0, 1.0], 0.0).is_err());
    let l = Limits::new(1.0, 1.0).unwrap();
    assert!(LinePath::new(vec![vec![0.0]], l).is_err());
    assert!(LinePath::new(vec![vec![0.0], vec![1.0, 2.0]], l).is_err());
    assert!(LinePath::new(vec![vec![0.0], vec![f64::INFINITY]], l).is_err());
}

#[test]
fn the_samples_end_exactly_on_the_last_point() {
    let l = Limits::new(1.0, 1.0).unwrap();
    let path = LinePath::new(vec![vec![0.0], vec![0.3], vec![-1.0]], l).unwrap();
    let samples: Vec<_> = path.samples(1000.0).collect();
    let last = samples.last().unwrap();
    assert_eq!(last.t, path.duration());
    assert_eq!(last.x, vec![-1.0]);
    // Evenly spaced at no more than 1 ms.
    let dt = samples[1].t - samples[0].t;
    assert!(dt <= 1e-3 && dt > 0.99e-3);
}
