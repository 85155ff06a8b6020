//! The ride metrics of a recorded run: RMS and peak body vertical acceleration, the
//! ISO 2631-1 frequency-weighted RMS accelerations (`W_k` vertical, `W_d` longitudinal
//! and lateral) and the vertical vibration dose value, suspension travel peaks, the
//! dynamic tire load coefficient and the wheel-lift time per corner; and the checks that
//! a run stayed where the model is valid (travel within [`TRAVEL_LIMIT_M`], no wheel
//! off the ground for [`SUSTAINED_LIFT_S`] at a stretch or [`LIFT_FRACTION_LIMIT`] of
//! the run). Static values are those of the first sample (a ride run starts at
//! equilibrium). [`RideMeter`] computes them as the samples arrive, so a run's memory
//! is flat in its duration but for the vertical acceleration kept for its PSD.

use core::marker::PhantomData;
use std::io;

use nalgebra::SVector;

use super::{Trajectory, VehicleModel, NU, NX, NY};
use crate::hmmwv::{Hmmwv14, Hmmwv14Mf, Hmmwv14Published};
use crate::signal::{Weighting, WeightingFilter};
use crate::sim::{Recorder, SampleRef};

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

/// The damper-table variant has the published structure.
impl RideChannels for crate::hmmwv::Hmmwv14DamperTable {
    const HORIZONTAL_ACCEL: bool = false;
}

/// The consistent derivation: the body's pitch and roll move the CG fore, aft and
/// sideways.
impl RideChannels for Hmmwv14 {
    const HORIZONTAL_ACCEL: bool = true;
}

/// The published form with the Magic Formula tire: the tire's shifts give forces at zero
/// slip that change with the load, so the ride motion reaches the horizontal accelerations.
impl RideChannels for Hmmwv14Mf {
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
        let mut meter = RideMeter::<M>::new(dt);
        for sample in samples {
            meter.add(&sample.outputs);
        }
        meter.metrics()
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

/// The ride metrics of a run of model `M`, accumulated sample by sample (a
/// [`Recorder`]); it keeps only running sums, the filters' states and the body vertical
/// acceleration (8 bytes a sample, for its PSD).
pub struct RideMeter<M> {
    dt: f64,
    samples: u64,
    /// Static suspension travel and tire load per corner: the first sample's.
    statics: Option<([f64; 4], [f64; 4])>,
    vertical: Vec<f64>,
    vertical_squares: f64,
    vertical_peak: f64,
    filter_z: WeightingFilter,
    weighted_z_squares: f64,
    weighted_z_fourth_powers: f64,
    filter_x: WeightingFilter,
    weighted_x_squares: f64,
    filter_y: WeightingFilter,
    weighted_y_squares: f64,
    travel_peak_m: [(f64, f64); 4],
    load_variation_squares: [f64; 4],
    lifted: [u64; 4],
    lift_run: [u64; 4],
    longest_lift: [u64; 4],
    model: PhantomData<fn() -> M>,
}

impl<M: RideChannels> RideMeter<M> {
    /// A meter for samples `dt` seconds apart.
    pub fn new(dt: f64) -> Self {
        let rate = 1.0 / dt;
        Self {
            dt,
            samples: 0,
            statics: None,
            vertical: Vec::new(),
            vertical_squares: 0.0,
            vertical_peak: 0.0,
            filter_z: WeightingFilter::new(&Weighting::WK, rate),
            weighted_z_squares: 0.0,
            weighted_z_fourth_powers: 0.0,
            filter_x: WeightingFilter::new(&Weighting::WD, rate),
            weighted_x_squares: 0.0,
            filter_y: WeightingFilter::new(&Weighting::WD, rate),
            weighted_y_squares: 0.0,
            travel_peak_m: [(0.0, 0.0); 4],
            load_variation_squares: [0.0; 4],
            lifted: [0; 4],
            lift_run: [0; 4],
            longest_lift: [0; 4],
            model: PhantomData,
        }
    }

    /// Adds the sample with outputs `y`.
    pub fn add(&mut self, y: &SVector<f64, NY>) {
        let travel = M::OUT_SUSPENSION_TRAVEL.map(|index| y[index]);
        let load = M::OUT_TIRE_LOAD.map(|index| y[index]);
        let (static_travel, static_load) = *self.statics.get_or_insert((travel, load));
        self.samples += 1;
        let vertical = y[M::OUT_BODY_ACCEL[0]];
        self.vertical.push(vertical);
        self.vertical_squares += vertical * vertical;
        self.vertical_peak = vertical.abs().max(self.vertical_peak);
        let z = self.filter_z.step(vertical);
        self.weighted_z_squares += z * z;
        self.weighted_z_fourth_powers += (z * z) * (z * z);
        if M::HORIZONTAL_ACCEL {
            let x = self.filter_x.step(y[M::OUT_LONGITUDINAL_ACCEL]);
            let y = self.filter_y.step(y[M::OUT_LATERAL_ACCEL]);
            self.weighted_x_squares += x * x;
            self.weighted_y_squares += y * y;
        }
        for corner in 0..4 {
            let stretch = travel[corner] - static_travel[corner];
            let (extension, compression) = &mut self.travel_peak_m[corner];
            *extension = extension.max(stretch);
            *compression = compression.max(-stretch);
            let variation = load[corner] - static_load[corner];
            self.load_variation_squares[corner] += variation * variation;
            if load[corner] < WHEEL_LIFT_LOAD_N {
                self.lifted[corner] += 1;
                self.lift_run[corner] += 1;
                self.longest_lift[corner] = self.longest_lift[corner].max(self.lift_run[corner]);
            } else {
                self.lift_run[corner] = 0;
            }
        }
    }

    /// The body vertical acceleration of every sample so far, m/s².
    pub fn vertical_accel(&self) -> &[f64] {
        &self.vertical
    }

    /// The metrics of the samples so far.
    pub fn metrics(&self) -> RideMetrics {
        let n = self.samples.max(1) as f64;
        let rms = |squares: f64| (squares / n).sqrt();
        let (_, static_load) = self.statics.unwrap_or(([0.0; 4], [0.0; 4]));
        let seconds = |count: u64| count as f64 * self.dt;
        RideMetrics {
            vertical_accel_rms: rms(self.vertical_squares),
            vertical_accel_peak: self.vertical_peak,
            weighted_rms_z: rms(self.weighted_z_squares),
            weighted_rms_x: M::HORIZONTAL_ACCEL.then(|| rms(self.weighted_x_squares)),
            weighted_rms_y: M::HORIZONTAL_ACCEL.then(|| rms(self.weighted_y_squares)),
            vdv_z: (self.weighted_z_fourth_powers * self.dt).powf(0.25),
            travel_peak_m: self.travel_peak_m,
            dynamic_load_coefficient: core::array::from_fn(|corner| {
                rms(self.load_variation_squares[corner]) / static_load[corner]
            }),
            wheel_lift_s: self.lifted.map(seconds),
            longest_lift_s: self.longest_lift.map(seconds),
            duration_s: seconds(self.samples),
        }
    }
}

impl<M: RideChannels> Recorder<NX, NU, NY> for RideMeter<M> {
    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        self.add(sample.outputs);
        Ok(())
    }
}
