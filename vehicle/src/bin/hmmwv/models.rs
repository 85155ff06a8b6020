//! The model variants the program offers, and reading their parameters: a (possibly
//! partial) parameter file, a tire choice (or Magic Formula file) over it, then `--set name=value` overrides,
//! each value checked by the model's parameter table. A new variant is one
//! `ModelChoice` variant and one arm of `with_model!`, given an `impl VehicleModel` for
//! it (`vehicle::hmmwv::study`).

use clap::ValueEnum;
use vehicle::cli::{load_params, Loaded};
use vehicle::hmmwv::study::{VehicleModel, NU, NX, NY};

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
    /// The published form with compression/rebound damper curves as tables
    /// (`vehicle::hmmwv::Hmmwv14DamperTable`).
    DamperTable,
    /// The published form with the Magic Formula tire (`--tire mf:FILE.tir`; default
    /// the sample PAC2002 file, `vehicle/assets/HMMWV_Pac02Tire.tir`).
    Mf,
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
            $crate::models::ModelChoice::DamperTable => {
                type $model = ::vehicle::hmmwv::Hmmwv14DamperTable;
                $body
            }
            $crate::models::ModelChoice::Mf => {
                type $model = ::vehicle::hmmwv::Hmmwv14Mf;
                $body
            }
        }
    };
}
pub(crate) use with_model;

/// The model with the parameters of the file (or the defaults), the chosen tire and
/// the `--set` overrides.
pub fn load_model<M: VehicleModel>(args: &ParamsFileArgs) -> Result<Loaded<M>, Failure> {
    let tire = match &args.tire {
        Some(tire) => tire.values::<M, NX, NU, NY>()?,
        None => Vec::new(),
    };
    load_params(
        M::with_params(Default::default()),
        &args.file,
        "--tire",
        &tire,
    )
}
