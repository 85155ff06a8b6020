//! Handling procedures for any model whose signals are mapped to [`Roles`]: steady
//! cornering [`trim`] and the standard tests built on it.

mod roles;
mod trim;

pub use roles::{Handling, Roles, Signal, Steer, SteerRatio};
pub use trim::{
    states_that_matter, trim, Trim, TrimError, TrimSpec, TrimTarget, MAX_TRIM_ITERATIONS,
    TRIM_TOLERANCE,
};
