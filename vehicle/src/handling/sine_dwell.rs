//! Sine with dwell (FMVSS 126 / UN R13-H) for any model with roles: from straight
//! running, one steer cycle at 0.7 Hz with a 500 ms dwell at the second peak, at
//! amplitudes that are multiples of the steer giving 0.3 g in slowly increasing steer
//! (taken as the steady trim at 0.3 g: slowly increasing steer is quasi-steady), the
//! drive held at straight running's. Per amplitude: the peak yaw rate after the steer
//! reversal, the yaw-rate ratios 1.0 s and 1.75 s after completion of steer (limits
//! 35 % and 20 %), and the lateral displacement 1.07 s after the beginning of steer
//! (from `∫ v_x (sin ψ + tan β cos ψ) dt` with `ψ = ∫ r dt`; the limit is the
//! vehicle's weight class's, for amplitudes of 5 × and more).

use core::f64::consts::TAU;
use core::fmt;

use nalgebra::{Const, DimMin, SVector};

use super::iso4138::STANDARD_GRAVITY;
use super::report::{Metric, Report};
use super::roles::Handling;
use super::trim::{trim, TrimError, TrimSpec, TrimTarget};
use crate::sim::{run, MemoryRecorder, Method, RunEnd, RunSpec, Stops};

/// The steer frequency, Hz.
pub const FREQUENCY_HZ: f64 = 0.7;
/// The dwell at the second peak, s.
pub const DWELL_S: f64 = 0.5;
/// Yaw-rate ratio limits 1.0 s and 1.75 s after completion of steer.
pub const YAW_RATE_RATIO_LIMITS: (f64, f64) = (0.35, 0.20);
/// Lateral-displacement limits 1.07 s after the beginning of steer, m: vehicles of a
/// gross vehicle weight rating up to 3500 kg, and above.
pub const LATERAL_DISPLACEMENT_LIMITS_M: (f64, f64) = (1.83, 1.52);
/// Amplitude multiples the displacement criterion applies from.
pub const DISPLACEMENT_FROM_MULTIPLE: f64 = 5.0;
/// Straight running before the beginning of steer, s.
const START_S: f64 = 0.5;
/// Simulated time after completion of steer, s.
const AFTER_S: f64 = 2.0;
/// Amplitudes at most.
pub const MAX_AMPLITUDES: usize = 50;

/// The test's conditions.
#[derive(Clone, Debug, PartialEq)]
pub struct SineDwellSpec {
    /// Speed, m/s (80 km/h in the standards).
    pub speed: f64,
    /// Amplitudes as multiples of the 0.3 g steer (1.5 to 6.5 in steps of 0.5 in the
    /// standards); positive: the first half-wave steers left.
    pub multiples: Vec<f64>,
    /// The vehicle's gross vehicle weight rating, kg (chooses the displacement limit).
    pub gvwr_kg: f64,
    /// RK4 step and sample interval, s.
    pub dt: f64,
}

/// One amplitude's run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SineDwellRun {
    /// The amplitude's multiple of the 0.3 g steer.
    pub multiple: f64,
    /// The steer amplitude, steer input unit.
    pub amplitude: f64,
    /// The peak yaw rate after the steer reversal (the second peak), rad/s.
    pub peak_yaw_rate: f64,
    /// Yaw rate 1.0 s after completion of steer over the peak.
    pub yaw_rate_ratio_1_00: f64,
    /// Yaw rate 1.75 s after completion of steer over the peak.
    pub yaw_rate_ratio_1_75: f64,
    /// Lateral displacement of the CG 1.07 s after the beginning of steer, m.
    pub lateral_displacement: f64,
    /// Whether the run reached its end (a run that diverged has `NaN` metrics).
    pub completed: bool,
}

/// The test's result.
#[derive(Clone, Debug, PartialEq)]
pub struct SineDwell {
    /// The steer input that trims to 0.3 g at the speed.
    pub reference_steer: f64,
    /// The lateral-displacement limit of the vehicle's weight class, m.
    pub displacement_limit: f64,
    /// One run per amplitude.
    pub runs: Vec<SineDwellRun>,
}

