//! `hmmwv`: runs the 14-DOF HMMWV model through the study's manoeuvres.
//!
//! - `hmmwv validate` runs the study and compares it with the expected bands;
//! - `hmmwv run MANOEUVRE` runs one manoeuvre and writes CSV and PNG;
//! - `hmmwv params` prints the parameter file, `--params FILE` reads one back;
//! - `hmmwv eom` prints the derived equations, `hmmwv linearize` the modes;
//! - `hmmwv ride --road ROAD --speed KMH` runs a ride study and prints its metrics;
//! - `hmmwv generic COMMAND` is the generic command line of `vehicle::cli` on the model;
//! - `hmmwv trim` finds a steady turn, `hmmwv test NAME` runs a standard handling test
//!   (`vehicle::handling`);
//! - `hmmwv plot A.csv B.csv --signals yaw_rate,roll` overlays runs and compares them;
//! - `hmmwv sweep MANOEUVRE --sweep NAME=FROM:TO:COUNT` runs it over parameter values.
//!
//! Exit codes: 0 success (also when standard output is closed by its reader), 1 a run
//! diverged or `validate --strict` found a row outside its band, 2 bad arguments or a
//! bad input file, 3 an output could not be written, 130 stopped by Ctrl-C (what was
//! recorded is written, the manifest says `interrupted`).

mod cli;
mod failure;
mod handling_command;
mod inspect;
mod linearize_command;
mod models;
mod output;
mod recording;
mod ride_command;
mod road_spec;
mod run_command;
mod sweep_command;
mod tire_arg;
mod validate;

use std::process::ExitCode;

use clap::Parser;

use cli::{Cli, Command};

/// Runs `hmmwv generic`: the generic command line on the chosen model.
fn generic(args: &cli::GenericArgs) -> Result<(), failure::Failure> {
    let command = std::iter::once(std::ffi::OsString::from("hmmwv generic"))
        .chain(args.command.iter().cloned());
    models::with_model!(args.model.model, M => vehicle::cli::main_with_args(&M::default(), command))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Validate(args) => validate::validate(&args),
        Command::Run(args) => run_command::run(&args),
        Command::Params(args) => inspect::params(&args),
        Command::Eom(args) => inspect::eom(&args),
        Command::Linearize(args) => linearize_command::linearize(&args),
        Command::Ride(args) => ride_command::ride_command(&args),
        Command::Generic(args) => generic(&args),
        Command::Trim(args) => handling_command::trim(&args),
        Command::Test(args) => handling_command::test(&args),
        Command::Plot(args) => vehicle::cli::compare(&args),
        Command::Sweep(args) => sweep_command::sweep(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}
