//! [`DynModel`]: any generated model behind one object-safe trait, with its sizes as
//! values and its functions on slices, for tools that cannot be generic over const
//! sizes (a command line choosing a model at run time, the C ABI, an FMU, Python).
//!
//! `model!` implements it for every model it generates (through [`__dyn_model!`],
//! which forwards to the model's [`Model`](crate::Model) implementation), so a
//! `&mut dyn DynModel` reaches every function and every name of any declared model.
//! Matrices are dense row-major. `no_std`, no allocation.

use core::fmt;

use crate::meta::{ParamError, ParamInfo};

/// A slice of the wrong length was passed to a [`DynModel`] function; nothing was
/// written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SizeError {
    /// Which argument (`"x"`, `"u"`, `"out"`).
    pub argument: &'static str,
    /// The length the model needs.
    pub expected: usize,
    /// The length given.
    pub found: usize,
}

impl fmt::Display for SizeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "`{}` has {} values where the model needs {}",
            self.argument, self.found, self.expected
        )
    }
}

/// A model with its sizes known at run time; see the module documentation.
pub trait DynModel {
    /// The model's name as declared.
    fn name(&self) -> &'static str;
    /// Number of states.
    fn nx(&self) -> usize;
    /// Number of inputs.
    fn nu(&self) -> usize;
    /// Number of outputs.
    fn ny(&self) -> usize;
    /// Names of the states.
    fn state_names(&self) -> &'static [&'static str];
    /// Units of the states.
    fn state_units(&self) -> &'static [&'static str];
    /// Doc comments of the states.
    fn state_docs(&self) -> &'static [&'static str];
    /// Names of the inputs.
    fn input_names(&self) -> &'static [&'static str];
    /// Units of the inputs.
    fn input_units(&self) -> &'static [&'static str];
    /// Doc comments of the inputs.
    fn input_docs(&self) -> &'static [&'static str];
    /// Names of the outputs.
    fn output_names(&self) -> &'static [&'static str];
    /// Units of the outputs.
    fn output_units(&self) -> &'static [&'static str];
    /// Doc comments of the outputs.
    fn output_docs(&self) -> &'static [&'static str];
    /// The parameter table ([`Model::PARAMS`](crate::Model::PARAMS)).
    fn param_table(&self) -> &'static [ParamInfo];
    /// The declaration's hash ([`Model::SOURCE_HASH`](crate::Model::SOURCE_HASH)).
    fn source_hash(&self) -> u64;
    /// The declaration as text.
    fn source(&self) -> &'static str;
    /// The generator's version.
    fn generator_version(&self) -> &'static str;
    /// The C99 header and source ([`Model::C_SOURCE`](crate::Model::C_SOURCE)).
    fn c_source(&self) -> Option<crate::CSource>;
    /// Non-zero entries of `∂f/∂x`.
    fn jacobian_x_sparsity(&self) -> &'static [(usize, usize)];
    /// Non-zero entries of `∂f/∂u`.
    fn jacobian_u_sparsity(&self) -> &'static [(usize, usize)];
    /// Non-zero entries of `∂g/∂x`.
    fn output_jacobian_x_sparsity(&self) -> &'static [(usize, usize)];
    /// Non-zero entries of `∂g/∂u`.
    fn output_jacobian_u_sparsity(&self) -> &'static [(usize, usize)];
    /// [`Model::JACOBIAN_P_SPARSITY`](crate::Model::JACOBIAN_P_SPARSITY).
    fn jacobian_p_sparsity(&self) -> &'static [(usize, usize)];
    /// [`Model::OUTPUT_JACOBIAN_P_SPARSITY`](crate::Model::OUTPUT_JACOBIAN_P_SPARSITY).
    fn output_jacobian_p_sparsity(&self) -> &'static [(usize, usize)];
    /// `∂f/∂p` row-major (`nx` rows, one column per parameter of the table).
    fn jacobian_p_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError>;
    /// `∂g/∂p` row-major (`ny` rows, one column per parameter of the table).
    fn output_jacobian_p_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError>;
    /// The value of parameter `name`.
    fn param_value(&self, name: &str) -> Option<f64>;
    /// Sets parameter `name`, checked against the table.
    fn set_param_value(&mut self, name: &str, value: f64) -> Result<(), ParamError>;
    /// `ẋ = f(t, x, u)` into `out` (`nx` values).
    fn rhs_into(&self, t: f64, x: &[f64], u: &[f64], out: &mut [f64]) -> Result<(), SizeError>;
    /// `∂f/∂x` into `out` (`nx · nx` values, row-major).
    fn jacobian_x_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError>;
    /// `∂f/∂u` into `out` (`nx · nu` values, row-major).
    /// The non-zero entries of `∂f/∂x` in the order of [`Self::jacobian_x_sparsity`]
    /// (row-major), the structural zeros never written: `out` has one value per entry of
    /// the pattern.
    fn jacobian_x_values_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError>;
    fn jacobian_u_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError>;
    /// `y = g(t, x, u)` into `out` (`ny` values).
    fn outputs_into(&self, t: f64, x: &[f64], u: &[f64], out: &mut [f64]) -> Result<(), SizeError>;
    /// `∂g/∂x` into `out` (`ny · nx` values, row-major).
    fn output_jacobian_x_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError>;
    /// `∂g/∂u` into `out` (`ny · nu` values, row-major).
    fn output_jacobian_u_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), SizeError>;
}

