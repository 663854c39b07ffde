//! Printing an evaluation: one JSON object, or a readable report.

use crate::report::Failure;
use serde_json::Value;

/// An evaluation: the contract's keys in order.
pub use agebot_model::facade::json::Object;

/// Prints `object` as JSON or as text. Refuses to print a non-finite number: every number of
/// the contract is finite (JSON has no infinity, and NaN is not data).
pub fn print(object: &Object, json: bool) -> Result<(), Failure> {
    agebot_model::facade::json::check_finite(object).map_err(Failure::Request)?;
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
