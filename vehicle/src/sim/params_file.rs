//! Parameter files: TOML with one `name = value` line per parameter, each preceded by
//! a comment with its meaning, source, unit and allowed range. Reading one back is
//! strict: every parameter must be present, finite and allowed by the model's
//! parameter table ([`ParamSet::TABLE`]), and unknown names are refused.

use std::fmt;
use std::fmt::Write as _;

use super::ParamSet;
use crate::meta::ParamError;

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
    /// A value the parameter table refuses (not finite, outside the range, not a
    /// choice).
    Refused {
        name: &'static str,
        error: ParamError,
    },
}

impl fmt::Display for ParamsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Syntax { message } => write!(f, "not a valid TOML file: {message}"),
            Self::Unknown { name } => write!(f, "unknown parameter `{name}`"),
            Self::Missing { name } => write!(f, "parameter `{name}` is missing"),
            Self::NotANumber { name } => write!(f, "parameter `{name}` is not a number"),
            Self::Refused { error, .. } => write!(f, "parameter {error}"),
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
    for info in P::TABLE {
        let (name, unit, doc) = (info.name, info.unit, info.doc);
        let value = params.get(name).unwrap_or(f64::NAN);
        let allowed = if info.is_choice() {
            let named: Vec<String> = info
                .choices
                .iter()
                .enumerate()
                .map(|(i, c)| format!("{i} = {c}"))
                .collect();
            named.join(", ")
        } else {
            info.range.to_string()
        };
        let _ = write!(
            text,
            "\n# {doc}\n# unit: {unit}; allowed: {allowed}\n{name} = {value:?}\n"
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
        params
            .set(name, number)
            .map_err(|error| ParamsError::Refused { name, error })?;
    }
    if let Some(&name) = P::NAMES.iter().find(|name| !table.contains_key(**name)) {
        return Err(ParamsError::Missing { name });
    }
    Ok(params)
}
