//! The command line of any model: [`main`] gives a user's binary `run`, `linearize`,
//! `equilibrium`, `params`, `eom` and `export-c` (each with `--params FILE` and `--set NAME=VALUE`
//! where they use parameters) in one line:
//!
//! ```ignore
//! fn main() -> std::process::ExitCode {
//!     vehicle::cli::main(MyModel::default())
//! }
//! ```
//!
//! and the pieces every program built on the generic layer shares (the `hmmwv`
//! program among them): failures and their exit codes (2 bad input naming the field and
//! the range, 1 diverged, 3 I/O, 130 Ctrl-C), printing that goes quiet when the reader
//! closes standard output, stated ranges of numeric
//! options, output paths checked before a run, and Ctrl-C; `plot` overlays and compares
//! runs' CSVs ([`compare`]). [`handling::main`] adds
//! `trim` and the handling tests for a model with roles.

mod args;
mod commands;
mod compare;
mod export_c;
mod failure;
pub mod handling;
mod interrupt;
mod outputs;
mod params;
mod ranges;
mod run_files;
mod sweep_spec;

pub use compare::{compare, CompareArgs};
pub use export_c::write_c_source;
pub use failure::{eprint_line, print, println, Failure};
pub use handling::{TestCommand, TrimOptions};
pub use interrupt::ctrl_c_flag;
pub use outputs::OutputPaths;
pub use params::{load_params, Loaded, ParamArgs};
pub use ranges::OptionRange;
pub use run_files::{run_to_files, Finished};
pub use sweep_spec::{sweep_sets, SweepAxis, MAX_AXIS_COUNT, MAX_SWEEP_RUNS};

pub use args::GenericCli;

use std::ffi::OsString;
use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches};
use nalgebra::{Const, DimMin};

use crate::Model;

/// The command line of `model`: parses the process's arguments, runs the command and
/// returns the exit code (usage errors exit 2 with clap's message).
pub fn main<M, const NX: usize, const NU: usize, const NY: usize>(model: M) -> ExitCode
where
    M: Model<NX, NU, NY> + Clone,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    match main_with_args(&model, std::env::args_os()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}

/// [`main`] with the arguments given (the first is the program name), returning the
/// failure instead of reporting it: for tests and for programs that add their own
/// commands.
pub fn main_with_args<M, I, T, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    args: I,
) -> Result<(), Failure>
where
    M: Model<NX, NU, NY> + Clone,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let command = GenericCli::command().name(M::NAME).about(format!(
        "Runs, linearises and inspects the {} model",
        M::NAME
    ));
    let Some(matches) = parse(command, args)? else {
        return Ok(());
    };
    let cli = GenericCli::from_arg_matches(&matches)
        .map_err(|error| Failure::BadInput(error.to_string()))?;
    commands::execute(model, M::NAME, &cli)
}

/// Parses `args` with `command`: `None` after printing help or the version, clap's
/// message as a bad input otherwise.
fn parse<I, T>(command: clap::Command, args: I) -> Result<Option<clap::ArgMatches>, Failure>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    match command.try_get_matches_from(args) {
        Ok(matches) => Ok(Some(matches)),
        Err(error) => {
            use clap::error::ErrorKind;
            if matches!(
                error.kind(),
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion
            ) {
                print(error.render())?;
                return Ok(None);
            }
            let message = error.render().to_string();
            let message = message.trim_end();
            Err(Failure::BadInput(
                message
                    .strip_prefix("error: ")
                    .unwrap_or(message)
                    .to_owned(),
            ))
        }
    }
}
