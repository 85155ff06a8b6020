//! Writes the `.fmu`: a zip archive with `modelDescription.xml` and the shared library
//! as `binaries/linux64/<modelIdentifier>.so`, both deflated.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::description::model_description;
use crate::exported::MODEL_IDENTIFIER;

/// The platform directory of the binary inside the FMU (FMI 2.0 names).
const PLATFORM: &str = "linux64";

/// Writes `<out_dir>/<modelIdentifier>.fmu` with the shared library at `library`;
/// returns the path written.
///
/// # Errors
/// A message naming the file that could not be read or written.
pub fn write_fmu(out_dir: &Path, library: &Path) -> Result<PathBuf, String> {
    let binary = std::fs::read(library).map_err(|error| {
        format!(
            "cannot read the FMU library {}: {error} (build it with `cargo build -p hmmwv-fmu`)",
            library.display()
        )
    })?;
    let description = model_description()?;
    std::fs::create_dir_all(out_dir)
        .map_err(|error| format!("cannot create {}: {error}", out_dir.display()))?;
    let path = out_dir.join(format!("{MODEL_IDENTIFIER}.fmu"));
    let file = File::create(&path)
        .map_err(|error| format!("cannot create {}: {error}", path.display()))?;
    let write_error =
        |error: &dyn std::fmt::Display| format!("writing {}: {error}", path.display());
    let mut archive = ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    let entries = [
        ("modelDescription.xml".to_owned(), description.into_bytes()),
        (format!("binaries/{PLATFORM}/{MODEL_IDENTIFIER}.so"), binary),
    ];
    for (name, bytes) in entries {
        archive
            .start_file(name, options)
            .map_err(|error| write_error(&error))?;
        archive
            .write_all(&bytes)
            .map_err(|error| write_error(&error))?;
    }
    archive.finish().map_err(|error| write_error(&error))?;
    Ok(path)
}
