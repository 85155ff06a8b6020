//! Handling procedures for any model whose signals are mapped to [`Roles`]: steady
//! cornering [`trim`] and the standard tests built on it, each handing back a
//! [`Report`] (metrics, table, plot) written as CSV, TOML and PNG side by side.
//!
//! - [`steady_state_circle`]: ISO 4138 steady-state circular driving (constant speed,
//!   from trim; [`ramp_steer_circle`], the slow ramp steer): understeer, sideslip and
//!   roll gradients, limit lateral acceleration;
//! - [`step_steer`]: ISO 7401 step steer to a trimmed steady lateral acceleration:
//!   response and peak times and overshoot of yaw rate and lateral acceleration;
//! - [`frequency_response`]: ISO 7401 frequency response of the exact linearisation;
//! - [`sine_dwell`]: sine with dwell (FMVSS 126 / UN R13-H): yaw-rate ratios and
//!   lateral displacement against their limits;
//! - [`fishhook`]: the NHTSA fishhook with roll-rate-timed dwell: load transfer per
//!   axle, wheel lift, beside the [`static_stability_factor`].

mod fishhook;
mod frequency;
mod iso4138;
mod iso7401;
mod report;
mod roles;
mod sine_dwell;
mod trim;

pub use fishhook::{
    fishhook, static_stability_factor, Fishhook, FishhookError, FishhookSpec, FIXED_DWELL_S,
    HOLD_S, LIFT_FRACTION,
};
pub use frequency::{
    frequency_response, FrequencyError, FrequencyResponse, FrequencySpec, MAX_FREQUENCIES,
};
pub use iso4138::{
    ramp_steer_circle, steady_state_circle, Circle, CircleError, CirclePoint, CircleSpec,
    RampSteerSpec, LINEAR_RANGE_G, MAX_POINTS, SPEED_HOLD_RATE, STANDARD_GRAVITY,
};
pub use iso7401::{
    step_response, step_steer, StepResponse, StepSteer, StepSteerError, StepSteerSpec, MAX_STEPS,
};
pub use report::{Metric, Report, WriteError};
pub use roles::{Handling, Roles, Signal, Steer, SteerRatio};
pub use sine_dwell::{
    sine_dwell, sine_with_dwell, steer_duration, SineDwell, SineDwellError, SineDwellRun,
    SineDwellSpec, DWELL_S, FREQUENCY_HZ, LATERAL_DISPLACEMENT_LIMITS_M, YAW_RATE_RATIO_LIMITS,
};
pub use trim::{
    states_that_matter, trim, Trim, TrimError, TrimSpec, TrimTarget, MAX_TRIM_ITERATIONS,
    TRIM_TOLERANCE,
};
