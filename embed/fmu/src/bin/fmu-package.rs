//! `fmu-package --library target/release/libmy_vehicle.so --out DIR`: writes
//! `DIR/<modelIdentifier>.fmu` from an FMU library built from a crate that invokes
//! `model_fmu::export!`, with the description the library itself returns; with
//! `--source`, the model's source-code FMU `DIR/<modelIdentifier>.source.fmu`.
//!
//! The library must be an x86-64 ELF shared object exporting the FMI 2.0 functions and
//! the description function ([`model_fmu::library`]); anything else is refused before a
//! file is written.
//!
//! Exit codes: 0 written, 1 a file could not be read or written, 2 bad arguments (a
//! library that is not an FMU library among them).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use model_fmu::package::PackageError;

/// Packages an FMU library (a cdylib made with `model_fmu::export!`) as an FMI 2.0 FMU
/// for Model Exchange and Co-Simulation.
#[derive(Debug, Parser)]
#[command(name = "fmu-package", version)]
struct Cli {
    /// The FMU's shared library.
    #[arg(long, value_name = "FILE.so")]
    library: PathBuf,
    /// Directory for the .fmu.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Write the source-code FMU instead, `<modelIdentifier>.source.fmu`: the model's
    /// generated C source and the FMI functions in C under `sources/`, no binary (the
    /// importer compiles it for its platform).
    #[arg(long)]
    source: bool,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let written = if cli.source {
        model_fmu::package::write_source_fmu(&cli.out, &cli.library)
    } else {
        model_fmu::package::write_fmu(&cli.out, &cli.library)
    };
    match written {
        Ok(path) => {
            println!("{}", path.display());
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("error: {error}");
            match error {
                PackageError::NotAnFmuLibrary(_) => ExitCode::from(2),
                PackageError::Io(_) => ExitCode::FAILURE,
            }
        }
    }
}
