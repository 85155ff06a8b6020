//! The ride metrics of a recorded run: RMS and peak body vertical acceleration, the
//! ISO 2631-1 frequency-weighted RMS accelerations (`W_k` vertical, `W_d` longitudinal
//! and lateral) and the vertical vibration dose value, suspension travel peaks, the
//! dynamic tire load coefficient and the wheel-lift time per corner. Static values are
//! those of the first sample (a ride run starts at equilibrium).

use super::{Sample, Trajectory, VehicleModel};
use crate::signal::{rms, vibration_dose_value, Weighting, WeightingFilter};

/// A tire counts as lifted below this load, N (the model's smooth clip at lift-off
/// gives 0.5 N where the tire spring's own load reaches zero).
pub const WHEEL_LIFT_LOAD_N: f64 = 1.0;

/// The metrics of one ride run.
#[derive(Clone, Debug, PartialEq)]
pub struct RideMetrics {
    /// RMS body vertical acceleration, m/s².
    pub vertical_accel_rms: f64,
    /// Largest |body vertical acceleration|, m/s².
    pub vertical_accel_peak: f64,
    /// ISO 2631-1 `W_k`-weighted RMS vertical acceleration, m/s².
    pub weighted_rms_z: f64,
    /// `W_d`-weighted RMS longitudinal acceleration, m/s².
    pub weighted_rms_x: f64,
    /// `W_d`-weighted RMS lateral acceleration, m/s².
    pub weighted_rms_y: f64,
    /// Vibration dose value of the `W_k`-weighted vertical acceleration, m/s^1.75.
    pub vdv_z: f64,
    /// Largest suspension extension and compression from static per corner, m.
    pub travel_peak_m: [(f64, f64); 4],
    /// RMS of the tire load variation over the static load, per corner.
    pub dynamic_load_coefficient: [f64; 4],
    /// Time each tire carried less than [`WHEEL_LIFT_LOAD_N`], s.
    pub wheel_lift_s: [f64; 4],
}

impl RideMetrics {
    /// The metrics of `trajectory`, a run of model `M` sampled at a constant interval.
    pub fn of<M: VehicleModel>(trajectory: &Trajectory) -> Self {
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
        let lifted = |corner: usize| {
            let index = M::OUT_TIRE_LOAD[corner];
            samples
                .iter()
                .filter(|s| s.outputs[index] < WHEEL_LIFT_LOAD_N)
                .count() as f64
                * dt
        };
        Self {
            vertical_accel_rms: rms(&vertical),
            vertical_accel_peak: vertical.iter().fold(0.0, |peak, a| a.abs().max(peak)),
            weighted_rms_z: rms(&weighted_z),
            weighted_rms_x: rms(&weighted(M::OUT_LONGITUDINAL_ACCEL, &Weighting::WD)),
            weighted_rms_y: rms(&weighted(M::OUT_LATERAL_ACCEL, &Weighting::WD)),
            vdv_z: vibration_dose_value(&weighted_z, dt),
            travel_peak_m: core::array::from_fn(|corner| {
                (travel(corner, 1.0), travel(corner, -1.0))
            }),
            dynamic_load_coefficient: core::array::from_fn(load_coefficient),
            wheel_lift_s: core::array::from_fn(lifted),
        }
    }
}
