//! Parameter files: TOML with one `name = value` line per parameter, each preceded by
//! a comment with its meaning, source, unit and allowed range, after a first line
//! `# model: NAME` naming the model the file was written for. Files may be partial:
//! parameters a file does not name keep their defaults, and the reader says which
//! ones it set. Reading reports every problem of a file at once: TOML syntax, names the
//! model does not have (with the mismatch named when the file was written for another
//! model), values that are not numbers, not finite or outside their range
//! ([`PARAM_RANGES`](super::PARAM_RANGES)).

use std::fmt;
use std::fmt::Write as _;

use super::{range_of, ParamRange, ParamSet};

/// One problem of a parameter file.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamProblem {
    /// The text is not TOML.
    Syntax { message: String },
    /// The file says it was written for another model.
    OtherModel { file_model: String, model: String },
    /// A name the model has no parameter for.
    Unknown { name: String },
    /// A value that is not a number.
    NotANumber { name: String },
    /// A value that is not finite or outside the allowed range.
    OutOfRange {
        name: &'static str,
        value: f64,
        range: ParamRange,
    },
}

impl fmt::Display for ParamProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Syntax { message } => write!(f, "not a valid TOML file: {message}"),
            Self::OtherModel { file_model, model } => write!(
                f,
                "the file was written for model `{file_model}`, not `{model}` (wrong --model?)"
            ),
            Self::Unknown { name } => write!(f, "unknown parameter `{name}`"),
            Self::NotANumber { name } => write!(f, "parameter `{name}` is not a number"),
            Self::OutOfRange { name, value, range } => write!(
                f,
                "parameter `{name}` = {value} is out of range; allowed: finite values in {range}"
            ),
        }
    }
}

/// Why a parameter file was refused: every problem found, in file order.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamsError {
    /// The problems.
    pub problems: Vec<ParamProblem>,
}

impl fmt::Display for ParamsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let count = self.problems.len();
        write!(f, "{count} problem{}", if count == 1 { "" } else { "s" })?;
        for problem in &self.problems {
            write!(f, "\n  {problem}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ParamsError {}

/// A parameter file read: the parameters, and the names the file set.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamsRead<P> {
    /// The parameters: the file's values over the defaults.
    pub params: P,
    /// The parameters the file set, in declaration order.
    pub given: Vec<&'static str>,
}

impl<P: ParamSet> ParamsRead<P> {
    /// The parameters the file did not set (left at their defaults).
    pub fn defaulted(&self) -> Vec<&'static str> {
        P::NAMES
            .iter()
            .copied()
            .filter(|name| !self.given.contains(name))
            .collect()
    }
}

/// The first line of a parameter file: `# model: NAME`.
const MODEL_LINE: &str = "# model: ";

/// `params` as a parameter file for model `model_name`.
pub fn params_to_toml<P: ParamSet>(params: &P, model_name: &str) -> String {
    let mut text = format!(
        "{MODEL_LINE}{model_name}\n\
         # Parameters of the {model_name} model, SI units.\n\
         # Tags: [P] published, [D] derived, [E] estimate (shared/reference/model-reference.md).\n\
         # A file may set only some parameters: the others keep these defaults.\n"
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

/// Reads a (possibly partial) parameter file of model `model_name` over the defaults.
pub fn params_from_toml<P: ParamSet>(
    text: &str,
    model_name: &str,
) -> Result<ParamsRead<P>, ParamsError> {
    let mut problems = Vec::new();
    if let Some(file_model) = text
        .lines()
        .next()
        .and_then(|line| line.strip_prefix(MODEL_LINE))
        .map(str::trim)
        .filter(|file_model| *file_model != model_name)
    {
        problems.push(ParamProblem::OtherModel {
            file_model: file_model.to_owned(),
            model: model_name.to_owned(),
        });
    }
    let table: toml::Table = match text.parse() {
        Ok(table) => table,
        Err(error) => {
            let error: toml::de::Error = error;
            problems.push(ParamProblem::Syntax {
                message: error.to_string(),
            });
            return Err(ParamsError { problems });
        }
    };
    let mut params = P::default();
    let mut given = Vec::new();
    for (key, value) in &table {
        let Some(&name) = P::NAMES.iter().find(|name| **name == key.as_str()) else {
            problems.push(ParamProblem::Unknown { name: key.clone() });
            continue;
        };
        let number = match value {
            toml::Value::Float(number) => *number,
            toml::Value::Integer(number) => *number as f64,
            _ => {
                problems.push(ParamProblem::NotANumber { name: key.clone() });
                continue;
            }
        };
        let range = range_of(name);
        if !range.contains(number) {
            problems.push(ParamProblem::OutOfRange {
                name,
                value: number,
                range,
            });
            continue;
        }
        params.set(name, number);
        given.push(name);
    }
    if problems.is_empty() {
        given.sort_by_key(|name| P::NAMES.iter().position(|n| n == name));
        Ok(ParamsRead { params, given })
    } else {
        Err(ParamsError { problems })
    }
}
