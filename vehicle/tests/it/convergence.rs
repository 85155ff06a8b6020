//! Orders of convergence and tolerance compliance on the harmonic oscillator, whose
//! exact solution is known.

use vehicle::integrate::{DormandPrince54, Integrator, Rk4, Ros34pw2, Tolerances};
use vehicle::nalgebra::{Matrix2, Vector2};

use crate::models::HarmonicOscillator;
use crate::{final_state, observed_order};

const END_S: f64 = 10.0;

fn global_error<G: Integrator<2>>(integrator: &mut G, oscillator: &HarmonicOscillator) -> f64 {
    let x1 = final_state(integrator, oscillator, Vector2::new(1.0, 0.0), END_S);
    (x1 - oscillator.exact(END_S)).norm()
}

fn orders_when_halving(steps: [f64; 3], error_at: impl Fn(f64) -> f64) -> [f64; 2] {
    let errors = steps.map(error_at);
    [
        observed_order(errors[0], errors[1]),
        observed_order(errors[1], errors[2]),
    ]
}

#[test]
fn rk4_global_error_is_fourth_order() {
    let oscillator = HarmonicOscillator::new(2.0);
    let orders = orders_when_halving([0.04, 0.02, 0.01], |dt| {
        global_error(&mut Rk4::new(dt), &oscillator)
    });
    assert!(
        orders.iter().all(|order| (3.8..4.2).contains(order)),
        "orders {orders:?}"
    );
}

#[test]
fn ros34pw2_fixed_step_is_third_order() {
    let oscillator = HarmonicOscillator::new(2.0);
    let orders = orders_when_halving([0.04, 0.02, 0.01], |dt| {
        global_error(&mut Ros34pw2::fixed(dt), &oscillator)
    });
    assert!(
        orders.iter().all(|order| (2.8..3.2).contains(order)),
        "orders {orders:?}"
    );
}

#[test]
fn ros34pw2_keeps_third_order_with_a_wrong_jacobian() {
    let oscillator = HarmonicOscillator {
        omega: 2.0,
        jacobian_offset: Matrix2::new(0.3, -0.7, 1.1, 0.4),
    };
    let orders = orders_when_halving([0.04, 0.02, 0.01], |dt| {
        global_error(&mut Ros34pw2::fixed(dt), &oscillator)
    });
    assert!(
        orders.iter().all(|order| (2.8..3.2).contains(order)),
        "orders {orders:?}"
    );
}

/// Global errors grow with the integration time; a method that keeps each step's
/// error within `tol` ends within a small multiple of `tol · END_S`.
const GLOBAL_ERROR_PER_TOL: f64 = 2.0 * END_S;

/// The errors of runs at decreasing tolerances: each within its bound, and each
/// tenfold tightening buying at least a fivefold smaller error.
fn assert_meets_tolerances(tolerances: &[f64], error_at: impl Fn(f64) -> f64) {
    let errors: Vec<f64> = tolerances.iter().map(|&tol| error_at(tol)).collect();
    for (tol, error) in tolerances.iter().zip(&errors) {
        assert!(
            *error < GLOBAL_ERROR_PER_TOL * tol,
            "tol {tol:e}: error {error:e}"
        );
    }
    for pair in errors.windows(2) {
        assert!(
            pair[1] * 5.0 < pair[0],
            "errors {errors:?} do not follow the tolerance"
        );
    }
}

#[test]
fn dopri5_meets_its_tolerance() {
    let oscillator = HarmonicOscillator::new(2.0);
    assert_meets_tolerances(&[1e-4, 1e-6, 1e-8, 1e-10], |tol| {
        global_error(
            &mut DormandPrince54::new(Tolerances::new(tol, tol)),
            &oscillator,
        )
    });
}

#[test]
fn ros34pw2_adaptive_meets_its_tolerance() {
    let oscillator = HarmonicOscillator::new(2.0);
    assert_meets_tolerances(&[1e-3, 1e-4, 1e-5, 1e-6, 1e-8], |tol| {
        global_error(
            &mut Ros34pw2::adaptive(Tolerances::new(tol, tol)),
            &oscillator,
        )
    });
}

#[test]
fn work_counters_match_each_method_s_cost_per_step() {
    let oscillator = HarmonicOscillator::new(2.0);
    let x0 = Vector2::new(1.0, 0.0);

    let mut rk4 = Rk4::new(0.01);
    final_state(&mut rk4, &oscillator, x0, END_S);
    let rk4_stats = Integrator::<2>::stats(&rk4);
    assert_eq!(rk4_stats.accepted_steps, 1000);
    assert_eq!(rk4_stats.rhs_evaluations_per_step(), 4.0);

    let mut ros = Ros34pw2::fixed(0.01);
    final_state(&mut ros, &oscillator, x0, END_S);
    let ros_stats = Integrator::<2>::stats(&ros);
    assert_eq!(ros_stats.accepted_steps, 1000);
    assert_eq!(ros_stats.rhs_evaluations, 4 * ros_stats.accepted_steps);
    assert_eq!(ros_stats.jacobian_evaluations, ros_stats.accepted_steps);
    assert_eq!(ros_stats.lu_factorisations, ros_stats.accepted_steps);

    // FSAL: six new evaluations per trial step, plus the first stage and the one
    // evaluation of the starting-step estimate.
    let mut dopri = DormandPrince54::new(Tolerances::new(1e-6, 1e-6));
    final_state(&mut dopri, &oscillator, x0, END_S);
    let dopri_stats = dopri.stats();
    let trials = dopri_stats.accepted_steps + dopri_stats.rejected_steps;
    assert_eq!(dopri_stats.rhs_evaluations, 6 * trials + 2);
    assert_eq!(dopri_stats.jacobian_evaluations, 0);
}
