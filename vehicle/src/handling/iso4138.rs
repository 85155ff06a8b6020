//! ISO 4138 steady-state circular driving, constant-speed method, two ways: from trim,
//! the steady turn at one speed point by point in lateral acceleration (each trim
//! starting from the one before), up to the lateral acceleration where trim stops
//! converging (the limit, found by bisection); and the varied-steer method, a slow
//! steer ramp at a stated rate with the speed held, up to the peak lateral
//! acceleration. Gradients are least-squares slopes over the linear
//! range 0.1–0.4 g (g = 9.80665 m/s²): the steer angle gradient, the understeer
//! gradient `K = dδ/da_y − L/V²` (road-wheel angle), the sideslip and roll gradients.

use core::fmt;

use super::report::{Metric, Report};
use super::roles::Handling;
use super::roles::Signal;
use super::trim::{trim, Trim, TrimError, TrimSpec, TrimTarget};
use crate::sim::{run, MemoryRecorder, Method, Recorded, RunEnd, RunSpec, Stops};
use nalgebra::{Const, DimMin};

/// Standard gravity, m/s².
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// The linear range the gradients are fitted over, in g.
pub const LINEAR_RANGE_G: (f64, f64) = (0.1, 0.4);
/// Steps of the curve at most (the step is chosen so that this bounds the work).
pub const MAX_POINTS: usize = 400;
/// Bisections of the limit.
const LIMIT_BISECTIONS: usize = 10;

/// The test's conditions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircleSpec {
    /// Speed, m/s.
    pub speed: f64,
    /// Lateral-acceleration step between points, m/s².
    pub step: f64,
    /// Highest lateral acceleration tried, m/s².
    pub max_lateral_accel: f64,
}

/// One point of the curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CirclePoint {
    /// Lateral acceleration, m/s².
    pub lateral_accel: f64,
    /// Steer input (handwheel or road wheel, as the model's steer role), rad.
    pub steer: f64,
    /// Road-wheel angle, rad.
    pub road_wheel_angle: f64,
    /// Sideslip at the CG, rad (`NaN` if the model has none).
    pub sideslip: f64,
    /// Roll angle, rad (`NaN` if the model has none).
    pub roll: f64,
    /// Total drive that holds the speed (N·m, or N for a force).
    pub drive: f64,
}

/// The curve and what was fitted to it.
#[derive(Clone, Debug, PartialEq)]
pub struct Circle {
    /// The points, in increasing lateral acceleration.
    pub points: Vec<CirclePoint>,
    /// `dδ_input/da_y` over the linear range, rad per m/s².
    pub steer_gradient: f64,
    /// `K = dδ/da_y − L/V²` (road-wheel angle), rad per m/s².
    pub understeer_gradient: f64,
    /// `dβ/da_y`, rad per m/s² (`NaN` if the model has no sideslip role).
    pub sideslip_gradient: f64,
    /// `dφ/da_y`, rad per m/s² (`NaN` if the model has no roll role).
    pub roll_gradient: f64,
    /// The highest lateral acceleration trimmed, m/s².
    pub limit_lateral_accel: f64,
    /// Why the curve ends there (trim: the error just above the limit, or that the
    /// highest lateral acceleration tried was reached).
    pub limit_reason: String,
    /// How the curve was obtained.
    pub method: String,
}

/// Why the test gave no result.
#[derive(Clone, Debug, PartialEq)]
pub enum CircleError {
    /// A field of the spec is out of its range.
    BadSpec {
        field: &'static str,
        value: f64,
        allowed: String,
    },
    /// Trim stopped converging below the top of the linear range.
    LinearRangeNotReached { limit: f64, reason: String },
}