/// Why the test gave no result.
#[derive(Clone, Debug, PartialEq)]
pub enum SineDwellError {
    /// A field of the spec is out of its range.
    BadSpec {
        field: &'static str,
        value: f64,
        allowed: String,
    },
    /// No trim at straight running or at 0.3 g.
    Trim(TrimError),
}

impl fmt::Display for SineDwellError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadSpec {
                field,
                value,
                allowed,
            } => write!(f, "sine with dwell: {field} = {value} is not {allowed}"),
            Self::Trim(error) => write!(f, "sine with dwell: {error}"),
        }
    }
}

impl std::error::Error for SineDwellError {}

/// The steer of amplitude 1 at `t` after the beginning of steer.
pub fn sine_with_dwell(t: f64) -> f64 {
    let quarter = 0.25 / FREQUENCY_HZ;
    if t < 0.0 {
        0.0
    } else if t < 3.0 * quarter {
        (TAU * FREQUENCY_HZ * t).sin()
    } else if t < 3.0 * quarter + DWELL_S {
        -1.0
    } else if t < 4.0 * quarter + DWELL_S {
        (TAU * FREQUENCY_HZ * (t - DWELL_S)).sin()
    } else {
        0.0
    }
}

/// Time from the beginning to the completion of steer, s.
pub fn steer_duration() -> f64 {
    1.0 / FREQUENCY_HZ + DWELL_S
}

impl SineDwell {
    /// Whether every completed run meets both yaw-rate ratio limits, every run
    /// completed, and every run of 5 × and more meets the displacement limit.
    pub fn passes(&self) -> bool {
        self.runs.iter().all(|r| {
            r.completed
                && r.yaw_rate_ratio_1_00 <= YAW_RATE_RATIO_LIMITS.0
                && r.yaw_rate_ratio_1_75 <= YAW_RATE_RATIO_LIMITS.1
                && (r.multiple.abs() < DISPLACEMENT_FROM_MULTIPLE
                    || r.lateral_displacement.abs() >= self.displacement_limit)
        })
    }
}

/// Runs the sine with dwell on `model`.
pub fn sine_dwell<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    spec: &SineDwellSpec,
) -> Result<SineDwell, SineDwellError>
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
        trim(model, &target, guess, SVector::zeros()).map_err(SineDwellError::Trim)
    };
    let straight = at(0.0, model.straight_running(spec.speed))?;
    let reference = at(0.3 * STANDARD_GRAVITY, straight.state)?;
    let reference_steer = reference.steer - straight.steer;
    let runs = spec
        .multiples
        .iter()
        .map(|&multiple| one_run(model, spec, &straight, multiple, multiple * reference_steer))
        .collect();
    Ok(SineDwell {
        reference_steer,
        displacement_limit: if spec.gvwr_kg <= 3500.0 {
            LATERAL_DISPLACEMENT_LIMITS_M.0
        } else {
            LATERAL_DISPLACEMENT_LIMITS_M.1
        },
        runs,
    })
}

