//! What a generated model says about itself beyond its sizes: the table of its
//! parameters (name, unit, doc, default, allowed range, choices) and the one error type
//! of setting a parameter by name.
//!
//! The table is generated from the declaration (`param ms: kg = 2086.5 in 500.0..8000.0;`,
//! `param tire_law: choice { calspan, dugoff } = calspan;`) and is the only table of
//! ranges: the CLI, the C ABI, the FMU and every other entry point check values against
//! it, each reporting a refusal in its own convention. `no_std`, no allocation.

use core::fmt;

/// The closed interval `[min, max]` of a parameter's allowed values; both ends are
/// included, as Modelica's `min`/`max` attributes are. A range declared without an end
/// has an infinite bound there, and only finite values are ever allowed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
}

impl Range {
    /// Every finite value: the range of a parameter declared without `in`.
    pub const FINITE: Self = Self {
        min: f64::NEG_INFINITY,
        max: f64::INFINITY,
    };

    /// Whether `value` is finite and inside the range.
    pub fn contains(&self, value: f64) -> bool {
        value.is_finite() && value >= self.min && value <= self.max
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.min.is_finite(), self.max.is_finite()) {
            (true, true) => write!(f, "[{}, {}]", self.min, self.max),
            (true, false) => write!(f, "[{}, inf)", self.min),
            (false, true) => write!(f, "(-inf, {}]", self.max),
            (false, false) => f.write_str("any finite value"),
        }
    }
}

/// One row of a model's parameter table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamInfo {
    /// The parameter's name as declared (an indexed parameter's members are `x_fl`, ...).
    pub name: &'static str,
    /// Its unit (`kg`, `N*s/m`; `1` for a plain number or a choice).
    pub unit: &'static str,
    /// Its doc comment (meaning and source).
    pub doc: &'static str,
    /// The declared value.
    pub default: f64,
    /// The allowed values.
    pub range: Range,
    /// A choice parameter's value names, in order: its value is the index of the chosen
    /// name (`0.0`, `1.0`, ...). Empty for a numeric parameter.
    pub choices: &'static [&'static str],
}

impl ParamInfo {
    /// Whether this is a choice parameter.
    pub fn is_choice(&self) -> bool {
        !self.choices.is_empty()
    }

    /// `Ok` if `value` may be given to this parameter: finite, inside the range and, for
    /// a choice, the index of one of its names.
    pub fn check(&'static self, value: f64) -> Result<(), ParamError> {
        if !value.is_finite() {
            return Err(ParamError::NotFinite { param: self, value });
        }
        if self.is_choice() {
            let index_of_choice =
                value >= 0.0 && value == libm::floor(value) && value < self.choices.len() as f64;
            return if index_of_choice {
                Ok(())
            } else {
                Err(ParamError::UnknownChoice { param: self })
            };
        }
        if self.range.contains(value) {
            Ok(())
        } else {
            Err(ParamError::OutOfRange { param: self, value })
        }
    }

    /// The value `text` stands for: a number (`2086.5`, `1e5`), or for a choice one of
    /// its names (`dugoff`) or indices; checked as [`Self::check`] does.
    pub fn parse_value(&'static self, text: &str) -> Result<f64, ParamError> {
        let text = text.trim();
        let value = match self.choices.iter().position(|&c| c == text) {
            Some(index) => index as f64,
            None => text.parse::<f64>().map_err(|_| {
                if self.is_choice() {
                    ParamError::UnknownChoice { param: self }
                } else {
                    ParamError::NotANumber { param: self }
                }
            })?,
        };
        self.check(value)?;
        Ok(value)
    }

    /// The name of the choice `value` selects, for a choice parameter.
    pub fn choice_name(&self, value: f64) -> Option<&'static str> {
        if value >= 0.0 && value == libm::floor(value) {
            self.choices.get(value as usize).copied()
        } else {
            None
        }
    }
}

/// Why a parameter was not set; the parameter keeps its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamError {
    /// The model has no parameter of that name (the caller knows the name it gave).
    Unknown,
    /// The value is NaN or infinite.
    NotFinite {
        /// The parameter's row.
        param: &'static ParamInfo,
        /// The refused value.
        value: f64,
    },
    /// The value is outside the declared range.
    OutOfRange {
        /// The parameter's row.
        param: &'static ParamInfo,
        /// The refused value.
        value: f64,
    },
    /// Not one of the choice's names or indices.
    UnknownChoice {
        /// The parameter's row.
        param: &'static ParamInfo,
    },
    /// Text that is not a number.
    NotANumber {
        /// The parameter's row.
        param: &'static ParamInfo,
    },
}

impl ParamError {
    /// The row of the parameter concerned, unless the name was unknown.
    pub fn param(&self) -> Option<&'static ParamInfo> {
        match *self {
            Self::Unknown => None,
            Self::NotFinite { param, .. }
            | Self::OutOfRange { param, .. }
            | Self::UnknownChoice { param }
            | Self::NotANumber { param } => Some(param),
        }
    }
}

