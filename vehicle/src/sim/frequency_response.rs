//! The frequency response of a model linearised about a state: `A = ∂f/∂x`,
//! `B = ∂f/∂u`, `C = ∂y/∂x` and `D = ∂y/∂u` from the model's exact Jacobians, and
//! `H(jω) = C (jωI − A)⁻¹ B + D` for one input and one output.

use nalgebra::{Complex, Const, DimMin, SMatrix, SVector};

use crate::Model;

/// A linearised model `ẋ = A x + B u`, `y = C x + D u` (deviations from the point).
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpace<const NX: usize, const NU: usize, const NY: usize> {
    /// `∂f/∂x`.
    pub a: SMatrix<f64, NX, NX>,
    /// `∂f/∂u`.
    pub b: SMatrix<f64, NX, NU>,
    /// `∂y/∂x`.
    pub c: SMatrix<f64, NY, NX>,
    /// `∂y/∂u`.
    pub d: SMatrix<f64, NY, NU>,
}

impl<const NX: usize, const NU: usize, const NY: usize> StateSpace<NX, NU, NY>
where
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    /// `model` linearised at state `x` and inputs `u` (time 0).
    pub fn of<M: Model<NX, NU, NY>>(model: &M, x: &SVector<f64, NX>, u: &SVector<f64, NU>) -> Self {
        Self {
            a: model.jacobian_x(0.0, x, u),
            b: model.jacobian_u(0.0, x, u),
            c: model.output_jacobian_x(0.0, x, u),
            d: model.output_jacobian_u(0.0, x, u),
        }
    }

    /// `H(j2πf)` from input `input` to output `output`; `None` if `j2πf` is an
    /// eigenvalue of `A`.
    pub fn response(&self, output: usize, input: usize, frequency_hz: f64) -> Option<Complex<f64>> {
        let x = self.state_responses(input, frequency_hz)?;
        let response = (0..NX)
            .map(|k| x[k] * self.c[(output, k)])
            .fold(Complex::new(self.d[(output, input)], 0.0), |sum, term| {
                sum + term
            });
        Some(response)
    }

    /// `H(j2πf)` from input `input` to state `state`; `None` if `j2πf` is an eigenvalue
    /// of `A`.
    pub fn state_response(
        &self,
        state: usize,
        input: usize,
        frequency_hz: f64,
    ) -> Option<Complex<f64>> {
        Some(self.state_responses(input, frequency_hz)?[state])
    }

    /// `(j2πf I − A)⁻¹ B` for input `input`.
    fn state_responses(
        &self,
        input: usize,
        frequency_hz: f64,
    ) -> Option<SVector<Complex<f64>, NX>> {
        let omega = core::f64::consts::TAU * frequency_hz;
        let to_complex = |value: &f64| Complex::new(*value, 0.0);
        let mut shifted: SMatrix<Complex<f64>, NX, NX> = self.a.map(|value| -to_complex(&value));
        for k in 0..NX {
            shifted[(k, k)] += Complex::new(0.0, omega);
        }
        let mut x: SVector<Complex<f64>, NX> = self.b.column(input).map(|value| to_complex(&value));
        shifted.lu().solve_mut(&mut x).then_some(x)
    }
}
