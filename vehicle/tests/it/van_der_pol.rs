//! Van der Pol (μ = 1) against a converged RK4 reference: the adaptive methods at
//! fixed output times, DOPRI5's through its dense output.

use vehicle::integrate::{
    rk4_step, DormandPrince54, Driven, Integrator, Rk4, Ros34pw2, Span, Tolerances,
};
use vehicle::nalgebra::Vector2;

use crate::models::VanDerPol;
use crate::{no_inputs, observed_order, run, Sample};

const SPAN: Span = Span {
    t0: 0.0,
    t1: 10.0,
    sample_interval: 0.05,
};
const MODEL: VanDerPol = VanDerPol { mu: 1.0 };

fn x0() -> Vector2<f64> {
    Vector2::new(2.0, 0.0)
}

fn samples_of<G: Integrator<2>>(integrator: &mut G) -> Vec<Sample<2>> {
    let (samples, end) = run(integrator, &MODEL, &mut no_inputs(), x0(), SPAN);
    end.expect("Van der Pol stays finite");
    samples
}

/// RK4 at 10⁻⁴ s: global error about 1e-14, far below what is tested.
fn reference() -> Vec<Sample<2>> {
    samples_of(&mut Rk4::new(1e-4))
}

fn largest_error(samples: &[Sample<2>], reference: &[Sample<2>]) -> f64 {
    assert_eq!(samples.len(), reference.len());
    samples
        .iter()
        .zip(reference)
        .map(|((t, x), (t_reference, x_reference))| {
            assert_eq!(t, t_reference);
            (x - x_reference).norm()
        })
        .fold(0.0, f64::max)
}

/// Global errors grow with time; over 10 s a method holding `tol` per step stays
/// within a small multiple of `tol · 10 s`.
const GLOBAL_ERROR_PER_TOL: f64 = 20.0;

#[test]
fn dopri5_dense_output_matches_the_reference_at_sample_points() {
    let reference = reference();
    for tol in [1e-5, 1e-7, 1e-9] {
        let mut dopri = DormandPrince54::new(Tolerances::new(tol, tol));
        let samples = samples_of(&mut dopri);
        let error = largest_error(&samples, &reference);
        assert!(
            error < GLOBAL_ERROR_PER_TOL * tol,
            "tol {tol:e}: error {error:e}"
        );
        if tol == 1e-5 {
            // Fewer steps than samples: most samples came from the dense output.
            assert!(
                dopri.stats().accepted_steps * 2 < samples.len() as u64,
                "{:?}",
                dopri.stats()
            );
        }
    }
}

#[test]
fn ros34pw2_adaptive_matches_the_reference_at_sample_points() {
    let reference = reference();
    for tol in [1e-4, 1e-6, 1e-8] {
        let error = largest_error(
            &samples_of(&mut Ros34pw2::adaptive(Tolerances::new(tol, tol))),
            &reference,
        );
        assert!(
            error < GLOBAL_ERROR_PER_TOL * tol,
            "tol {tol:e}: error {error:e}"
        );
    }
}

/// The state at `t` from RK4 at a tiny step.
fn reference_at(t: f64) -> Vector2<f64> {
    let inputs = no_inputs();
    let ode = Driven::new(&MODEL, &inputs);
    let steps = 2000;
    let dt = t / f64::from(steps);
    (0..steps).fold(x0(), |x, step| rk4_step(&ode, f64::from(step) * dt, &x, dt))
}

#[test]
fn dopri5_interpolant_is_exact_at_step_ends_and_fifth_order_locally_inside() {
    let inputs = no_inputs();
    let ode = Driven::new(&MODEL, &inputs);
    let midpoint_errors = [0.2, 0.1, 0.05].map(|h| {
        // Loose tolerances: the first step (about 0.3 s) is cut to end on `h`.
        let mut dopri = DormandPrince54::new(Tolerances::new(1.0, 1.0));
        let (t_end, x_end) = dopri.step(&ode, 0.0, &x0(), h).expect("one step");
        assert_eq!(t_end, h);
        assert_eq!(dopri.interpolate(0.0), Some(x0()));
        let at_end = dopri.interpolate(h).expect("dense output");
        assert!(
            (at_end - x_end).norm() < 1e-15,
            "interpolant misses the step end by {:e}",
            (at_end - x_end).norm()
        );
        (dopri.interpolate(0.5 * h).expect("dense output") - reference_at(0.5 * h)).norm()
    });
    // A 4th-order continuous extension has local error O(h⁵); the cubic Hermite
    // interpolant (the quartic term dropped) would show 4.
    for pair in midpoint_errors.windows(2) {
        let order = observed_order(pair[0], pair[1]);
        assert!(
            (4.6..6.0).contains(&order),
            "midpoint errors {midpoint_errors:?}, order {order}"
        );
    }
}
