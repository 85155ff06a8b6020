//! A ride run: the model driven straight ahead at a held speed over a road, each corner
//! on its track ([`RoadFeed`]), from straight running at `t = 0` with the CG at
//! distance 0 (so the front axle starts at `a`, the rear at `−b`). The road is faded in
//! smoothly over the [`FADE_IN_M`] ahead of the front axle's start, so that every run
//! starts at its static equilibrium (a random road is not flat where the tires start).

use nalgebra::SVector;

use super::{
    run, run_recorded, straight_running_state, DriverInputs, Method, RunOutcome, RunSettings,
    SpeedControl, VehicleModel, NU, NX, NY,
};
use crate::maneuver::HandwheelProfile;
use crate::road::{RoadProfile, Track};
use crate::sim::{Recorder, RoadFeed, RunReport, RunSpecError};

/// Largest |sideslip| of a ride run before it counts as diverged, rad (a straight run
/// that yaws this far has left the ride study).
const RIDE_MAX_SIDESLIP_RAD: f64 = 0.5;

/// Length over which the road is faded in, m.
pub const FADE_IN_M: f64 = 10.0;

/// A road scaled by a smooth ramp (`(1 − cos)/2`) from 0 at `start_m` to 1 at
/// `start_m + FADE_IN_M`.
struct FadeIn<'a> {
    road: &'a dyn RoadProfile,
    start_m: f64,
}

impl RoadProfile for FadeIn<'_> {
    fn height_m(&self, track: Track, distance_m: f64) -> f64 {
        let fraction = ((distance_m - self.start_m) / FADE_IN_M).clamp(0.0, 1.0);
        let ramp = 0.5 * (1.0 - (core::f64::consts::PI * fraction).cos());
        ramp * self.road.height_m(track, distance_m)
    }
}

/// The handwheel held straight ahead.
struct StraightAhead;

impl HandwheelProfile for StraightAhead {
    fn handwheel_deg(&self, _t: f64) -> f64 {
        0.0
    }
}

/// How a ride run is driven, integrated and recorded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RideSettings {
    /// Held speed, m/s.
    pub speed_mps: f64,
    /// Simulated time, s.
    pub duration_s: f64,
    /// The integrator.
    pub method: Method,
    /// Time between recorded samples, s (at 1000 samples/s the ISO 2631 filters are
    /// within 0.5 % of the standard's weighting to 45 Hz and 1.4 % at 80 Hz).
    pub sample_s: f64,
}

impl RideSettings {
    /// RK4 at 1 ms, a sample every step.
    pub fn new(speed_mps: f64, duration_s: f64) -> Self {
        Self {
            speed_mps,
            duration_s,
            method: Method::RK4_STUDY,
            sample_s: 1e-3,
        }
    }
}

/// Runs `model` over `road` as `settings` say, keeping every sample.
pub fn ride<M: VehicleModel>(
    model: &M,
    road: &dyn RoadProfile,
    settings: &RideSettings,
) -> RunOutcome {
    with_ride_driver(model, road, settings, |driver, x0, run_settings| {
        run(model, driver, x0, run_settings)
    })
}

/// Runs `model` over `road` as `settings` say, streaming every sample to `recorder`.
///
/// # Errors
/// Settings the run path refuses (a duration or sample interval not finite and
/// positive).
pub fn ride_recorded<M: VehicleModel, R: Recorder<NX, NU, NY>>(
    model: &M,
    road: &dyn RoadProfile,
    settings: &RideSettings,
    recorder: &mut R,
) -> Result<RunReport<NX>, RunSpecError> {
    with_ride_driver(model, road, settings, |driver, x0, run_settings| {
        run_recorded(model, driver, x0, run_settings, None, recorder)
    })
}

/// Calls `body` with the ride's driver (straight ahead, speed held, the road faded in
/// under each corner), its start and the run's settings.
fn with_ride_driver<M: VehicleModel, T>(
    model: &M,
    road: &dyn RoadProfile,
    settings: &RideSettings,
    body: impl FnOnce(&mut DriverInputs<'_, M>, SVector<f64, NX>, &RunSettings) -> T,
) -> T {
    let offsets = model.corner_offsets_m();
    let faded = FadeIn {
        road,
        start_m: offsets.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    };
    let feed = RoadFeed::new(&faded, offsets);
    let speed = SpeedControl::hold(settings.speed_mps, 0.0);
    let mut driver = DriverInputs::<M>::new(&StraightAhead, speed).with_road(feed);
    let run_settings = RunSettings {
        method: settings.method,
        duration_s: settings.duration_s,
        sample_s: settings.sample_s,
        max_sideslip_rad: RIDE_MAX_SIDESLIP_RAD,
    };
    let x0 = straight_running_state(model, settings.speed_mps);
    body(&mut driver, x0, &run_settings)
}
