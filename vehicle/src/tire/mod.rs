//! Tire models beyond the study's Calspan and Dugoff laws: the Magic Formula as DSL
//! functions ([`magic_formula`]) and the reader of its property files ([`tir`]).

pub mod magic_formula;
#[cfg(feature = "std")]
pub mod tir;

pub use magic_formula::{MagicFormulaTire, MagicFormulaTireParams};
