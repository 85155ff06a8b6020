//! What a manoeuvre run drives with: the steering, the speed and its control, the
//! brakes and the road's friction ([`RunSetup`]); the driver and the start state they
//! give a model, and when a braked run has ended (stopped). [`RunSetup::run_recorded`]
//! runs it on the generic run path into any recorder, as `hmmwv run` does into its files.

use std::sync::atomic::AtomicBool;

use nalgebra::SVector;

use super::{
    sideslip_exceeded, straight_running_state, BrakeApplication, DriverInputs, RunSettings,
    SpeedControl, Steering, VehicleModel, NU, NX, NY, STOPPED_MPS,
};
use crate::road::RoadFriction;
use crate::sim::{self, FrictionFeed, Recorder, RunReport, RunSpecError, Stops};

/// What to run: steering, speed and speed control, brakes and road friction.
#[derive(Clone, Copy)]
pub struct RunSetup<'a> {
    /// How the handwheel is steered.
    pub steering: Steering<'a>,
    /// Initial (and held) speed, m/s.
    pub speed_mps: f64,
    /// Whether the speed is held (else coasting).
    pub hold_speed: bool,
    /// The brakes, if the manoeuvre brakes.
    pub braking: Option<BrakeApplication>,
    /// The road's friction, if not the nominal road.
    pub friction: Option<&'a (dyn RoadFriction + Sync)>,
}

impl<'a> RunSetup<'a> {
    /// The driver of `model`.
    pub fn driver<M: VehicleModel>(&self, model: &M) -> DriverInputs<'a, M> {
        let speed = if self.hold_speed {
            SpeedControl::hold(self.speed_mps, 0.0)
        } else {
            SpeedControl::Coast
        };
        let mut driver = DriverInputs::<M>::with_steering(self.steering, speed);
        if let Some(braking) = self.braking {
            driver = driver.with_braking(braking);
        }
        if let Some(friction) = self.friction {
            let nominal = model.param("mu0").unwrap_or(0.0);
            driver = driver.with_friction(FrictionFeed::new(
                friction,
                model.corner_offsets_m(),
                nominal,
            ));
        }
        driver
    }

    /// The start state: straight running at the speed.
    pub fn x0<M: VehicleModel>(&self, model: &M) -> SVector<f64, NX> {
        straight_running_state(model, self.speed_mps)
    }

    /// Whether a braked run has ended at `(t, x)`: the vehicle has stopped (below it the
    /// sideslip is no measure of anything), at half the speed that counts as stopped
    /// so that the samples recorded include the stop.
    pub fn stopped<M: VehicleModel>(&self, t: f64, x: &SVector<f64, NX>) -> bool {
        self.braking
            .is_some_and(|b| t > b.start_s && x[M::IDX_VX] <= 0.5 * STOPPED_MPS)
    }

    /// Runs it on `model` as `settings` say (the sideslip limit as the divergence test,
    /// a braked run ending when stopped), every sample to `recorder`; `cancel` stops it
    /// after the current step.
    pub fn run_recorded<M: VehicleModel, R: Recorder<NX, NU, NY>>(
        &self,
        model: &M,
        settings: &RunSettings,
        cancel: Option<&AtomicBool>,
        recorder: &mut R,
    ) -> Result<RunReport<NX>, RunSpecError> {
        let diverged =
            |_t: f64, x: &SVector<f64, NX>| sideslip_exceeded::<M>(settings.max_sideslip_rad, x);
        let stopped = |t: f64, x: &SVector<f64, NX>| self.stopped::<M>(t, x);
        let stops = Stops {
            diverged: Some(&diverged),
            finished: Some(&stopped),
            cancel,
        };
        let mut driver = self.driver(model);
        sim::run(
            model,
            &mut driver,
            self.x0(model),
            &settings.spec(),
            stops,
            recorder,
        )
    }
}