/// `Ok` if `slice` has `expected` values.
#[doc(hidden)]
pub fn check_len(argument: &'static str, slice: &[f64], expected: usize) -> Result<(), SizeError> {
    if slice.len() == expected {
        Ok(())
    } else {
        Err(SizeError {
            argument,
            expected,
            found: slice.len(),
        })
    }
}

/// Implements [`DynModel`] for a generated model by forwarding to its `Model<NX, NU, NY>`
/// implementation; `model!` invokes it, it is not meant to be written by hand.
#[doc(hidden)]
#[macro_export]
macro_rules! __dyn_model {
    ($model:ty, $nx:literal, $nu:literal, $ny:literal) => {
        impl $crate::DynModel for $model {
            fn name(&self) -> &'static str {
                <Self as $crate::Model<$nx, $nu, $ny>>::NAME
            }
            fn nx(&self) -> usize {
                $nx
            }
            fn nu(&self) -> usize {
                $nu
            }
            fn ny(&self) -> usize {
                $ny
            }
            fn state_names(&self) -> &'static [&'static str] {
                &<Self as $crate::Model<$nx, $nu, $ny>>::STATE_NAMES
            }
            fn state_units(&self) -> &'static [&'static str] {
                &<Self as $crate::Model<$nx, $nu, $ny>>::STATE_UNITS
            }
            fn state_docs(&self) -> &'static [&'static str] {
                &<Self as $crate::Model<$nx, $nu, $ny>>::STATE_DOCS
            }
            fn input_names(&self) -> &'static [&'static str] {
                &<Self as $crate::Model<$nx, $nu, $ny>>::INPUT_NAMES
            }
            fn input_units(&self) -> &'static [&'static str] {
                &<Self as $crate::Model<$nx, $nu, $ny>>::INPUT_UNITS
            }
            fn input_docs(&self) -> &'static [&'static str] {
                &<Self as $crate::Model<$nx, $nu, $ny>>::INPUT_DOCS
            }
            fn output_names(&self) -> &'static [&'static str] {
                &<Self as $crate::Model<$nx, $nu, $ny>>::OUTPUT_NAMES
            }
            fn output_units(&self) -> &'static [&'static str] {
                &<Self as $crate::Model<$nx, $nu, $ny>>::OUTPUT_UNITS
            }
            fn output_docs(&self) -> &'static [&'static str] {
                &<Self as $crate::Model<$nx, $nu, $ny>>::OUTPUT_DOCS
            }
            fn param_table(&self) -> &'static [$crate::meta::ParamInfo] {
                <Self as $crate::Model<$nx, $nu, $ny>>::PARAMS
            }
            fn source_hash(&self) -> u64 {
                <Self as $crate::Model<$nx, $nu, $ny>>::SOURCE_HASH
            }
            fn source(&self) -> &'static str {
                <Self as $crate::Model<$nx, $nu, $ny>>::SOURCE
            }
            fn generator_version(&self) -> &'static str {
                <Self as $crate::Model<$nx, $nu, $ny>>::GENERATOR_VERSION
            }
            fn c_source(&self) -> ::core::option::Option<$crate::CSource> {
                <Self as $crate::Model<$nx, $nu, $ny>>::C_SOURCE
            }
            fn jacobian_x_sparsity(&self) -> &'static [(usize, usize)] {
                <Self as $crate::Model<$nx, $nu, $ny>>::JACOBIAN_X_SPARSITY
            }
            fn jacobian_u_sparsity(&self) -> &'static [(usize, usize)] {
                <Self as $crate::Model<$nx, $nu, $ny>>::JACOBIAN_U_SPARSITY
            }
            fn output_jacobian_x_sparsity(&self) -> &'static [(usize, usize)] {
                <Self as $crate::Model<$nx, $nu, $ny>>::OUTPUT_JACOBIAN_X_SPARSITY
            }
            fn output_jacobian_u_sparsity(&self) -> &'static [(usize, usize)] {
                <Self as $crate::Model<$nx, $nu, $ny>>::OUTPUT_JACOBIAN_U_SPARSITY
            }
            fn jacobian_p_sparsity(&self) -> &'static [(usize, usize)] {
                <Self as $crate::Model<$nx, $nu, $ny>>::JACOBIAN_P_SPARSITY
            }
            fn output_jacobian_p_sparsity(&self) -> &'static [(usize, usize)] {
                <Self as $crate::Model<$nx, $nu, $ny>>::OUTPUT_JACOBIAN_P_SPARSITY
            }
            fn jacobian_p_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                out: &mut [f64],
            ) -> ::core::result::Result<(), $crate::SizeError> {
                $crate::__dyn_model!(@sensitivities self, jacobian_p, t, x, u, out, $nx, $nu, $ny, $nx)
            }
            fn output_jacobian_p_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                out: &mut [f64],
            ) -> ::core::result::Result<(), $crate::SizeError> {
                $crate::__dyn_model!(@sensitivities self, output_jacobian_p, t, x, u, out, $nx, $nu, $ny, $ny)
            }
            fn param_value(&self, name: &str) -> ::core::option::Option<f64> {
                <Self as $crate::Model<$nx, $nu, $ny>>::param(self, name)
            }
            fn set_param_value(
                &mut self,
                name: &str,
                value: f64,
            ) -> ::core::result::Result<(), $crate::meta::ParamError> {
                <Self as $crate::Model<$nx, $nu, $ny>>::set_param(self, name, value)
            }
            fn rhs_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                out: &mut [f64],
            ) -> ::core::result::Result<(), $crate::SizeError> {
                $crate::__dyn_model!(@eval self, rhs, t, x, u, out, $nx, $nu, $ny, $nx)
            }
            fn jacobian_x_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                out: &mut [f64],
            ) -> ::core::result::Result<(), $crate::SizeError> {
                $crate::__dyn_model!(@eval self, jacobian_x, t, x, u, out, $nx, $nu, $ny, $nx * $nx)
            }
            fn jacobian_x_values_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                out: &mut [f64],
            ) -> ::core::result::Result<(), $crate::SizeError> {
                $crate::dyn_model::check_len("x", x, $nx)?;
                $crate::dyn_model::check_len("u", u, $nu)?;
                let found = out.len();
                let values = <&mut [f64; <$model>::JACOBIAN_X_NNZ]>::try_from(out).map_err(|_| {
                    $crate::SizeError {
                        argument: "out",
                        expected: <$model>::JACOBIAN_X_NNZ,
                        found,
                    }
                })?;
                let x = $crate::nalgebra::SVector::<f64, $nx>::from_column_slice(x);
                let u = $crate::nalgebra::SVector::<f64, $nu>::from_column_slice(u);
                <$model>::jacobian_x_values(self, t, &x, &u, values);
                Ok(())
            }
            fn jacobian_u_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                out: &mut [f64],
            ) -> ::core::result::Result<(), $crate::SizeError> {
                $crate::__dyn_model!(@eval self, jacobian_u, t, x, u, out, $nx, $nu, $ny, $nx * $nu)
            }
            fn outputs_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                out: &mut [f64],
            ) -> ::core::result::Result<(), $crate::SizeError> {
                $crate::__dyn_model!(@eval self, outputs, t, x, u, out, $nx, $nu, $ny, $ny)
            }
            fn output_jacobian_x_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                out: &mut [f64],
            ) -> ::core::result::Result<(), $crate::SizeError> {
                $crate::__dyn_model!(@eval self, output_jacobian_x, t, x, u, out, $nx, $nu, $ny, $ny * $nx)
            }
            fn output_jacobian_u_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                out: &mut [f64],
            ) -> ::core::result::Result<(), $crate::SizeError> {
                $crate::__dyn_model!(@eval self, output_jacobian_u, t, x, u, out, $nx, $nu, $ny, $ny * $nu)
            }
        }
    };
    (@sensitivities $self:ident, $function:ident, $t:ident, $x:ident, $u:ident, $out:ident, $nx:literal, $nu:literal, $ny:literal, $rows:expr) => {{
        $crate::dyn_model::check_len("x", $x, $nx)?;
        $crate::dyn_model::check_len("u", $u, $nu)?;
        let columns = <Self as $crate::Model<$nx, $nu, $ny>>::PARAMS.len();
        $crate::dyn_model::check_len("out", $out, $rows * columns)?;
        let x = $crate::nalgebra::SVector::<f64, $nx>::from_column_slice($x);
        let u = $crate::nalgebra::SVector::<f64, $nu>::from_column_slice($u);
        <Self as $crate::Model<$nx, $nu, $ny>>::$function($self, $t, &x, &u, $out)
    }};
    (@eval $self:ident, $function:ident, $t:ident, $x:ident, $u:ident, $out:ident, $nx:literal, $nu:literal, $ny:literal, $len:expr) => {{
        $crate::dyn_model::check_len("x", $x, $nx)?;
        $crate::dyn_model::check_len("u", $u, $nu)?;
        $crate::dyn_model::check_len("out", $out, $len)?;
        let x = $crate::nalgebra::SVector::<f64, $nx>::from_column_slice($x);
        let u = $crate::nalgebra::SVector::<f64, $nu>::from_column_slice($u);
        let value = <Self as $crate::Model<$nx, $nu, $ny>>::$function($self, $t, &x, &u);
        // nalgebra stores column-major; the slices are row-major
        let columns = value.ncols();
        for (k, slot) in $out.iter_mut().enumerate() {
            *slot = value[(k / columns, k % columns)];
        }
        Ok(())
    }};
}
