//! Comma-separated numbers on the command line: `--q -0.1,0.2` or `--q=-0.1,0.2`.

use std::str::FromStr;

/// A list of finite numbers written `v,v,...` (spaces allowed).
#[derive(Clone, Debug, PartialEq)]
pub struct Values(pub Vec<f64>);

impl FromStr for Values {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        if text.trim().is_empty() {
            return Ok(Self(Vec::new()));
        }
        text.split(',')
            .enumerate()
            .map(|(i, item)| {
                let item = item.trim();
                let v: f64 = item
                    .parse()
                    .map_err(|_| format!("value {} (`{item}`) is not a number", i + 1))?;
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(format!("value {} (`{item}`) is not finite", i + 1))
                }
            })
            .collect::<Result<_, _>>()
            .map(Self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_negative_and_spaced_values() {
        assert_eq!("-0.1, 0.2,3".parse(), Ok(Values(vec![-0.1, 0.2, 3.0])));
        assert!("1,nan".parse::<Values>().is_err());
        assert!("1,,2".parse::<Values>().is_err());
    }
}