/// The choices of a choice parameter as `a, b, c`.
struct Choices(&'static [&'static str]);

impl fmt::Display for Choices {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, c) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            f.write_str(c)?;
        }
        Ok(())
    }
}

/// The range of `param` with its unit: `[500, 8000] kg`.
struct RangeWithUnit(&'static ParamInfo);

impl fmt::Display for RangeWithUnit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0.range)?;
        if self.0.unit != "1" && self.0.range != Range::FINITE {
            write!(f, " {}", self.0.unit)?;
        }
        Ok(())
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Unknown => f.write_str("no parameter of that name"),
            Self::NotFinite { param, value } if param.is_choice() => write!(
                f,
                "`{}` = {value} is not one of its choices: {} (or 0 to {})",
                param.name,
                Choices(param.choices),
                param.choices.len() - 1
            ),
            Self::NotFinite { param, value } => write!(
                f,
                "`{}` = {value} is not a finite number; allowed: {}",
                param.name,
                RangeWithUnit(param)
            ),
            Self::OutOfRange { param, value } => write!(
                f,
                "`{}` = {value} is outside its range {}",
                param.name,
                RangeWithUnit(param)
            ),
            Self::UnknownChoice { param } => write!(
                f,
                "`{}` must be one of {} (or its index, 0 to {})",
                param.name,
                Choices(param.choices),
                param.choices.len().saturating_sub(1)
            ),
            Self::NotANumber { param } => write!(
                f,
                "`{}` must be a number in {}",
                param.name,
                RangeWithUnit(param)
            ),
        }
    }
}

/// The FNV-1a offset basis, the seed of [`source_hash`].
pub const FNV_OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;

/// 64-bit FNV-1a of `bytes` starting from `seed` ([`FNV_OFFSET_BASIS`] for the standard
/// hash; another seed gives a second, independent word), usable in constants.
pub const fn fnv1a(bytes: &[u8], seed: u64) -> u64 {
    let mut hash = seed;
    let mut i = 0;
    while i < bytes.len() {
        hash ^= bytes[i] as u64;
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    hash
}

/// The hash of a model's declaration text ([`crate::Model::SOURCE_HASH`]): FNV-1a, the
/// same on every platform and toolchain.
pub const fn source_hash(source: &str) -> u64 {
    fnv1a(source.as_bytes(), FNV_OFFSET_BASIS)
}

#[cfg(test)]
mod tests {
    use super::*;

    static MASS: ParamInfo = ParamInfo {
        name: "ms",
        unit: "kg",
        doc: "",
        default: 2086.5,
        range: Range {
            min: 500.0,
            max: 8000.0,
        },
        choices: &[],
    };
    static LAW: ParamInfo = ParamInfo {
        name: "tire_law",
        unit: "1",
        doc: "",
        default: 0.0,
        range: Range { min: 0.0, max: 1.0 },
        choices: &["calspan", "dugoff"],
    };

    #[test]
    fn ranges_include_both_ends_and_refuse_non_finite_values() {
        assert!(MASS.check(500.0).is_ok() && MASS.check(8000.0).is_ok());
        assert_eq!(
            MASS.check(-2000.0),
            Err(ParamError::OutOfRange {
                param: &MASS,
                value: -2000.0
            })
        );
        assert!(matches!(
            MASS.check(f64::NAN),
            Err(ParamError::NotFinite { .. })
        ));
        assert!(!Range::FINITE.contains(f64::INFINITY) && Range::FINITE.contains(-1e300));
    }

    #[test]
    fn choices_take_their_names_or_indices_only() {
        assert_eq!(LAW.parse_value("dugoff"), Ok(1.0));
        assert_eq!(LAW.parse_value("0"), Ok(0.0));
        for refused in ["0.3", "-7", "42", "magic"] {
            assert_eq!(
                LAW.parse_value(refused),
                Err(ParamError::UnknownChoice { param: &LAW }),
                "{refused}"
            );
        }
        assert_eq!(LAW.choice_name(1.0), Some("dugoff"));
    }

    #[test]
    fn messages_name_the_parameter_and_its_range() {
        extern crate std;
        use std::string::ToString;
        let refused = MASS.check(-2000.0).unwrap_err().to_string();
        assert_eq!(refused, "`ms` = -2000 is outside its range [500, 8000] kg");
        let text = MASS.parse_value("heavy").unwrap_err().to_string();
        assert_eq!(text, "`ms` must be a number in [500, 8000] kg");
        let choice = LAW.parse_value("magic").unwrap_err().to_string();
        assert_eq!(
            choice,
            "`tire_law` must be one of calspan, dugoff (or its index, 0 to 1)"
        );
    }
}
