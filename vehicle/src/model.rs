//! The contract between generated models and everything that simulates them.
//!
//! `model!` implements [`Model`] for every declared model: straight-line `rhs`,
//! Jacobians and outputs on fixed-size nalgebra types, with the names and units of
//! states, inputs and outputs as constants. The state, input and output counts are const
//! generic parameters of the trait, so integrators are monomorphised for each model and
//! need no heap. Each function also has an `_into` form writing into the caller's
//! vector or matrix.

use nalgebra::{SMatrix, SVector};

use crate::meta::{ParamError, ParamInfo};
use crate::SizeError;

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
    /// A hash of [`Self::SOURCE`] (64-bit FNV-1a), so that a binary, a description file
    /// or a result can name the declaration it came from.
    const SOURCE_HASH: u64 = crate::meta::source_hash(Self::SOURCE);
    /// The version of the generator that wrote the model.
    const GENERATOR_VERSION: &'static str = "";
    /// Names of the states, `x = (q, u)`.
    const STATE_NAMES: [&'static str; NX];
    /// Units of the states.
    const STATE_UNITS: [&'static str; NX];
    /// Doc comments of the states (of the coordinate or speed they are); empty for a
    /// model written by hand that does not give them.
    const STATE_DOCS: [&'static str; NX] = [""; NX];
    /// Names of the inputs.
    const INPUT_NAMES: [&'static str; NU];
    /// Units of the inputs.
    const INPUT_UNITS: [&'static str; NU];
    /// Doc comments of the inputs.
    const INPUT_DOCS: [&'static str; NU] = [""; NU];
    /// Names of the outputs.
    const OUTPUT_NAMES: [&'static str; NY];
    /// Units of the outputs, from the dimension of each output's expression (empty for
    /// a model written by hand that does not give them).
    const OUTPUT_UNITS: [&'static str; NY] = [""; NY];
    /// Doc comments of the outputs.
    const OUTPUT_DOCS: [&'static str; NY] = [""; NY];
    /// The parameter table, in declaration order: names, units, docs, defaults, ranges
    /// and choices. The only table of allowed values: [`Self::set_param`] checks it.
    /// Empty for a model written by hand without named parameters.
    const PARAMS: &'static [ParamInfo] = &[];
    /// Non-zero entries `(row, column)` of `∂ẋ/∂x`, row-major.
    const JACOBIAN_X_SPARSITY: &'static [(usize, usize)];
    /// Non-zero entries of `∂ẋ/∂u`, row-major.
    const JACOBIAN_U_SPARSITY: &'static [(usize, usize)];
    /// Non-zero entries of `∂y/∂x`, row-major.
    const OUTPUT_JACOBIAN_X_SPARSITY: &'static [(usize, usize)];
    /// Non-zero entries of `∂y/∂u`, row-major.
    const OUTPUT_JACOBIAN_U_SPARSITY: &'static [(usize, usize)];
    /// Non-zero entries `(state, parameter)` of `∂ẋ/∂p`, row-major, the parameter an
    /// index into [`Self::PARAMS`] (empty for a model without named parameters).
    const JACOBIAN_P_SPARSITY: &'static [(usize, usize)] = &[];
    /// Non-zero entries `(output, parameter)` of `∂y/∂p`, row-major.
    const OUTPUT_JACOBIAN_P_SPARSITY: &'static [(usize, usize)] = &[];
    /// The model's C99 header and source, printed from the same schedules as these
    /// functions; `None` for a model written by hand.
    const C_SOURCE: Option<crate::CSource> = None;

    /// The parameters in use.
    fn params(&self) -> &Self::Params;

    /// The value of parameter `name`, if the model has it (a model without named
    /// parameters has none).
    fn param(&self, name: &str) -> Option<f64> {
        let _ = name;
        None
    }

    /// Sets parameter `name` to `value` if [`Self::PARAMS`] allows it (finite, inside
    /// its range, one of its choices); otherwise nothing changes. A model without named
    /// parameters knows no name.
    fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let _ = (name, value);
        Err(ParamError::Unknown)
    }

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

    /// `∂g/∂x`, exact (through `ẋ` where an output uses it).
    fn output_jacobian_x(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
    ) -> SMatrix<f64, NY, NX>;

    /// `∂g/∂u`, exact: the direct feedthrough.
    fn output_jacobian_u(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
    ) -> SMatrix<f64, NY, NU>;

    /// `ẋ = f(t, x, u)` written into `res`, every entry (zeros included) overwritten, so that no
    /// result is returned by value. Generated models compute here and `rhs` wraps it;
    /// the default calls `rhs`.
    fn rhs_into(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        res: &mut SVector<f64, NX>,
    ) {
        *res = self.rhs(t, x, u);
    }

    /// `∂f/∂x` written into `res`, every entry (zeros included) overwritten, so that no
    /// result is returned by value. Generated models compute here and `jacobian_x` wraps it;
    /// the default calls `jacobian_x`.
    fn jacobian_x_into(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        res: &mut SMatrix<f64, NX, NX>,
    ) {
        *res = self.jacobian_x(t, x, u);
    }

    /// `∂f/∂u` written into `res`, every entry (zeros included) overwritten, so that no
    /// result is returned by value. Generated models compute here and `jacobian_u` wraps it;
    /// the default calls `jacobian_u`.
    fn jacobian_u_into(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        res: &mut SMatrix<f64, NX, NU>,
    ) {
        *res = self.jacobian_u(t, x, u);
    }

    /// `y = g(t, x, u)` written into `res`, every entry (zeros included) overwritten, so that no
    /// result is returned by value. Generated models compute here and `outputs` wraps it;
    /// the default calls `outputs`.
    fn outputs_into(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        res: &mut SVector<f64, NY>,
    ) {
        *res = self.outputs(t, x, u);
    }

    /// `∂g/∂x` written into `res`, every entry (zeros included) overwritten, so that no
    /// result is returned by value. Generated models compute here and `output_jacobian_x` wraps it;
    /// the default calls `output_jacobian_x`.
    fn output_jacobian_x_into(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        res: &mut SMatrix<f64, NY, NX>,
    ) {
        *res = self.output_jacobian_x(t, x, u);
    }

    /// `∂g/∂u` written into `res`, every entry (zeros included) overwritten, so that no
    /// result is returned by value. Generated models compute here and `output_jacobian_u` wraps it;
    /// the default calls `output_jacobian_u`.
    fn output_jacobian_u_into(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        res: &mut SMatrix<f64, NY, NU>,
    ) {
        *res = self.output_jacobian_u(t, x, u);
    }

    /// `∂f/∂p`, exact: the sensitivities of `ẋ` to the parameters, row-major into `res`
    /// (`NX` rows, one column per entry of [`Self::PARAMS`]), every entry overwritten;
    /// refused with nothing written unless `res` has `NX × PARAMS.len()` values.
    /// Generated models compute it; the default is that of a model without named
    /// parameters (an empty `PARAMS`, so nothing to write).
    fn jacobian_p(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        res: &mut [f64],
    ) -> Result<(), SizeError> {
        let _ = (t, x, u);
        crate::dyn_model::check_len("res", res, NX * Self::PARAMS.len())?;
        res.fill(0.0);
        Ok(())
    }

    /// `∂g/∂p`, exact (through `ẋ` where an output uses it), row-major into `res`
    /// (`NY` rows, one column per entry of [`Self::PARAMS`]); as [`Self::jacobian_p`].
    fn output_jacobian_p(
        &self,
        t: f64,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        res: &mut [f64],
    ) -> Result<(), SizeError> {
        let _ = (t, x, u);
        crate::dyn_model::check_len("res", res, NY * Self::PARAMS.len())?;
        res.fill(0.0);
        Ok(())
    }
}
