//! One run path for any model: integrate `M: Model<NX, NU, NY>` driven by [`Inputs`]
//! from a given initial state with the chosen [`Method`], hand every output sample to
//! a [`Recorder`] as soon as the integrator has passed it, and stop on a non-finite
//! state, the caller's divergence test, a cancellation flag (Ctrl-C) or a recorder
//! error. Nothing is kept but what the recorder keeps, and the result is returned by
//! value, so runs on many threads (batches) need no shared state.

use core::cell::RefCell;
use core::fmt;
use std::io;
use std::sync::atomic::{AtomicBool, Ordering};

use nalgebra::{Const, DimMin, SVector};

use super::record::{Recorder, SampleRef};
use super::Method;
use crate::integrate::Inputs;
use crate::integrate::{
    simulate, DormandPrince54, IntegrationError, Integrator, Ode, Rk4, Ros34pw2, Span, Stats,
    Tolerances,
};
use crate::Model;

/// How long a run lasts and how often it is sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSpec {
    /// The integrator.
    pub method: Method,
    /// Simulated time from t = 0, s.
    pub duration_s: f64,
    /// Time between recorded samples, s; sample `k` is at `k·sample_s`, and the last
    /// one at `duration_s`.
    pub sample_s: f64,
}

/// A [`RunSpec`] value that cannot be run: which field, its value and what it must be.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSpecError {
    /// The field (`duration_s`, `sample_s`, `dt`, `rtol`, `atol`).
    pub field: &'static str,
    /// Its value.
    pub value: f64,
    /// What it must be.
    pub allowed: &'static str,
}

impl fmt::Display for RunSpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} is not allowed: it must be {}",
            self.field, self.value, self.allowed
        )
    }
}

impl std::error::Error for RunSpecError {}

impl RunSpec {
    /// Refuses a duration, sample interval, RK4 step or tolerance that is not finite
    /// and positive.
    pub fn check(&self) -> Result<(), RunSpecError> {
        let positive = |field, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(RunSpecError {
                    field,
                    value,
                    allowed: "finite and positive",
                })
            }
        };
        positive("duration_s", self.duration_s)?;
        positive("sample_s", self.sample_s)?;
        match self.method {
            Method::Rk4 { dt } => positive("dt", dt),
            Method::DormandPrince54 { rtol, atol } | Method::Ros34pw2 { rtol, atol } => {
                positive("rtol", rtol)?;
                positive("atol", atol)
            }
        }
    }
}

/// A divergence test: `true` stops the run at `(t, x)`.
pub type DivergenceTest<'a, const NX: usize> = &'a dyn Fn(f64, &SVector<f64, NX>) -> bool;

/// What else may stop a run early.
#[derive(Clone, Copy, Default)]
pub struct Stops<'a, const NX: usize> {
    /// A divergence test asked after every step (besides the non-finite check).
    pub diverged: Option<DivergenceTest<'a, NX>>,
    /// Set from elsewhere (a Ctrl-C handler) to stop the run after the current step.
    pub cancel: Option<&'a AtomicBool>,
    /// An end condition asked after every step: `true` ends the run there as completed
    /// (a vehicle braked to a standstill), before its duration.
    pub finished: Option<DivergenceTest<'a, NX>>,
}

/// The smallest and largest step the integrator took, s (`NaN` before the first step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepsTaken {
    /// Shortest accepted step, s.
    pub smallest_s: f64,
    /// Longest accepted step, s.
    pub largest_s: f64,
}

/// How a run ended.
#[derive(Debug)]
pub enum RunEnd<const NX: usize> {
    /// It reached its end time in this state.
    Completed { state: SVector<f64, NX> },
    /// The state became non-finite, the divergence test fired, or the integrator could
    /// not go on (step size collapsed, singular iteration matrix).
    Diverged(IntegrationError<NX>),
    /// The cancellation flag was set; the last step ended at `t`.
    Interrupted { t: f64 },
    /// The recorder failed (e.g. the disk is full).
    RecorderFailed(io::Error),
}

/// What a run did.
#[derive(Debug)]
pub struct RunReport<const NX: usize> {
    /// How it ended.
    pub end: RunEnd<NX>,
    /// Samples handed to the recorder.
    pub samples: u64,
    /// Time of the last sample recorded, s (`NaN` if none).
    pub last_sample_s: f64,
    /// The integrator's work.
    pub stats: Stats,
    /// The steps it took.
    pub steps: StepsTaken,
}

impl<const NX: usize> RunReport<NX> {
    /// Whether the run reached its end time.
    pub fn completed(&self) -> bool {
        matches!(self.end, RunEnd::Completed { .. })
    }
}

