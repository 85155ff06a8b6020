//! ROS34PW2 (Rang & Angermann 2005, *BIT* 45:761–787): a linearly implicit
//! Rosenbrock–W method with 4 stages, order 3 and an embedded order-2 solution, for
//! stiff problems such as tire slip at low speed.
//!
//! Why this method:
//! - **L-stable and stiffly accurate**: its stability function vanishes at infinity, so
//!   the fast modes of a stiff model (eigenvalues far left in the plane) are damped out
//!   in one step instead of ringing; the weights `b` are the last row of `A + Γ`, which
//!   keeps the solution accurate where the fast modes have settled onto their slow
//!   manifold.
//! - **A W-method**: order 3 holds for *any* matrix in place of `∂f/∂x`. That matters
//!   here twice. Models give `∂f/∂x` at fixed inputs, while a controller makes `u`
//!   depend on `x`; and time-varying inputs make `f` depend on `t`, whose derivative
//!   Rosenbrock methods proper need and models do not provide. A W-method loses no order
//!   to either, so the step uses the model's exact `jacobian_x` and no `∂f/∂t`.
//! - **Cheap per step**: one Jacobian, one LU of the fixed-size `I − hγJ` (stack only,
//!   nalgebra's partial-pivoting LU), four evaluations of `f` and four triangular solves.
//!   Order 3 with an order-2 estimate suits the 1e-3…1e-6 tolerances of vehicle work.
//!
//! A stage is `(I − hγJ) kᵢ = h f(t + αᵢh, x + Σⱼ aᵢⱼkⱼ) + hJ Σⱼ γᵢⱼkⱼ`,
//! `x_new = x + Σ bᵢkᵢ`; coefficients as published (also PETSc's `TSROSWRA34PW2`).

// The coefficients are written with the published 17 digits, so that they can be checked
// against the paper and PETSc digit by digit; rounding them to f64 is the compiler's job.
#![allow(clippy::excessive_precision)]

use nalgebra::{Const, DimMin, SMatrix, SVector};

use super::step_control::{error_norm, fit_to_stop, AdaptiveSteps};
use super::{IntegrationError, Integrator, Ode, Stats, Tolerances};

const STAGES: usize = 4;

/// The diagonal of Γ.
const GAMMA: f64 = 4.3586652150845900e-01;

/// `aᵢⱼ`, strictly lower triangular.
const STAGE_A: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [8.7173304301691801e-01, 0.0, 0.0, 0.0],
    [8.4457060015369423e-01, -1.1299064236484185e-01, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];

/// `γᵢⱼ` below the diagonal.
const STAGE_GAMMA: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [-8.7173304301691801e-01, 0.0, 0.0, 0.0],
    [-9.0338057013044082e-01, 5.4180672388095326e-02, 0.0, 0.0],
    [
        2.4212380706095346e-01,
        -1.2232505839045147e+00,
        5.4526025533510214e-01,
        0.0,
    ],
];

/// `αᵢ = Σⱼ aᵢⱼ`, where each stage evaluates `f` in time.
const STAGE_TIME: [f64; STAGES] = [0.0, 8.7173304301691801e-01, 7.3157995778885238e-01, 1.0];

/// Weights of the order-3 solution.
const B: [f64; STAGES] = [
    2.4212380706095346e-01,
    -1.2232505839045147e+00,
    1.5452602553351020e+00,
    4.3586652150845900e-01,
];

/// Weights of the embedded order-2 solution.
const B_EMBEDDED: [f64; STAGES] = [
    3.7810903145819369e-01,
    -9.6042292212423178e-02,
    0.5,
    2.1793326075422950e-01,
];

/// The embedded solution's local error is `O(h³)`.
const ERROR_ORDER: i32 = 3;

