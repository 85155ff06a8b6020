//! Parameter files: TOML with one `name = value` line per parameter, each preceded by
//! a comment with its meaning, source, unit and allowed range. Reading one back is
//! strict: every parameter must be present, finite and inside its range
//! ([`PARAM_RANGES`](super::PARAM_RANGES)), and unknown names are refused.

use std::fmt;
use std::fmt::Write as _;

use super::{range_of, ParamRange, ParamSet};

/// Why a parameter file was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamsError {
    /// The text is not TOML.
    Syntax { message: String },
    /// A name the model has no parameter for.
    Unknown { name: String },
    /// A parameter the file does not set.
    Missing { name: &'static str },
    /// A value that is not a number.
    NotANumber { name: String },
    /// A value that is not finite or outside the allowed range.
    OutOfRange {
        name: &'static str,
        value: f64,
        range: ParamRange,
    },
}

impl fmt::Display for ParamsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Syntax { message } => write!(f, "not a valid TOML file: {message}"),
            Self::Unknown { name } => write!(f, "unknown parameter `{name}`"),
            Self::Missing { name } => write!(f, "parameter `{name}` is missing"),
            Self::NotANumber { name } => write!(f, "parameter `{name}` is not a number"),
            Self::OutOfRange { name, value, range } => write!(
                f,
                "parameter `{name}` = {value} is out of range; allowed: finite values in {range}"
            ),
        }
    }
}

impl std::error::Error for ParamsError {}

/// `params` as a parameter file for model `model_name`.
pub fn params_to_toml<P: ParamSet>(params: &P, model_name: &str) -> String {
    let mut text = format!(
        "# Parameters of the {model_name} model, SI units.\n\
         # Tags: [P] published, [D] derived, [E] estimate (shared/reference/model-reference.md).\n\
         # Every parameter must be given; values must be finite and in the range shown.\n"
    );
    for ((name, unit), doc) in P::NAMES.iter().zip(P::UNITS).zip(P::DOCS) {
        let value = params.get(name).unwrap_or(f64::NAN);
        let _ = write!(
            text,
            "\n# {doc}\n# unit: {unit}; allowed: {}\n{name} = {value:?}\n",
            range_of(name)
        );
    }
    text
}

/// Reads a parameter file.
pub fn params_from_toml<P: ParamSet>(text: &str) -> Result<P, ParamsError> {
    let table: toml::Table =
        text.parse()
            .map_err(|error: toml::de::Error| ParamsError::Syntax {
                message: error.to_string(),
            })?;
    let mut params = P::default();
    for (key, value) in &table {
        let Some(&name) = P::NAMES.iter().find(|name| **name == key.as_str()) else {
            return Err(ParamsError::Unknown { name: key.clone() });
        };
        let number = match value {
            toml::Value::Float(number) => *number,
            toml::Value::Integer(number) => *number as f64,
            _ => return Err(ParamsError::NotANumber { name: key.clone() }),
        };
        let range = range_of(name);
        if !range.contains(number) {
            return Err(ParamsError::OutOfRange {
                name,
                value: number,
                range,
            });
        }
        params.set(name, number);
    }
    if let Some(&name) = P::NAMES.iter().find(|name| !table.contains_key(**name)) {
        return Err(ParamsError::Missing { name });
    }
    Ok(params)
}
