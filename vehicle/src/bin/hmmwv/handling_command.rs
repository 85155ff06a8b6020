//! `hmmwv trim` and `hmmwv test NAME` (`iso4138`, `iso7401`, `sine-dwell`): the
//! handling commands of `vehicle::cli::handling` on the chosen HMMWV variant with its
//! parameters (its roles are declared in `vehicle::hmmwv`).

use vehicle::cli::handling::{test_command, trim_command};
use vehicle::cli::Failure;

use crate::cli::{TestArgs, TrimArgs};
use crate::models::{load_model, with_model};

/// Runs `hmmwv trim`.
pub fn trim(args: &TrimArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => trim_command(&load_model::<M>(&args.params)?.model, &args.options))
}

/// Runs `hmmwv test NAME`.
pub fn test(args: &TestArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => test_command(&load_model::<M>(&args.params)?.model, &args.test))
}
