//! The NHTSA fishhook (and, without its counter-steer, the J-turn) for any model with
//! roles, with the static stability factor:
//! from straight running, the steer ramps at a stated rate (720 °/s of handwheel in
//! the standard) to `A` = a multiple (6.5) of the steer of the 0.3 g trim, dwells
//! there until the roll rate changes sign (found by a first run holding `A`; a fixed
//! 250 ms for a model without a roll role), counter-steers to `−A` at the same rate
//! and holds it for 3 s, the drive held at straight running's. Reported: the load
//! transfer ratio `(F_R − F_L)/(F_R + F_L)` per axle, the peak roll angle, the first
//! wheel lift (a wheel load below 1 % of its static value) and two-wheel lift (both
//! wheels of one side lifted at once), beside the static stability factor `t/(2h)`.
//! Lift heights (the 50.8 mm criterion) are not measured: a model whose tire is a
//! vertical spring that stays in contact does not model a lifted wheel, and the report
//! says when a run leaves that validity.

use core::fmt;

use nalgebra::{Const, DimMin, SVector};

use super::iso4138::STANDARD_GRAVITY;
use super::report::{Metric, Report};
use super::roles::Handling;
use super::trim::{trim, Trim, TrimError, TrimSpec, TrimTarget};
use crate::sim::{run, MemoryRecorder, Method, Recorded, RunEnd, RunSpec, Stops};

/// A wheel counts as lifted below this fraction of its static load.
pub const LIFT_FRACTION: f64 = 0.01;
/// The dwell of a model without a roll role (Fishhook 1a), s.
pub const FIXED_DWELL_S: f64 = 0.25;
/// The hold of the counter-steer, s.
pub const HOLD_S: f64 = 3.0;
/// Straight running before the beginning of steer, s.
const START_S: f64 = 0.5;
/// The longest dwell searched for, s.
const MAX_DWELL_S: f64 = 2.0;

/// The test's conditions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FishhookSpec {
    /// Speed, m/s.
    pub speed: f64,
    /// The amplitude as a multiple of the 0.3 g trim's steer (positive: first steer left).
    pub multiple: f64,
    /// Steer rate, steer input unit per second.
    pub steer_rate: f64,
    /// RK4 step and sample interval, s.
    pub dt: f64,
    /// The fishhook's counter-steer after the dwell; without it, a J-turn (the first
    /// steer held for 3 s).
    pub counter_steer: bool,
}

/// The test's result.
#[derive(Clone, Debug, PartialEq)]
pub struct Fishhook {
    /// The static stability factor `t/(2h)` (`NaN` for a model without track and CG
    /// height).
    pub static_stability_factor: f64,
    /// The steer amplitude, steer input unit.
    pub amplitude: f64,
    /// The dwell at the first steer (the J-turn: its hold), s.
    pub dwell: f64,
    /// Whether the run reached its end; if not, why not.
    pub end: Result<(), String>,
    /// The largest |load transfer ratio| of each axle.
    pub peak_load_transfer: Vec<f64>,
    /// The largest |roll angle|, rad (`NaN` without a roll role).
    pub peak_roll: f64,
    /// Time of the first wheel lift after the beginning of steer, s.
    pub first_wheel_lift: Option<f64>,
    /// Time of the first two-wheel lift (one side) after the beginning of steer, s.
    pub two_wheel_lift: Option<f64>,
    /// Time history: time from the beginning of steer, steer, roll, LTR per axle.
    pub samples: Vec<Vec<f64>>,
}

/// Why the test gave no result.
#[derive(Clone, Debug, PartialEq)]
pub enum FishhookError {
    /// A field of the spec is not finite and positive (or too large).
    BadSpec { field: &'static str, value: f64 },
    /// No trim at straight running or at 0.3 g.
    Trim(TrimError),
}

impl fmt::Display for FishhookError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadSpec { field, value } => {
                write!(
                    f,
                    "fishhook: {field} = {value} is not allowed (finite and positive)"
                )
            }
            Self::Trim(error) => write!(f, "fishhook: {error}"),
        }
    }
}

impl std::error::Error for FishhookError {}

/// The static stability factor `t/(2h)` of `model`, if it gives its track and CG height.
pub fn static_stability_factor<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
) -> Option<f64>
where
    M: Handling<NX, NU, NY>,
{
    model
        .track_and_cg_height()
        .map(|(track, height)| track / (2.0 * height))
}

/// The fishhook steer of amplitude `a` at `t` after the beginning of steer.
fn steer_at(t: f64, a: f64, rate: f64, dwell: f64) -> f64 {
    let ramp = a.abs() / rate;
    let sign = a.signum();
    if t < 0.0 {
        0.0
    } else if t < ramp {
        sign * rate * t
    } else if t < ramp + dwell {
        a
    } else {
        (a - sign * rate * (t - ramp - dwell))
            .max(-a.abs())
            .min(a.abs())
    }
}

