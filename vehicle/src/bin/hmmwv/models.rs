//! The model variants the program offers, and reading their parameters: a (possibly
//! partial) parameter file, a tire choice over it, then `--set name=value` overrides,
//! each value checked against the parameter's range. A new variant is one
//! `ModelChoice` variant and one arm of `with_model!`, given an `impl VehicleModel` for
//! it (`vehicle::hmmwv::study`).

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use clap::ValueEnum;
use vehicle::hmmwv::study::VehicleModel;
use vehicle::sim::{params_from_toml, range_of, Manifest, ParamSet, RunStatus};

use crate::cli::ParamsFileArgs;
use crate::failure::Failure;

/// A model variant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModelChoice {
    /// The published (Ahmad/Hudha) form, reference §2.
    Published,
    /// The consistent derivation from the bodies, with the couplings the published
    /// form drops.
    Coupled,
}

/// Evaluates `$body` with the type alias `$model` naming the chosen model type.
macro_rules! with_model {
    ($choice:expr, $model:ident => $body:expr) => {
        match $choice {
            $crate::models::ModelChoice::Published => {
                type $model = ::vehicle::hmmwv::Hmmwv14Published;
                $body
            }
            $crate::models::ModelChoice::Coupled => {
                type $model = ::vehicle::hmmwv::Hmmwv14;
                $body
            }
        }
    };
}
pub(crate) use with_model;

/// A model with its parameters and where they came from.
pub struct Loaded<M: VehicleModel> {
    /// The model.
    pub model: M,
    /// Its parameters.
    pub params: M::Set,
    /// The parameter file read.
    pub file: Option<PathBuf>,
    /// Values set over the file (tire choice, `--set`).
    pub overrides: BTreeMap<String, f64>,
    /// Parameters left at their defaults.
    pub defaulted: Vec<String>,
}

impl<M: VehicleModel> Loaded<M> {
    /// A manifest of a run of this model (status incomplete, nothing run yet).
    pub fn manifest(&self, csv: &Path, duration_s: f64, sample_s: f64) -> Manifest {
        Manifest {
            program: "hmmwv".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            command_line: std::env::args().collect(),
            model: M::NAME.into(),
            model_source_hash: vehicle::sim::source_hash::<M, 28, 13, 19>(),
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
        }
    }
}

/// One `--set name=value`: the name and the checked value.
fn parse_set<P: ParamSet>(text: &str) -> Result<(&'static str, f64), Failure> {
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| Failure::BadInput(format!("--set `{text}`: expected NAME=VALUE")))?;
    let name = name.trim();
    let &known = P::NAMES
        .iter()
        .find(|known| **known == name)
        .ok_or_else(|| {
            Failure::BadInput(format!(
                "--set: unknown parameter `{name}` (`hmmwv params` lists them)"
            ))
        })?;
    let range = range_of(known);
    let value: f64 = value.trim().parse().map_err(|_| {
        Failure::BadInput(format!("--set {known}: `{}` is not a number", value.trim()))
    })?;
    if !range.contains(value) {
        return Err(Failure::BadInput(format!(
            "--set {known} = {value} is out of range; allowed: finite values in {range}"
        )));
    }
    Ok((known, value))
}

/// The model with the parameters of the file (or the defaults), the chosen tire and
/// the `--set` overrides.
pub fn load_model<M: VehicleModel>(args: &ParamsFileArgs) -> Result<Loaded<M>, Failure> {
    let (mut params, mut given) = match &args.params {
        None => (M::Set::default(), Vec::new()),
        Some(path) => {
            let text = fs::read_to_string(path).map_err(|error| {
                Failure::BadInput(format!("cannot read `{}`: {error}", path.display()))
            })?;
            let read = params_from_toml::<M::Set>(&text, M::NAME)
                .map_err(|error| Failure::BadInput(format!("{}: {error}", path.display())))?;
            (read.params.clone(), read.given)
        }
    };
    let mut overrides = BTreeMap::new();
    if let Some(tire) = args.tire {
        for (name, value) in tire.apply(&mut params) {
            overrides.insert(name.to_owned(), value);
            given.push(name);
        }
    }
    for text in &args.set {
        let (name, value) = parse_set::<M::Set>(text)?;
        params.set(name, value);
        overrides.insert(name.to_owned(), value);
        given.push(name);
    }
    let defaulted = M::Set::NAMES
        .iter()
        .filter(|name| !given.contains(name))
        .map(|name| (*name).to_owned())
        .collect();
    Ok(Loaded {
        model: M::with_params(params.clone()),
        params,
        file: args.params.clone(),
        overrides,
        defaulted,
    })
}
