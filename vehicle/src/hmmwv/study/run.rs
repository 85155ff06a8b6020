//! Running an HMMWV model with a driver on the generic run path ([`crate::sim::run`]):
//! the study's settings (integrator, duration, sample interval, a sideslip limit as the
//! divergence test), either recorded in memory as a [`Trajectory`] ([`run`], for the
//! study's fixed-length runs and tests) or streamed to any [`Recorder`]
//! ([`run_recorded`], for runs of any length).

use std::sync::atomic::AtomicBool;

use nalgebra::SVector;

use super::trajectory::{Trajectory, TrajectoryRecorder};
use super::{DriverInputs, Method, VehicleModel, NU, NX, NY};
use crate::integrate::{IntegrationError, Stats};
use crate::sim::{self, Recorder, RunEnd, RunReport, RunSpec, RunSpecError, Stops};

/// How a run is integrated and recorded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSettings {
    /// The integrator.
    pub method: Method,
    /// Simulated time from t = 0, s.
    pub duration_s: f64,
    /// Time between recorded samples, s.
    pub sample_s: f64,
    /// Largest |sideslip| before the run counts as diverged, rad.
    pub max_sideslip_rad: f64,
}

impl RunSettings {
    /// The generic run's spec of these settings.
    pub fn spec(&self) -> RunSpec {
        RunSpec {
            method: self.method,
            duration_s: self.duration_s,
            sample_s: self.sample_s,
        }
    }
}

/// Whether state `x` of model `M` has a sideslip beyond `max_rad`: the study's
/// divergence test.
pub fn sideslip_exceeded<M: VehicleModel>(max_rad: f64, x: &SVector<f64, NX>) -> bool {
    libm::atan2(x[M::IDX_VY], x[M::IDX_VX]).abs() > max_rad
}

/// What a run produced: the samples recorded, and why it stopped early, if it did.
#[derive(Clone, Debug)]
pub struct RunOutcome {
    /// Samples up to the end or up to the divergence.
    pub trajectory: Trajectory,
    /// The error that stopped the run early.
    pub error: Option<IntegrationError<NX>>,
    /// The integrator's work (steps, right-hand-side and Jacobian evaluations).
    pub stats: Stats,
}

/// Runs `model` from `x0` driven by `driver` as `settings` say, keeping every sample.
pub fn run<M: VehicleModel>(
    model: &M,
    driver: &mut DriverInputs<'_, M>,
    x0: SVector<f64, NX>,
    settings: &RunSettings,
) -> RunOutcome {
    let mut recorder = TrajectoryRecorder::<M>::unbounded();
    let (error, stats) = match run_recorded(model, driver, x0, settings, None, &mut recorder) {
        Ok(report) => {
            let error = match report.end {
                RunEnd::Diverged(error) => Some(error),
                RunEnd::Completed { .. }
                | RunEnd::Interrupted { .. }
                | RunEnd::RecorderFailed(_) => None,
            };
            (error, report.stats)
        }
        Err(_) => (
            Some(IntegrationError::InvalidSpan {
                t0: 0.0,
                t1: settings.duration_s,
                sample_interval: settings.sample_s,
            }),
            Stats::default(),
        ),
    };
    RunOutcome {
        trajectory: recorder.into_trajectory(),
        error,
        stats,
    }
}

/// Runs `model` from `x0` driven by `driver` as `settings` say, streaming every sample
/// to `recorder`; `cancel` stops it after the current step.
pub fn run_recorded<M: VehicleModel, R: Recorder<NX, NU, NY>>(
    model: &M,
    driver: &mut DriverInputs<'_, M>,
    x0: SVector<f64, NX>,
    settings: &RunSettings,
    cancel: Option<&AtomicBool>,
    recorder: &mut R,
) -> Result<RunReport<NX>, RunSpecError> {
    let diverged =
        |_t: f64, x: &SVector<f64, NX>| sideslip_exceeded::<M>(settings.max_sideslip_rad, x);
    let stops = Stops {
        diverged: Some(&diverged),
        cancel,
        finished: None,
    };
    sim::run(model, driver, x0, &settings.spec(), stops, recorder)
}