/// Runs the fishhook on `model`.
pub fn fishhook<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    spec: &FishhookSpec,
) -> Result<Fishhook, FishhookError>
where
    M: Handling<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    for (field, value) in [
        ("speed", spec.speed),
        ("multiple", spec.multiple.abs()),
        ("steer rate", spec.steer_rate),
        ("dt", spec.dt),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(FishhookError::BadSpec { field, value });
        }
    }
    if spec.dt > 0.01 {
        return Err(FishhookError::BadSpec {
            field: "dt (at most 0.01 s)",
            value: spec.dt,
        });
    }
    let at = |lateral_accel: f64, guess: SVector<f64, NX>| {
        let target = TrimSpec {
            speed: spec.speed,
            target: TrimTarget::LateralAccel(lateral_accel),
        };
        trim(model, &target, guess, SVector::zeros()).map_err(FishhookError::Trim)
    };
    let straight = at(0.0, model.straight_running(spec.speed))?;
    let reference = at(0.3 * STANDARD_GRAVITY, straight.state)?;
    let amplitude = spec.multiple * (reference.steer - straight.steer);
    let ramp = amplitude.abs() / spec.steer_rate;
    let roles = M::ROLES;
    // The dwell: from reaching A to the roll rate's sign change (the roll's first
    // extremum) while A is held.
    let dwell = match roles.roll {
        _ if !spec.counter_steer => HOLD_S,
        Some(roll) => {
            let held = simulate(model, spec, &straight, MAX_DWELL_S + ramp, |t| {
                steer_at(t, amplitude, spec.steer_rate, f64::INFINITY)
            });
            let rolls: Vec<(f64, f64)> = held
                .0
                .iter()
                .map(|s| (s.time_s - START_S, roll.sampled(&s.state, &s.outputs)))
                .filter(|(t, _)| *t >= ramp)
                .collect();
            first_extremum(&rolls).map_or(FIXED_DWELL_S, |t| (t - ramp).clamp(0.0, MAX_DWELL_S))
        }
        None => FIXED_DWELL_S,
    };
    let (duration, held) = if spec.counter_steer {
        (ramp + dwell + 2.0 * ramp + HOLD_S, dwell)
    } else {
        (ramp + HOLD_S, f64::INFINITY)
    };
    let (samples, end) = simulate(model, spec, &straight, duration, |t| {
        steer_at(t, amplitude, spec.steer_rate, held)
    });
    let static_loads: Vec<f64> = roles
        .wheel_loads
        .iter()
        .map(|w| straight.read(model, *w))
        .collect();
    let mut peak_load_transfer = vec![0.0_f64; roles.axles.len()];
    let mut peak_roll = roles.roll.map_or(f64::NAN, |_| 0.0);
    let (mut first_wheel_lift, mut two_wheel_lift) = (None, None);
    let mut rows = Vec::with_capacity(samples.len());
    for s in &samples {
        let t = s.time_s - START_S;
        let loads: Vec<f64> = roles
            .wheel_loads
            .iter()
            .map(|w| w.sampled(&s.state, &s.outputs))
            .collect();
        let lifted: Vec<bool> = loads
            .iter()
            .zip(&static_loads)
            .map(|(load, stat)| *load < LIFT_FRACTION * stat)
            .collect();
        if t >= 0.0 && first_wheel_lift.is_none() && lifted.iter().any(|&l| l) {
            first_wheel_lift = Some(t);
        }
        let side_lifted = |side: fn(&(usize, usize)) -> usize| {
            !roles.axles.is_empty() && roles.axles.iter().all(|axle| lifted[side(axle)])
        };
        if t >= 0.0 && two_wheel_lift.is_none() && (side_lifted(|a| a.0) || side_lifted(|a| a.1)) {
            two_wheel_lift = Some(t);
        }
        let roll = roles
            .roll
            .map_or(f64::NAN, |r| r.sampled(&s.state, &s.outputs));
        if roll.abs() > peak_roll.abs() {
            peak_roll = roll;
        }
        let mut row = vec![t, s.inputs[roles.steer.input], roll];
        for (k, &(left, right)) in roles.axles.iter().enumerate() {
            let ltr = (loads[right] - loads[left]) / (loads[right] + loads[left]);
            peak_load_transfer[k] = peak_load_transfer[k].max(ltr.abs());
            row.push(ltr);
        }
        rows.push(row);
    }
    Ok(Fishhook {
        static_stability_factor: static_stability_factor(model).unwrap_or(f64::NAN),
        amplitude,
        dwell,
        end,
        peak_load_transfer,
        peak_roll,
        first_wheel_lift,
        two_wheel_lift,
        samples: rows,
    })
}

/// The time of the first extremum of `values` (where the slope changes sign).
fn first_extremum(values: &[(f64, f64)]) -> Option<f64> {
    values
        .windows(3)
        .find(|w| (w[1].1 - w[0].1) * (w[2].1 - w[1].1) < 0.0)
        .map(|w| w[1].0)
}

type Samples<const NX: usize, const NU: usize, const NY: usize> = Vec<Recorded<NX, NU, NY>>;