impl fmt::Display for CircleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadSpec {
                field,
                value,
                allowed,
            } => write!(f, "ISO 4138: {field} = {value} is not {allowed}"),
            Self::LinearRangeNotReached { limit, reason } => write!(
                f,
                "ISO 4138: the steady turn ends at {limit:.3} m/s², below the linear range's top {} g: {reason}",
                LINEAR_RANGE_G.1
            ),
        }
    }
}

impl std::error::Error for CircleError {}

/// Runs the constant-speed steady-state circle on `model`.
pub fn steady_state_circle<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    spec: &CircleSpec,
) -> Result<Circle, CircleError>
where
    M: Handling<NX, NU, NY>,
{
    check(spec)?;
    let guess = model.straight_running(spec.speed);
    let at = |lateral_accel: f64, from: &Trim<NX, NU>| {
        let target = TrimSpec {
            speed: spec.speed,
            target: TrimTarget::LateralAccel(lateral_accel),
        };
        trim(model, &target, from.state, from.input)
    };
    let mut last = trim(
        model,
        &TrimSpec {
            speed: spec.speed,
            target: TrimTarget::LateralAccel(0.0),
        },
        guess,
        nalgebra::SVector::zeros(),
    )
    .map_err(|error| CircleError::LinearRangeNotReached {
        limit: 0.0,
        reason: error.to_string(),
    })?;
    let mut points = Vec::new();
    let mut limit_reason = format!(
        "the highest lateral acceleration tried ({} m/s²) was reached",
        spec.max_lateral_accel
    );
    let mut failure: Option<(f64, TrimError)> = None;
    for k in 1..=MAX_POINTS {
        let a = (k as f64 * spec.step).min(spec.max_lateral_accel);
        match at(a, &last) {
            Ok(found) => {
                points.push(point(model, a, &found));
                last = found;
            }
            Err(error) => {
                failure = Some((a, error));
                break;
            }
        }
        if a >= spec.max_lateral_accel {
            break;
        }
    }
    if let Some((mut high, mut error)) = failure {
        let mut low = points.last().map_or(0.0, |p| p.lateral_accel);
        for _ in 0..LIMIT_BISECTIONS {
            let mid = 0.5 * (low + high);
            match at(mid, &last) {
                Ok(found) => {
                    points.push(point(model, mid, &found));
                    last = found;
                    low = mid;
                }
                Err(e) => {
                    error = e;
                    high = mid;
                }
            }
        }
        limit_reason = format!("above it: {error}");
    }
    let limit = points.last().map_or(0.0, |p| p.lateral_accel);
    fitted(
        points,
        limit,
        limit_reason,
        model.wheelbase(),
        spec.speed,
        "from trim, point by point".to_owned(),
    )
}

/// The gradients fitted over the linear range of `points` (those up to the limit).
fn fitted(
    points: Vec<CirclePoint>,
    limit: f64,
    limit_reason: String,
    wheelbase: f64,
    speed: f64,
    method: String,
) -> Result<Circle, CircleError> {
    let (low, high) = (
        LINEAR_RANGE_G.0 * STANDARD_GRAVITY,
        LINEAR_RANGE_G.1 * STANDARD_GRAVITY,
    );
    if limit < high * (1.0 - 1e-9) {
        return Err(CircleError::LinearRangeNotReached {
            limit,
            reason: limit_reason,
        });
    }
    let linear: Vec<&CirclePoint> = points
        .iter()
        .filter(|p| p.lateral_accel >= low * (1.0 - 1e-9) && p.lateral_accel <= high * (1.0 + 1e-9))
        .collect();
    let slope =
        |value: fn(&CirclePoint) -> f64| slope(linear.iter().map(|p| (p.lateral_accel, value(p))));
    let road_wheel_gradient = slope(|p| p.road_wheel_angle);
    Ok(Circle {
        steer_gradient: slope(|p| p.steer),
        understeer_gradient: road_wheel_gradient - wheelbase / (speed * speed),
        sideslip_gradient: slope(|p| p.sideslip),
        roll_gradient: slope(|p| p.roll),
        limit_lateral_accel: limit,
        limit_reason,
        method,
        points,
    })
}

