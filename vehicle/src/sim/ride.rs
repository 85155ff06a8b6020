//! A ride run: the model driven straight ahead at a held speed over a road, each corner
//! on its track ([`RoadFeed`]), from straight running on a flat road at `t = 0` with the
//! CG at distance 0 (so the front axle starts at `a`, the rear at `−b`).

use super::{
    run, straight_running_state, DriverInputs, Method, RoadFeed, RunOutcome, RunSettings,
    SpeedControl, VehicleModel,
};
use crate::maneuver::HandwheelProfile;
use crate::road::RoadProfile;

/// Largest |sideslip| of a ride run before it counts as diverged, rad (a straight run
/// that yaws this far has left the ride study).
const RIDE_MAX_SIDESLIP_RAD: f64 = 0.5;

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
    /// Time between recorded samples, s (ISO 2631 weighting needs ≥ 250 samples/s).
    pub sample_s: f64,
}

impl RideSettings {
    /// RK4 at 1 ms, samples every 2 ms.
    pub fn new(speed_mps: f64, duration_s: f64) -> Self {
        Self {
            speed_mps,
            duration_s,
            method: Method::RK4_DEFAULT,
            sample_s: 2e-3,
        }
    }
}

/// Runs `model` over `road` as `settings` say.
pub fn ride<M: VehicleModel>(
    model: &M,
    road: &dyn RoadProfile,
    settings: &RideSettings,
) -> RunOutcome {
    let feed = RoadFeed::new(road, model.corner_offsets_m());
    let speed = SpeedControl::hold(settings.speed_mps, 0.0);
    let mut driver = DriverInputs::<M>::new(&StraightAhead, speed).with_road(feed);
    let run_settings = RunSettings {
        method: settings.method,
        duration_s: settings.duration_s,
        sample_s: settings.sample_s,
        max_sideslip_rad: RIDE_MAX_SIDESLIP_RAD,
    };
    let x0 = straight_running_state(model, settings.speed_mps);
    run(model, &mut driver, x0, &run_settings)
}
