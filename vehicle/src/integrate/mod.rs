//! Time integration of [`Model`](crate::Model)s.
//!
//! A model `ẋ = f(t, x, u)` becomes an ODE `ẋ = f(t, x, u(t, x))` once its inputs are
//! given ([`Inputs`]: a constant vector, a closure of time and state, or a controller
//! with discrete updates). [`Driven`] pairs a model with its inputs and implements
//! [`Ode`], the interface every integrator works on.
//!
//! Methods, one file each:
//! - [`rk4`]: classic fixed-step Runge–Kutta of order 4 (what the source study's
//!   Simulink model used);
//! - [`dopri5`]: adaptive Dormand–Prince 5(4) with FSAL, PI step-size control and the
//!   4th-order dense output;
//! - [`rosenbrock`]: ROS34PW2, an L-stable Rosenbrock–W method of order 3 that uses
//!   the exact `∂f/∂x`, with fixed or adaptive steps, for stiff cases.
//!
//! [`simulate`](simulate::simulate) runs any of them from `t0` to `t1`, hands every
//! output sample to a callback and stops with an [`IntegrationError`] when the state
//! stops being finite or a divergence test fires.
//!
//! Everything here is `no_std` and allocation-free: states, stages and matrices are
//! fixed-size nalgebra types on the stack.

pub mod dopri5;
mod error;
mod inputs;
pub mod rk4;
pub mod rosenbrock;
pub mod simulate;
mod step_control;

pub use dopri5::DormandPrince54;
pub use error::IntegrationError;
pub use inputs::{Driven, Inputs, SampleClock};
pub use rk4::{rk4_step, rk4_step_dyn, rk4_step_dyn_driven, DynInputs, Rk4};
pub use rosenbrock::Ros34pw2;
pub use simulate::{simulate, Span};
#[cfg(feature = "std")]
pub(crate) use step_control::fit_to_stop;
pub use step_control::Tolerances;

use nalgebra::{SMatrix, SVector};

/// An ODE `ẋ = f(t, x)` with its Jacobian `∂f/∂x`: what integrators step.
pub trait Ode<const NX: usize> {
    /// `f(t, x)`.
    fn rhs(&self, t: f64, x: &SVector<f64, NX>) -> SVector<f64, NX>;

    /// `∂f/∂x` at `(t, x)` (the Rosenbrock method tolerates an approximation).
    fn jacobian(&self, t: f64, x: &SVector<f64, NX>) -> SMatrix<f64, NX, NX>;
}

/// Work counters of an integrator, for benchmarks and tests.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Evaluations of `f(t, x)`.
    pub rhs_evaluations: u64,
    /// Evaluations of `∂f/∂x`.
    pub jacobian_evaluations: u64,
    /// LU factorisations of the iteration matrix `I − hγJ`.
    pub lu_factorisations: u64,
    /// Steps taken.
    pub accepted_steps: u64,
    /// Trial steps rejected by the error test.
    pub rejected_steps: u64,
}

impl Stats {
    /// Right-hand-side evaluations per accepted step (rejections included in the count).
    pub fn rhs_evaluations_per_step(&self) -> f64 {
        self.rhs_evaluations as f64 / self.accepted_steps.max(1) as f64
    }
}

/// A one-step method that [`simulate`](simulate::simulate) can drive.
///
/// One value integrates one trajectory: it may carry the step size and the last
/// derivative from step to step.
pub trait Integrator<const NX: usize> {
    /// Whether [`interpolate`](Integrator::interpolate) gives states inside the last
    /// step. Without dense output the driver ends a step on every output time.
    const DENSE_OUTPUT: bool;

    /// Takes one step from `(t, x)` that ends no later than `t_stop`; returns the time
    /// and state at its end. A step that would end within a tiny fraction of a step
    /// before `t_stop` ends exactly on `t_stop` instead.
    fn step<S: Ode<NX>>(
        &mut self,
        ode: &S,
        t: f64,
        x: &SVector<f64, NX>,
        t_stop: f64,
    ) -> Result<(f64, SVector<f64, NX>), IntegrationError<NX>>;

    /// The state at `t` inside the last accepted step, when the method has dense output.
    fn interpolate(&self, t: f64) -> Option<SVector<f64, NX>>;

    /// Forgets what the next step would reuse from the last one (the FSAL derivative):
    /// call it when the right-hand side changed at the current time, e.g. after a
    /// controller update.
    fn restart(&mut self);

    /// Work done so far.
    fn stats(&self) -> Stats;
}
