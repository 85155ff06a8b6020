//! The ride metrics of a recorded run: RMS and peak body vertical acceleration, the
//! ISO 2631-1 frequency-weighted RMS accelerations (`W_k` vertical, `W_d` longitudinal
//! and lateral) and the vertical vibration dose value, suspension travel peaks, the
//! dynamic tire load coefficient and the wheel-lift time per corner; and the checks that
//! a run stayed where the model is valid (travel within [`TRAVEL_LIMIT_M`], no wheel
//! off the ground for [`SUSTAINED_LIFT_S`] at a stretch or [`LIFT_FRACTION_LIMIT`] of
//! the run). Static values are those of the first
//! sample (a ride run starts at equilibrium).

use super::{Sample, Trajectory, VehicleModel};
use crate::hmmwv::{Hmmwv14, Hmmwv14Published};
use crate::signal::{rms, vibration_dose_value, Weighting, WeightingFilter};

/// A tire counts as lifted below this load, N (the model's smooth clip at lift-off
/// gives 0.5 N where the tire spring's own load reaches zero).
pub const WHEEL_LIFT_LOAD_N: f64 = 1.0;

/// Largest suspension travel from static, either way, within which the model is valid,
/// m (about 6 in). The model's springs and dampers are linear and it has no bump or
/// rebound stops; the HMMWV's wheel travel is about 0.25 m in all (an estimate: the
/// reference gives no jounce or rebound limit), so ±0.15 m from static is beyond it.
pub const TRAVEL_LIMIT_M: f64 = 0.15;

/// Longest time a wheel may stay off the ground before the run counts as outside the
/// model, s. Short hops are modelled (the tire load is clipped smoothly at lift-off),
/// but a wheel hanging free for longer is held only by the linear spring, with no
/// rebound stop.
pub const SUSTAINED_LIFT_S: f64 = 0.2;

/// Largest fraction of a run a wheel may spend off the ground, however short each hop:
/// a wheel that hops that often is no longer carried by the tire the model describes.
pub const LIFT_FRACTION_LIMIT: f64 = 0.1;

/// Which ride channels a model computes.
pub trait RideChannels: VehicleModel {
    /// Whether the model's longitudinal and lateral accelerations respond to the ride
    /// motion, so that `a_wx` and `a_wy` of a straight run mean something.
    const HORIZONTAL_ACCEL: bool;
}

/// The published form couples its ride and handling motions only through the tire
/// loads, which produce no horizontal force at the zero slip of a straight run.
impl RideChannels for Hmmwv14Published {
    const HORIZONTAL_ACCEL: bool = false;
}

/// The consistent derivation: the body's pitch and roll move the CG fore, aft and
/// sideways.
impl RideChannels for Hmmwv14 {
    const HORIZONTAL_ACCEL: bool = true;
}

/// The metrics of one ride run.
#[derive(Clone, Debug, PartialEq)]
pub struct RideMetrics {
    /// RMS body vertical acceleration, m/s².
    pub vertical_accel_rms: f64,
    /// Largest |body vertical acceleration|, m/s².
    pub vertical_accel_peak: f64,
    /// ISO 2631-1 `W_k`-weighted RMS vertical acceleration, m/s².
    pub weighted_rms_z: f64,
    /// `W_d`-weighted RMS longitudinal acceleration, m/s²; `None` when the model does not
    /// compute it ([`RideChannels::HORIZONTAL_ACCEL`]).
    pub weighted_rms_x: Option<f64>,
    /// `W_d`-weighted RMS lateral acceleration, m/s²; `None` as for `weighted_rms_x`.
    pub weighted_rms_y: Option<f64>,
    /// Vibration dose value of the `W_k`-weighted vertical acceleration, m/s^1.75.
    pub vdv_z: f64,
    /// Largest suspension extension and compression from static per corner, m.
    pub travel_peak_m: [(f64, f64); 4],
    /// RMS of the tire load variation over the static load, per corner.
    pub dynamic_load_coefficient: [f64; 4],
    /// Time each tire carried less than [`WHEEL_LIFT_LOAD_N`], s.
    pub wheel_lift_s: [f64; 4],
    /// Longest uninterrupted time each tire carried less than [`WHEEL_LIFT_LOAD_N`], s.
    pub longest_lift_s: [f64; 4],
    /// The time the samples span, s.
    pub duration_s: f64,
}

