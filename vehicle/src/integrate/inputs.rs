//! What drives a model: its inputs as functions of time and state, and the pairing of a
//! model with its inputs into the ODE the integrators step.
//!
//! Inputs are evaluated at every stage of every step, so [`Inputs::at`] must be a pure
//! function of `(t, x)` and of values the inputs hold. Controllers with memory (the PI
//! speed hold) are sampled-data systems: they change what they hold only in
//! [`Inputs::update`], at instants they announce with [`Inputs::next_update`]. The
//! driver ends a step on each of those instants, so the result does not depend on the
//! integrator's step sizes.

use nalgebra::{SMatrix, SVector};

use super::Ode;
use crate::Model;

/// The inputs `u(t, x)` of a model with `NX` states and `NU` inputs.
///
/// Implemented for a constant `SVector<f64, NU>` and for closures
/// `Fn(f64, &SVector<f64, NX>) -> SVector<f64, NU>`.
pub trait Inputs<const NX: usize, const NU: usize> {
    /// The inputs at time `t` in state `x`.
    fn at(&self, t: f64, x: &SVector<f64, NX>) -> SVector<f64, NU>;

    /// The time of the next discrete update, `f64::INFINITY` when there is none.
    fn next_update(&self) -> f64 {
        f64::INFINITY
    }

    /// The discrete update due at [`next_update`](Inputs::next_update), given the state
    /// then; it must move `next_update` later.
    fn update(&mut self, _t: f64, _x: &SVector<f64, NX>) {}
}

impl<const NX: usize, const NU: usize> Inputs<NX, NU> for SVector<f64, NU> {
    fn at(&self, _t: f64, _x: &SVector<f64, NX>) -> SVector<f64, NU> {
        *self
    }
}

impl<F, const NX: usize, const NU: usize> Inputs<NX, NU> for F
where
    F: Fn(f64, &SVector<f64, NX>) -> SVector<f64, NU>,
{
    fn at(&self, t: f64, x: &SVector<f64, NX>) -> SVector<f64, NU> {
        self(t, x)
    }
}

/// Evenly spaced update instants `t0 + k·period`, for sampled controllers' `next_update`.
///
/// Instants are computed by multiplication, not by summing periods, so the thousandth
/// one is as exact as the first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleClock {
    t0: f64,
    period: f64,
    ticks: u64,
}

impl SampleClock {
    /// A clock whose first instant is `t0`.
    ///
    /// # Panics
    /// If `period` is not positive and finite.
    pub fn new(t0: f64, period: f64) -> Self {
        assert!(
            period > 0.0 && period.is_finite(),
            "sample period must be positive, got {period}"
        );
        Self {
            t0,
            period,
            ticks: 0,
        }
    }

    /// The sample period.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The next instant.
    pub fn next_tick(&self) -> f64 {
        self.t0 + self.ticks as f64 * self.period
    }

    /// Moves to the instant after the current one.
    pub fn advance(&mut self) {
        self.ticks += 1;
    }
}

/// A model with its inputs: the ODE `ẋ = f(t, x, u(t, x))`.
///
/// The Jacobian is the model's `∂f/∂x` at the current inputs; the path through a
/// state-dependent `u` (`∂f/∂u · ∂u/∂x`) is left out, which the Rosenbrock–W method
/// tolerates without losing order.
pub struct Driven<'a, M, I, const NU: usize, const NY: usize> {
    model: &'a M,
    inputs: &'a I,
}

impl<'a, M, I, const NU: usize, const NY: usize> Driven<'a, M, I, NU, NY> {
    /// Pairs `model` with `inputs`.
    pub fn new<const NX: usize>(model: &'a M, inputs: &'a I) -> Self
    where
        M: Model<NX, NU, NY>,
        I: Inputs<NX, NU>,
    {
        Self { model, inputs }
    }
}

impl<M, I, const NX: usize, const NU: usize, const NY: usize> Ode<NX> for Driven<'_, M, I, NU, NY>
where
    M: Model<NX, NU, NY>,
    I: Inputs<NX, NU>,
{
    fn rhs(&self, t: f64, x: &SVector<f64, NX>) -> SVector<f64, NX> {
        self.model.rhs(t, x, &self.inputs.at(t, x))
    }

    fn jacobian(&self, t: f64, x: &SVector<f64, NX>) -> SMatrix<f64, NX, NX> {
        self.model.jacobian_x(t, x, &self.inputs.at(t, x))
    }
}
