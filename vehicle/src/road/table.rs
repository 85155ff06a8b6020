//! A measured road profile: a CSV file `distance_m,left_m,right_m` (header, then one row
//! per point, distances strictly increasing, `#` lines are comments, heights within
//! ±[`PROFILE_HEIGHT_LIMIT_M`]), interpolated linearly between points and held at its
//! first and last heights beyond them.

use std::fmt;
use std::fs::File;
use std::io;
use std::path::Path;

use super::{RoadProfile, Track};

/// The header a profile file must start with.
const COLUMNS: [&str; 3] = ["distance_m", "left_m", "right_m"];

/// Largest |height| a profile file may give, m: a road surface a metre above or below
/// the reference is a cliff or a data error (a file in millimetres, say), not a road.
pub const PROFILE_HEIGHT_LIMIT_M: f64 = 1.0;

/// Why a profile file does not give a profile.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileError {
    /// Line number (1 is the header), 0 for the file as a whole.
    pub line: u64,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            f.write_str(&self.message)
        } else {
            write!(f, "line {}: {}", self.line, self.message)
        }
    }
}

impl std::error::Error for ProfileError {}

fn error(line: u64, message: impl Into<String>) -> ProfileError {
    ProfileError {
        line,
        message: message.into(),
    }
}

/// Heights of both tracks at increasing distances.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileTable {
    distance_m: Vec<f64>,
    left_m: Vec<f64>,
    right_m: Vec<f64>,
}

impl ProfileTable {
    /// Reads the profile file at `path`.
    pub fn from_csv_file(path: &Path) -> Result<Self, ProfileError> {
        let file = File::open(path)
            .map_err(|e| error(0, format!("cannot open `{}`: {e}", path.display())))?;
        Self::from_csv(io::BufReader::new(file))
    }

    /// Reads a profile in the CSV form from `reader`.
    pub fn from_csv(reader: impl io::Read) -> Result<Self, ProfileError> {
        let mut csv_reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .flexible(true)
            .from_reader(reader);
        let mut records = csv_reader.records();
        let header = records
            .next()
            .ok_or_else(|| error(0, "the file is empty"))?
            .map_err(|e| error(1, format!("cannot read: {e}")))?;
        if header.iter().ne(COLUMNS) {
            let found = header.iter().collect::<Vec<_>>().join(",");
            return Err(error(
                1,
                format!("header is `{found}`; expected `{}`", COLUMNS.join(",")),
            ));
        }
        let mut table = Self {
            distance_m: Vec::new(),
            left_m: Vec::new(),
            right_m: Vec::new(),
        };
        for record in records {
            let record = record.map_err(|e| {
                let line = e.position().map_or(0, |p| p.line());
                error(line, format!("cannot read: {e}"))
            })?;
            let line = record.position().map_or(0, |p| p.line());
            if record.len() != COLUMNS.len() {
                return Err(error(
                    line,
                    format!(
                        "{} fields; expected 3 (`{}`)",
                        record.len(),
                        COLUMNS.join(",")
                    ),
                ));
            }
            let mut values = [0.0; 3];
            for ((value, text), column) in values.iter_mut().zip(record.iter()).zip(COLUMNS) {
                *value = text
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| {
                        error(line, format!("{column} `{text}` is not a finite number"))
                    })?;
            }
            let [distance, left, right] = values;
            for (height, column) in [(left, COLUMNS[1]), (right, COLUMNS[2])] {
                if height.abs() > PROFILE_HEIGHT_LIMIT_M {
                    return Err(error(
                        line,
                        format!(
                            "{column} {height} is outside ±{PROFILE_HEIGHT_LIMIT_M} m \
                             (heights are in metres)"
                        ),
                    ));
                }
            }
            if let Some(&previous) = table.distance_m.last() {
                if distance <= previous {
                    return Err(error(
                        line,
                        format!(
                            "distance_m {distance} must be greater than the previous {previous}"
                        ),
                    ));
                }
            }
            table.distance_m.push(distance);
            table.left_m.push(left);
            table.right_m.push(right);
        }
        if table.distance_m.is_empty() {
            return Err(error(0, "the file has no points after its header"));
        }
        Ok(table)
    }

    /// The distance of the first point, m.
    pub fn start_m(&self) -> f64 {
        self.distance_m.first().copied().unwrap_or(0.0)
    }

    /// The distance of the last point, m.
    pub fn end_m(&self) -> f64 {
        self.distance_m.last().copied().unwrap_or(0.0)
    }
}

impl RoadProfile for ProfileTable {
    fn height_m(&self, track: Track, distance_m: f64) -> f64 {
        let heights = match track {
            Track::Left => &self.left_m,
            Track::Right => &self.right_m,
        };
        let after = self.distance_m.partition_point(|&d| d <= distance_m);
        if after == 0 {
            return heights[0];
        }
        if after == heights.len() {
            return heights[after - 1];
        }
        let (d0, d1) = (self.distance_m[after - 1], self.distance_m[after]);
        let fraction = (distance_m - d0) / (d1 - d0);
        heights[after - 1] + fraction * (heights[after] - heights[after - 1])
    }
}
