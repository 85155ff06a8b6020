//! `export-c DIR`: the model's C99 header and source (`Model::C_SOURCE`, printed by
//! `model!` from the schedules of its Rust functions) written as `DIR/<stem>.h` and
//! `DIR/<stem>.c`, the directory created if needed.

use std::fs;
use std::path::{Path, PathBuf};

use super::{println, Failure};
use crate::Model;

/// Writes `M`'s C header and source into `dir` and prints their paths.
pub fn export_c<M, const NX: usize, const NU: usize, const NY: usize>(
    dir: &Path,
) -> Result<(), Failure>
where
    M: Model<NX, NU, NY>,
{
    let written = write_c_source::<M, NX, NU, NY>(dir)?;
    for path in written {
        println(path.display())?;
    }
    Ok(())
}

/// Writes `M`'s C header and source into `dir`; the paths written. A model written by
/// hand has none (exit 2); a directory that cannot be made or a file that cannot be
/// written is an I/O failure (exit 3).
pub fn write_c_source<M, const NX: usize, const NU: usize, const NY: usize>(
    dir: &Path,
) -> Result<[PathBuf; 2], Failure>
where
    M: Model<NX, NU, NY>,
{
    let Some(c) = M::C_SOURCE else {
        return Err(Failure::BadInput(format!(
            "{} has no C source: only models declared with model! have one",
            M::NAME
        )));
    };
    if dir.exists() && !dir.is_dir() {
        return Err(Failure::BadInput(format!(
            "export-c `{}` exists and is not a directory",
            dir.display()
        )));
    }
    fs::create_dir_all(dir)
        .map_err(|error| Failure::Io(format!("cannot create `{}`: {error}", dir.display())))?;
    let header = dir.join(format!("{}.h", c.stem));
    let source = dir.join(format!("{}.c", c.stem));
    for (path, text) in [(&header, c.header), (&source, c.source)] {
        fs::write(path, text)
            .map_err(|error| Failure::Io(format!("cannot write `{}`: {error}", path.display())))?;
    }
    Ok([header, source])
}
