//! Inputs from a table of named columns: a CSV file whose header is `time[s]` (or
//! `time`) and any of the model's input names, each bare or with its unit as the model
//! declares it (`zr` or `zr[m]`), then one row per time. Between rows an input is
//! interpolated linearly; before the first row and after the last it holds the first
//! and last value. Inputs the table does not name keep the constant value the caller
//! gives. Every problem is reported with its line and column; times must be finite,
//! strictly increasing, and the table must not end before the run starts (t = 0).

use std::fmt;
use std::io;
use std::path::Path;

use nalgebra::SVector;

use crate::integrate::Inputs;
use crate::Model;

/// Inputs of a model with `NU` inputs from a table, the rest constant.
#[derive(Clone, Debug, PartialEq)]
pub struct InputTable<const NU: usize> {
    times: Vec<f64>,
    /// Which input each table column sets.
    columns: Vec<usize>,
    /// Row-major values: `rows[k * columns.len() + c]`.
    values: Vec<f64>,
    base: SVector<f64, NU>,
}

/// Why a table was refused.
#[derive(Debug)]
pub enum InputTableError {
    /// The file could not be read.
    Io(io::Error),
    /// The header names something that is not an input of the model.
    UnknownColumn { name: String, inputs: String },
    /// A column's unit is not the model's unit for that input.
    WrongUnit {
        name: String,
        found: String,
        expected: &'static str,
    },
    /// An input named twice.
    DuplicateColumn { name: String },
    /// The first column is not the time.
    NoTimeColumn { found: String },
    /// A row with the wrong number of fields.
    FieldCount {
        line: u64,
        found: usize,
        expected: usize,
    },
    /// A field that is not a finite number.
    NotANumber {
        line: u64,
        column: String,
        text: String,
    },
    /// A time not after the one before.
    TimeNotIncreasing { line: u64, time: f64, previous: f64 },
    /// No rows.
    NoRows,
    /// Every time is before the run starts.
    EndsBeforeStart { last_time_s: f64 },
    /// The CSV reader could not parse the file.
    Unreadable { line: u64, message: String },
}

impl fmt::Display for InputTableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io(error) => write!(f, "{error}"),
            Self::UnknownColumn { name, inputs } => {
                write!(
                    f,
                    "column `{name}` is not an input of the model; its inputs are {inputs}"
                )
            }
            Self::WrongUnit {
                name,
                found,
                expected,
            } => write!(
                f,
                "column `{name}` is given in `{found}`; the model takes it in `{expected}`"
            ),
            Self::DuplicateColumn { name } => write!(f, "input `{name}` is given twice"),
            Self::NoTimeColumn { found } => {
                write!(f, "the first column must be `time[s]`, not `{found}`")
            }
            Self::FieldCount {
                line,
                found,
                expected,
            } => write!(f, "line {line}: {found} fields, expected {expected}"),
            Self::NotANumber { line, column, text } => {
                write!(f, "line {line}: {column} `{text}` is not a finite number")
            }
            Self::TimeNotIncreasing {
                line,
                time,
                previous,
            } => write!(
                f,
                "line {line}: time {time} s does not follow {previous} s (times must increase)"
            ),
            Self::NoRows => f.write_str("the table has a header but no rows"),
            Self::EndsBeforeStart { last_time_s } => write!(
                f,
                "every time is negative (the last is {last_time_s} s): the run starts at 0 s"
            ),
            Self::Unreadable { line, message } => write!(f, "line {line}: {message}"),
        }
    }
}

impl std::error::Error for InputTableError {}

/// The index of input `column` (`name` or `name[unit]`) of model `M`.
fn input_column<M, const NX: usize, const NU: usize, const NY: usize>(
    column: &str,
) -> Result<usize, InputTableError>
where
    M: Model<NX, NU, NY>,
{
    let (name, unit) = split_unit(column);
    let index = M::INPUT_NAMES
        .iter()
        .position(|input| *input == name)
        .ok_or_else(|| InputTableError::UnknownColumn {
            name: name.to_owned(),
            inputs: M::INPUT_NAMES
                .iter()
                .zip(M::INPUT_UNITS)
                .map(|(name, unit)| format!("`{name}[{unit}]`"))
                .collect::<Vec<_>>()
                .join(", "),
        })?;
    match unit {
        Some(unit) if unit != M::INPUT_UNITS[index] => Err(InputTableError::WrongUnit {
            name: name.to_owned(),
            found: unit.to_owned(),
            expected: M::INPUT_UNITS[index],
        }),
        _ => Ok(index),
    }
}

/// `name[unit]` → (`name`, `Some(unit)`); `name` → (`name`, `None`).
fn split_unit(column: &str) -> (&str, Option<&str>) {
    let column = column.trim();
    match column
        .strip_suffix(']')
        .and_then(|rest| rest.split_once('['))
    {
        Some((name, unit)) => (name.trim(), Some(unit.trim())),
        None => (column, None),
    }
}

