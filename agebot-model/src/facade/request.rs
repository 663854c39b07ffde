//! Checks of a request's values, with the command line's messages.

/// Checks that the input vector `name` (`q`, `xd`, ...) has `n` values; `what` names them in
/// the message (`joints`, `platform coordinates`).
///
/// # Errors
/// The message `--q has 3 values, the part has 4 joints`.
pub fn expect_len(name: &str, values: &[f64], n: usize, what: &str) -> Result<(), String> {
    if values.len() == n {
        Ok(())
    } else {
        Err(format!(
            "--{name} has {} value{}, the part has {n} {what}",
            values.len(),
            if values.len() == 1 { "" } else { "s" }
        ))
    }
}
