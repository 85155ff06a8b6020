//! ISO 7401 frequency response from the exact linearisation: the model linearised at
//! straight running (the trim at zero lateral acceleration, `StateSpace` from the exact
//! Jacobians), yaw rate and lateral acceleration per steer input as gain and phase
//! against frequency, log-spaced. Characteristic values: the gains at the lowest
//! frequency, the yaw-rate resonance (peak gain) frequency and its ratio to the
//! lowest-frequency gain, and the phases at 1 Hz.

use nalgebra::{Complex, Const, DimMin, SVector};

use super::report::{Metric, Report};
use super::roles::{Handling, Signal};
use super::trim::{trim, TrimError, TrimSpec, TrimTarget};
use crate::sim::StateSpace;

/// Points of the response at most.
pub const MAX_FREQUENCIES: usize = 10_000;

/// The frequency range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrequencySpec {
    /// Speed, m/s.
    pub speed: f64,
    /// Lowest frequency, Hz (above 0: positions make `A` singular at 0 Hz).
    pub min_hz: f64,
    /// Highest frequency, Hz.
    pub max_hz: f64,
    /// Number of log-spaced frequencies (2 to [`MAX_FREQUENCIES`]).
    pub points: usize,
}

/// The response per steer input.
#[derive(Clone, Debug, PartialEq)]
pub struct FrequencyResponse {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Yaw rate per steer input (`NaN` where `j2πf` is an eigenvalue).
    pub yaw_rate: Vec<Complex<f64>>,
    /// Lateral acceleration per steer input.
    pub lateral_accel: Vec<Complex<f64>>,
}

/// Why no response was computed.
#[derive(Clone, Debug, PartialEq)]
pub enum FrequencyError {
    /// The range is not `0 < min < max` with 2 to [`MAX_FREQUENCIES`] points.
    BadRange(FrequencySpec),
    /// No straight-running trim.
    Trim(TrimError),
}

impl core::fmt::Display for FrequencyError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::BadRange(spec) => write!(
                f,
                "frequency response: {} to {} Hz in {} points is not 0 < min < max with 2 to {MAX_FREQUENCIES} points",
                spec.min_hz, spec.max_hz, spec.points
            ),
            Self::Trim(error) => write!(f, "frequency response: {error}"),
        }
    }
}

impl std::error::Error for FrequencyError {}

/// The frequency response of `model` at straight running.
pub fn frequency_response<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    spec: &FrequencySpec,
) -> Result<FrequencyResponse, FrequencyError>
where
    M: Handling<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let valid = spec.min_hz.is_finite()
        && spec.max_hz.is_finite()
        && 0.0 < spec.min_hz
        && spec.min_hz < spec.max_hz
        && (2..=MAX_FREQUENCIES).contains(&spec.points);
    if !valid {
        return Err(FrequencyError::BadRange(*spec));
    }
    let straight = trim(
        model,
        &TrimSpec {
            speed: spec.speed,
            target: TrimTarget::LateralAccel(0.0),
        },
        model.straight_running(spec.speed),
        SVector::zeros(),
    )
    .map_err(FrequencyError::Trim)?;
    let linear = StateSpace::of(model, &straight.state, &straight.input);
    let steer = M::ROLES.steer.input;
    let response = |signal: Signal, f: f64| {
        match signal {
            Signal::State(i) => linear.state_response(i, steer, f),
            Signal::Output(i) => linear.response(i, steer, f),
        }
        .unwrap_or(Complex::new(f64::NAN, f64::NAN))
    };
    let ratio = spec.max_hz / spec.min_hz;
    let frequency_hz: Vec<f64> = (0..spec.points)
        .map(|k| spec.min_hz * ratio.powf(k as f64 / (spec.points - 1) as f64))
        .collect();
    Ok(FrequencyResponse {
        yaw_rate: frequency_hz
            .iter()
            .map(|&f| response(M::ROLES.yaw_rate, f))
            .collect(),
        lateral_accel: frequency_hz
            .iter()
            .map(|&f| response(M::ROLES.lateral_accel, f))
            .collect(),
        frequency_hz,
    })
}

