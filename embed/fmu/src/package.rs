//! Writes the `.fmu`: a zip archive with `modelDescription.xml` and the shared library
//! as `binaries/linux64/<modelIdentifier>.so`, both deflated, once the library has
//! passed [`check_fmu_library`].

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::description::model_description;
use crate::exported::MODEL_IDENTIFIER;
use crate::library::check_fmu_library;

/// Why no `.fmu` was written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PackageError {
    /// The given library is not an FMU library (the caller's mistake).
    NotAnFmuLibrary(String),
    /// A file could not be read or written.
    Io(String),
}

impl std::fmt::Display for PackageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotAnFmuLibrary(message) | Self::Io(message) => f.write_str(message),
        }
    }
}

/// The platform directory of the binary inside the FMU (FMI 2.0 names).
const PLATFORM: &str = "linux64";

/// Writes `<out_dir>/<modelIdentifier>.fmu` with the shared library at `library`;
/// returns the path written.
///
/// # Errors
/// [`PackageError::NotAnFmuLibrary`] naming the library and what it lacks, before
/// anything is written; [`PackageError::Io`] naming the file that could not be read or
/// written.
pub fn write_fmu(out_dir: &Path, library: &Path) -> Result<PathBuf, PackageError> {
    let binary = std::fs::read(library).map_err(|error| {
        PackageError::Io(format!(
            "cannot read the FMU library {}: {error} (build it with `cargo build -p hmmwv-fmu`)",
            library.display()
        ))
    })?;
    check_fmu_library(&binary).map_err(|reason| {
        PackageError::NotAnFmuLibrary(format!("--library {}: {reason}", library.display()))
    })?;
    let description = model_description().map_err(PackageError::Io)?;
    std::fs::create_dir_all(out_dir).map_err(|error| {
        PackageError::Io(format!("cannot create {}: {error}", out_dir.display()))
    })?;
    let path = out_dir.join(format!("{MODEL_IDENTIFIER}.fmu"));
    let file = File::create(&path)
        .map_err(|error| PackageError::Io(format!("cannot create {}: {error}", path.display())))?;
    let write_error = |error: &dyn std::fmt::Display| {
        PackageError::Io(format!("writing {}: {error}", path.display()))
    };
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
