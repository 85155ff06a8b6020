//! Why an integration stopped early. The error carries the time and the state, so a
//! caller can report where the model left its domain without having logged every step.

use core::fmt;

use nalgebra::SVector;

/// An integration that could not reach its end time.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrationError<const NX: usize> {
    /// A step produced a NaN or infinite state component at `t` (`state`); the step
    /// began at `last_t` from `last_state`, the last finite state (for a non-finite
    /// initial state, `t` and that state).
    NonFiniteState {
        t: f64,
        state: SVector<f64, NX>,
        last_t: f64,
        last_state: SVector<f64, NX>,
    },
    /// The caller's divergence test flagged the state at `t`.
    Diverged { t: f64, state: SVector<f64, NX> },
    /// The adaptive step size fell below what the time resolution at `t` allows; the
    /// state is the last accepted one.
    StepSizeTooSmall {
        t: f64,
        step: f64,
        state: SVector<f64, NX>,
    },
    /// `I − hγJ` was singular for the fixed step `step` at `t`.
    SingularIterationMatrix {
        t: f64,
        step: f64,
        state: SVector<f64, NX>,
    },
    /// The time span is empty or reversed, or the sample interval is not positive.
    InvalidSpan {
        t0: f64,
        t1: f64,
        sample_interval: f64,
    },
}

impl<const NX: usize> fmt::Display for IntegrationError<NX> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteState {
                t,
                state,
                last_t,
                last_state,
            } => {
                write!(f, "the state became non-finite at t = {t} s: ")?;
                write_state(f, state)?;
                if last_t != t {
                    write!(f, "; the last finite state, at t = {last_t} s: ")?;
                    write_state(f, last_state)?;
                }
                Ok(())
            }
            Self::Diverged { t, state } => {
                write!(f, "the divergence test fired at t = {t} s: ")?;
                write_state(f, state)
            }
            Self::StepSizeTooSmall { t, step, state } => {
                write!(
                    f,
                    "the step size fell to {step} s at t = {t} s (the model may leave its domain \
                     there, or be too stiff for an explicit method); the last accepted state is "
                )?;
                write_state(f, state)
            }
            Self::SingularIterationMatrix { t, step, state } => {
                write!(
                    f,
                    "I - h*gamma*J is singular for h = {step} s at t = {t} s; try another step size; state "
                )?;
                write_state(f, state)
            }
            Self::InvalidSpan { t0, t1, sample_interval } => write!(
                f,
                "invalid time span: t0 = {t0} s, t1 = {t1} s, sample interval = {sample_interval} s; \
                 need t0 <= t1 and a positive sample interval"
            ),
        }
    }
}

#[cfg(feature = "std")]
impl<const NX: usize> std::error::Error for IntegrationError<NX> {}

fn write_state<const NX: usize>(
    f: &mut fmt::Formatter<'_>,
    state: &SVector<f64, NX>,
) -> fmt::Result {
    f.write_str("x = [")?;
    for (index, value) in state.iter().enumerate() {
        if index > 0 {
            f.write_str(", ")?;
        }
        write!(f, "{value}")?;
    }
    f.write_str("]")
}
