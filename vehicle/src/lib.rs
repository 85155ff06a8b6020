//! `vehicle`: the crate users depend on. It holds the [`Model`] trait that `model!`
//! implements, with the parameter table it carries ([`meta`]) and its object-safe view
//! ([`DynModel`]), the math functions generated code calls ([`math`]), the integrators and
//! simulation driver ([`integrate`]), the manoeuvre inputs ([`maneuver`]), the HMMWV models ([`hmmwv`]),
//! road profiles ([`road`]), ride-signal processing ([`signal`]), the generic run path,
//! CSV and linearisation for any model ([`sim`]) and the command-line building blocks
//! ([`cli`]).
//!
//! With `default-features = false` the crate is `no_std` and allocation-free.
#![cfg_attr(not(feature = "std"), no_std)]

// generated code names this crate `::vehicle`, also inside it
extern crate self as vehicle;

#[cfg(feature = "std")]
pub mod batch;
pub mod c_source;
#[cfg(feature = "std")]
pub mod cli;
pub mod dyn_model;
#[cfg(feature = "std")]
pub mod handling;
pub mod hmmwv;
pub mod integrate;
pub mod maneuver;
pub mod math;
pub mod meta;
pub mod model;
mod params_macro;
pub mod road;
pub mod signal;
pub mod sim;
pub mod tire;

pub use c_source::CSource;
pub use dyn_model::{DynModel, SizeError};
pub use model::Model;
pub use model_macros::model;
pub use nalgebra;

/// Re-exports generated code relies on; not part of the public API.
#[doc(hidden)]
pub mod __private {
    #[cfg(feature = "std")]
    pub use serde;
}
