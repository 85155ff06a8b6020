//! ISO 7401 lateral transient response, step steer: from straight running at a speed,
//! the steer ramps at a stated rate to the amplitude that trims to a steady lateral
//! acceleration (4 m/s² in the standard), the drive ramping with it to the trim's, so
//! the run ends in that trim. Per response (yaw rate, lateral acceleration): the
//! steady value (the trim's), the response time from 50 % steer to 90 % of the
//! response, the peak response time and the overshoot.

use core::fmt;

use nalgebra::{Const, DimMin, SVector};

use super::report::{Metric, Report};
use super::roles::Handling;
use super::trim::{trim, Trim, TrimError, TrimSpec, TrimTarget};
use crate::sim::{describe_stop, run, MemoryRecorder, Method, RunEnd, RunSpec, Stops};

/// Steps of a run at most (the samples are kept in memory).
pub const MAX_STEPS: f64 = 100_000.0;

/// The test's conditions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSteerSpec {
    /// Speed, m/s.
    pub speed: f64,
    /// Steady lateral acceleration the steer amplitude trims to, m/s².
    pub lateral_accel: f64,
    /// Steer rate, in the steer input's unit per second.
    pub steer_rate: f64,
    /// Time of straight running before the steer starts, s.
    pub start: f64,
    /// Time simulated after the steer starts, s.
    pub duration: f64,
    /// RK4 step and sample interval, s.
    pub dt: f64,
}

/// The metrics of one response.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepResponse {
    /// The value before the step.
    pub initial: f64,
    /// The steady value after it.
    pub steady: f64,
    /// From 50 % steer to the first crossing of 90 % of the response, s (`NaN` if it
    /// never gets there).
    pub response_time: f64,
    /// From 50 % steer to the response's peak, s (`NaN` without overshoot).
    pub peak_time: f64,
    /// The peak beyond the steady value over the response, `(peak − steady)/(steady −
    /// initial)` (0 without overshoot).
    pub overshoot: f64,
}

/// The metrics of `values` at `times`, a step from `initial` to `steady` with 50 %
/// steer at `t50`; crossings are interpolated linearly between samples.
pub fn step_response(
    times: &[f64],
    values: &[f64],
    t50: f64,
    initial: f64,
    steady: f64,
) -> StepResponse {
    let change = steady - initial;
    let progress = |v: f64| (v - initial) / change;
    let after: Vec<(f64, f64)> = times
        .iter()
        .zip(values)
        .filter(|(&t, _)| t >= t50)
        .map(|(&t, &v)| (t, progress(v)))
        .collect();
    let response_time = after
        .windows(2)
        .find(|w| w[0].1 < 0.9 && w[1].1 >= 0.9)
        .map_or(f64::NAN, |w| {
            let (t0, p0) = w[0];
            let (t1, p1) = w[1];
            t0 + (0.9 - p0) / (p1 - p0) * (t1 - t0) - t50
        });
    let peak = after
        .iter()
        .copied()
        .fold((f64::NAN, f64::NEG_INFINITY), |best, p| {
            if p.1 > best.1 {
                p
            } else {
                best
            }
        });
    let (peak_time, overshoot) = if peak.1 > 1.0 {
        (peak.0 - t50, peak.1 - 1.0)
    } else {
        (f64::NAN, 0.0)
    };
    StepResponse {
        initial,
        steady,
        response_time,
        peak_time,
        overshoot,
    }
}

/// The test's result.
#[derive(Clone, Debug, PartialEq)]
pub struct StepSteer<const NX: usize, const NU: usize> {
    /// The steady turn the step ends in.
    pub trim: Trim<NX, NU>,
    /// The steer amplitude, in the steer input's unit.
    pub steer_amplitude: f64,
    /// Duration of the steer ramp, s.
    pub ramp: f64,
    /// Time of 50 % steer, s.
    pub t50: f64,
    /// Yaw rate.
    pub yaw_rate: StepResponse,
    /// Lateral acceleration.
    pub lateral_accel: StepResponse,
    /// The run's samples: time, steer, yaw rate, lateral acceleration.
    pub samples: Vec<[f64; 4]>,
}

