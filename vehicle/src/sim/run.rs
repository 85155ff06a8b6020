//! Running a model with a driver over a time span with a chosen integrator, recording a
//! [`Trajectory`] at a sample interval, and stopping on divergence (a non-finite state,
//! or a sideslip beyond a limit) with what was recorded so far.

use core::fmt;

use nalgebra::SVector;

use super::trajectory::{Sample, Trajectory};
use super::{DriverInputs, VehicleModel, NX};
use crate::integrate::{
    simulate, DormandPrince54, IntegrationError, Integrator, Rk4, Ros34pw2, Span, Stats, Tolerances,
};

/// An integration method with its settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// Fixed-step RK4 (the study's setting: 1 ms).
    Rk4 { dt: f64 },
    /// Adaptive Dormand–Prince 5(4).
    DormandPrince54 { rtol: f64, atol: f64 },
    /// Adaptive, linearly implicit ROS34PW2.
    Ros34pw2 { rtol: f64, atol: f64 },
}

impl Method {
    /// RK4 at 1 ms, the study's step (`hmmwv validate`); `hmmwv run` takes
    /// [`default_rk4_step`](super::default_rk4_step) unless given `--dt`.
    pub const RK4_STUDY: Self = Self::Rk4 { dt: 1e-3 };
    /// Dormand–Prince with rtol 1e-6, atol 1e-8.
    pub const DP54_DEFAULT: Self = Self::DormandPrince54 {
        rtol: 1e-6,
        atol: 1e-8,
    };
    /// ROS34PW2 with rtol 1e-5, atol 1e-7 (order 3: tighter costs many steps).
    pub const IMPLICIT_DEFAULT: Self = Self::Ros34pw2 {
        rtol: 1e-5,
        atol: 1e-7,
    };
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Rk4 { dt } => write!(f, "RK4, step {} ms", dt * 1e3),
            Self::DormandPrince54 { rtol, atol } => {
                write!(f, "Dormand-Prince 5(4), rtol {rtol:e}, atol {atol:e}")
            }
            Self::Ros34pw2 { rtol, atol } => write!(f, "ROS34PW2, rtol {rtol:e}, atol {atol:e}"),
        }
    }
}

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
