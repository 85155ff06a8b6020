//! Step-size selection shared by the adaptive methods: the scaled RMS error norm, the
//! starting step (Hairer, Nørsett & Wanner, *Solving ODEs I*, II.4), the PI controller
//! (Gustafsson; Hairer & Wanner, *Solving ODEs II*, IV.2) and the accept/reject loop
//! around a trial step.

use nalgebra::SVector;

use super::{IntegrationError, Ode, Stats};
use crate::math;

/// Error tolerances of the adaptive methods: a step is accepted when every component's
/// local error estimate, in RMS, stays below `atol + rtol·|x|`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance, in the units of the states.
    pub atol: f64,
}

impl Tolerances {
    /// Tolerances `rtol` and `atol`.
    ///
    /// # Panics
    /// If either is negative or not finite, or both are zero.
    pub fn new(rtol: f64, atol: f64) -> Self {
        let valid = |tol: f64| tol >= 0.0 && tol.is_finite();
        assert!(
            valid(rtol) && valid(atol) && rtol + atol > 0.0,
            "tolerances must be finite, non-negative and not both zero, got rtol = {rtol}, atol = {atol}"
        );
        Self { rtol, atol }
    }
}

/// A step that would end within this fraction of itself before a stop ends on the stop,
/// so that rounding in `t + h` never leaves a sliver of a step.
const STOP_SLACK: f64 = 1e-8;

/// The step to take from `t` with the nominal step `step`, and the time it ends at:
/// `t_stop` exactly when the step reaches it or nearly does.
pub(crate) fn fit_to_stop(step: f64, t: f64, t_stop: f64) -> (f64, f64) {
    let remaining = t_stop - t;
    if remaining <= step * (1.0 + STOP_SLACK) {
        (remaining, t_stop)
    } else {
        (step, t + step)
    }
}

/// The RMS over components of `error_i / (atol + rtol·max(|x_old_i|, |x_new_i|))`;
/// infinite when the estimate is not finite, so that the step is rejected.
pub(crate) fn error_norm<const NX: usize>(
    error: &SVector<f64, NX>,
    x_old: &SVector<f64, NX>,
    x_new: &SVector<f64, NX>,
    tolerances: &Tolerances,
) -> f64 {
    let sum_of_squares: f64 = (0..NX)
        .map(|i| {
            let scale = tolerances.atol + tolerances.rtol * x_old[i].abs().max(x_new[i].abs());
            (error[i] / scale) * (error[i] / scale)
        })
        .sum();
    let norm = math::sqrt(sum_of_squares / NX as f64);
    if norm.is_finite() {
        norm
    } else {
        f64::INFINITY
    }
}

const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;
/// Floor for the remembered error, so that one tiny error does not let the step explode.
const MIN_PREVIOUS_ERROR: f64 = 1e-4;

/// The PI controller `h_new = h · safety · err^(−α) · err_prev^β` with
/// `α = 0.7/k`, `β = 0.4/k`, where the error estimate is `O(hᵏ)`.
#[derive(Clone, Copy, Debug)]
struct PiController {
    alpha: f64,
    beta: f64,
    previous_error: f64,
    rejected_last: bool,
}

impl PiController {
    fn new(error_order: i32) -> Self {
        let order = f64::from(error_order);
        Self {
            alpha: 0.7 / order,
            beta: 0.4 / order,
            previous_error: MIN_PREVIOUS_ERROR,
            rejected_last: false,
        }
    }

    /// The factor for the step after an accepted one with error `error <= 1`.
    fn accepted_factor(&mut self, error: f64) -> f64 {
        let factor = if error == 0.0 {
            MAX_FACTOR
        } else {
            SAFETY * math::pow(error, -self.alpha) * math::pow(self.previous_error, self.beta)
        };
        let ceiling = if self.rejected_last { 1.0 } else { MAX_FACTOR };
        self.previous_error = error.max(MIN_PREVIOUS_ERROR);
        self.rejected_last = false;
        factor.clamp(MIN_FACTOR, ceiling)
    }