/// Why the test gave no result.
#[derive(Clone, Debug, PartialEq)]
pub enum StepSteerError {
    /// A field of the spec is out of its range.
    BadSpec {
        field: &'static str,
        value: f64,
        allowed: String,
    },
    /// No trim at straight running or at the target.
    Trim(TrimError),
    /// The run did not complete.
    Run(String),
}

impl fmt::Display for StepSteerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadSpec {
                field,
                value,
                allowed,
            } => write!(f, "ISO 7401: {field} = {value} is not {allowed}"),
            Self::Trim(error) => write!(f, "ISO 7401: {error}"),
            Self::Run(reason) => write!(f, "ISO 7401: the step run did not complete: {reason}"),
        }
    }
}

impl std::error::Error for StepSteerError {}

/// Runs the step steer on `model`.
pub fn step_steer<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    spec: &StepSteerSpec,
) -> Result<StepSteer<NX, NU>, StepSteerError>
where
    M: Handling<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    check(spec)?;
    let at = |lateral_accel: f64, guess: SVector<f64, NX>| {
        let target = TrimSpec {
            speed: spec.speed,
            target: TrimTarget::LateralAccel(lateral_accel),
        };
        trim(model, &target, guess, SVector::zeros()).map_err(StepSteerError::Trim)
    };
    let straight = at(0.0, model.straight_running(spec.speed))?;
    let turn = at(spec.lateral_accel, straight.state)?;
    let amplitude = turn.steer - straight.steer;
    let ramp = amplitude.abs() / spec.steer_rate;
    let t50 = spec.start + 0.5 * ramp;
    let (u0, u1) = (straight.input, turn.input);
    let start = spec.start;
    let mut inputs = move |t: f64, _: &SVector<f64, NX>| {
        let s = if ramp > 0.0 {
            ((t - start) / ramp).clamp(0.0, 1.0)
        } else {
            f64::from(u8::from(t >= start))
        };
        u0 + (u1 - u0) * s
    };
    let run_spec = RunSpec {
        method: Method::Rk4 { dt: spec.dt },
        duration_s: spec.start + spec.duration,
        sample_s: spec.dt,
    };
    let steps = (run_spec.duration_s / spec.dt).ceil() as usize + 1;
    let mut recorder = MemoryRecorder::with_capacity(steps);
    let report = run(
        model,
        &mut inputs,
        straight.state,
        &run_spec,
        Stops::default(),
        &mut recorder,
    )
    .map_err(|error| StepSteerError::Run(error.to_string()))?;
    match &report.end {
        RunEnd::Completed { .. } => {}
        RunEnd::Diverged(error) => {
            return Err(StepSteerError::Run(describe_stop::<M, NX, NU, NY>(error)))
        }
        other => return Err(StepSteerError::Run(format!("{other:?}"))),
    }
    let roles = M::ROLES;
    let samples: Vec<[f64; 4]> = recorder
        .samples()
        .iter()
        .map(|s| {
            [
                s.time_s,
                s.inputs[roles.steer.input],
                roles.yaw_rate.sampled(&s.state, &s.outputs),
                roles.lateral_accel.sampled(&s.state, &s.outputs),
            ]
        })
        .collect();
    let times: Vec<f64> = samples.iter().map(|s| s[0]).collect();
    let column = |k: usize| samples.iter().map(|s| s[k]).collect::<Vec<f64>>();
    let response = |k: usize, signal| {
        step_response(
            &times,
            &column(k),
            t50,
            straight.read(model, signal),
            turn.read(model, signal),
        )
    };
    Ok(StepSteer {
        yaw_rate: response(2, roles.yaw_rate),
        lateral_accel: response(3, roles.lateral_accel),
        steer_amplitude: amplitude,
        ramp,
        t50,
        trim: turn,
        samples,
    })
}

