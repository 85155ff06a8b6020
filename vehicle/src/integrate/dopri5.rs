//! Dormand–Prince 5(4) (Dormand & Prince 1980; Hairer's DOPRI5): an explicit
//! Runge–Kutta pair of orders 5 and 4, propagating the 5th-order solution.
//!
//! Seven stages, the last evaluated at the new state, so it is the first stage of the
//! next step (FSAL): six evaluations of `f` per step. The step size follows a PI
//! controller on the embedded error estimate (order 4, so `k = 5`). Dense output is
//! Shampine's 4th-order continuous extension (Hairer's `CONTD5`), built from the stages
//! the step already computed: sampling at output times costs no evaluations and leaves
//! the step sequence alone.

use nalgebra::SVector;

use super::step_control::{error_norm, AdaptiveSteps};
use super::{IntegrationError, Integrator, Ode, Stats, Tolerances};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;

const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;

/// 5th-order weights (`b2 = b7 = 0`); also the last row of the stage matrix.
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;

/// `b − b̂`: the 5th- minus the 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// Dense-output coefficients of Hairer's `CONTD5`.
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// The embedded 4th-order solution's local error is `O(h⁵)`.
const ERROR_ORDER: i32 = 5;

/// Where the last accepted step started and ended; its stages stay in `stages`.
#[derive(Clone, Copy, Debug)]
struct LastStep<const NX: usize> {
    t_start: f64,
    step: f64,
    t_end: f64,
    x_start: SVector<f64, NX>,
    x_end: SVector<f64, NX>,
}

/// Adaptive Dormand–Prince 5(4) with dense output.
#[derive(Clone, Debug)]
pub struct DormandPrince54<const NX: usize> {
    steps: AdaptiveSteps,
    /// `k1 … k7` of the last trial step, which after `step` returns is the accepted one.
    stages: [SVector<f64, NX>; 7],
    last: Option<LastStep<NX>>,
    /// Whether `stages[6]` is `f` at the end of the last step and may start the next.
    fsal_valid: bool,
    stats: Stats,
}

impl<const NX: usize> DormandPrince54<NX> {
    /// DP5(4) with the given tolerances.
    pub fn new(tolerances: Tolerances) -> Self {
        Self {
            steps: AdaptiveSteps::new(tolerances, ERROR_ORDER),
            stages: [SVector::zeros(); 7],
            last: None,
            fsal_valid: false,
            stats: Stats::default(),
        }
    }

    /// Limits the step size, e.g. so that no step can pass over a short input pulse.
    pub fn with_max_step(mut self, max_step: f64) -> Self {
        self.steps.max_step = max_step;
        self
    }

    /// `f(t, x)` for the first stage, from the last step when it ended at `(t, x)`.
    fn first_stage<S: Ode<NX>>(
        &mut self,
        ode: &S,
        t: f64,
        x: &SVector<f64, NX>,
    ) -> SVector<f64, NX> {
        let continues_last = self
            .last
            .is_some_and(|last| last.t_end == t && last.x_end == *x);
        if self.fsal_valid && continues_last {
            self.stages[6]
        } else {
            self.stats.rhs_evaluations += 1;
            ode.rhs(t, x)
        }
    }
}

/// Stages 2–7 of a step of size `h` from `(t, x)` with `k[0]` given; returns the
/// 5th-order state and the error estimate.
fn trial_step<S: Ode<NX>, const NX: usize>(
    ode: &S,
    t: f64,
    x: &SVector<f64, NX>,
    h: f64,
    k: &mut [SVector<f64, NX>; 7],
) -> (SVector<f64, NX>, SVector<f64, NX>) {
    k[1] = ode.rhs(t + C2 * h, &(x + k[0] * (A21 * h)));
    k[2] = ode.rhs(t + C3 * h, &(x + (k[0] * A31 + k[1] * A32) * h));
    k[3] = ode.rhs(
        t + C4 * h,
        &(x + (k[0] * A41 + k[1] * A42 + k[2] * A43) * h),
    );
    k[4] = ode.rhs(
        t + C5 * h,
        &(x + (k[0] * A51 + k[1] * A52 + k[2] * A53 + k[3] * A54) * h),
    );
    let to_stage6 = k[0] * A61 + k[1] * A62 + k[2] * A63 + k[3] * A64 + k[4] * A65;
    k[5] = ode.rhs(t + h, &(x + to_stage6 * h));
    let x_new = x + (k[0] * B1 + k[2] * B3 + k[3] * B4 + k[4] * B5 + k[5] * B6) * h;
    k[6] = ode.rhs(t + h, &x_new);
    let error = (k[0] * E1 + k[2] * E3 + k[3] * E4 + k[4] * E5 + k[5] * E6 + k[6] * E7) * h;
    (x_new, error)
}

impl<const NX: usize> Integrator<NX> for DormandPrince54<NX> {
    const DENSE_OUTPUT: bool = true;

    fn step<S: Ode<NX>>(
        &mut self,
        ode: &S,
        t: f64,
        x: &SVector<f64, NX>,
        t_stop: f64,
    ) -> Result<(f64, SVector<f64, NX>), IntegrationError<NX>> {
        self.stages[0] = self.first_stage(ode, t, x);
        if self.steps.needs_start() {
            self.steps
                .start(ode, t, x, &self.stages[0], t_stop, &mut self.stats);
        }
        let tolerances = self.steps.tolerances;
        let stages = &mut self.stages;
        let mut last_step = 0.0;
        let outcome = self.steps.step(t, x, t_stop, &mut self.stats, |h, stats| {
            let (x_new, error) = trial_step(ode, t, x, h, stages);
            stats.rhs_evaluations += 6;
            last_step = h;
            (x_new, error_norm(&error, x, &x_new, &tolerances))
        });
        match outcome {
            Ok((t_end, x_end)) => {
                self.last = Some(LastStep {
                    t_start: t,
                    step: last_step,
                    t_end,
                    x_start: *x,
                    x_end,
                });
                self.fsal_valid = true;
            }
            Err(_) => {
                self.last = None;
                self.fsal_valid = false;
            }
        }
        outcome
    }

    fn interpolate(&self, t: f64) -> Option<SVector<f64, NX>> {
        let last = self.last.as_ref()?;
        let k = &self.stages;
        let h = last.step;
        let theta = (t - last.t_start) / h;
        let rise = last.x_end - last.x_start;
        let start_slope_defect = k[0] * h - rise;
        let end_slope_defect = rise - k[6] * h - start_slope_defect;
        let quartic = (k[0] * D1 + k[2] * D3 + k[3] * D4 + k[4] * D5 + k[5] * D6 + k[6] * D7) * h;
        let inner = end_slope_defect + quartic * (1.0 - theta);
        Some(last.x_start + (rise + (start_slope_defect + inner * theta) * (1.0 - theta)) * theta)
    }

    fn restart(&mut self) {
        self.fsal_valid = false;
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}