/// The bound on `Const<NX>` is nalgebra's for the implicit method's LU; every concrete
/// model size satisfies it.
///
/// Runs `model` driven by `inputs` from `x0` as `spec` says, recording into
/// `recorder` (whose [`start`](Recorder::start) is called first and
/// [`finish`](Recorder::finish) however the run ends);
/// refuses a spec that [`RunSpec::check`] refuses, before anything is recorded.
pub fn run<M, I, R, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    inputs: &mut I,
    x0: SVector<f64, NX>,
    spec: &RunSpec,
    stops: Stops<'_, NX>,
    recorder: &mut R,
) -> Result<RunReport<NX>, RunSpecError>
where
    M: Model<NX, NU, NY>,
    I: Inputs<NX, NU>,
    R: Recorder<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    spec.check()?;
    Ok(match spec.method {
        Method::Rk4 { dt } => run_with(Rk4::new(dt), model, inputs, x0, spec, stops, recorder),
        Method::DormandPrince54 { rtol, atol } => {
            let dopri = DormandPrince54::new(Tolerances::new(rtol, atol));
            run_with(dopri, model, inputs, x0, spec, stops, recorder)
        }
        Method::Ros34pw2 { rtol, atol } => {
            let ros = Ros34pw2::adaptive(Tolerances::new(rtol, atol));
            run_with(ros, model, inputs, x0, spec, stops, recorder)
        }
    })
}

/// Why the run stopped other than by the model: kept aside while `simulate` unwinds.
enum Interruption {
    Cancelled,
    Finished,
    Recorder(io::Error),
}

fn run_with<G, M, I, R, const NX: usize, const NU: usize, const NY: usize>(
    integrator: G,
    model: &M,
    inputs: &mut I,
    x0: SVector<f64, NX>,
    spec: &RunSpec,
    stops: Stops<'_, NX>,
    recorder: &mut R,
) -> RunReport<NX>
where
    G: Integrator<NX>,
    M: Model<NX, NU, NY>,
    I: Inputs<NX, NU>,
    R: Recorder<NX, NU, NY>,
{
    let span = Span {
        t0: 0.0,
        t1: spec.duration_s,
        sample_interval: spec.sample_s,
    };
    let mut measured = Measured::new(integrator);
    let interruption: RefCell<Option<Interruption>> = RefCell::new(None);
    let mut samples = 0_u64;
    let mut last_sample_s = f64::NAN;
    let diverged = |t: f64, x: &SVector<f64, NX>| {
        if interruption.borrow().is_some() {
            return true;
        }
        if stops
            .cancel
            .is_some_and(|flag| flag.load(Ordering::Relaxed))
        {
            *interruption.borrow_mut() = Some(Interruption::Cancelled);
            return true;
        }
        if stops.finished.is_some_and(|test| test(t, x)) {
            *interruption.borrow_mut() = Some(Interruption::Finished);
            return true;
        }
        stops.diverged.is_some_and(|test| test(t, x))
    };
    if let Err(error) = recorder.start() {
        return RunReport {
            end: RunEnd::RecorderFailed(error),
            samples: 0,
            last_sample_s: f64::NAN,
            stats: Stats::default(),
            steps: measured.steps,
        };
    }
    let result = simulate(
        &mut measured,
        model,
        inputs,
        x0,
        &span,
        diverged,
        |t, x, u| {
            if interruption.borrow().is_some() {
                return;
            }
            let y = model.outputs(t, x, u);
            let sample = SampleRef {
                index: samples,
                time_s: t,
                state: x,
                inputs: u,
                outputs: &y,
            };
            match recorder.record(&sample) {
                Ok(()) => {
                    samples += 1;
                    last_sample_s = t;
                }
                Err(error) => *interruption.borrow_mut() = Some(Interruption::Recorder(error)),
            }
        },
    );
    let finished = recorder.finish();
    let end = match (interruption.into_inner(), result) {
        (Some(Interruption::Recorder(error)), _) => RunEnd::RecorderFailed(error),
        (Some(Interruption::Cancelled), Err(error)) => RunEnd::Interrupted {
            t: error_time(&error),
        },
        (Some(Interruption::Cancelled), Ok(_)) => RunEnd::Interrupted { t: spec.duration_s },
        (Some(Interruption::Finished), Err(IntegrationError::Diverged { state, .. })) => {
            RunEnd::Completed { state }
        }
        (Some(Interruption::Finished), Err(error)) => RunEnd::Diverged(error),
        (Some(Interruption::Finished), Ok(state)) => RunEnd::Completed { state },
        (None, Err(error)) => RunEnd::Diverged(error),
        (None, Ok(state)) => RunEnd::Completed { state },
    };
    let end = match (end, finished) {
        (
            RunEnd::Completed { .. } | RunEnd::Diverged(_) | RunEnd::Interrupted { .. },
            Err(error),
        ) => RunEnd::RecorderFailed(error),
        (end, _) => end,
    };
    RunReport {
        end,
        samples,
        last_sample_s,
        stats: measured.inner.stats(),
        steps: measured.steps,
    }
}

