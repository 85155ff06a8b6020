//! Writes the `.fmu` of a built FMU library: a zip archive with the
//! `modelDescription.xml` the library itself returns ([`DESCRIPTION_FUNCTION`]) and the
//! library as `binaries/linux64/<modelIdentifier>.so`, both deflated, once the library
//! has passed [`check_fmu_library`]; or the source-code FMU, with the description and
//! `sources/` the library returns ([`SOURCE_FILE_FUNCTION`]) and no binary.
//!
//! The description is asked of the library by loading it (`libloading`, a `dlopen`):
//! the description cannot be written without running the model's code, and asking the
//! very file that is zipped is what keeps the two from disagreeing.

use std::ffi::{c_char, CStr};
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use quick_xml::events::Event;
use quick_xml::Reader;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::library::check_fmu_library;
use crate::source::SOURCE_FILE_FUNCTION;
use crate::DESCRIPTION_FUNCTION;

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
pub const PLATFORM: &str = "linux64";

/// The description the library at `library` returns.
///
/// # Errors
/// When it cannot be loaded, lacks [`DESCRIPTION_FUNCTION`] or returns null or text
/// that is not UTF-8.
pub fn library_description(library: &Path) -> Result<String, PackageError> {
    let refuse = |reason: String| {
        PackageError::NotAnFmuLibrary(format!("--library {}: {reason}", library.display()))
    };
    // SAFETY: the file passed `check_fmu_library`, so it is a shared library built for
    // this platform with the FMI functions; loading runs its initialisers, which a
    // library built by `model_fmu::export!` does not have beyond Rust's own
    let loaded = unsafe { libloading::Library::new(library) }
        .map_err(|error| refuse(format!("cannot be loaded: {error}")))?;
    // SAFETY: `export!` defines the function with exactly this signature
    let text = unsafe {
        let describe = loaded
            .get::<unsafe extern "C" fn() -> *const c_char>(DESCRIPTION_FUNCTION.as_bytes())
            .map_err(|error| refuse(format!("no {DESCRIPTION_FUNCTION}: {error}")))?;
        let pointer = describe();
        if pointer.is_null() {
            return Err(refuse(format!(
                "{DESCRIPTION_FUNCTION} returned no description"
            )));
        }
        CStr::from_ptr(pointer).to_str().map(str::to_owned)
    };
    text.map_err(|error| refuse(format!("its description is not UTF-8: {error}")))
}

/// The `modelIdentifier` of a description.
///
/// # Errors
/// When the description has none.
pub fn model_identifier(description: &str) -> Result<String, String> {
    let mut reader = Reader::from_str(description);
    loop {
        match reader.read_event() {
            Ok(Event::Empty(element) | Event::Start(element))
                if element.name().0 == "ModelExchange" =>
            {
                let identifier = element
                    .try_get_attribute("modelIdentifier")
                    .map_err(|error| error.to_string())?
                    .ok_or("ModelExchange has no modelIdentifier")?;
                // an identifier (a Rust type name): nothing to unescape
                return Ok(identifier.value.into_owned());
            }
            Ok(Event::Eof) => return Err("the description has no ModelExchange".to_owned()),
            Ok(_) => {}
            Err(error) => return Err(format!("the description is not XML: {error}")),
        }
    }
}

/// The files of the source-code FMU the library at `library` returns
/// ([`SOURCE_FILE_FUNCTION`]): `(path in the FMU, text)`.
///
/// # Errors
/// When it cannot be loaded, lacks the function or returns no files.
pub fn library_source_files(library: &Path) -> Result<Vec<(String, String)>, PackageError> {
    let refuse = |reason: String| {
        PackageError::NotAnFmuLibrary(format!("--library {}: {reason}", library.display()))
    };
    // SAFETY: as in `library_description`
    let loaded = unsafe { libloading::Library::new(library) }
        .map_err(|error| refuse(format!("cannot be loaded: {error}")))?;
    let mut files = Vec::new();
    // SAFETY: `export!` defines the function with exactly this signature; it returns
    // null or NUL-terminated strings the library keeps
    unsafe {
        let file = loaded
            .get::<unsafe extern "C" fn(u32, u32) -> *const c_char>(SOURCE_FILE_FUNCTION.as_bytes())
            .map_err(|error| refuse(format!("no {SOURCE_FILE_FUNCTION}: {error}")))?;
        for index in 0.. {
            let (path, text) = (file(index, 0), file(index, 1));
            if path.is_null() || text.is_null() {
                break;
            }
            let read = |pointer| {
                CStr::from_ptr(pointer)
                    .to_str()
                    .map(str::to_owned)
                    .map_err(|error| refuse(format!("a source file is not UTF-8: {error}")))
            };
            files.push((read(path)?, read(text)?));
        }
    }
    if files.is_empty() {
        return Err(refuse(
            "it returns no source files (its model has no C source)".to_owned(),
        ));
    }
    Ok(files)
}

/// Writes `<out_dir>/<modelIdentifier>.source.fmu`, the source-code FMU of the model of
/// the FMU library at `library` (no binary: the importer compiles `sources/`); returns
/// the path written.
///
/// # Errors
/// As [`write_fmu`].
pub fn write_source_fmu(out_dir: &Path, library: &Path) -> Result<PathBuf, PackageError> {
    let binary = std::fs::read(library).map_err(|error| {
        PackageError::Io(format!(
            "cannot read the FMU library {}: {error}",
            library.display()
        ))
    })?;
    check_fmu_library(&binary).map_err(|reason| {
        PackageError::NotAnFmuLibrary(format!("--library {}: {reason}", library.display()))
    })?;
    let files = library_source_files(library)?;
    let identifier = model_identifier(&files[0].1).map_err(|reason| {
        PackageError::NotAnFmuLibrary(format!("--library {}: {reason}", library.display()))
    })?;
    let entries = files
        .into_iter()
        .map(|(path, text)| (path, text.into_bytes()))
        .collect();
    write_archive(out_dir, &format!("{identifier}.source.fmu"), entries)
}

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
            "cannot read the FMU library {}: {error}",
            library.display()
        ))
    })?;
    check_fmu_library(&binary).map_err(|reason| {
        PackageError::NotAnFmuLibrary(format!("--library {}: {reason}", library.display()))
    })?;
    let description = library_description(library)?;
    let identifier = model_identifier(&description).map_err(|reason| {
        PackageError::NotAnFmuLibrary(format!("--library {}: {reason}", library.display()))
    })?;
    let entries = vec![
        ("modelDescription.xml".to_owned(), description.into_bytes()),
        (format!("binaries/{PLATFORM}/{identifier}.so"), binary),
    ];
    write_archive(out_dir, &format!("{identifier}.fmu"), entries)
}

/// Writes the zip `<out_dir>/<name>` of `entries` (path in the archive, bytes), each
/// deflated; returns its path.
fn write_archive(
    out_dir: &Path,
    name: &str,
    entries: Vec<(String, Vec<u8>)>,
) -> Result<PathBuf, PackageError> {
    std::fs::create_dir_all(out_dir).map_err(|error| {
        PackageError::Io(format!("cannot create {}: {error}", out_dir.display()))
    })?;
    let path = out_dir.join(name);
    let file = File::create(&path)
        .map_err(|error| PackageError::Io(format!("cannot create {}: {error}", path.display())))?;
    let write_error = |error: &dyn std::fmt::Display| {
        PackageError::Io(format!("writing {}: {error}", path.display()))
    };
    let mut archive = ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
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
