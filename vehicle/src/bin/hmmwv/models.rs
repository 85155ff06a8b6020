//! The model variants the program offers, and reading their parameters. A new variant
//! is one `ModelChoice` variant and one arm of `with_model!`, given an `impl
//! VehicleModel` for it (`vehicle::sim`).

use std::fs;
use std::path::Path;

use clap::ValueEnum;
use vehicle::sim::{params_from_toml, TireChoice, VehicleModel};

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

/// The model with the parameters of `file` (or the defaults) and the chosen tire.
pub fn load_model<M: VehicleModel>(
    file: Option<&Path>,
    tire: Option<TireChoice>,
) -> Result<M, Failure> {
    let mut params = match file {
        None => M::Set::default(),
        Some(path) => {
            let text = fs::read_to_string(path).map_err(|error| {
                Failure::BadInput(format!("cannot read `{}`: {error}", path.display()))
            })?;
            params_from_toml::<M::Set>(&text)
                .map_err(|error| Failure::BadInput(format!("{}: {error}", path.display())))?
        }
    };
    if let Some(tire) = tire {
        tire.apply(&mut params)
            .map_err(|error| Failure::BadInput(format!("--tire: {error}")))?;
    }
    Ok(M::with_params(params))
}