/// The time an integration error happened at.
pub fn error_time<const NX: usize>(error: &IntegrationError<NX>) -> f64 {
    match error {
        IntegrationError::NonFiniteState { t, .. }
        | IntegrationError::Diverged { t, .. }
        | IntegrationError::StepSizeTooSmall { t, .. }
        | IntegrationError::SingularIterationMatrix { t, .. } => *t,
        IntegrationError::InvalidSpan { t0, .. } => *t0,
    }
}

/// An integrator that notes the shortest and longest step the wrapped one takes.
struct Measured<G> {
    inner: G,
    steps: StepsTaken,
}

impl<G> Measured<G> {
    fn new(inner: G) -> Self {
        Self {
            inner,
            steps: StepsTaken {
                smallest_s: f64::NAN,
                largest_s: f64::NAN,
            },
        }
    }
}

impl<G: Integrator<NX>, const NX: usize> Integrator<NX> for Measured<G> {
    const DENSE_OUTPUT: bool = G::DENSE_OUTPUT;

    fn step<S: Ode<NX>>(
        &mut self,
        ode: &S,
        t: f64,
        x: &SVector<f64, NX>,
        t_stop: f64,
    ) -> Result<(f64, SVector<f64, NX>), IntegrationError<NX>> {
        let (t_end, x_end) = self.inner.step(ode, t, x, t_stop)?;
        let h = t_end - t;
        // `f64::min`/`max` ignore the NaN the range starts with.
        self.steps.smallest_s = self.steps.smallest_s.min(h);
        self.steps.largest_s = self.steps.largest_s.max(h);
        Ok((t_end, x_end))
    }

    fn interpolate(&self, t: f64) -> Option<SVector<f64, NX>> {
        self.inner.interpolate(t)
    }

    fn restart(&mut self) {
        self.inner.restart();
    }

    fn stats(&self) -> Stats {
        self.inner.stats()
    }
}

/// Why a run stopped early, with the time and the named states: which states became
/// non-finite, and the last finite state by name (the whole state for the other stops).
pub fn describe_stop<M, const NX: usize, const NU: usize, const NY: usize>(
    error: &IntegrationError<NX>,
) -> String
where
    M: Model<NX, NU, NY>,
{
    let (t, state) = match error {
        IntegrationError::NonFiniteState {
            t,
            state,
            last_t,
            last_state,
        } => {
            let bad: Vec<&str> = M::STATE_NAMES
                .iter()
                .zip(state.iter())
                .filter(|(_, value)| !value.is_finite())
                .map(|(name, _)| *name)
                .collect();
            let which = match bad.len() {
                n if n == NX => "every state".to_owned(),
                1..=3 => format!("state `{}`", bad.join("`, `")),
                n => format!("state `{}` and {} more", bad[0], n - 1),
            };
            return format!(
                "{which} became non-finite at t = {t} s; the last finite state, at t = {last_t} s: {}",
                NamedState::<M, NX, NU, NY>::new(last_state)
            );
        }
        IntegrationError::Diverged { t, state }
        | IntegrationError::StepSizeTooSmall { t, state, .. }
        | IntegrationError::SingularIterationMatrix { t, state, .. } => (*t, state),
        IntegrationError::InvalidSpan { .. } => return error.to_string(),
    };
    let reason = match error {
        IntegrationError::Diverged { .. } => "the divergence test fired".to_owned(),
        IntegrationError::StepSizeTooSmall { step, .. } => {
            format!("the step size collapsed to {step:e} s")
        }
        _ => "the iteration matrix became singular".to_owned(),
    };
    format!(
        "{reason} at t = {t} s; state: {}",
        NamedState::<M, NX, NU, NY>::new(state)
    )
}

/// A state printed as `name=value` pairs.
pub struct NamedState<'a, M, const NX: usize, const NU: usize, const NY: usize> {
    state: &'a SVector<f64, NX>,
    model: core::marker::PhantomData<fn() -> M>,
}

impl<'a, M, const NX: usize, const NU: usize, const NY: usize> NamedState<'a, M, NX, NU, NY> {
    /// `state` of model `M`.
    pub fn new(state: &'a SVector<f64, NX>) -> Self {
        Self {
            state,
            model: core::marker::PhantomData,
        }
    }
}

impl<M: Model<NX, NU, NY>, const NX: usize, const NU: usize, const NY: usize> fmt::Display
    for NamedState<'_, M, NX, NU, NY>
{
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (index, (name, value)) in M::STATE_NAMES.iter().zip(self.state.iter()).enumerate() {
            if index > 0 {
                f.write_str(" ")?;
            }
            write!(f, "{name}={value:.6}")?;
        }
        Ok(())
    }
}