/// Runs `model` from straight running with the steer `steer(t after BOS)` added.
fn simulate<M, F, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    spec: &FishhookSpec,
    straight: &Trim<NX, NU>,
    after_bos: f64,
    steer: F,
) -> (Samples<NX, NU, NY>, Result<(), String>)
where
    M: Handling<NX, NU, NY>,
    F: Fn(f64) -> f64,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let u0 = straight.input;
    let input = M::ROLES.steer.input;
    let mut inputs = move |t: f64, _: &SVector<f64, NX>| {
        let mut u = u0;
        u[input] += steer(t - START_S);
        u
    };
    let run_spec = RunSpec {
        method: Method::Rk4 { dt: spec.dt },
        duration_s: START_S + after_bos,
        sample_s: spec.dt,
    };
    let steps = (run_spec.duration_s / spec.dt).ceil() as usize + 1;
    let mut recorder = MemoryRecorder::with_capacity(steps);
    let end = match run(
        model,
        &mut inputs,
        straight.state,
        &run_spec,
        Stops::default(),
        &mut recorder,
    ) {
        Err(error) => Err(error.to_string()),
        Ok(report) => match report.end {
            RunEnd::Completed { .. } => Ok(()),
            RunEnd::Diverged(error) => Err(crate::sim::describe_stop::<M, NX, NU, NY>(&error)),
            other => Err(format!("{other:?}")),
        },
    };
    (recorder.samples(), end)
}

impl Fishhook {
    /// The report: SSF, load transfer per axle, peak roll, wheel lift and whether the
    /// run stayed where a model with tires in contact is valid; the time history and
    /// its plot.
    pub fn report(&self, model_name: &str, spec: &FishhookSpec, axle_count: usize) -> Report {
        let metric = |name, unit, value: f64, note: String| Metric {
            name,
            unit,
            value,
            note,
        };
        let lift_time = |t: Option<f64>| t.unwrap_or(f64::NAN);
        let validity = match (&self.end, self.first_wheel_lift) {
            (Err(reason), _) => format!("the run stopped: {reason}"),
            (Ok(()), None) => "no wheel lifted: the run stays where the model is valid".to_owned(),
            (Ok(()), Some(t)) => format!(
                "a wheel lifts at {t:.3} s: from there a model whose tires stay in contact \
                 and whose roll is small-angle is outside its validity (a 6-DOF body with \
                 tire lift-off is the model for it)"
            ),
        };
        let names = ["peak_load_transfer_front", "peak_load_transfer_rear"];
        let mut metrics = vec![
            metric(
                "speed",
                "m/s",
                spec.speed,
                "from straight running".to_owned(),
            ),
            metric(
                "static_stability_factor",
                "1",
                self.static_stability_factor,
                "t / (2 h), the model's track and CG height".to_owned(),
            ),
            metric(
                "amplitude",
                "rad",
                self.amplitude,
                format!("{} x the 0.3 g trim's steer", spec.multiple),
            ),
            metric(
                "dwell",
                "s",
                self.dwell,
                if spec.counter_steer {
                    "at the first steer, until the roll rate changes sign".to_owned()
                } else {
                    "the J-turn's hold of the first steer".to_owned()
                },
            ),
            metric(
                "peak_roll_deg",
                "deg",
                self.peak_roll.to_degrees(),
                "largest |roll|".to_owned(),
            ),
        ];
        for (k, ltr) in self.peak_load_transfer.iter().enumerate().take(names.len()) {
            metrics.push(metric(
                names[k],
                "1",
                *ltr,
                "largest |(F_R - F_L) / (F_R + F_L)| (1: a wheel lifted)".to_owned(),
            ));
        }
        metrics.extend([
            metric(
                "first_wheel_lift",
                "s",
                lift_time(self.first_wheel_lift),
                format!("after beginning of steer; load below {LIFT_FRACTION} x static (none: -)"),
            ),
            metric(
                "two_wheel_lift",
                "s",
                lift_time(self.two_wheel_lift),
                "both wheels of a side lifted (none: -); lift height not measured".to_owned(),
            ),
            metric(
                "valid",
                "",
                f64::from(u8::from(
                    self.end.is_ok() && self.first_wheel_lift.is_none(),
                )),
                validity,
            ),
        ]);
        let mut columns = vec![
            "time[s]".to_owned(),
            "steer[rad]".to_owned(),
            "roll[rad]".to_owned(),
        ];
        let mut plot_y = vec![(1, "steer [rad]".to_owned()), (2, "roll [rad]".to_owned())];
        for k in 0..axle_count {
            columns.push(format!("load_transfer_axle_{}[1]", k + 1));
            plot_y.push((3 + k, format!("load transfer, axle {}", k + 1)));
        }
        Report {
            title: format!(
                "{model_name}: {}, {:.1} km/h, {} x the 0.3 g steer",
                if spec.counter_steer {
                    "fishhook"
                } else {
                    "J-turn"
                },
                spec.speed * 3.6,
                spec.multiple
            ),
            metrics,
            columns,
            rows: self
                .samples
                .iter()
                .filter(|row| row[0] >= 0.0)
                .cloned()
                .collect(),
            plot_x: (0, "time from the beginning of steer [s]".to_owned()),
            plot_y,
        }
    }
}
