//! `sweeps/agebot-1000.yaml`, the sweep docs/benchmarks.md times (issue 20's check: 1,000
//! AGEBOT variants on the paper's two scenarios): it stays valid and has 1,000 designs, each
//! inside its parameters' ranges. Only loaded here (milliseconds): no test evaluates it.

mod common;

use agebot_model::sweep::Sweep;
use common::repo_path;

#[test]
fn the_timed_sweep_loads_with_a_thousand_designs_in_range() {
    let sweep =
        Sweep::from_path(repo_path("sweeps/agebot-1000.yaml")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(sweep.designs.len(), 1000);
    assert_eq!(sweep.scenarios.len(), 2);
    let ranges = [(0.68, 0.76), (0.45, 0.50)];
    for d in &sweep.designs {
        assert_eq!(d.len(), 2);
        for (v, (lo, hi)) in d.iter().zip(ranges) {
            assert!((lo..=hi).contains(v), "{v} outside [{lo}, {hi}]");
        }
    }
    // A Latin hypercube: each of the 1,000 strata of each range holds exactly one design.
    for (k, (lo, hi)) in ranges.iter().enumerate() {
        let mut strata: Vec<usize> = sweep
            .designs
            .iter()
            .map(|d| (((d[k] - lo) / (hi - lo) * 1000.0).floor() as usize).min(999))
            .collect();
        strata.sort_unstable();
        assert_eq!(strata, (0..1000).collect::<Vec<_>>(), "parameter {k}");
    }
}
