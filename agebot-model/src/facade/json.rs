//! The JSON of the `agebot eval --json` contract (docs/eval-json.md): vectors as arrays,
//! matrices as arrays of rows, no `-0.0`.

use serde_json::{Map, Value};

/// An evaluation as JSON: the contract's keys, in the order `agebot eval --json` prints them.
pub type Object = Map<String, Value>;

/// A matrix as an array of rows.
pub fn rows<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|r| {
                Value::Array(
                    (0..m.ncols())
                        .map(|c| Value::from(m[(r, c)] + 0.0))
                        .collect(),
                )
            })
            .collect(),
    )
}

/// A vector as an array.
pub fn vector<'a>(v: impl IntoIterator<Item = &'a f64>) -> Value {
    // `+ 0.0` turns -0.0 into 0.0, which readers of the JSON do not trip over.
    Value::Array(v.into_iter().map(|x| Value::from(*x + 0.0)).collect())
}

/// Rows given as vectors, as an array of rows.
pub fn vector_rows(rows: &[Vec<f64>]) -> Value {
    Value::Array(rows.iter().map(vector).collect())
}

/// Names as an array of strings.
pub fn names<S: AsRef<str>>(names: &[S]) -> Value {
    Value::Array(names.iter().map(|n| Value::from(n.as_ref())).collect())
}

/// Checks that every number of `object` is finite (JSON has no infinity, and NaN is not data;
/// serde_json writes either as `null`).
///
/// # Errors
/// The command line's message naming the first key that is not finite.
pub fn check_finite(object: &Object) -> Result<(), String> {
    match object.iter().find(|(_, v)| has_non_finite(v)) {
        None => Ok(()),
        // Every input is finite (the argument parser refuses NaN and infinity), so a
        // non-finite result is an overflow of inputs too large for double precision (`--qd
        // 1e200` squares to infinity in the inverse dynamics).
        Some((key, _)) => Err(format!(
            "`{key}` is not a finite number at this configuration: the inputs are too large for double precision (a result overflows); give smaller values, or report it with the command line if they are not large"
        )),
    }
}

fn has_non_finite(v: &Value) -> bool {
    match v {
        Value::Null => true,
        Value::Array(items) => items.iter().any(has_non_finite),
        Value::Object(map) => map.values().any(has_non_finite),
        _ => false,
    }
}
