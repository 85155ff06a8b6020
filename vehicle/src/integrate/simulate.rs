//! The simulation driver: integrates a model with its inputs from `t0` to `t1` and
//! hands the state and inputs at evenly spaced output times to a callback.
//!
//! Steps end on every discrete input update (so controllers see exact states and the
//! result does not depend on where the integrator's steps happen to fall) and at `t1`.
//! Methods with dense output step past output times and interpolate; the others end a
//! step on each output time. The callback is the only output channel, so the driver
//! needs neither `std` nor allocation: collect into a `Vec`, write CSV or keep peaks, as
//! the caller likes.

use nalgebra::SVector;

use super::{Driven, Inputs, IntegrationError, Integrator};
use crate::Model;

/// Times of a simulation: from `t0` to `t1`, with output samples every
/// `sample_interval` from `t0` and a last one at `t1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    /// Start time.
    pub t0: f64,
    /// End time.
    pub t1: f64,
    /// Time between output samples.
    pub sample_interval: f64,
}

/// Output times and update instants closer than this fraction of the sample interval
/// count as the same instant, so that rounding never forces a sliver of a step.
const SAME_INSTANT: f64 = 1e-9;

impl Span {
    pub(crate) fn is_valid(&self) -> bool {
        self.t0.is_finite()
            && self.t1.is_finite()
            && self.t0 <= self.t1
            && self.sample_interval > 0.0
            && self.sample_interval.is_finite()
    }

    /// Times closer than this are the same instant.
    pub(crate) fn slack(&self) -> f64 {
        SAME_INSTANT * self.sample_interval
    }

    /// Index of the last sample, the one at `t1`.
    pub fn last_sample(&self) -> u64 {
        let intervals = (self.t1 - self.t0) / self.sample_interval;
        libm::ceil(intervals - SAME_INSTANT) as u64
    }

    /// Time of sample `index`: `t0 + index·sample_interval`, and `t1` for the last.
    pub fn sample_time(&self, index: u64) -> f64 {
        if index >= self.last_sample() {
            self.t1
        } else {
            self.t0 + index as f64 * self.sample_interval
        }
    }
}

/// Integrates `model` driven by `inputs` from `x0` over `span` with `integrator`.
///
/// `on_sample(t, x, u)` receives every output sample, including `t0` and `t1`; at an
/// instant where the inputs update, `u` is the updated value.
/// `diverged(t, x)` is asked after every step; when it answers `true`, or when a step
/// produces a NaN or infinite state, the simulation stops with the time and the state.
/// Returns the state at `t1`.
pub fn simulate<G, M, I, const NX: usize, const NU: usize, const NY: usize>(
    integrator: &mut G,
    model: &M,
    inputs: &mut I,
    x0: SVector<f64, NX>,
    span: &Span,
    diverged: impl Fn(f64, &SVector<f64, NX>) -> bool,
    mut on_sample: impl FnMut(f64, &SVector<f64, NX>, &SVector<f64, NU>),
) -> Result<SVector<f64, NX>, IntegrationError<NX>>
where
    G: Integrator<NX>,
    M: Model<NX, NU, NY>,
    I: Inputs<NX, NU>,
{
    if !span.is_valid() {
        return Err(IntegrationError::InvalidSpan {
            t0: span.t0,
            t1: span.t1,
            sample_interval: span.sample_interval,
        });
    }
    let slack = span.slack();
    let (mut t, mut x) = (span.t0, x0);
    check_state(t, &x, (t, &x), &diverged)?;
    integrator.restart();
    update_if_due(inputs, t, &x, slack);
    on_sample(t, &x, &inputs.at(t, &x));
    let mut next_sample = 1;
    while t < span.t1 {
        let stop = step_stop(
            span,
            inputs.next_update(),
            t,
            span.sample_time(next_sample),
            G::DENSE_OUTPUT,
        );
        let (t_end, x_end) = integrator.step(&Driven::new(model, &*inputs), t, &x, stop)?;
        check_state(t_end, &x_end, (t, &x), &diverged)?;
        while span.sample_time(next_sample) < t_end - slack {
            let t_sample = span.sample_time(next_sample);
            let x_sample = integrator
                .interpolate(t_sample)
                .expect("only an integrator with DENSE_OUTPUT steps past an output time");
            on_sample(t_sample, &x_sample, &inputs.at(t_sample, &x_sample));
            next_sample += 1;
        }
        (t, x) = (t_end, x_end);
        if update_if_due(inputs, t, &x, slack) {
            integrator.restart();
        }
        if next_sample <= span.last_sample() && span.sample_time(next_sample) <= t + slack {
            on_sample(span.sample_time(next_sample), &x, &inputs.at(t, &x));
            next_sample += 1;
        }
    }
    Ok(x)
}

/// Where the next step must end at the latest: `t1`, the next input update, and without
/// dense output the next sample.
fn step_stop(span: &Span, next_update: f64, t: f64, next_sample: f64, dense_output: bool) -> f64 {
    // An update that failed to reschedule itself later must not stall the loop.
    let hard_stop = if next_update > t + span.slack() {
        span.t1.min(next_update)
    } else {
        span.t1
    };
    if dense_output {
        hard_stop
    } else {
        hard_stop.min(next_sample)
    }
}

/// The error for a state `x` at `t` that is not finite or that `diverged` flags; `last`
/// is the time and state the step to it began from.
fn check_state<const NX: usize>(
    t: f64,
    x: &SVector<f64, NX>,
    last: (f64, &SVector<f64, NX>),
    diverged: impl Fn(f64, &SVector<f64, NX>) -> bool,
) -> Result<(), IntegrationError<NX>> {
    if !x.iter().all(|value| value.is_finite()) {
        Err(IntegrationError::NonFiniteState {
            t,
            state: *x,
            last_t: last.0,
            last_state: *last.1,
        })
    } else if diverged(t, x) {
        Err(IntegrationError::Diverged { t, state: *x })
    } else {
        Ok(())
    }
}

/// Performs the inputs' discrete update when it is due at `t`; whether it was.
fn update_if_due<I: Inputs<NX, NU>, const NX: usize, const NU: usize>(
    inputs: &mut I,
    t: f64,
    x: &SVector<f64, NX>,
    slack: f64,
) -> bool {
    let due = inputs.next_update() <= t + slack;
    if due {
        inputs.update(t, x);
    }
    due
}