/// The conditions of the ramp-steer (constant speed, varied steer) method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RampSteerSpec {
    /// Speed, m/s.
    pub speed: f64,
    /// Steer rate, steer input unit per second (slow: the turn stays quasi-steady).
    pub steer_rate: f64,
    /// The steer the ramp ends at, steer input unit.
    pub max_steer: f64,
    /// RK4 step and sample interval, s.
    pub dt: f64,
}

/// The speed hold's rate, 1/s: the drive is `T₀ + k (V − v_x) / (∂v̇_x/∂T)`.
pub const SPEED_HOLD_RATE: f64 = 5.0;
/// Straight running before the ramp, s.
const RAMP_START_S: f64 = 0.5;
/// Steps of the ramp run at most.
const MAX_RAMP_STEPS: f64 = 1e6;

/// The ISO 4138 constant-speed, varied-steer method: from straight running the steer
/// ramps at `spec.steer_rate` to `spec.max_steer`, the speed held by a proportional
/// drive (rate [`SPEED_HOLD_RATE`], on the sensitivity of `v̇_x` to the drive at
/// straight running); the curve is the run's samples up to the peak lateral
/// acceleration (the limit), fitted like [`steady_state_circle`]. A model without a
/// drive coasts (its speed falls). A run that diverges (spins) ends the curve.
pub fn ramp_steer_circle<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    spec: &RampSteerSpec,
) -> Result<Circle, CircleError>
where
    M: Handling<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    for (field, value) in [
        ("speed", spec.speed),
        ("steer rate", spec.steer_rate),
        ("max steer", spec.max_steer),
        ("dt", spec.dt),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(CircleError::BadSpec {
                field,
                value,
                allowed: "finite and positive".to_owned(),
            });
        }
    }
    let duration = RAMP_START_S + spec.max_steer / spec.steer_rate;
    if duration / spec.dt > MAX_RAMP_STEPS {
        return Err(CircleError::BadSpec {
            field: "steer rate",
            value: spec.steer_rate,
            allowed: format!("fast enough for {MAX_RAMP_STEPS} steps of dt at most"),
        });
    }
    let straight = trim(
        model,
        &TrimSpec {
            speed: spec.speed,
            target: TrimTarget::LateralAccel(0.0),
        },
        model.straight_running(spec.speed),
        nalgebra::SVector::zeros(),
    )
    .map_err(|error| CircleError::LinearRangeNotReached {
        limit: 0.0,
        reason: error.to_string(),
    })?;
    let roles = M::ROLES;
    let b = model.jacobian_u(0.0, &straight.state, &straight.input);
    let sensitivity: f64 = roles
        .drive
        .iter()
        .map(|&(input, share)| share * b[(roles.speed, input)])
        .sum();
    let gain = if sensitivity != 0.0 {
        SPEED_HOLD_RATE / sensitivity
    } else {
        0.0
    };
    let (u0, steer, rate, speed) = (
        straight.input,
        roles.steer.input,
        spec.steer_rate,
        spec.speed,
    );
    let total0 = straight.drive_torque;
    let mut inputs = move |t: f64, x: &nalgebra::SVector<f64, NX>| {
        let mut u = u0;
        u[steer] += rate * (t - RAMP_START_S).max(0.0);
        let total = total0 + gain * (speed - x[roles.speed]);
        for &(input, share) in roles.drive {
            u[input] = share * total;
        }
        u
    };
    let run_spec = RunSpec {
        method: Method::Rk4 { dt: spec.dt },
        duration_s: duration,
        sample_s: spec.dt,
    };
    let mut recorder = MemoryRecorder::with_capacity(2000);
    let report = run(
        model,
        &mut inputs,
        straight.state,
        &run_spec,
        Stops::default(),
        &mut recorder,
    )
    .map_err(|error| CircleError::BadSpec {
        field: "dt",
        value: spec.dt,
        allowed: error.to_string(),
    })?;
    let ratio = model.steer_ratio();
    let read = |signal: Option<Signal>, s: &Recorded<NX, NU, NY>| {
        signal.map_or(f64::NAN, |signal| signal.sampled(&s.state, &s.outputs))
    };
    let all: Vec<CirclePoint> = recorder
        .samples()
        .iter()
        .filter(|s| s.time_s >= RAMP_START_S)
        .map(|s| CirclePoint {
            lateral_accel: roles.lateral_accel.sampled(&s.state, &s.outputs),
            steer: s.inputs[steer],
            road_wheel_angle: s.inputs[steer] / ratio,
            sideslip: read(roles.sideslip, s),
            roll: read(roles.roll, s),
            drive: roles.drive.iter().map(|&(input, _)| s.inputs[input]).sum(),
        })
        .collect();
    let peak = all
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.lateral_accel.total_cmp(&b.1.lateral_accel))
        .map_or(0, |(k, _)| k);
    let recorded = all.len();
    let points: Vec<CirclePoint> = all.into_iter().take(peak + 1).collect();
    let limit = points.last().map_or(0.0, |p| p.lateral_accel);
    let limit_reason = match report.end {
        RunEnd::Completed { .. } if peak + 1 < recorded => {
            "the peak of the ramp: more steer gave less lateral acceleration".to_owned()
        }
        RunEnd::Completed { .. } => format!("the ramp's end at {} (steer input)", spec.max_steer),
        RunEnd::Diverged(error) => format!(
            "the run diverged: {}",
            crate::sim::describe_stop::<M, NX, NU, NY>(&error)
        ),
        other => format!("the run stopped: {other:?}"),
    };
    fitted(
        points,
        limit,
        limit_reason,
        model.wheelbase(),
        spec.speed,
        format!(
            "ramp steer at {:.3} deg/s of steer input, speed held",
            spec.steer_rate.to_degrees()
        ),
    )
}

