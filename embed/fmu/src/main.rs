//! `hmmwv-fmu --out DIR`: writes `DIR/Hmmwv14Published.fmu` from the FMU library that
//! cargo built beside this program (`libhmmwv_fmu.so` in the same `target/<profile>`
//! directory; `cargo build -p hmmwv-fmu` builds both), or from `--library FILE`.
//!
//! Exit codes: 0 written, 1 a file could not be read or written, 2 bad arguments.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Parser;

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
fn library_beside_program() -> Result<PathBuf, String> {
    let program =
        std::env::current_exe().map_err(|error| format!("cannot locate this program: {error}"))?;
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
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
