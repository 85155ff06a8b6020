//! What a braking run is judged by, from its recorded trajectory and the time the
//! brakes were applied: for straight-line braking the stopping distance and time, the
//! mean deceleration, the yaw rate and the drift from the line the vehicle was on
//! (ISO 21994's and a split-μ test's figures); for braking in a turn the yaw rate,
//! lateral acceleration and speed one second after the brakes, and how far the vehicle
//! has left the circle it was on (ISO 7975's figures).

use super::{Sample, Trajectory};

/// Speed below which the vehicle counts as stopped, m/s. The distance to a standstill
/// beyond it is added as `v² / (2 a)` with the run's mean deceleration.
pub const STOPPED_MPS: f64 = 0.5;
/// When brake-in-turn figures are read after the brakes, s (ISO 7975).
pub const TURN_READING_S: f64 = 1.0;
/// Standard gravity for decelerations in g, m/s².
const G: f64 = 9.80665;

/// Straight-line braking figures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StraightBraking {
    /// Speed when the brakes were applied, m/s.
    pub start_speed_mps: f64,
    /// Distance travelled from the brakes to a standstill, m; `None` if the run ended
    /// first.
    pub stopping_distance_m: Option<f64>,
    /// Time from the brakes to [`STOPPED_MPS`], s.
    pub stopping_time_s: Option<f64>,
    /// Mean deceleration from the brakes to the stop (or the run's end), g.
    pub mean_deceleration_g: f64,
    /// Largest |yaw rate| after the brakes, signed, deg/s.
    pub peak_yaw_rate_deg_s: f64,
    /// Largest lateral drift from the line the vehicle was on at the brakes, signed
    /// (left positive), m.
    pub lateral_drift_m: f64,
}

/// Brake-in-turn figures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrakeInTurn {
    /// Speed, yaw rate (deg/s) and lateral acceleration (g) when the brakes were applied.
    pub at_brakes: (f64, f64, f64),
    /// The same [`TURN_READING_S`] later.
    pub after: (f64, f64, f64),
    /// Mean deceleration over that second, g.
    pub mean_deceleration_g: f64,
    /// Distance from the circle of the turn at the brakes, m: positive outside
    /// (the vehicle runs wide), negative inside.
    pub path_deviation_m: f64,
}

/// The samples from `start_s` on.
fn from(trajectory: &Trajectory, start_s: f64) -> &[Sample] {
    let samples = trajectory.samples();
    let first = samples.partition_point(|s| s.time_s < start_s);
    &samples[first..]
}

/// The straight-braking figures of `trajectory` with the brakes at `start_s`; `None`
/// when the run ended before.
pub fn straight_braking(trajectory: &Trajectory, start_s: f64) -> Option<StraightBraking> {
    let samples = from(trajectory, start_s);
    let first = samples.first()?;
    let stop = samples.iter().position(|s| s.vx_mps <= STOPPED_MPS);
    let end = &samples[stop.unwrap_or(samples.len() - 1)];
    let elapsed = end.time_s - first.time_s;
    let deceleration = if elapsed > 0.0 {
        (first.vx_mps - end.vx_mps) / elapsed
    } else {
        0.0
    };
    let travelled: f64 = samples[..=stop.unwrap_or(samples.len() - 1)]
        .windows(2)
        .map(|w| (w[1].x_m - w[0].x_m).hypot(w[1].y_m - w[0].y_m))
        .sum();
    let heading = first.heading_rad;
    let (sin, cos) = heading.sin_cos();
    let lateral = |s: &Sample| -(s.x_m - first.x_m) * sin + (s.y_m - first.y_m) * cos;
    let signed_peak = |values: &mut dyn Iterator<Item = f64>| {
        values.fold(
            0.0_f64,
            |kept, v| if v.abs() > kept.abs() { v } else { kept },
        )
    };
    let until_stop = &samples[..=stop.unwrap_or(samples.len() - 1)];
    Some(StraightBraking {
        start_speed_mps: first.vx_mps,
        stopping_distance_m: stop.map(|_| {
            let rest = if deceleration > 0.0 {
                end.vx_mps.powi(2) / (2.0 * deceleration)
            } else {
                0.0
            };
            travelled + rest
        }),
        stopping_time_s: stop.map(|_| elapsed),
        mean_deceleration_g: deceleration / G,
        peak_yaw_rate_deg_s: signed_peak(&mut until_stop.iter().map(|s| s.yaw_rate_deg_s)),
        lateral_drift_m: signed_peak(&mut until_stop.iter().map(lateral)),
    })
}

/// The brake-in-turn figures of `trajectory` with the brakes at `start_s`; `None` when
/// the run ended before [`TURN_READING_S`] after them.
pub fn brake_in_turn(trajectory: &Trajectory, start_s: f64) -> Option<BrakeInTurn> {
    let samples = from(trajectory, start_s);
    let first = samples.first()?;
    let later = samples
        .iter()
        .find(|s| s.time_s >= first.time_s + TURN_READING_S)?;
    let reading = |s: &Sample| (s.vx_mps, s.yaw_rate_deg_s, s.lateral_accel_g);
    // The circle of the turn at the brakes: radius v / r, centre to the side of the turn.
    let yaw_rate = first.yaw_rate_deg_s.to_radians();
    let path_deviation_m = if yaw_rate.abs() > 1e-6 {
        let heading = first.heading_rad;
        let speed = first.vx_mps.hypot(first.vy_mps);
        let radius = speed / yaw_rate;
        let course = heading + first.vy_mps.atan2(first.vx_mps);
        let (cx, cy) = (
            first.x_m - radius * course.sin(),
            first.y_m + radius * course.cos(),
        );
        (later.x_m - cx).hypot(later.y_m - cy) - radius.abs()
    } else {
        0.0
    };
    Some(BrakeInTurn {
        at_brakes: reading(first),
        after: reading(later),
        mean_deceleration_g: (first.vx_mps - later.vx_mps) / (later.time_s - first.time_s) / G,
        path_deviation_m,
    })
}
