//! A summary of the state when a run stopped early (the runs themselves are written by
//! `recording`).

use vehicle::hmmwv::study::{VehicleModel, NX};
use vehicle::integrate::IntegrationError;

/// Why a run stopped, with the time and the named states.
pub fn stop_summary<M: VehicleModel>(error: &IntegrationError<NX>) -> String {
    let (t, state) = match error {
        IntegrationError::NonFiniteState { t, state }
        | IntegrationError::Diverged { t, state }
        | IntegrationError::StepSizeTooSmall { t, state, .. }
        | IntegrationError::SingularIterationMatrix { t, state, .. } => (*t, state),
        IntegrationError::InvalidSpan { .. } => return error.to_string(),
    };
    let reason = match error {
        IntegrationError::NonFiniteState { .. } => "the state became non-finite",
        IntegrationError::Diverged { .. } => "the sideslip exceeded its limit",
        IntegrationError::StepSizeTooSmall { .. } => "the step size collapsed",
        _ => "the iteration matrix became singular",
    };
    let states: Vec<String> = M::STATE_NAMES
        .iter()
        .zip(state.iter())
        .map(|(name, value)| format!("{name}={value:.4}"))
        .collect();
    format!("{reason} at t = {t:.4} s; state: {}", states.join(" "))
}
