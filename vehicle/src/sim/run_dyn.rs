//! The run path of a model whose sizes are known only at run time ([`DynModel`]: a
//! model chosen by name, a C library loaded by a tool, a Python binding): fixed-step
//! RK4 ([`rk4_step_dyn_driven`], the same stages and order of operations as
//! [`rk4_step`](crate::integrate::rk4_step), so it gives the state [`run`](super::run)
//! gives with [`Method::Rk4`](super::Method::Rk4)), samples at the same times (every
//! step ends on a sample and at the end), the inputs a function of time and state
//! evaluated at every stage, and a stop with the time and the state when the state
//! becomes non-finite or the caller's divergence test fires. Samples go to a callback
//! as soon as they are reached; nothing else is kept.

use core::fmt;

use super::{Method, RunSpec, RunSpecError};
use crate::integrate::{fit_to_stop, rk4_step_dyn_driven, DynInputs, Span};
use crate::{DynModel, SizeError};

/// One sample handed to the callback of [`run_dyn`].
#[derive(Clone, Copy, Debug)]
pub struct DynSample<'a> {
    /// Its index, from 0.
    pub index: u64,
    /// Its time, s.
    pub time_s: f64,
    /// The state (`nx` values).
    pub state: &'a [f64],
    /// The inputs (`nu` values).
    pub inputs: &'a [f64],
    /// The outputs (`ny` values).
    pub outputs: &'a [f64],
}

/// A divergence test on slices: `true` stops the run at `(t, x)`.
pub type DynDivergenceTest<'a> = &'a dyn Fn(f64, &[f64]) -> bool;

/// Why a [`run_dyn`] stopped before its end time.
#[derive(Clone, Debug, PartialEq)]
pub enum DynStop {
    /// A state component became non-finite at `t`.
    NonFinite { t: f64, state: Vec<f64> },
    /// The divergence test fired at `t`.
    Diverged { t: f64, state: Vec<f64> },
}

impl DynStop {
    /// The time and state of the stop.
    pub fn time_and_state(&self) -> (f64, &[f64]) {
        match self {
            Self::NonFinite { t, state } | Self::Diverged { t, state } => (*t, state),
        }
    }
}

impl fmt::Display for DynStop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (t, _) = self.time_and_state();
        match self {
            Self::NonFinite { .. } => write!(f, "the state became non-finite at t = {t} s"),
            Self::Diverged { .. } => write!(f, "the divergence test fired at t = {t} s"),
        }
    }
}

/// Why a [`run_dyn`] did not start.
#[derive(Clone, Debug, PartialEq)]
pub enum DynRunError {
    /// The spec's duration, sample interval or step is not finite and positive.
    Spec(RunSpecError),
    /// The spec asks for an integrator other than RK4.
    NotRk4(Method),
    /// The initial state has the wrong length.
    Size(SizeError),
}

impl fmt::Display for DynRunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Spec(error) => error.fmt(f),
            Self::NotRk4(method) => write!(
                f,
                "a model of run-time size runs with RK4 only, not {method}"
            ),
            Self::Size(error) => error.fmt(f),
        }
    }
}

impl std::error::Error for DynRunError {}

/// Runs `model` from `x0` for `spec` (whose method must be RK4), the inputs written by
/// `inputs(t, x, u)`, every sample handed to `on_sample`; `diverged(t, x)` is asked
/// after every step. Returns the final state, or how the run stopped.
pub fn run_dyn(
    model: &dyn DynModel,
    inputs: DynInputs<'_>,
    x0: &[f64],
    spec: &RunSpec,
    diverged: Option<DynDivergenceTest<'_>>,
    on_sample: &mut dyn FnMut(&DynSample<'_>),
) -> Result<Result<Vec<f64>, DynStop>, DynRunError> {
    spec.check().map_err(DynRunError::Spec)?;
    let Method::Rk4 { dt } = spec.method else {
        return Err(DynRunError::NotRk4(spec.method));
    };
    let (nx, nu, ny) = (model.nx(), model.nu(), model.ny());
    crate::dyn_model::check_len("x", x0, nx).map_err(DynRunError::Size)?;
    let span = Span {
        t0: 0.0,
        t1: spec.duration_s,
        sample_interval: spec.sample_s,
    };
    let slack = span.slack();
    let mut x = x0.to_vec();
    let mut x_end = vec![0.0; nx];
    let mut work = vec![0.0; 5 * nx];
    let mut stage_u = vec![0.0; nu];
    let mut u = vec![0.0; nu];
    let mut y = vec![0.0; ny];
    let mut index = 0_u64;
    let mut sample = |t_sample: f64, t: f64, x: &[f64], u: &mut [f64], y: &mut [f64]| {
        inputs(t, x, u);
        // the lengths are the model's own
        let _ = model.outputs_into(t_sample, x, u, y);
        on_sample(&DynSample {
            index,
            time_s: t_sample,
            state: x,
            inputs: u,
            outputs: y,
        });
        index += 1;
    };
    let check = |t: f64, x: &[f64]| {
        if !x.iter().all(|value| value.is_finite()) {
            Err(DynStop::NonFinite {
                t,
                state: x.to_vec(),
            })
        } else if diverged.is_some_and(|test| test(t, x)) {
            Err(DynStop::Diverged {
                t,
                state: x.to_vec(),
            })
        } else {
            Ok(())
        }
    };
    let mut t = span.t0;
    if let Err(stop) = check(t, &x) {
        return Ok(Err(stop));
    }
    sample(t, t, &x, &mut u, &mut y);
    let mut next_sample = 1;
    while t < span.t1 {
        let stop = span.t1.min(span.sample_time(next_sample));
        let (step, t_end) = fit_to_stop(dt, t, stop);
        rk4_step_dyn_driven(
            model,
            t,
            &x,
            inputs,
            &mut stage_u,
            step,
            &mut x_end,
            &mut work,
        )
        .map_err(DynRunError::Size)?;
        if let Err(stop) = check(t_end, &x_end) {
            return Ok(Err(stop));
        }
        core::mem::swap(&mut x, &mut x_end);
        t = t_end;
        if next_sample <= span.last_sample() && span.sample_time(next_sample) <= t + slack {
            sample(span.sample_time(next_sample), t, &x, &mut u, &mut y);
            next_sample += 1;
        }
    }
    Ok(Ok(x))
}
