//! Integration tests of the `vehicle` crate: integrators on hand-written models with
//! known solutions, the simulation driver, the manoeuvre inputs, the lane course and its
//! driver, the speed hold, and ride analysis (roads, ISO 2631-1 weighting, a bump run).

mod batch;
mod convergence;
mod course;
mod maneuvers;
mod models;
mod ride;
mod simulation;
mod speed_hold;
mod stiff;
mod table;
mod van_der_pol;

use vehicle::integrate::{simulate, Inputs, IntegrationError, Integrator, Span};
use vehicle::nalgebra::SVector;
use vehicle::Model;

/// One output sample: time and state.
pub type Sample<const NX: usize> = (f64, SVector<f64, NX>);

/// Runs `simulate` without a divergence test and collects the samples.
pub fn run<G, M, I, const NX: usize, const NU: usize, const NY: usize>(
    integrator: &mut G,
    model: &M,
    inputs: &mut I,
    x0: SVector<f64, NX>,
    span: Span,
) -> (
    Vec<Sample<NX>>,
    Result<SVector<f64, NX>, IntegrationError<NX>>,
)
where
    G: Integrator<NX>,
    M: Model<NX, NU, NY>,
    I: Inputs<NX, NU>,
{
    let mut samples = Vec::new();
    let end = simulate(
        integrator,
        model,
        inputs,
        x0,
        &span,
        |_, _| false,
        |t, x, _| samples.push((t, *x)),
    );
    (samples, end)
}

/// The state at `t1` of a run that must succeed.
pub fn final_state<G, M, const NX: usize, const NY: usize>(
    integrator: &mut G,
    model: &M,
    x0: SVector<f64, NX>,
    t1: f64,
) -> SVector<f64, NX>
where
    G: Integrator<NX>,
    M: Model<NX, 0, NY>,
{
    let span = Span {
        t0: 0.0,
        t1,
        sample_interval: t1,
    };
    let (_, end) = run(integrator, model, &mut no_inputs(), x0, span);
    end.expect("the run reaches t1")
}

/// The inputs of a model without inputs.
pub fn no_inputs() -> SVector<f64, 0> {
    SVector::zeros()
}

/// `log2(coarse/fine)`: the observed order when the step halves.
pub fn observed_order(coarse_error: f64, fine_error: f64) -> f64 {
    (coarse_error / fine_error).log2()
}