fn check(spec: &CircleSpec) -> Result<(), CircleError> {
    let positive = |field: &'static str, value: f64| {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(CircleError::BadSpec {
                field,
                value,
                allowed: "finite and positive".to_owned(),
            })
        }
    };
    positive("speed", spec.speed)?;
    positive("step", spec.step)?;
    positive("max lateral acceleration", spec.max_lateral_accel)?;
    let fewest = spec.max_lateral_accel / MAX_POINTS as f64;
    if spec.step < fewest {
        return Err(CircleError::BadSpec {
            field: "step",
            value: spec.step,
            allowed: format!("at least {fewest} m/s² ({MAX_POINTS} points at most)"),
        });
    }
    if spec.step > 0.05 * STANDARD_GRAVITY {
        return Err(CircleError::BadSpec {
            field: "step",
            value: spec.step,
            allowed: format!(
                "at most 0.05 g = {} m/s² (at least seven points in the linear range)",
                0.05 * STANDARD_GRAVITY
            ),
        });
    }
    Ok(())
}

fn point<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    lateral_accel: f64,
    found: &Trim<NX, NU>,
) -> CirclePoint
where
    M: Handling<NX, NU, NY>,
{
    let read = |signal: Option<super::Signal>| signal.map_or(f64::NAN, |s| found.read(model, s));
    CirclePoint {
        lateral_accel,
        steer: found.steer,
        road_wheel_angle: found.road_wheel_angle,
        sideslip: read(M::ROLES.sideslip),
        roll: read(M::ROLES.roll),
        drive: found.drive_torque,
    }
}