impl RideMetrics {
    /// The metrics of `trajectory`, a run of model `M` sampled at a constant interval.
    pub fn of<M: RideChannels>(trajectory: &Trajectory) -> Self {
        let samples = trajectory.samples();
        let dt = match samples {
            [first, second, ..] => second.time_s - first.time_s,
            _ => 0.0,
        };
        let channel =
            |value: &dyn Fn(&Sample) -> f64| -> Vec<f64> { samples.iter().map(value).collect() };
        let weighted = |index: usize, weighting: &Weighting| -> Vec<f64> {
            let mut filter = WeightingFilter::new(weighting, 1.0 / dt);
            samples
                .iter()
                .map(|s| filter.step(s.outputs[index]))
                .collect()
        };
        let vertical = channel(&|s| s.outputs[M::OUT_BODY_ACCEL[0]]);
        let weighted_z = weighted(M::OUT_BODY_ACCEL[0], &Weighting::WK);
        let start = |index: usize| samples.first().map_or(0.0, |s| s.outputs[index]);
        let travel = |corner: usize, direction: f64| {
            let index = M::OUT_SUSPENSION_TRAVEL[corner];
            let static_travel = start(index);
            samples
                .iter()
                .map(|s| direction * (s.outputs[index] - static_travel))
                .fold(0.0_f64, f64::max)
        };
        let load_coefficient = |corner: usize| {
            let index = M::OUT_TIRE_LOAD[corner];
            let static_load = start(index);
            rms(&channel(&|s| s.outputs[index] - static_load)) / static_load
        };
        let is_lifted =
            |corner: usize, s: &Sample| s.outputs[M::OUT_TIRE_LOAD[corner]] < WHEEL_LIFT_LOAD_N;
        let lifted =
            |corner: usize| samples.iter().filter(|s| is_lifted(corner, s)).count() as f64 * dt;
        let longest_lift = |corner: usize| {
            let (longest, _) = samples
                .iter()
                .fold((0_usize, 0_usize), |(longest, run), s| {
                    let run = if is_lifted(corner, s) { run + 1 } else { 0 };
                    (longest.max(run), run)
                });
            longest as f64 * dt
        };
        let horizontal =
            |index: usize| M::HORIZONTAL_ACCEL.then(|| rms(&weighted(index, &Weighting::WD)));
        Self {
            vertical_accel_rms: rms(&vertical),
            vertical_accel_peak: vertical.iter().fold(0.0, |peak, a| a.abs().max(peak)),
            weighted_rms_z: rms(&weighted_z),
            weighted_rms_x: horizontal(M::OUT_LONGITUDINAL_ACCEL),
            weighted_rms_y: horizontal(M::OUT_LATERAL_ACCEL),
            vdv_z: vibration_dose_value(&weighted_z, dt),
            travel_peak_m: core::array::from_fn(|corner| {
                (travel(corner, 1.0), travel(corner, -1.0))
            }),
            dynamic_load_coefficient: core::array::from_fn(load_coefficient),
            wheel_lift_s: core::array::from_fn(lifted),
            longest_lift_s: core::array::from_fn(longest_lift),
            duration_s: samples.len() as f64 * dt,
        }
    }

    /// How the run left the model's validity, one sentence per corner and reason; empty
    /// when it stayed inside.
    pub fn validity_warnings(&self) -> Vec<String> {
        let mut warnings = Vec::new();
        for (corner, name) in CORNERS.iter().enumerate() {
            let (extension, compression) = self.travel_peak_m[corner];
            let travel = extension.max(compression);
            if travel > TRAVEL_LIMIT_M {
                warnings.push(format!(
                    "{name}: suspension travel reached {:.0} mm from static, beyond the model's \
                     ±{:.0} mm (linear springs, no bump or rebound stops)",
                    1e3 * travel,
                    1e3 * TRAVEL_LIMIT_M
                ));
            }
            let (longest, total) = (self.longest_lift_s[corner], self.wheel_lift_s[corner]);
            if longest > SUSTAINED_LIFT_S || total > LIFT_FRACTION_LIMIT * self.duration_s {
                warnings.push(format!(
                    "{name}: the wheel was off the ground for {total:.2} s of {:.2} s (at most \
                     {longest:.2} s at a stretch), beyond the model's {SUSTAINED_LIFT_S} s at \
                     a stretch or {:.0} % of the run",
                    self.duration_s,
                    1e2 * LIFT_FRACTION_LIMIT
                ));
            }
        }
        warnings
    }
}

/// The corner names, in the order of the per-corner arrays.
pub const CORNERS: [&str; 4] = ["fl", "fr", "rl", "rr"];
