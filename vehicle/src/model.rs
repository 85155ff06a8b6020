//! The contract between generated models and everything that simulates them.
//!
//! `model!` implements [`Model`] for every declared model: straight-line `rhs`,
//! Jacobians and outputs on fixed-size nalgebra types, with the names and units of
//! states, inputs and outputs as constants. The state, input and output counts are const
//! generic parameters of the trait, so integrators are monomorphised for each model and
//! need no heap.

use nalgebra::{SMatrix, SVector};

/// A model `ẋ = f(t, x, u)`, `y = g(t, x, u)` with exact Jacobians.
///
/// `NX` states, `NU` inputs, `NY` outputs. Implementations never allocate and never
/// panic; a NaN in the result means the state left the model's domain.
pub trait Model<const NX: usize, const NU: usize, const NY: usize> {
    /// The parameter struct (one field per `param`).
    type Params;

    /// The model's name as declared.
    const NAME: &'static str;
    /// The declaration the model was generated from (the `model!` input as text), so
    /// that tools and tests can derive it again at run time
    /// (`model_syntax::parse_model_text`); empty for a model written by hand.
    const SOURCE: &'static str = "";
    /// Names of the states, `x = (q, u)`.
    const STATE_NAMES: [&'static str; NX];
    /// Units of the states.
    const STATE_UNITS: [&'static str; NX];
    /// Names of the inputs.
    const INPUT_NAMES: [&'static str; NU];
    /// Units of the inputs.
    const INPUT_UNITS: [&'static str; NU];
    /// Names of the outputs.
    const OUTPUT_NAMES: [&'static str; NY];
    /// Non-zero entries `(row, column)` of `∂ẋ/∂x`, row-major.
    const JACOBIAN_X_SPARSITY: &'static [(usize, usize)];

    /// The parameters in use.
    fn params(&self) -> &Self::Params;

    /// `ẋ = f(t, x, u)`.
    fn rhs(&self, t: f64, x: &SVector<f64, NX>, u: &SVector<f64, NU>) -> SVector<f64, NX>;

    /// `∂f/∂x`, exact.
    fn jacobian_x(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
    ) -> SMatrix<f64, NX, NX>;

    /// `∂f/∂u`, exact.
    fn jacobian_u(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
    ) -> SMatrix<f64, NX, NU>;

    /// `y = g(t, x, u)` (outputs may use `ẋ`, which is computed inside).
    fn outputs(&self, t: f64, x: &SVector<f64, NX>, u: &SVector<f64, NU>) -> SVector<f64, NY>;
}
