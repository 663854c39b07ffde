//! Drawing designs: the full grid of the parameters' values, or a Latin hypercube.

/// A parameter's values: a grid (a list, or `steps` values over a range) or an interval.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Values {
    /// Every one of these values (the grid's axis).
    List(Vec<f64>),
    /// The interval `[from, to]` a random sampler draws from.
    Interval(f64, f64),
}

/// Every combination of the lists, the first parameter varying slowest (the rows of
/// `designs.csv` in the order of nested loops).
#[must_use]
pub fn grid(axes: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut out = vec![Vec::new()];
    for axis in axes {
        out = out
            .into_iter()
            .flat_map(|prefix| {
                axis.iter().map(move |v| {
                    let mut p = prefix.clone();
                    p.push(*v);
                    p
                })
            })
            .collect();
    }
    out
}

/// `samples` designs over the intervals by Latin hypercube sampling (McKay, Beckman & Conover
/// 1979): each interval cut into `samples` equal strata, one uniform draw in each, the strata
/// of the parameters paired by independent random permutations. Deterministic for a seed
/// (xorshift64*, Vigna 2016).
#[must_use]
pub fn latin_hypercube(intervals: &[(f64, f64)], samples: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut state = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
    let mut next = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        state.wrapping_mul(0x2545_f491_4f6c_dd1d)
    };
    #[allow(
        clippy::cast_precision_loss,
        reason = "53 random bits to a uniform in [0, 1)"
    )]
    let mut uniform = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    let mut columns = Vec::with_capacity(intervals.len());
    for &(from, to) in intervals {
        let mut strata: Vec<usize> = (0..samples).collect();
        // Fisher-Yates.
        for i in (1..samples).rev() {
            #[allow(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                clippy::cast_precision_loss,
                reason = "an index below i + 1"
            )]
            let j = ((uniform() * (i + 1) as f64) as usize).min(i);
            strata.swap(i, j);
        }
        #[allow(clippy::cast_precision_loss, reason = "a sample count")]
        let column: Vec<f64> = strata
            .iter()
            .map(|&s| from + (to - from) * (s as f64 + uniform()) / samples as f64)
            .collect();
        columns.push(column);
    }
    (0..samples)
        .map(|k| columns.iter().map(|c| c[k]).collect())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_has_every_combination_once() {
        let g = grid(&[vec![1.0, 2.0], vec![10.0, 20.0, 30.0]]);
        assert_eq!(g.len(), 6);
        assert_eq!(g[0], vec![1.0, 10.0]);
        assert_eq!(g[5], vec![2.0, 30.0]);
    }

    #[test]
    fn a_latin_hypercube_puts_one_sample_in_each_stratum_and_repeats_for_a_seed() {
        let d = latin_hypercube(&[(0.0, 1.0), (-2.0, 2.0)], 50, 7);
        for (p, (from, to)) in [(0.0, 1.0), (-2.0, 2.0)].iter().enumerate() {
            let mut seen = [false; 50];
            for s in &d {
                let v = s[p];
                assert!(v >= *from && v < *to);
                #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                let k = ((v - from) / (to - from) * 50.0) as usize;
                assert!(!seen[k], "two samples in stratum {k}");
                seen[k] = true;
            }
        }
        assert_eq!(d, latin_hypercube(&[(0.0, 1.0), (-2.0, 2.0)], 50, 7));
        assert_ne!(d, latin_hypercube(&[(0.0, 1.0), (-2.0, 2.0)], 50, 8));
    }
}
