//! Parameter files of any model: TOML with one `name = value` line per parameter, each
//! preceded by a comment with its meaning, source, unit and allowed values from the
//! model's parameter table ([`Model::PARAMS`]), after a first line `# model: NAME`
//! naming the model the file was written for. A choice may be given by name
//! (`tire_law = "dugoff"`) or index. Files may be partial: parameters a file does not
//! name keep their values, and the reader says which ones it set. Reading reports every
//! problem of a file at once: TOML syntax, names the model does not have (with the
//! mismatch named when the file was written for another model), values that are not
//! numbers and values the table refuses.

use std::fmt;
use std::fmt::Write as _;

use crate::meta::{ParamError, ParamInfo};
use crate::Model;

/// One problem of a parameter file.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamProblem {
    /// The text is not TOML.
    Syntax { message: String },
    /// The file says it was written for another model.
    OtherModel { file_model: String, model: String },
    /// A name the model has no parameter for.
    Unknown { name: String },
    /// A value that is not a number (or a choice's name).
    NotANumber { name: String },
    /// A value the parameter table refuses (not finite, outside the range, not a
    /// choice).
    Refused {
        name: &'static str,
        error: ParamError,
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
            Self::Refused { error, .. } => write!(f, "parameter {error}"),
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

/// The first line of a parameter file: `# model: NAME`.
const MODEL_LINE: &str = "# model: ";

/// What a parameter may take, as the file's comment says it.
fn allowed(info: &ParamInfo) -> String {
    if info.is_choice() {
        let named: Vec<String> = info
            .choices
            .iter()
            .enumerate()
            .map(|(i, c)| format!("{i} = {c}"))
            .collect();
        named.join(", ")
    } else {
        info.range.to_string()
    }
}

/// The parameters of `model` as a parameter file.
pub fn params_to_toml<M, const NX: usize, const NU: usize, const NY: usize>(model: &M) -> String
where
    M: Model<NX, NU, NY>,
{
    let name = M::NAME;
    let mut text = format!(
        "{MODEL_LINE}{name}\n\
         # Parameters of the {name} model, SI units.\n\
         # A file may set only some parameters: the others keep their defaults.\n"
    );
    for info in M::PARAMS {
        let value = model.param(info.name).unwrap_or(f64::NAN);
        let _ = write!(
            text,
            "\n# {}\n# unit: {}; allowed: {}\n{} = {value:?}\n",
            info.doc,
            info.unit,
            allowed(info),
            info.name
        );
    }
    text
}

/// Reads a (possibly partial) parameter file into `model`; returns the names it set,
/// in declaration order. On an error nothing is set.
pub fn params_from_toml<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &mut M,
    text: &str,
) -> Result<Vec<&'static str>, ParamsError>
where
    M: Model<NX, NU, NY> + Clone,
{
    let values = parse_params_toml(M::PARAMS, M::NAME, text)?;
    let mut updated = model.clone();
    let mut problems = Vec::new();
    for &(name, value) in &values {
        if let Err(error) = updated.set_param(name, value) {
            problems.push(ParamProblem::Refused { name, error });
        }
    }
    if problems.is_empty() {
        *model = updated;
        Ok(values.into_iter().map(|(name, _)| name).collect())
    } else {
        Err(ParamsError { problems })
    }
}

/// The values a (possibly partial) parameter file gives, each checked against
/// `params` (the parameter table of the model called `model_name`), in declaration
/// order: what [`params_from_toml`] sets, for callers that hold a model of run-time
/// size ([`DynModel`](crate::DynModel)). Every problem of the file is reported at once.
pub fn parse_params_toml(
    params: &'static [ParamInfo],
    model_name: &str,
    text: &str,
) -> Result<Vec<(&'static str, f64)>, ParamsError> {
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
    let mut given = Vec::new();
    for (key, value) in &table {
        let Some(info) = params.iter().find(|info| info.name == key.as_str()) else {
            problems.push(ParamProblem::Unknown { name: key.clone() });
            continue;
        };
        let number = match value {
            toml::Value::Float(number) => Ok(*number),
            toml::Value::Integer(number) => Ok(*number as f64),
            toml::Value::String(choice) => info.parse_value(choice),
            _ => {
                problems.push(ParamProblem::NotANumber { name: key.clone() });
                continue;
            }
        };
        match number.and_then(|number| info.check(number).map(|()| number)) {
            Ok(number) => given.push((info.name, number)),
            Err(error) => problems.push(ParamProblem::Refused {
                name: info.name,
                error,
            }),
        }
    }
    if problems.is_empty() {
        given.sort_by_key(|(name, _)| params.iter().position(|info| info.name == *name));
        Ok(given)
    } else {
        Err(ParamsError { problems })
    }
}