fn one_run<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    spec: &SineDwellSpec,
    straight: &super::Trim<NX, NU>,
    multiple: f64,
    amplitude: f64,
) -> SineDwellRun
where
    M: Handling<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let roles = M::ROLES;
    let u0 = straight.input;
    let mut inputs = move |t: f64, _: &SVector<f64, NX>| {
        let mut u = u0;
        u[roles.steer.input] += amplitude * sine_with_dwell(t - START_S);
        u
    };
    let run_spec = RunSpec {
        method: Method::Rk4 { dt: spec.dt },
        duration_s: START_S + steer_duration() + AFTER_S,
        sample_s: spec.dt,
    };
    let steps = (run_spec.duration_s / spec.dt).ceil() as usize + 1;
    let mut recorder = MemoryRecorder::with_capacity(steps);
    let failed = SineDwellRun {
        multiple,
        amplitude,
        peak_yaw_rate: f64::NAN,
        yaw_rate_ratio_1_00: f64::NAN,
        yaw_rate_ratio_1_75: f64::NAN,
        lateral_displacement: f64::NAN,
        completed: false,
    };
    let Ok(report) = run(
        model,
        &mut inputs,
        straight.state,
        &run_spec,
        Stops::default(),
        &mut recorder,
    ) else {
        return failed;
    };
    if !matches!(report.end, RunEnd::Completed { .. }) {
        return failed;
    }
    let samples = recorder.samples();
    let time = |s: &crate::sim::Recorded<NX, NU, NY>| s.time_s - START_S;
    let yaw = |s: &crate::sim::Recorded<NX, NU, NY>| roles.yaw_rate.sampled(&s.state, &s.outputs);
    // The second peak: the largest yaw rate against the first half-wave's direction
    // after the steer reverses (half a period after the beginning of steer).
    let sign = amplitude.signum();
    let peak_yaw_rate = samples
        .iter()
        .filter(|s| time(s) >= 0.5 / FREQUENCY_HZ)
        .map(yaw)
        .fold(
            0.0_f64,
            |peak, r| if -sign * r > -sign * peak { r } else { peak },
        );
    let at_time = |t_after_bos: f64, value: &dyn Fn(&crate::sim::Recorded<NX, NU, NY>) -> f64| {
        interpolate(&samples, t_after_bos, &time, value)
    };
    let completion = steer_duration();
    let ratio = |after: f64| at_time(completion + after, &yaw) / peak_yaw_rate;
    // Lateral displacement from the beginning of steer, by the trapezoidal rule.
    let lateral_velocity = |s: &crate::sim::Recorded<NX, NU, NY>, heading: f64| {
        let beta = roles
            .sideslip
            .map_or(f64::NAN, |b| b.sampled(&s.state, &s.outputs));
        s.state[roles.speed] * (heading.sin() + beta.tan() * heading.cos())
    };
    let mut heading = 0.0;
    let mut displacement = 0.0;
    let mut lateral_displacement = f64::NAN;
    let target = 1.07;
    for pair in samples.windows(2) {
        let (t0, t1) = (time(&pair[0]), time(&pair[1]));
        if t1 <= 0.0 {
            continue;
        }
        let h1 = heading + 0.5 * (yaw(&pair[0]) + yaw(&pair[1])) * (t1 - t0);
        let d1 = displacement
            + 0.5
                * (lateral_velocity(&pair[0], heading) + lateral_velocity(&pair[1], h1))
                * (t1 - t0);
        if t0 < target && t1 >= target {
            lateral_displacement = displacement + (d1 - displacement) * (target - t0) / (t1 - t0);
            break;
        }
        (heading, displacement) = (h1, d1);
    }
    SineDwellRun {
        multiple,
        amplitude,
        peak_yaw_rate,
        yaw_rate_ratio_1_00: ratio(1.0),
        yaw_rate_ratio_1_75: ratio(1.75),
        lateral_displacement,
        completed: true,
    }
}

/// `value` at time `t` (by `time`) between the samples around it.
fn interpolate<S>(
    samples: &[S],
    t: f64,
    time: &dyn Fn(&S) -> f64,
    value: &dyn Fn(&S) -> f64,
) -> f64 {
    samples
        .windows(2)
        .find(|w| time(&w[0]) <= t && t <= time(&w[1]))
        .map_or(f64::NAN, |w| {
            let (t0, t1) = (time(&w[0]), time(&w[1]));
            let (v0, v1) = (value(&w[0]), value(&w[1]));
            v0 + (v1 - v0) * (t - t0) / (t1 - t0)
        })
}

fn check(spec: &SineDwellSpec) -> Result<(), SineDwellError> {
    let bad = |field, value, allowed: &str| SineDwellError::BadSpec {
        field,
        value,
        allowed: allowed.to_owned(),
    };
    for (field, value) in [
        ("speed", spec.speed),
        ("dt", spec.dt),
        ("GVWR", spec.gvwr_kg),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(bad(field, value, "finite and positive"));
        }
    }
    if spec.dt > 0.01 {
        return Err(bad("dt", spec.dt, "at most 0.01 s"));
    }
    if spec.multiples.is_empty() || spec.multiples.len() > MAX_AMPLITUDES {
        return Err(bad(
            "the number of amplitudes",
            spec.multiples.len() as f64,
            &format!("1 to {MAX_AMPLITUDES}"),
        ));
    }
    if let Some(&m) = spec
        .multiples
        .iter()
        .find(|m| !(m.is_finite() && **m != 0.0))
    {
        return Err(bad("an amplitude multiple", m, "finite and non-zero"));
    }
    Ok(())
}

