//! Signals read from any run's CSV by name: the generic CSV's `name[unit]` headers, the
//! HMMWV study's `name_unit` headers (`roll_deg`) and measured data with either. A
//! signal is found by its exact header, then by its name before `[unit]`, then as the
//! one header that is the name followed by `_unit`; the time column is `time`.

use std::fmt;
use std::path::{Path, PathBuf};

/// One signal of a CSV: its header, unit and samples against the file's time.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// The header it was found under.
    pub header: String,
    /// Its unit: the text in brackets or after the name (`deg_s`); empty when none.
    pub unit: String,
    /// One value per row.
    pub values: Vec<f64>,
}

/// A run read from a CSV: the time and the chosen signals, in the order asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct RunColumns {
    /// The file it was read from.
    pub path: PathBuf,
    /// Time of each row, s, strictly increasing.
    pub time_s: Vec<f64>,
    /// The chosen signals.
    pub columns: Vec<Column>,
}

/// Why a run's CSV could not be read.
#[derive(Debug)]
pub enum ColumnsError {
    /// The file cannot be read or is not CSV.
    Read(PathBuf, String),
    /// No header matches the signal; the headers are listed.
    Missing {
        /// The file.
        path: PathBuf,
        /// The signal asked for.
        signal: String,
        /// The file's headers.
        headers: Vec<String>,
    },
    /// More than one header matches the signal.
    Ambiguous {
        /// The file.
        path: PathBuf,
        /// The signal asked for.
        signal: String,
        /// The headers it matches.
        matches: Vec<String>,
    },
    /// A cell is not a number, or a time does not increase.
    Value {
        /// The file.
        path: PathBuf,
        /// 1-based line of the file.
        line: u64,
        /// The header of the column.
        header: String,
        /// What is wrong.
        problem: String,
    },
    /// The file has no rows.
    Empty(PathBuf),
}

impl fmt::Display for ColumnsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Read(path, error) => write!(f, "{}: {error}", path.display()),
            Self::Missing {
                path,
                signal,
                headers,
            } => write!(
                f,
                "{}: no column `{signal}`; the columns are {}",
                path.display(),
                headers.join(", ")
            ),
            Self::Ambiguous {
                path,
                signal,
                matches,
            } => write!(
                f,
                "{}: `{signal}` matches the columns {}; give one of them in full",
                path.display(),
                matches.join(", ")
            ),
            Self::Value {
                path,
                line,
                header,
                problem,
            } => write!(f, "{}:{line}: column `{header}`: {problem}", path.display()),
            Self::Empty(path) => write!(f, "{}: the file has a header but no rows", path.display()),
        }
    }
}

impl std::error::Error for ColumnsError {}

/// A header's name and unit: `name[unit]`, or the whole header with no unit.
fn name_and_unit(header: &str) -> (&str, &str) {
    match header.strip_suffix(']').and_then(|h| h.split_once('[')) {
        Some((name, unit)) => (name.trim(), unit.trim()),
        None => (header.trim(), ""),
    }
}

/// The column of `headers` that `signal` names, with its unit (see the module doc).
fn find(path: &Path, headers: &[String], signal: &str) -> Result<(usize, String), ColumnsError> {
    if let Some(index) = headers.iter().position(|h| h.trim() == signal) {
        return Ok((index, name_and_unit(&headers[index]).1.to_owned()));
    }
    if let Some(index) = headers.iter().position(|h| name_and_unit(h).0 == signal) {
        return Ok((index, name_and_unit(&headers[index]).1.to_owned()));
    }
    let prefix = format!("{signal}_");
    let matches: Vec<usize> = (0..headers.len())
        .filter(|&i| headers[i].trim().starts_with(&prefix))
        .collect();
    match matches.as_slice() {
        [index] => Ok((*index, headers[*index].trim()[prefix.len()..].to_owned())),
        [] => Err(ColumnsError::Missing {
            path: path.to_owned(),
            signal: signal.to_owned(),
            headers: headers.to_vec(),
        }),
        _ => Err(ColumnsError::Ambiguous {
            path: path.to_owned(),
            signal: signal.to_owned(),
            matches: matches.iter().map(|&i| headers[i].clone()).collect(),
        }),
    }
}

