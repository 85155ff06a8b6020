//! A model's parameters from the command line: a (possibly partial) parameter file,
//! then values a program chooses (e.g. a tire set), then `--set name=value` overrides
//! (a choice also by name), each checked by the model's parameter table; what was set
//! where is kept for the run's manifest.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use clap::Args;

use super::Failure;
use crate::meta::ParamError;
use crate::sim::{params_from_toml, Manifest, RunStatus};
use crate::Model;

/// `--params FILE` and `--set NAME=VALUE`.
#[derive(Clone, Debug, Default, Args)]
pub struct ParamArgs {
    /// Parameter file (TOML, as `params` prints; partial files keep the other defaults).
    #[arg(long, value_name = "FILE.toml")]
    pub params: Option<PathBuf>,
    /// Sets one parameter over the file (repeatable); the value must be allowed by the
    /// parameter's range or be one of its choices (`params` shows them).
    #[arg(long = "set", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
}

/// A model with its parameters and where they came from.
#[derive(Clone, Debug)]
pub struct Loaded<M> {
    /// The model.
    pub model: M,
    /// The parameter file read.
    pub file: Option<PathBuf>,
    /// Values set over the file (the program's choices, `--set`).
    pub overrides: BTreeMap<String, f64>,
    /// Parameters neither the file nor an override set.
    pub defaulted: Vec<String>,
}

/// A refused parameter value as a bad input, naming the option.
fn refused(option: &str, name: &str, error: ParamError) -> Failure {
    match error {
        ParamError::Unknown => Failure::BadInput(format!(
            "{option}: unknown parameter `{name}` (`params` lists them)"
        )),
        error => Failure::BadInput(format!("{option}: {error}")),
    }
}

/// `model` with the file of `args`, then `chosen` (each refused as `chosen_option`),
/// then the `--set` overrides.
pub fn load_params<M, const NX: usize, const NU: usize, const NY: usize>(
    mut model: M,
    args: &ParamArgs,
    chosen_option: &str,
    chosen: &[(&'static str, f64)],
) -> Result<Loaded<M>, Failure>
where
    M: Model<NX, NU, NY> + Clone,
{
    let mut given = match &args.params {
        None => Vec::new(),
        Some(path) => {
            let text = fs::read_to_string(path).map_err(|error| {
                Failure::BadInput(format!(
                    "--params: cannot read `{}`: {error}",
                    path.display()
                ))
            })?;
            params_from_toml(&mut model, &text).map_err(|error| {
                Failure::BadInput(format!("--params `{}`: {error}", path.display()))
            })?
        }
    };
    let mut overrides = BTreeMap::new();
    for &(name, value) in chosen {
        model
            .set_param(name, value)
            .map_err(|error| refused(chosen_option, name, error))?;
        overrides.insert(name.to_owned(), value);
        given.push(name);
    }
    for text in &args.set {
        let (name, value) = text
            .split_once('=')
            .ok_or_else(|| Failure::BadInput(format!("--set `{text}`: expected NAME=VALUE")))?;
        let name = name.trim();
        let info = M::PARAMS
            .iter()
            .find(|info| info.name == name)
            .ok_or_else(|| refused("--set", name, ParamError::Unknown))?;
        let value = info
            .parse_value(value)
            .and_then(|value| model.set_param(info.name, value).map(|()| value))
            .map_err(|error| refused("--set", name, error))?;
        overrides.insert(info.name.to_owned(), value);
        given.push(info.name);
    }
    let defaulted = M::PARAMS
        .iter()
        .filter(|info| !given.contains(&info.name))
        .map(|info| info.name.to_owned())
        .collect();
    Ok(Loaded {
        model,
        file: args.params.clone(),
        overrides,
        defaulted,
    })
}

impl<M> Loaded<M> {
    /// A manifest of a run of this model by `program` (status incomplete, nothing run
    /// yet; the caller fills in the integrator and settings).
    pub fn manifest<const NX: usize, const NU: usize, const NY: usize>(
        &self,
        program: &str,
        csv: &Path,
        duration_s: f64,
        sample_s: f64,
    ) -> Manifest
    where
        M: Model<NX, NU, NY>,
    {
        Manifest {
            program: program.to_owned(),
            version: env!("CARGO_PKG_VERSION").to_owned(),
            command_line: std::env::args().collect(),
            model: M::NAME.to_owned(),
            model_source_hash: format!("{:016x}", M::SOURCE_HASH),
            parameter_file: self.file.clone(),
            parameter_overrides: self.overrides.clone(),
            parameters_defaulted: self.defaulted.clone(),
            integrator: String::new(),
            requested_step_s: None,
            steps: None,
            duration_s,
            sample_s,
            seed: None,
            csv: csv.to_path_buf(),
            settings: BTreeMap::new(),
            status: RunStatus::Incomplete,
            samples: 0,
            end_time_s: None,
            stop_reason: None,
            warnings: Vec::new(),
        }
    }
}