impl FrequencyResponse {
    /// The yaw-rate resonance: the frequency of the largest gain, Hz, and that gain.
    pub fn yaw_rate_peak(&self) -> (f64, f64) {
        self.frequency_hz
            .iter()
            .zip(&self.yaw_rate)
            .map(|(&f, h)| (f, h.norm()))
            .fold((f64::NAN, f64::NEG_INFINITY), |best, p| {
                if p.1 > best.1 {
                    p
                } else {
                    best
                }
            })
    }

    /// The report: characteristic values, the table, and the Bode plot (gains and
    /// phases against frequency, Hz).
    pub fn report(&self, model_name: &str, spec: &FrequencySpec) -> Report {
        let metric = |name, unit, value: f64, note: String| Metric {
            name,
            unit,
            value,
            note,
        };
        let (peak_hz, peak_gain) = self.yaw_rate_peak();
        let low_yaw = self.yaw_rate.first().map_or(f64::NAN, |h| h.norm());
        let low_ay = self.lateral_accel.first().map_or(f64::NAN, |h| h.norm());
        let at_1_hz = |values: &[Complex<f64>]| {
            self.frequency_hz
                .iter()
                .zip(values)
                .min_by(|a, b| (a.0 - 1.0).abs().total_cmp(&(b.0 - 1.0).abs()))
                .map_or(f64::NAN, |(_, h)| h.arg().to_degrees())
        };
        let lowest = format!("at {} Hz, the lowest frequency", spec.min_hz);
        let metrics = vec![
            metric(
                "speed",
                "m/s",
                spec.speed,
                "linearised at straight running".to_owned(),
            ),
            metric("yaw_rate_gain_low", "1/s", low_yaw, lowest.clone()),
            metric("lateral_accel_gain_low", "m/s^2/rad", low_ay, lowest),
            metric(
                "yaw_rate_resonance",
                "Hz",
                peak_hz,
                "frequency of the largest yaw-rate gain".to_owned(),
            ),
            metric(
                "yaw_rate_peak_ratio",
                "1",
                peak_gain / low_yaw,
                "largest yaw-rate gain over the lowest-frequency gain".to_owned(),
            ),
            metric(
                "yaw_rate_phase_1hz",
                "deg",
                at_1_hz(&self.yaw_rate),
                "nearest frequency to 1 Hz".to_owned(),
            ),
            metric(
                "lateral_accel_phase_1hz",
                "deg",
                at_1_hz(&self.lateral_accel),
                "nearest frequency to 1 Hz".to_owned(),
            ),
        ];
        let rows = self
            .frequency_hz
            .iter()
            .zip(self.yaw_rate.iter().zip(&self.lateral_accel))
            .map(|(&f, (r, a))| {
                vec![
                    f,
                    r.norm(),
                    r.arg().to_degrees(),
                    a.norm(),
                    a.arg().to_degrees(),
                ]
            })
            .collect();
        Report {
            title: format!(
                "{model_name}: ISO 7401 frequency response (exact linearisation), {:.1} km/h",
                spec.speed * 3.6
            ),
            metrics,
            columns: [
                "frequency[Hz]",
                "yaw_rate_gain[1/s]",
                "yaw_rate_phase[deg]",
                "lateral_accel_gain[m/s^2/rad]",
                "lateral_accel_phase[deg]",
            ]
            .map(str::to_owned)
            .to_vec(),
            rows,
            plot_x: (0, "frequency [Hz]".to_owned()),
            plot_y: vec![
                (1, "yaw-rate gain [1/s]".to_owned()),
                (2, "yaw-rate phase [deg]".to_owned()),
                (3, "lateral-acceleration gain [m/s^2/rad]".to_owned()),
                (4, "lateral-acceleration phase [deg]".to_owned()),
            ],
        }
    }
}