impl RunColumns {
    /// Reads the time and `signals` of the CSV at `path`.
    pub fn read(path: &Path, signals: &[&str]) -> Result<Self, ColumnsError> {
        let read_error = |error: csv::Error| ColumnsError::Read(path.to_owned(), error.to_string());
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_path(path)
            .map_err(read_error)?;
        let headers: Vec<String> = reader
            .headers()
            .map_err(read_error)?
            .iter()
            .map(str::to_owned)
            .collect();
        let (time_index, _) = find(path, &headers, "time")?;
        let found = signals
            .iter()
            .map(|signal| find(path, &headers, signal))
            .collect::<Result<Vec<_>, _>>()?;
        let mut time_s = Vec::new();
        let mut columns: Vec<Column> = found
            .iter()
            .map(|(index, unit)| Column {
                header: headers[*index].clone(),
                unit: unit.clone(),
                values: Vec::new(),
            })
            .collect();
        for record in reader.records() {
            let record = record.map_err(read_error)?;
            let line = record.position().map_or(0, |p| p.line());
            let cell = |index: usize| {
                let text = record.get(index).unwrap_or("");
                text.parse::<f64>().map_err(|_| ColumnsError::Value {
                    path: path.to_owned(),
                    line,
                    header: headers[index].clone(),
                    problem: format!("`{text}` is not a number"),
                })
            };
            let time = cell(time_index)?;
            if time_s.last().is_some_and(|&last| time <= last) || !time.is_finite() {
                return Err(ColumnsError::Value {
                    path: path.to_owned(),
                    line,
                    header: headers[time_index].clone(),
                    problem: format!("time {time} does not increase"),
                });
            }
            time_s.push(time);
            for ((index, _), column) in found.iter().zip(&mut columns) {
                column.values.push(cell(*index)?);
            }
        }
        if time_s.is_empty() {
            return Err(ColumnsError::Empty(path.to_owned()));
        }
        Ok(Self {
            path: path.to_owned(),
            time_s,
            columns,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn written(name: &str, text: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("columns-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }

    #[test]
    fn finds_generic_study_and_exact_headers() {
        let path = written(
            "mixed.csv",
            "time[s],yaw_rate[rad/s],roll_deg,pitch\n0,1,2,3\n0.5,4,5,6\n",
        );
        let run = RunColumns::read(&path, &["yaw_rate", "roll", "pitch", "roll_deg"]).unwrap();
        assert_eq!(run.time_s, [0.0, 0.5]);
        let units: Vec<&str> = run.columns.iter().map(|c| c.unit.as_str()).collect();
        assert_eq!(units, ["rad/s", "deg", "", ""]);
        assert_eq!(run.columns[1].values, [2.0, 5.0]);
        assert_eq!(run.columns[3].values, [2.0, 5.0]);
    }

    #[test]
    fn refusals_name_the_file_line_and_column() {
        let ambiguous = written("ambiguous.csv", "time_s,fz_fl_n,fz_fr_n\n0,1,2\n");
        let error = RunColumns::read(&ambiguous, &["fz"])
            .unwrap_err()
            .to_string();
        assert!(error.contains("fz_fl_n, fz_fr_n"), "{error}");
        let missing = RunColumns::read(&ambiguous, &["roll"])
            .unwrap_err()
            .to_string();
        assert!(missing.contains("no column `roll`"), "{missing}");
        let bad = written("bad.csv", "time,a\n0,1\n0.1,x\n");
        let error = RunColumns::read(&bad, &["a"]).unwrap_err().to_string();
        assert!(
            error.ends_with("bad.csv:3: column `a`: `x` is not a number"),
            "{error}"
        );
        let back = written("back.csv", "time,a\n0,1\n0,2\n");
        let error = RunColumns::read(&back, &["a"]).unwrap_err().to_string();
        assert!(error.contains("does not increase"), "{error}");
        let empty = written("empty.csv", "time,a\n");
        assert!(matches!(
            RunColumns::read(&empty, &["a"]),
            Err(ColumnsError::Empty(_))
        ));
    }
}