    /// The factor for retrying a step rejected with error `error > 1`.
    fn rejected_factor(&mut self, error: f64) -> f64 {
        self.rejected_last = true;
        (SAFETY * math::pow(error, -self.alpha)).clamp(MIN_FACTOR, 1.0)
    }
}

/// The accept/reject loop of an adaptive method around its trial step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AdaptiveSteps {
    pub(crate) tolerances: Tolerances,
    pub(crate) max_step: f64,
    error_order: i32,
    controller: PiController,
    proposal: Option<f64>,
}

impl AdaptiveSteps {
    /// Steps meeting `tolerances` for a method whose error estimate is `O(h^error_order)`.
    pub(crate) fn new(tolerances: Tolerances, error_order: i32) -> Self {
        Self {
            tolerances,
            max_step: f64::INFINITY,
            error_order,
            controller: PiController::new(error_order),
            proposal: None,
        }
    }

    /// Whether no step size has been chosen yet: call [`start`](Self::start) first.
    pub(crate) fn needs_start(&self) -> bool {
        self.proposal.is_none()
    }

    /// Chooses the first step from `(t, x)` with slope `f0` towards `t_stop` by Hairer's
    /// estimate; costs one evaluation of `f`.
    pub(crate) fn start<S: Ode<NX>, const NX: usize>(
        &mut self,
        ode: &S,
        t: f64,
        x: &SVector<f64, NX>,
        f0: &SVector<f64, NX>,
        t_stop: f64,
        stats: &mut Stats,
    ) {
        let max_step = self.max_step.min(t_stop - t);
        let zero = SVector::<f64, NX>::zeros();
        let scaled_norm = |v: &SVector<f64, NX>| error_norm(v, x, &zero, &self.tolerances);
        let state_size = scaled_norm(x);
        let slope_size = scaled_norm(f0);
        let trial = if state_size < 1e-5 || slope_size < 1e-5 {
            1e-6
        } else {
            0.01 * state_size / slope_size
        }
        .min(max_step);
        let f1 = ode.rhs(t + trial, &(x + f0 * trial));
        stats.rhs_evaluations += 1;
        let curvature_size = scaled_norm(&(f1 - f0)) / trial;
        let largest = slope_size.max(curvature_size);
        let from_curvature = if largest <= 1e-15 {
            (trial * 1e-3).max(1e-6)
        } else {
            math::pow(0.01 / largest, 1.0 / f64::from(self.error_order))
        };
        self.proposal = Some((100.0 * trial).min(from_curvature).min(max_step));
    }

    /// Tries steps from `(t, x)` towards `t_stop` until one passes the error test;
    /// `trial(h)` returns the state after a step of `h` and its error norm.
    pub(crate) fn step<const NX: usize>(
        &mut self,
        t: f64,
        x: &SVector<f64, NX>,
        t_stop: f64,
        stats: &mut Stats,
        mut trial: impl FnMut(f64, &mut Stats) -> (SVector<f64, NX>, f64),
    ) -> Result<(f64, SVector<f64, NX>), IntegrationError<NX>> {
        let mut nominal = self.proposal.unwrap_or(self.max_step).min(self.max_step);
        let min_step = 16.0 * f64::EPSILON * t.abs().max(t_stop.abs());
        loop {
            let (step, t_end) = fit_to_stop(nominal, t, t_stop);
            if step.is_nan() || step < min_step {
                return Err(IntegrationError::StepSizeTooSmall { t, step, state: *x });
            }
            let (x_new, error) = trial(step, stats);
            if error <= 1.0 {
                stats.accepted_steps += 1;
                let factor = self.controller.accepted_factor(error);
                // A step shortened to meet `t_stop` says nothing against the longer one.
                let shortened = step < nominal && factor >= 1.0;
                let next = if shortened {
                    nominal.max(step * factor)
                } else {
                    step * factor
                };
                self.proposal = Some(next);
                return Ok((t_end, x_new));
            }
            stats.rejected_steps += 1;
            nominal = step * self.controller.rejected_factor(error);
        }
    }
}
