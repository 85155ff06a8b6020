//! A handwheel angle given as samples `(time_s, handwheel_deg)`, linearly interpolated,
//! e.g. a recorded driver trace. Before the first and after the last sample the end
//! values hold.
//!
//! The table borrows or owns its samples (any `AsRef<[TableSample]>`), so it works
//! without allocation; reading one from CSV is in `table_csv` (behind `std`).

use core::fmt;

use super::HandwheelProfile;

/// One sample of a handwheel table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableSample {
    /// Time, seconds.
    pub time_s: f64,
    /// Handwheel angle, degrees.
    pub handwheel_deg: f64,
}

/// What is wrong with one sample given the one before it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SampleProblem {
    /// The time or the angle is NaN or infinite.
    NotFinite { time_s: f64, handwheel_deg: f64 },
    /// The time is not after the previous sample's.
    TimeNotIncreasing { previous_s: f64, time_s: f64 },
}

impl fmt::Display for SampleProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite {
                time_s,
                handwheel_deg,
            } => {
                write!(f, "sample ({time_s} s, {handwheel_deg} deg) is not finite")
            }
            Self::TimeNotIncreasing { previous_s, time_s } => write!(
                f,
                "time {time_s} s does not follow {previous_s} s; times must strictly increase"
            ),
        }
    }
}

/// Checks `sample` as the successor of `previous`.
pub(crate) fn check_sample(
    previous: Option<&TableSample>,
    sample: &TableSample,
) -> Result<(), SampleProblem> {
    if !(sample.time_s.is_finite() && sample.handwheel_deg.is_finite()) {
        return Err(SampleProblem::NotFinite {
            time_s: sample.time_s,
            handwheel_deg: sample.handwheel_deg,
        });
    }
    match previous {
        Some(previous) if sample.time_s <= previous.time_s => {
            Err(SampleProblem::TimeNotIncreasing {
                previous_s: previous.time_s,
                time_s: sample.time_s,
            })
        }
        _ => Ok(()),
    }
}

/// Why samples do not make a table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TableError {
    /// There are no samples.
    Empty,
    /// Sample `index` (from 0) is bad.
    Sample {
        index: usize,
        problem: SampleProblem,
    },
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => f.write_str("a handwheel table needs at least one sample"),
            Self::Sample { index, problem } => write!(f, "sample {index}: {problem}"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for TableError {}

/// A handwheel angle interpolated linearly between samples.
#[derive(Clone, Debug, PartialEq)]
pub struct HandwheelTable<S> {
    samples: S,
}

impl<S: AsRef<[TableSample]>> HandwheelTable<S> {
    /// A table of `samples`, which must be finite with strictly increasing times.
    pub fn new(samples: S) -> Result<Self, TableError> {
        let slice = samples.as_ref();
        if slice.is_empty() {
            return Err(TableError::Empty);
        }
        for (index, sample) in slice.iter().enumerate() {
            let previous = index.checked_sub(1).map(|before| &slice[before]);
            check_sample(previous, sample)
                .map_err(|problem| TableError::Sample { index, problem })?;
        }
        Ok(Self { samples })
    }

    /// A table of samples the caller has already checked with [`check_sample`].
    #[cfg(feature = "std")]
    pub(super) fn from_checked_samples(samples: S) -> Self {
        Self { samples }
    }

    /// The samples.
    pub fn samples(&self) -> &[TableSample] {
        self.samples.as_ref()
    }
}

impl<S: AsRef<[TableSample]>> HandwheelProfile for HandwheelTable<S> {
    fn handwheel_deg(&self, t: f64) -> f64 {
        let samples = self.samples();
        let after = samples.partition_point(|sample| sample.time_s <= t);
        match (
            after.checked_sub(1).map(|before| &samples[before]),
            samples.get(after),
        ) {
            (Some(left), Some(right)) => {
                let fraction = (t - left.time_s) / (right.time_s - left.time_s);
                left.handwheel_deg + fraction * (right.handwheel_deg - left.handwheel_deg)
            }
            (Some(last), None) => last.handwheel_deg,
            (None, _) => samples[0].handwheel_deg,
        }
    }
}
