//! Reading a [`HandwheelTable`] from CSV: a header `time_s,handwheel_deg`, then one
//! sample per line. Whitespace around fields is ignored and lines starting with `#` are
//! comments. Every problem is reported with its line number.

use std::fmt;
use std::fs::File;
use std::io;
use std::path::{Path, PathBuf};

use super::table::{check_sample, HandwheelTable, SampleProblem, TableSample};

/// The header a handwheel CSV file must start with.
const COLUMNS: [&str; 2] = ["time_s", "handwheel_deg"];

/// What is wrong with one line of a handwheel CSV file.
#[derive(Debug, Clone, PartialEq)]
pub enum LineProblem {
    /// The header is not `time_s,handwheel_deg`.
    Header { found: String },
    /// The line does not have two fields.
    FieldCount { found: usize },
    /// A field is not a number.
    NotANumber { column: &'static str, text: String },
    /// The sample is not finite or does not follow the previous one in time.
    Sample(SampleProblem),
    /// The CSV reader could not read the line (bad quoting, invalid UTF-8, I/O).
    Unreadable { message: String },
}

impl fmt::Display for LineProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Header { found } => {
                write!(f, "header is `{found}`; expected `{}`", COLUMNS.join(","))
            }
            Self::FieldCount { found } => {
                write!(f, "{found} fields; expected 2 (`{}`)", COLUMNS.join(","))
            }
            Self::NotANumber { column, text } => write!(f, "{column} `{text}` is not a number"),
            Self::Sample(problem) => write!(f, "{problem}"),
            Self::Unreadable { message } => write!(f, "cannot read: {message}"),
        }
    }
}

/// Why a handwheel CSV file does not give a table.
#[derive(Debug)]
pub enum TableFileError {
    /// The file could not be opened.
    Open { path: PathBuf, error: io::Error },
    /// A line is bad (line numbers start at 1, the header's).
    Line { line: u64, problem: LineProblem },
    /// The file has a header but no samples.
    NoSamples,
}

impl fmt::Display for TableFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Open { path, error } => write!(f, "cannot open `{}`: {error}", path.display()),
            Self::Line { line, problem } => write!(f, "line {line}: {problem}"),
            Self::NoSamples => f.write_str("the file has no samples after its header"),
        }
    }
}

impl std::error::Error for TableFileError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Open { error, .. } => Some(error),
            _ => None,
        }
    }
}

impl HandwheelTable<Vec<TableSample>> {
    /// Reads the table in the CSV file at `path`.
    pub fn from_csv_file(path: impl AsRef<Path>) -> Result<Self, TableFileError> {
        let path = path.as_ref();
        let file = File::open(path).map_err(|error| TableFileError::Open {
            path: path.to_path_buf(),
            error,
        })?;
        Self::from_csv(io::BufReader::new(file))
    }

    /// Reads a table from CSV text.
    pub fn from_csv(reader: impl io::Read) -> Result<Self, TableFileError> {
        let mut csv_reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .flexible(true)
            .from_reader(reader);
        check_header(csv_reader.headers().map_err(unreadable)?)?;
        let mut samples: Vec<TableSample> = Vec::new();
        for record in csv_reader.records() {
            let record = record.map_err(unreadable)?;
            let line = record_line(&record);
            let on_line = |problem| TableFileError::Line { line, problem };
            let sample = parse_sample(&record).map_err(on_line)?;
            check_sample(samples.last(), &sample)
                .map_err(|problem| on_line(LineProblem::Sample(problem)))?;
            samples.push(sample);
        }
        if samples.is_empty() {
            return Err(TableFileError::NoSamples);
        }
        Ok(Self::from_checked_samples(samples))
    }
}

fn record_line(record: &csv::StringRecord) -> u64 {
    record.position().map_or(0, csv::Position::line)
}

fn check_header(header: &csv::StringRecord) -> Result<(), TableFileError> {
    if header.iter().eq(COLUMNS) {
        Ok(())
    } else {
        let found = header.iter().collect::<Vec<_>>().join(",");
        Err(TableFileError::Line {
            line: record_line(header).max(1),
            problem: LineProblem::Header { found },
        })
    }
}

fn parse_sample(record: &csv::StringRecord) -> Result<TableSample, LineProblem> {
    if record.len() != COLUMNS.len() {
        return Err(LineProblem::FieldCount {
            found: record.len(),
        });
    }
    let number = |column: usize| {
        record[column]
            .parse::<f64>()
            .map_err(|_| LineProblem::NotANumber {
                column: COLUMNS[column],
                text: record[column].to_string(),
            })
    };
    Ok(TableSample {
        time_s: number(0)?,
        handwheel_deg: number(1)?,
    })
}

fn unreadable(error: csv::Error) -> TableFileError {
    let line = error.position().map_or(0, csv::Position::line);
    TableFileError::Line {
        line,
        problem: LineProblem::Unreadable {
            message: error.to_string(),
        },
    }
}
