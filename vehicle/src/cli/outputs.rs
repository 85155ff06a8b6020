//! The files a run writes, checked before it starts: the CSV (the path must end in
//! `.csv` and may not be a directory or a device), its manifest `NAME.run.toml` and
//! its plots `NAME.png` (and `NAME.SUFFIX.png`) beside it. The names derive from the
//! CSV's, so no output overwrites another, and the directory is created up front, so
//! a run never ends with nowhere to write.

use std::fs;
use std::path::{Path, PathBuf};

use super::Failure;
use crate::sim::manifest_path;

/// The checked output paths of one run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutputPaths {
    /// The CSV.
    pub csv: PathBuf,
    /// The manifest beside it.
    pub manifest: PathBuf,
    /// The main plot beside it.
    pub plot: PathBuf,
}

impl OutputPaths {
    /// The outputs of a run writing its CSV to `csv`, given as option `option`; creates
    /// the directory. Refuses a path without the `.csv` extension or one that exists and
    /// is not a regular file (exit 2), and a directory that cannot be created (exit 3).
    pub fn for_csv(option: &str, csv: &Path) -> Result<Self, Failure> {
        if csv.extension().is_none_or(|extension| extension != "csv") {
            return Err(Failure::BadInput(format!(
                "{option} `{}`: the CSV path must end in `.csv` (the manifest and the plots \
                 are written beside it as NAME.run.toml and NAME.png)",
                csv.display()
            )));
        }
        if let Ok(metadata) = fs::metadata(csv) {
            if !metadata.is_file() {
                return Err(Failure::BadInput(format!(
                    "{option} `{}` exists and is not a regular file",
                    csv.display()
                )));
            }
        }
        if let Some(parent) = csv.parent().filter(|p| !p.as_os_str().is_empty()) {
            if parent.exists() && !parent.is_dir() {
                return Err(Failure::BadInput(format!(
                    "{option} `{}`: `{}` exists and is not a directory",
                    csv.display(),
                    parent.display()
                )));
            }
            fs::create_dir_all(parent).map_err(|error| {
                Failure::Io(format!("cannot create `{}`: {error}", parent.display()))
            })?;
        }
        Ok(Self {
            csv: csv.to_path_buf(),
            manifest: manifest_path(csv),
            plot: csv.with_extension("png"),
        })
    }

    /// Another plot beside the CSV: `NAME.SUFFIX.png`.
    pub fn plot_named(&self, suffix: &str) -> PathBuf {
        self.csv.with_extension(format!("{suffix}.png"))
    }
}