/// One step of size `h` from `(t, x)` with iteration matrix built on `jacobian`; the new
/// state and the error estimate, or `None` when `I − hγJ` is singular.
fn ros34pw2_step<S: Ode<NX>, const NX: usize>(
    ode: &S,
    t: f64,
    x: &SVector<f64, NX>,
    h: f64,
    jacobian: &SMatrix<f64, NX, NX>,
    stats: &mut Stats,
) -> Option<(SVector<f64, NX>, SVector<f64, NX>)>
where
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let iteration_matrix = SMatrix::<f64, NX, NX>::identity() - jacobian * (h * GAMMA);
    let lu = iteration_matrix.lu();
    stats.lu_factorisations += 1;
    let mut k = [SVector::<f64, NX>::zeros(); STAGES];
    for stage in 0..STAGES {
        let mut state = *x;
        let mut coupling = SVector::<f64, NX>::zeros();
        for earlier in 0..stage {
            state += k[earlier] * STAGE_A[stage][earlier];
            coupling += k[earlier] * STAGE_GAMMA[stage][earlier];
        }
        let slope = ode.rhs(t + STAGE_TIME[stage] * h, &state);
        stats.rhs_evaluations += 1;
        k[stage] = (slope + jacobian * coupling) * h;
        if !lu.solve_mut(&mut k[stage]) {
            return None;
        }
    }
    let mut x_new = *x;
    let mut error = SVector::<f64, NX>::zeros();
    for stage in 0..STAGES {
        x_new += k[stage] * B[stage];
        error += k[stage] * (B[stage] - B_EMBEDDED[stage]);
    }
    Some((x_new, error))
}

#[derive(Clone, Copy, Debug)]
enum StepSize {
    Fixed(f64),
    Adaptive(AdaptiveSteps),
}

/// The ROS34PW2 Rosenbrock–W method, with a fixed step or adaptive steps. It has no
/// dense output: the driver ends its steps on output times.
#[derive(Clone, Copy, Debug)]
pub struct Ros34pw2 {
    step_size: StepSize,
    stats: Stats,
}

impl Ros34pw2 {
    /// Fixed steps of `dt`.
    ///
    /// # Panics
    /// If `dt` is not positive and finite.
    pub fn fixed(dt: f64) -> Self {
        assert!(
            dt > 0.0 && dt.is_finite(),
            "Rosenbrock step must be positive, got {dt}"
        );
        Self {
            step_size: StepSize::Fixed(dt),
            stats: Stats::default(),
        }
    }

    /// Steps chosen by the embedded error estimate to meet `tolerances`.
    pub fn adaptive(tolerances: Tolerances) -> Self {
        Self {
            step_size: StepSize::Adaptive(AdaptiveSteps::new(tolerances, ERROR_ORDER)),
            stats: Stats::default(),
        }
    }
}

/// nalgebra's LU needs `DimMin` on the dimension, which it implements for every
/// `Const<N>` up to 127 (through typenum); concrete models satisfy the bound.
impl<const NX: usize> Integrator<NX> for Ros34pw2
where
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    const DENSE_OUTPUT: bool = false;

    fn step<S: Ode<NX>>(
        &mut self,
        ode: &S,
        t: f64,
        x: &SVector<f64, NX>,
        t_stop: f64,
    ) -> Result<(f64, SVector<f64, NX>), IntegrationError<NX>> {
        let jacobian = ode.jacobian(t, x);
        self.stats.jacobian_evaluations += 1;
        let stats = &mut self.stats;
        match &mut self.step_size {
            StepSize::Fixed(dt) => {
                let (step, t_end) = fit_to_stop(*dt, t, t_stop);
                let (x_end, _) = ros34pw2_step(ode, t, x, step, &jacobian, stats)
                    .ok_or(IntegrationError::SingularIterationMatrix { t, step, state: *x })?;
                stats.accepted_steps += 1;
                Ok((t_end, x_end))
            }
            StepSize::Adaptive(steps) => {
                if steps.needs_start() {
                    let slope = ode.rhs(t, x);
                    stats.rhs_evaluations += 1;
                    steps.start(ode, t, x, &slope, t_stop, stats);
                }
                let tolerances = steps.tolerances;
                steps.step(t, x, t_stop, stats, |h, stats| {
                    match ros34pw2_step(ode, t, x, h, &jacobian, stats) {
                        Some((x_new, error)) => (x_new, error_norm(&error, x, &x_new, &tolerances)),
                        // A singular matrix rejects the step; a shorter one moves hγ off the eigenvalue.
                        None => (*x, f64::INFINITY),
                    }
                })
            }
        }
    }

    fn interpolate(&self, _t: f64) -> Option<SVector<f64, NX>> {
        None
    }

    fn restart(&mut self) {}

    fn stats(&self) -> Stats {
        self.stats
    }
}