fn check(spec: &StepSteerSpec) -> Result<(), StepSteerError> {
    let bad = |field, value, allowed: &str| StepSteerError::BadSpec {
        field,
        value,
        allowed: allowed.to_owned(),
    };
    for (field, value) in [
        ("speed", spec.speed),
        ("steer rate", spec.steer_rate),
        ("duration", spec.duration),
        ("dt", spec.dt),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(bad(field, value, "finite and positive"));
        }
    }
    if !(spec.start.is_finite() && spec.start >= 0.0) {
        return Err(bad("start", spec.start, "finite and non-negative"));
    }
    if !(spec.lateral_accel.is_finite() && spec.lateral_accel != 0.0) {
        return Err(bad(
            "lateral acceleration",
            spec.lateral_accel,
            "finite and non-zero",
        ));
    }
    if (spec.start + spec.duration) / spec.dt > MAX_STEPS {
        return Err(bad(
            "dt",
            spec.dt,
            &format!("large enough for {MAX_STEPS} steps at most"),
        ));
    }
    Ok(())
}

impl<const NX: usize, const NU: usize> StepSteer<NX, NU> {
    /// The report: metrics per response, the time history, and the plot of steer, yaw
    /// rate and lateral acceleration against time.
    pub fn report(&self, model_name: &str, spec: &StepSteerSpec) -> Report {
        let metric = |name, unit, value: f64, note: &str| Metric {
            name,
            unit,
            value,
            note: note.to_owned(),
        };
        let mut metrics = vec![
            metric("speed", "m/s", spec.speed, "from straight running"),
            metric(
                "steer_amplitude",
                "rad",
                self.steer_amplitude,
                "steer input, from trim",
            ),
            metric(
                "steer_amplitude_deg",
                "deg",
                self.steer_amplitude.to_degrees(),
                "the same in degrees",
            ),
            metric(
                "steer_rate_deg_s",
                "deg/s",
                spec.steer_rate.to_degrees(),
                "steer input",
            ),
            metric("t50", "s", self.t50, "time of 50 % steer"),
        ];
        let responses: [(&StepResponse, &'static str, &'static str, [&'static str; 5]); 2] = [
            (
                &self.yaw_rate,
                "rad/s",
                "1/s",
                [
                    "yaw_rate_steady",
                    "yaw_rate_gain",
                    "yaw_rate_response_time",
                    "yaw_rate_peak_time",
                    "yaw_rate_overshoot",
                ],
            ),
            (
                &self.lateral_accel,
                "m/s^2",
                "m/s^2/rad",
                [
                    "lateral_accel_steady",
                    "lateral_accel_gain",
                    "lateral_accel_response_time",
                    "lateral_accel_peak_time",
                    "lateral_accel_overshoot",
                ],
            ),
        ];
        for (response, unit, gain_unit, names) in responses {
            metrics.extend([
                metric(names[0], unit, response.steady, "the trim's value"),
                metric(
                    names[1],
                    gain_unit,
                    (response.steady - response.initial) / self.steer_amplitude,
                    "steady response per steer input",
                ),
                metric(
                    names[2],
                    "s",
                    response.response_time,
                    "50 % steer to 90 % response",
                ),
                metric(
                    names[3],
                    "s",
                    response.peak_time,
                    "50 % steer to the peak (none without overshoot)",
                ),
                metric(
                    names[4],
                    "1",
                    response.overshoot,
                    "(peak − steady) / (steady − initial)",
                ),
            ]);
        }
        Report {
            title: format!(
                "{model_name}: ISO 7401 step steer, {:.1} km/h to {} m/s^2",
                spec.speed * 3.6,
                spec.lateral_accel
            ),
            metrics,
            columns: [
                "time[s]",
                "steer[rad]",
                "yaw_rate[rad/s]",
                "lateral_accel[m/s^2]",
            ]
            .map(str::to_owned)
            .to_vec(),
            rows: self.samples.iter().map(|s| s.to_vec()).collect(),
            plot_x: (0, "time [s]".to_owned()),
            plot_y: vec![
                (1, "steer [rad]".to_owned()),
                (2, "yaw rate [rad/s]".to_owned()),
                (3, "lateral acceleration [m/s^2]".to_owned()),
            ],
        }
    }
}
