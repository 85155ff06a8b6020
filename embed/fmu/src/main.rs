//! `hmmwv-fmu --out DIR`: writes `DIR/Hmmwv14Published.fmu` from the FMU library that
//! cargo built beside this program (`libhmmwv_fmu.so` in the same `target/<profile>`
//! directory; `cargo build -p hmmwv-fmu` builds both), or from `--library FILE`.
//!
//! The library must be an x86-64 ELF shared object exporting the FMI 2.0 functions
//! ([`hmmwv_fmu::library`]); anything else is refused before a file is written.
//!
//! Exit codes: 0 written, 1 a file could not be read or written, 2 bad arguments (a
//! library that is not an FMU library among them).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Parser;
use hmmwv_fmu::package::PackageError;

/// Writes the FMI 2.0 FMU (Model Exchange and Co-Simulation) of the published HMMWV
/// model.
#[derive(Debug, Parser)]
#[command(name = "hmmwv-fmu", version)]
struct Cli {
    /// Directory for the .fmu.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// The FMU's shared library [default: libhmmwv_fmu.so beside this program].
    #[arg(long, value_name = "FILE.so")]
    library: Option<PathBuf>,
}

/// `libhmmwv_fmu.so` in the directory of the running program.
fn library_beside_program() -> Result<PathBuf, PackageError> {
    let program = std::env::current_exe()
        .map_err(|error| PackageError::Io(format!("cannot locate this program: {error}")))?;
    Ok(program
        .parent()
        .unwrap_or(Path::new("."))
        .join("libhmmwv_fmu.so"))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = cli
        .library
        .map_or_else(library_beside_program, Ok)
        .and_then(|library| hmmwv_fmu::package::write_fmu(&cli.out, &library));
    match result {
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
