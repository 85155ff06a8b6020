//! Values of both wheel tracks along a road, read from CSV (a header, then one row per
//! point, distances strictly increasing, `#` lines are comments), interpolated linearly
//! between points and held at the first and last values beyond them: a measured road
//! profile `distance_m,left_m,right_m` (heights within ±[`PROFILE_HEIGHT_LIMIT_M`]),
//! and a road's friction `distance_m,mu_left,mu_right` (within a stated range).

use std::fmt;
use std::fs::File;
use std::io;
use std::path::Path;

use super::{RoadProfile, Track};

/// The header a profile file must start with.
const PROFILE_COLUMNS: [&str; 3] = ["distance_m", "left_m", "right_m"];
/// The header a friction file must start with.
const FRICTION_COLUMNS: [&str; 3] = ["distance_m", "mu_left", "mu_right"];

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

/// Values of both tracks at increasing distances.
#[derive(Clone, Debug, PartialEq)]
struct TrackTable {
    distance_m: Vec<f64>,
    left: Vec<f64>,
    right: Vec<f64>,
}

/// Opens `path` for a table reader.
fn open(path: &Path) -> Result<io::BufReader<File>, ProfileError> {
    File::open(path)
        .map(io::BufReader::new)
        .map_err(|e| error(0, format!("cannot open `{}`: {e}", path.display())))
}

impl TrackTable {
    /// Reads a table with header `COLUMNS` from `reader`; `check` refuses a value of
    /// the named column with its reason.
    fn from_csv(
        reader: impl io::Read,
        columns: [&str; 3],
        check: impl Fn(f64, &str) -> Result<(), String>,
    ) -> Result<Self, ProfileError> {
        const COLUMNS: usize = 3;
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
        if header.iter().ne(columns) {
            let found = header.iter().collect::<Vec<_>>().join(",");
            return Err(error(
                1,
                format!("header is `{found}`; expected `{}`", columns.join(",")),
            ));
        }
        let mut table = Self {
            distance_m: Vec::new(),
            left: Vec::new(),
            right: Vec::new(),
        };
        for record in records {
            let record = record.map_err(|e| {
                let line = e.position().map_or(0, |p| p.line());
                error(line, format!("cannot read: {e}"))
            })?;
            let line = record.position().map_or(0, |p| p.line());
            if record.len() != COLUMNS {
                return Err(error(
                    line,
                    format!(
                        "{} fields; expected 3 (`{}`)",
                        record.len(),
                        columns.join(",")
                    ),
                ));
            }
            let mut values = [0.0; COLUMNS];
            for ((value, text), column) in values.iter_mut().zip(record.iter()).zip(columns) {
                *value = text
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| {
                        error(line, format!("{column} `{text}` is not a finite number"))
                    })?;
            }
            let [distance, left, right] = values;
            for (value, column) in [(left, columns[1]), (right, columns[2])] {
                check(value, column).map_err(|why| error(line, why))?;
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
            table.left.push(left);
            table.right.push(right);
        }
        if table.distance_m.is_empty() {
            return Err(error(0, "the file has no points after its header"));
        }
        Ok(table)
    }

    /// The value of `track` at `distance_m`.
    fn value(&self, track: Track, distance_m: f64) -> f64 {
        let heights = match track {
            Track::Left => &self.left,
            Track::Right => &self.right,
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

/// A measured road profile: heights of both tracks along the road.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileTable(TrackTable);

impl ProfileTable {
    /// Reads the profile file at `path`.
    pub fn from_csv_file(path: &Path) -> Result<Self, ProfileError> {
        Self::from_csv(open(path)?)
    }

    /// Reads a profile in the CSV form `distance_m,left_m,right_m` from `reader`.
    pub fn from_csv(reader: impl io::Read) -> Result<Self, ProfileError> {
        TrackTable::from_csv(reader, PROFILE_COLUMNS, |height, column| {
            if height.abs() > PROFILE_HEIGHT_LIMIT_M {
                Err(format!(
                    "{column} {height} is outside ±{PROFILE_HEIGHT_LIMIT_M} m (heights are in metres)"
                ))
            } else {
                Ok(())
            }
        })
        .map(Self)
    }

    /// The distance of the first point, m.
    pub fn start_m(&self) -> f64 {
        self.0.distance_m.first().copied().unwrap_or(0.0)
    }

    /// The distance of the last point, m.
    pub fn end_m(&self) -> f64 {
        self.0.distance_m.last().copied().unwrap_or(0.0)
    }
}

impl RoadProfile for ProfileTable {
    fn height_m(&self, track: Track, distance_m: f64) -> f64 {
        self.0.value(track, distance_m)
    }
}

/// A road's friction coefficient on both tracks along the road.
#[derive(Clone, Debug, PartialEq)]
pub struct FrictionTable(TrackTable);

impl FrictionTable {
    /// Reads the friction file at `path`, every value within `allowed` (closed).
    pub fn from_csv_file(path: &Path, allowed: (f64, f64)) -> Result<Self, ProfileError> {
        Self::from_csv(open(path)?, allowed)
    }

    /// Reads friction in the CSV form `distance_m,mu_left,mu_right` from `reader`.
    pub fn from_csv(reader: impl io::Read, allowed: (f64, f64)) -> Result<Self, ProfileError> {
        let (low, high) = allowed;
        TrackTable::from_csv(reader, FRICTION_COLUMNS, |mu, column| {
            if (low..=high).contains(&mu) {
                Ok(())
            } else {
                Err(format!(
                    "{column} {mu} is outside the allowed range [{low}, {high}]"
                ))
            }
        })
        .map(Self)
    }

    /// The friction coefficient of `track` at `distance_m`.
    pub fn mu(&self, track: Track, distance_m: f64) -> f64 {
        self.0.value(track, distance_m)
    }
}
