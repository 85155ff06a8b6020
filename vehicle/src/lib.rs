//! `vehicle`: the crate users depend on. It holds the [`Model`] trait that `model!`
//! implements, the math functions generated code calls ([`math`]), the integrators and
//! simulation driver ([`integrate`]), the manoeuvre inputs ([`maneuver`]), and (in
//! progress) the HMMWV models and the `hmmwv` program.
//!
//! With `default-features = false` the crate is `no_std` and allocation-free.
#![cfg_attr(not(feature = "std"), no_std)]

pub mod integrate;
pub mod maneuver;
pub mod math;
pub mod model;

pub use model::Model;
pub use nalgebra;
