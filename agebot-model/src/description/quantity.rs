//! Numbers with an optional unit: `0.44`, `90deg`, `1.5708rad`.

use serde::de::{self, Deserialize, Deserializer, Visitor};
use std::fmt;

/// The unit written after a number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Unit {
    /// `deg` (or `°`): degrees, converted to radians by the model.
    Degree,
    /// `rad`: radians, written explicitly.
    Radian,
}

/// A number as written in the YAML: plain (SI units: metres, radians, kilograms) or with an
/// angle unit. Which units a field accepts is checked by the model, which can then name the
/// field and its line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quantity {
    /// The number as written.
    pub value: f64,
    /// The unit, if one was written.
    pub unit: Option<Unit>,
}

impl Quantity {
    /// The value in SI units (radians for angles).
    #[must_use]
    pub fn si(&self) -> f64 {
        match self.unit {
            Some(Unit::Degree) => self.value.to_radians(),
            Some(Unit::Radian) | None => self.value,
        }
    }

    /// A number with an optional angle unit, as written in a description: `0.44`, `90deg`,
    /// `-45 deg`, `90°`, `1.5708rad`; `None` for anything else (`0.44m`).
    #[must_use]
    pub fn parse(text: &str) -> Option<Self> {
        let text = text.trim();
        let (number, unit) = if let Some(n) = text.strip_suffix("deg") {
            (n, Some(Unit::Degree))
        } else if let Some(n) = text.strip_suffix('°') {
            (n, Some(Unit::Degree))
        } else if let Some(n) = text.strip_suffix("rad") {
            (n, Some(Unit::Radian))
        } else {
            (text, None)
        };
        let value = number.trim().parse::<f64>().ok()?;
        Some(Self { value, unit })
    }
}

impl<'de> Deserialize<'de> for Quantity {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct QuantityVisitor;
        impl Visitor<'_> for QuantityVisitor {
            type Value = Quantity;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(
                    "a number (SI units) or an angle with its unit, like `90deg` or `1.57rad`",
                )
            }
            fn visit_f64<E: de::Error>(self, value: f64) -> Result<Quantity, E> {
                Ok(Quantity { value, unit: None })
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Quantity, E> {
                #[allow(
                    clippy::cast_precision_loss,
                    reason = "a DH value of 2^53 m is not a robot"
                )]
                Ok(Quantity {
                    value: v as f64,
                    unit: None,
                })
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Quantity, E> {
                #[allow(
                    clippy::cast_precision_loss,
                    reason = "a DH value of 2^53 m is not a robot"
                )]
                Ok(Quantity {
                    value: v as f64,
                    unit: None,
                })
            }
            fn visit_str<E: de::Error>(self, text: &str) -> Result<Quantity, E> {
                Quantity::parse(text).ok_or_else(|| {
                    // The loader adds what the field takes (a length, an angle), which it knows
                    // from the path.
                    E::custom(format!(
                        "expected a number or an angle like `90deg`, found `{text}`"
                    ))
                })
            }
        }
        deserializer.deserialize_any(QuantityVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_units() {
        assert_eq!(
            Quantity::parse("90deg").map(|q| q.si()),
            Some(90f64.to_radians())
        );
        assert_eq!(
            Quantity::parse("-45 deg").map(|q| q.unit),
            Some(Some(Unit::Degree))
        );
        assert_eq!(Quantity::parse("1.5rad").map(|q| q.si()), Some(1.5));
        assert_eq!(Quantity::parse("0.44m"), None);
    }
}
