//! `vehicle`: the crate users depend on. It holds the [`Model`] trait that `model!`
//! implements, the math functions generated code calls ([`math`]), and (in progress)
//! integrators, the HMMWV models, manoeuvres and the `hmmwv` program.
//!
//! With `default-features = false` the crate is `no_std` and allocation-free.
#![cfg_attr(not(feature = "std"), no_std)]

pub mod math;
pub mod model;

pub use model::Model;
pub use nalgebra;