impl<const NU: usize> InputTable<NU> {
    /// Reads the table of model `M` from CSV text; inputs it does not name are `base`.
    pub fn from_reader<M, R, const NX: usize, const NY: usize>(
        reader: R,
        base: SVector<f64, NU>,
    ) -> Result<Self, InputTableError>
    where
        M: Model<NX, NU, NY>,
        R: io::Read,
    {
        let mut csv_reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .flexible(true)
            .from_reader(reader);
        let unreadable = |error: csv::Error| InputTableError::Unreadable {
            line: error.position().map_or(1, |p| p.line()),
            message: error.to_string(),
        };
        let header = csv_reader.headers().map_err(unreadable)?.clone();
        let mut fields = header.iter();
        let time = fields.next().unwrap_or("");
        if !matches!(split_unit(time), ("time", None | Some("s"))) {
            return Err(InputTableError::NoTimeColumn {
                found: time.to_owned(),
            });
        }
        let mut columns = Vec::new();
        for field in fields {
            let index = input_column::<M, NX, NU, NY>(field)?;
            if columns.contains(&index) {
                return Err(InputTableError::DuplicateColumn {
                    name: M::INPUT_NAMES[index].to_owned(),
                });
            }
            columns.push(index);
        }
        let mut table = Self {
            times: Vec::new(),
            columns,
            values: Vec::new(),
            base,
        };
        for record in csv_reader.records() {
            let record = record.map_err(unreadable)?;
            let line = record.position().map_or(0, |p| p.line());
            table.push_row(&record, line, &header)?;
        }
        match table.times.last() {
            None => Err(InputTableError::NoRows),
            Some(&last) if last < 0.0 => {
                Err(InputTableError::EndsBeforeStart { last_time_s: last })
            }
            Some(_) => Ok(table),
        }
    }

    /// Reads the table of model `M` from the CSV file at `path`.
    pub fn from_csv_file<M, const NX: usize, const NY: usize>(
        path: &Path,
        base: SVector<f64, NU>,
    ) -> Result<Self, InputTableError>
    where
        M: Model<NX, NU, NY>,
    {
        let file = std::fs::File::open(path).map_err(InputTableError::Io)?;
        Self::from_reader::<M, _, NX, NY>(io::BufReader::new(file), base)
    }

    fn push_row(
        &mut self,
        record: &csv::StringRecord,
        line: u64,
        header: &csv::StringRecord,
    ) -> Result<(), InputTableError> {
        let expected = self.columns.len() + 1;
        if record.len() != expected {
            return Err(InputTableError::FieldCount {
                line,
                found: record.len(),
                expected,
            });
        }
        let mut numbers = record.iter().zip(header.iter()).map(|(text, column)| {
            text.parse::<f64>()
                .ok()
                .filter(|value| value.is_finite())
                .ok_or_else(|| InputTableError::NotANumber {
                    line,
                    column: column.to_owned(),
                    text: text.to_owned(),
                })
        });
        let time = numbers.next().unwrap_or(Ok(f64::NAN))?;
        if let Some(&previous) = self.times.last() {
            if time <= previous {
                return Err(InputTableError::TimeNotIncreasing {
                    line,
                    time,
                    previous,
                });
            }
        }
        for value in numbers {
            self.values.push(value?);
        }
        self.times.push(time);
        Ok(())
    }

    /// The time of the last row, s.
    pub fn last_time_s(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.0)
    }

    /// The inputs at time `t`.
    pub fn at_time(&self, t: f64) -> SVector<f64, NU> {
        let mut u = self.base;
        interpolate_rows(&self.times, &self.values, t, |c, value| {
            u[self.columns[c]] = value;
        });
        u
    }
}

/// Columns sampled at increasing `times` (`values` row-major, `values.len() / times.len()`
/// columns) at time `t`: linear between rows, the first and last row held outside
/// them; `set(c, value)` receives column `c`'s value. The interpolation of
/// [`InputTable`] and of every other sampled input. `times` must not be empty.
pub fn interpolate_rows(times: &[f64], values: &[f64], t: f64, mut set: impl FnMut(usize, f64)) {
    let width = values.len() / times.len();
    let row = |k: usize| &values[k * width..(k + 1) * width];
    let last = times.len() - 1;
    let (k, fraction) = match times.partition_point(|&time| time <= t) {
        0 => (0, 0.0),
        after if after > last => (last, 0.0),
        after => {
            let (t0, t1) = (times[after - 1], times[after]);
            (after - 1, (t - t0) / (t1 - t0))
        }
    };
    for c in 0..width {
        let v0 = row(k)[c];
        set(
            c,
            if fraction > 0.0 {
                v0 + fraction * (row(k + 1)[c] - v0)
            } else {
                v0
            },
        );
    }
}

impl<const NX: usize, const NU: usize> Inputs<NX, NU> for InputTable<NU> {
    fn at(&self, t: f64, _x: &SVector<f64, NX>) -> SVector<f64, NU> {
        self.at_time(t)
    }
}
