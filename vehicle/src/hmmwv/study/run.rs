//! Running a model with a driver over a time span with a chosen integrator, recording a
//! [`Trajectory`] at a sample interval, and stopping on divergence (a non-finite state,
//! or a sideslip beyond a limit) with what was recorded so far.

use nalgebra::SVector;

use super::trajectory::{Sample, Trajectory};
use super::{DriverInputs, Method, VehicleModel, NX};

use crate::integrate::{
    simulate, DormandPrince54, IntegrationError, Integrator, Rk4, Ros34pw2, Span, Stats, Tolerances,
};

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

/// Runs `model` from `x0` driven by `driver` as `settings` say.
pub fn run<M: VehicleModel>(
    model: &M,
    driver: &mut DriverInputs<'_, M>,
    x0: SVector<f64, NX>,
    settings: &RunSettings,
) -> RunOutcome {
    match settings.method {
        Method::Rk4 { dt } => run_with(&mut Rk4::new(dt), model, driver, x0, settings),
        Method::DormandPrince54 { rtol, atol } => {
            let mut dopri = DormandPrince54::new(Tolerances::new(rtol, atol));
            run_with(&mut dopri, model, driver, x0, settings)
        }
        Method::Ros34pw2 { rtol, atol } => {
            let mut ros = Ros34pw2::adaptive(Tolerances::new(rtol, atol));
            run_with(&mut ros, model, driver, x0, settings)
        }
    }
}

fn run_with<G: Integrator<NX>, M: VehicleModel>(
    integrator: &mut G,
    model: &M,
    driver: &mut DriverInputs<'_, M>,
    x0: SVector<f64, NX>,
    settings: &RunSettings,
) -> RunOutcome {
    let span = Span {
        t0: 0.0,
        t1: settings.duration_s,
        sample_interval: settings.sample_s,
    };
    let mut trajectory = Trajectory::default();
    let sideslip_exceeded = |_t: f64, x: &SVector<f64, NX>| {
        libm::atan2(x[M::IDX_VY], x[M::IDX_VX]).abs() > settings.max_sideslip_rad
    };
    let result = simulate(
        integrator,
        model,
        driver,
        x0,
        &span,
        sideslip_exceeded,
        |t, x, u| {
            let y = model.outputs(t, x, u);
            trajectory.push(Sample::new::<M>(t, *x, *u, y));
        },
    );
    RunOutcome {
        trajectory,
        error: result.err(),
        stats: integrator.stats(),
    }
}