impl SineDwell {
    /// The report: the worst ratios and the smallest displacement against their
    /// limits, a row per amplitude, and the plot of the ratios and the displacement
    /// against the amplitude multiple.
    pub fn report(&self, model_name: &str, spec: &SineDwellSpec) -> Report {
        let metric = |name, unit, value: f64, note: String| Metric {
            name,
            unit,
            value,
            note,
        };
        let worst = |value: fn(&SineDwellRun) -> f64| {
            self.runs
                .iter()
                .map(value)
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let smallest_displacement = self
            .runs
            .iter()
            .filter(|r| r.multiple.abs() >= DISPLACEMENT_FROM_MULTIPLE)
            .map(|r| r.lateral_displacement.abs())
            .fold(f64::INFINITY, f64::min);
        let completed = self.runs.iter().filter(|r| r.completed).count();
        let metrics = vec![
            metric("speed", "m/s", spec.speed, "from straight running".to_owned()),
            metric(
                "reference_steer",
                "rad",
                self.reference_steer,
                "steer input of the 0.3 g trim (slowly increasing steer)".to_owned(),
            ),
            metric(
                "reference_steer_deg",
                "deg",
                self.reference_steer.to_degrees(),
                "the same in degrees".to_owned(),
            ),
            metric(
                "worst_yaw_rate_ratio_1_00",
                "1",
                worst(|r| r.yaw_rate_ratio_1_00),
                format!("1.0 s after completion of steer; limit {}", YAW_RATE_RATIO_LIMITS.0),
            ),
            metric(
                "worst_yaw_rate_ratio_1_75",
                "1",
                worst(|r| r.yaw_rate_ratio_1_75),
                format!("1.75 s after completion of steer; limit {}", YAW_RATE_RATIO_LIMITS.1),
            ),
            metric(
                "smallest_lateral_displacement",
                "m",
                smallest_displacement,
                format!(
                    "1.07 s after beginning of steer, amplitudes >= {DISPLACEMENT_FROM_MULTIPLE} x; limit {} m (GVWR {} kg)",
                    self.displacement_limit, spec.gvwr_kg
                ),
            ),
            metric(
                "runs_completed",
                "",
                completed as f64,
                format!("of {} (a diverged run fails)", self.runs.len()),
            ),
            metric(
                "passes",
                "",
                f64::from(u8::from(self.passes())),
                "1 if every criterion is met".to_owned(),
            ),
        ];
        Report {
            title: format!(
                "{model_name}: sine with dwell, {:.1} km/h, {} Hz, {} ms dwell",
                spec.speed * 3.6,
                FREQUENCY_HZ,
                DWELL_S * 1000.0
            ),
            metrics,
            columns: [
                "multiple[1]",
                "amplitude[rad]",
                "peak_yaw_rate[rad/s]",
                "yaw_rate_ratio_1_00[1]",
                "yaw_rate_ratio_1_75[1]",
                "lateral_displacement[m]",
                "completed[1]",
            ]
            .map(str::to_owned)
            .to_vec(),
            rows: self
                .runs
                .iter()
                .map(|r| {
                    vec![
                        r.multiple,
                        r.amplitude,
                        r.peak_yaw_rate,
                        r.yaw_rate_ratio_1_00,
                        r.yaw_rate_ratio_1_75,
                        r.lateral_displacement,
                        f64::from(u8::from(r.completed)),
                    ]
                })
                .collect(),
            plot_x: (0, "amplitude / steer at 0.3 g".to_owned()),
            plot_y: vec![
                (3, "yaw-rate ratio at COS + 1.0 s".to_owned()),
                (4, "yaw-rate ratio at COS + 1.75 s".to_owned()),
                (5, "lateral displacement at BOS + 1.07 s [m]".to_owned()),
            ],
        }
    }
}
