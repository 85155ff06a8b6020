//! How far one run's signal is from a reference's: over the times both cover, the run
//! is interpolated linearly onto a uniform grid with as many points as the reference
//! has samples there, and compared with the reference interpolated onto the same grid.
//!
//! - NRMSE: the RMS of the difference over the reference's range (max − min) there;
//! - peaks: the signed value of largest magnitude of each, and their difference;
//! - lag: the delay of the run behind the reference at the largest cross-correlation,
//!   to one grid interval, searched up to a quarter of the common span.

use core::fmt;

use crate::signal::correlation_lag;

/// A signal: sample times (strictly increasing) and values.
#[derive(Clone, Copy, Debug)]
pub struct Series<'a> {
    /// Sample times, s.
    pub time_s: &'a [f64],
    /// One value per time.
    pub values: &'a [f64],
}

/// The differences of a run from a reference (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Difference {
    /// RMS difference over the reference's range; `None` when the reference is constant.
    pub nrmse: Option<f64>,
    /// The reference's signed peak.
    pub peak_reference: f64,
    /// The run's signed peak.
    pub peak_run: f64,
    /// `peak_run − peak_reference`.
    pub peak_error: f64,
    /// Delay of the run behind the reference, s; `None` when either is constant.
    pub lag_s: Option<f64>,
    /// Start and end of the common span, s.
    pub span_s: (f64, f64),
}

/// Why two signals cannot be compared.
#[derive(Clone, Debug, PartialEq)]
pub enum CompareError {
    /// They share fewer than two reference samples of time.
    NoOverlap,
    /// A value in the common span is not finite.
    NotFinite,
}

impl fmt::Display for CompareError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoOverlap => f.write_str("the runs share too little time to be compared"),
            Self::NotFinite => f.write_str("a value in the common time span is not finite"),
        }
    }
}

impl std::error::Error for CompareError {}

/// `series` linearly interpolated at each of `times` (ascending, inside its span).
fn interpolated(series: Series<'_>, times: impl Iterator<Item = f64>) -> Vec<f64> {
    let (t, v) = (series.time_s, series.values);
    let mut segment = 0;
    times
        .map(|time| {
            while segment + 2 < t.len() && t[segment + 1] < time {
                segment += 1;
            }
            if t.len() == 1 {
                return v[0];
            }
            let (t0, t1) = (t[segment], t[segment + 1]);
            let share = ((time - t0) / (t1 - t0)).clamp(0.0, 1.0);
            v[segment] + share * (v[segment + 1] - v[segment])
        })
        .collect()
}

/// The signed value of largest magnitude.
fn signed_peak(values: &[f64]) -> f64 {
    values
        .iter()
        .copied()
        .fold(0.0, |kept, v| if v.abs() > kept.abs() { v } else { kept })
}

/// The differences of `run` from `reference` (module doc).
pub fn difference(reference: Series<'_>, run: Series<'_>) -> Result<Difference, CompareError> {
    let (Some(&r0), Some(&r1), Some(&s0), Some(&s1)) = (
        reference.time_s.first(),
        reference.time_s.last(),
        run.time_s.first(),
        run.time_s.last(),
    ) else {
        return Err(CompareError::NoOverlap);
    };
    let (start, end) = (r0.max(s0), r1.min(s1));
    let points = reference
        .time_s
        .iter()
        .filter(|&&t| t >= start && t <= end)
        .count();
    if points < 2 || end <= start {
        return Err(CompareError::NoOverlap);
    }
    let step = (end - start) / (points - 1) as f64;
    let grid = || (0..points).map(|k| (start + k as f64 * step).min(end));
    let reference_values = interpolated(reference, grid());
    let run_values = interpolated(run, grid());
    if reference_values
        .iter()
        .chain(&run_values)
        .any(|v| !v.is_finite())
    {
        return Err(CompareError::NotFinite);
    }
    let (low, high) = reference_values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    let mean_square = reference_values
        .iter()
        .zip(&run_values)
        .map(|(r, s)| (s - r).powi(2))
        .sum::<f64>()
        / points as f64;
    let (peak_reference, peak_run) = (signed_peak(&reference_values), signed_peak(&run_values));
    Ok(Difference {
        nrmse: (high > low).then(|| mean_square.sqrt() / (high - low)),
        peak_reference,
        peak_run,
        peak_error: peak_run - peak_reference,
        lag_s: correlation_lag(&reference_values, &run_values, points / 4).map(|k| k as f64 * step),
        span_s: (start, end),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_signal_against_itself_differs_by_nothing() {
        let t: Vec<f64> = (0..300).map(|k| k as f64 * 0.01).collect();
        let v: Vec<f64> = t.iter().map(|t| (3.0 * t).sin()).collect();
        let s = Series {
            time_s: &t,
            values: &v,
        };
        let d = difference(s, s).unwrap();
        assert_eq!(d.nrmse, Some(0.0));
        assert_eq!(d.peak_error, 0.0);
        assert_eq!(d.lag_s, Some(0.0));
    }

    #[test]
    fn a_constant_reference_has_no_nrmse_and_disjoint_runs_are_refused() {
        let t = [0.0, 1.0, 2.0];
        let flat = Series {
            time_s: &t,
            values: &[1.0, 1.0, 1.0],
        };
        let d = difference(flat, flat).unwrap();
        assert_eq!((d.nrmse, d.lag_s), (None, None));
        let later = Series {
            time_s: &[5.0, 6.0],
            values: &[0.0, 1.0],
        };
        assert_eq!(difference(flat, later), Err(CompareError::NoOverlap));
    }
}