/// The least-squares slope of `points` (`NaN` for fewer than two or a non-finite value).
fn slope(points: impl Iterator<Item = (f64, f64)> + Clone) -> f64 {
    let n = points.clone().count() as f64;
    if n < 2.0 {
        return f64::NAN;
    }
    let (sx, sy) = points
        .clone()
        .fold((0.0, 0.0), |(sx, sy), (x, y)| (sx + x, sy + y));
    let (mx, my) = (sx / n, sy / n);
    let (sxy, sxx) = points.fold((0.0, 0.0), |(sxy, sxx), (x, y)| {
        (sxy + (x - mx) * (y - my), sxx + (x - mx) * (x - mx))
    });
    sxy / sxx
}

impl Circle {
    /// The report: metrics (SI, and the gradients also per g in degrees), the curve,
    /// and the plot of steer, sideslip and roll against lateral acceleration in g.
    pub fn report(&self, model_name: &str, speed: f64) -> Report {
        let per_g = STANDARD_GRAVITY.to_degrees();
        let metric = |name, unit, value: f64, note: &str| Metric {
            name,
            unit,
            value,
            note: note.to_owned(),
        };
        let fit = format!(
            "least-squares slope over {}–{} g",
            LINEAR_RANGE_G.0, LINEAR_RANGE_G.1
        );
        let metrics = vec![
            metric("speed", "m/s", speed, "held"),
            metric(
                "understeer_gradient",
                "rad/(m/s^2)",
                self.understeer_gradient,
                &format!("K = dδ/da_y − L/V², road-wheel angle; {fit}"),
            ),
            metric(
                "understeer_gradient_deg_per_g",
                "deg/g",
                self.understeer_gradient * per_g,
                "the same in degrees per g",
            ),
            metric(
                "steer_gradient",
                "rad/(m/s^2)",
                self.steer_gradient,
                &format!("steer input per lateral acceleration; {fit}"),
            ),
            metric(
                "sideslip_gradient",
                "rad/(m/s^2)",
                self.sideslip_gradient,
                &fit,
            ),
            metric("roll_gradient", "rad/(m/s^2)", self.roll_gradient, &fit),
            metric(
                "roll_gradient_deg_per_g",
                "deg/g",
                self.roll_gradient * per_g,
                "the same in degrees per g",
            ),
            metric(
                "limit_lateral_accel",
                "m/s^2",
                self.limit_lateral_accel,
                &format!(
                    "highest lateral acceleration of the curve; {}",
                    self.limit_reason
                ),
            ),
            metric(
                "limit_lateral_accel_g",
                "g",
                self.limit_lateral_accel / STANDARD_GRAVITY,
                "the same in g",
            ),
        ];
        let rows = self
            .points
            .iter()
            .map(|p| {
                vec![
                    p.lateral_accel,
                    p.lateral_accel / STANDARD_GRAVITY,
                    p.steer,
                    p.steer.to_degrees(),
                    p.road_wheel_angle,
                    p.sideslip,
                    p.sideslip.to_degrees(),
                    p.roll,
                    p.roll.to_degrees(),
                    p.drive,
                ]
            })
            .collect();
        let columns = [
            "lateral_accel[m/s^2]",
            "lateral_accel[g]",
            "steer[rad]",
            "steer[deg]",
            "road_wheel_angle[rad]",
            "sideslip[rad]",
            "sideslip[deg]",
            "roll[rad]",
            "roll[deg]",
            "drive",
        ]
        .map(str::to_owned)
        .to_vec();
        Report {
            title: format!(
                "{model_name}: ISO 4138 steady-state circle, {:.1} km/h, {}",
                speed * 3.6,
                self.method
            ),
            metrics,
            columns,
            rows,
            plot_x: (1, "lateral acceleration [g]".to_owned()),
            plot_y: [
                (3, "steer [deg]", true),
                (6, "sideslip [deg]", self.sideslip_gradient.is_finite()),
                (8, "roll [deg]", self.roll_gradient.is_finite()),
            ]
            .into_iter()
            .filter(|panel| panel.2)
            .map(|(column, label, _)| (column, label.to_owned()))
            .collect(),
        }
    }
}
