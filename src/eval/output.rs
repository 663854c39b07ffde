//! Printing an evaluation: one JSON object, or a readable report.

use crate::report::Failure;
use serde_json::{Map, Value};

/// An evaluation: the contract's keys in order.
pub type Object = Map<String, Value>;

/// Prints `object` as JSON or as text. Refuses to print a non-finite number: every number of
/// the contract is finite (JSON has no infinity, and NaN is not data).
pub fn print(object: &Object, json: bool) -> Result<(), Failure> {
    if let Some(key) = object
        .iter()
        .find(|(_, v)| has_non_finite(v))
        .map(|(k, _)| k)
    {
        // Every input is finite (the argument parser refuses NaN and infinity), so a non-finite
        // result is an overflow of inputs too large for double precision (`--qd 1e200` squares
        // to infinity in the inverse dynamics).
        return Err(Failure::Request(format!(
            "`{key}` is not a finite number at this configuration: the inputs are too large for double precision (a result overflows); give smaller values, or report it with the command line if they are not large"
        )));
    }
    let text = if json {
        format!("{}\n", Value::Object(object.clone()))
    } else {
        object
            .iter()
            .map(|(key, value)| format!("{key}:{}\n", readable(value, 1)))
            .collect()
    };
    crate::report::stdout(&text)
}

fn has_non_finite(v: &Value) -> bool {
    match v {
        Value::Null => true,
        Value::Array(items) => items.iter().any(has_non_finite),
        Value::Object(map) => map.values().any(has_non_finite),
        _ => false,
    }
}

fn readable(v: &Value, depth: usize) -> String {
    match v {
        Value::Number(n) => format!(" {}", fmt_number(n.as_f64().unwrap_or_default())),
        Value::String(s) => format!(" {s}"),
        Value::Array(rows) if rows.iter().all(Value::is_array) => rows
            .iter()
            .map(|r| {
                format!(
                    "\n{}{}",
                    "  ".repeat(depth),
                    readable(r, depth + 1).trim_start()
                )
            })
            .collect(),
        Value::Array(items) => {
            let cells: Vec<String> = items
                .iter()
                .map(|i| readable(i, depth).trim().to_string())
                .collect();
            format!(" [{}]", cells.join(", "))
        }
        other => format!(" {other}"),
    }
}

fn fmt_number(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() >= 1e-3 && x.abs() < 1e6 {
        format!("{x:.6}")
    } else {
        format!("{x:.6e}")
    }
}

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
