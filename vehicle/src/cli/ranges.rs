//! Stated ranges of numeric command-line options: a closed interval with its unit,
//! checked by the parser, so a non-finite or absurd value is refused (exit 2) with a
//! message naming the option and the range before anything runs.

use core::fmt;

/// The allowed values of a numeric option: finite, in `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OptionRange {
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Unit, for the message (`km/h`, `s`, `deg`; empty if none).
    pub unit: &'static str,
}

impl OptionRange {
    /// `[min, max] unit`.
    pub const fn new(min: f64, max: f64, unit: &'static str) -> Self {
        Self { min, max, unit }
    }

    /// Parses `text` as a value in the range (for clap's `value_parser`).
    pub fn parse(&self, text: &str) -> Result<f64, String> {
        let value: f64 = text
            .trim()
            .parse()
            .map_err(|_| format!("`{text}` is not a number; allowed: {self}"))?;
        self.check(value)
    }

    /// `value` if it is finite and in the range.
    pub fn check(&self, value: f64) -> Result<f64, String> {
        if value.is_finite() && self.min <= value && value <= self.max {
            Ok(value)
        } else {
            Err(format!("{value} is outside the allowed range {self}"))
        }
    }
}

impl fmt::Display for OptionRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}, {}]", self.min, self.max)?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        Ok(())
    }
}
