//! The Pareto front of a table of objectives.

/// `true` when `a` dominates `b`: no worse in every objective and better in one. Objectives
/// are to be minimised (a maximised one enters negated).
#[must_use]
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

/// The indices of the rows no other row dominates, in row order (O(n² m): a sweep's rows are
/// thousands, not millions).
#[must_use]
pub fn front(rows: &[Vec<f64>]) -> Vec<usize> {
    (0..rows.len())
        .filter(|&i| !rows.iter().any(|other| dominates(other, &rows[i])))
        .collect()
}
