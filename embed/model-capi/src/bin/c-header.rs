//! `c-header --library libmy_vehicle.so --prefix my_vehicle --out my_vehicle.h`: writes
//! the C header a library made by `model_capi::export!` carries (`<prefix>_c_header`),
//! so the header is always the one of the library it is compiled against.
//!
//! Exit codes: 0 written, 1 the header could not be written, 2 bad arguments (a file
//! that cannot be loaded or lacks the function among them).

use std::ffi::{c_char, CStr};
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;

/// Writes the C header of a library made by `model_capi::export!`.
#[derive(Debug, Parser)]
#[command(name = "c-header", version)]
struct Cli {
    /// The library (a cdylib).
    #[arg(long, value_name = "FILE.so")]
    library: PathBuf,
    /// The prefix given to `model_capi::export!`.
    #[arg(long)]
    prefix: String,
    /// The header to write.
    #[arg(long, value_name = "FILE.h")]
    out: PathBuf,
}

/// The header the library returns.
fn header(cli: &Cli) -> Result<String, String> {
    let function = format!("{}_c_header", cli.prefix);
    let library = cli.library.display();
    // SAFETY: loading runs the library's initialisers; a library made by
    // `model_capi::export!` has none beyond Rust's own
    let loaded = unsafe { libloading::Library::new(&cli.library) }
        .map_err(|error| format!("--library {library} cannot be loaded: {error}"))?;
    // SAFETY: `export!` defines the function with exactly this signature
    unsafe {
        let c_header = loaded
            .get::<unsafe extern "C" fn() -> *const c_char>(function.as_bytes())
            .map_err(|error| {
                format!("--library {library} has no {function} (is the prefix right?): {error}")
            })?;
        let text = c_header();
        if text.is_null() {
            return Err(format!("{function} returned no header"));
        }
        CStr::from_ptr(text)
            .to_str()
            .map(str::to_owned)
            .map_err(|error| format!("the header is not UTF-8: {error}"))
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let text = match header(&cli) {
        Ok(text) => text,
        Err(error) => {
            eprintln!("error: {error}");
            return ExitCode::from(2);
        }
    };
    match std::fs::write(&cli.out, text) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: cannot write {}: {error}", cli.out.display());
            ExitCode::FAILURE
        }
    }
}
