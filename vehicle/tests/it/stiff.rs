//! A stiff linear system (eigenvalues −1 and −10⁴): the L-stable Rosenbrock method
//! takes steps the explicit methods cannot, RK4 blows up at a predictable step, and the
//! driver stops there; a model that leaves its domain is stopped the same way.

use vehicle::integrate::{
    DormandPrince54, IntegrationError, Integrator, Rk4, Ros34pw2, Span, Tolerances,
};
use vehicle::nalgebra::Vector2;

use crate::models::{DomainExit, StiffLinear};
use crate::{final_state, no_inputs, run};

/// Slow mode 1, fast mode 1.
fn x0() -> Vector2<f64> {
    Vector2::new(2.0, 0.0)
}

#[test]
fn ros34pw2_is_stable_and_accurate_with_a_step_far_beyond_the_explicit_limit() {
    // hλ = −100, where RK4's stability interval ends near −2.8.
    let x_end = final_state(&mut Ros34pw2::fixed(0.01), &StiffLinear, x0(), 2.0);
    let error = (x_end - StiffLinear::exact(2.0, &x0())).norm();
    assert!(error < 1e-7, "error {error:e}");
}

#[test]
fn adaptive_rosenbrock_needs_far_fewer_steps_than_dopri5() {
    let tolerances = Tolerances::new(1e-6, 1e-6);
    let mut ros = Ros34pw2::adaptive(tolerances);
    let mut dopri = DormandPrince54::new(tolerances);
    let exact = StiffLinear::exact(2.0, &x0());
    for end in [
        final_state(&mut ros, &StiffLinear, x0(), 2.0),
        final_state(&mut dopri, &StiffLinear, x0(), 2.0),
    ] {
        assert!(
            (end - exact).norm() < 1e-5,
            "error {:e}",
            (end - exact).norm()
        );
    }
    // DOPRI5's stability limit |hλ| ≲ 3.3 caps its steps near 3.3e-4 s: about 6000.
    let ros_steps = Integrator::<2>::stats(&ros).accepted_steps;
    let dopri_steps = dopri.stats().accepted_steps;
    assert!(dopri_steps > 5000, "{dopri_steps} DOPRI5 steps");
    assert!(
        ros_steps * 10 < dopri_steps,
        "{ros_steps} Rosenbrock steps against {dopri_steps}"
    );
}

/// The step in which RK4 first overflows on the fast mode (amplitude 1, `z = hλ`): its
/// largest intermediate is the last stage, `λ(1 + z + z²/2 + z³/4)` times the state,
/// and the state grows by `R(z) = 1 + z + z²/2 + z³/6 + z⁴/24` per step.
fn first_overflowing_rk4_step(z: f64, eigenvalue: f64) -> u32 {
    let growth = (1.0 + z + z * z / 2.0 + z.powi(3) / 6.0 + z.powi(4) / 24.0).abs();
    let last_stage = (eigenvalue * (1.0 + z + z * z / 2.0 + z.powi(3) / 4.0)).abs();
    let mut step = 1;
    while (f64::from(step - 1) * growth.ln() + last_stage.ln()) < f64::MAX.ln() {
        step += 1;
    }
    step
}

#[test]
fn rk4_blows_up_and_the_driver_stops_at_the_first_non_finite_step() {
    let dt = 1e-3;
    let span = Span {
        t0: 0.0,
        t1: 1.0,
        sample_interval: 0.01,
    };
    let (samples, end) = run(
        &mut Rk4::new(dt),
        &StiffLinear,
        &mut no_inputs(),
        x0(),
        span,
    );
    let expected_step = first_overflowing_rk4_step(
        dt * StiffLinear::FAST_EIGENVALUE,
        StiffLinear::FAST_EIGENVALUE,
    );
    let Err(IntegrationError::NonFiniteState {
        t,
        state,
        last_t,
        last_state,
    }) = end
    else {
        panic!("expected a blow-up, got {end:?}")
    };
    assert!(last_t < t && t - last_t <= dt + 1e-12);
    assert!(last_state.iter().all(|v| v.is_finite()));
    assert!(
        (t - f64::from(expected_step) * dt).abs() < 1e-9,
        "stopped at {t}, expected step {expected_step}"
    );
    assert!(state.iter().any(|value| !value.is_finite()));
    assert!(samples
        .iter()
        .all(|(_, x)| x.iter().all(|value| value.is_finite())));
    assert!(samples.last().is_some_and(|(t_sample, _)| *t_sample <= t));
}

#[test]
fn rk4_stops_at_the_step_whose_stages_leave_the_domain() {
    // s = 1.05 − t: the step from 1.0 to 1.1 evaluates √s at s = −0.05.
    let span = Span {
        t0: 0.0,
        t1: 2.0,
        sample_interval: 0.1,
    };
    let (samples, end) = run(
        &mut Rk4::new(0.1),
        &DomainExit,
        &mut no_inputs(),
        Vector2::new(1.05, 0.0),
        span,
    );
    let Err(IntegrationError::NonFiniteState {
        t,
        state,
        last_t,
        last_state,
    }) = end
    else {
        panic!("expected NaN, got {end:?}")
    };
    assert!((t - 1.1).abs() < 1e-12, "stopped at {t}");
    assert!(state[1].is_nan());
    // the step began at 1.0 from the last finite state, s = 0.05
    assert!((last_t - 1.0).abs() < 1e-12);
    assert!((last_state[0] - 0.05).abs() < 1e-12);
    assert_eq!(samples.len(), 11);
    assert!((samples[10].0 - 1.0).abs() < 1e-12);
}

#[test]
fn adaptive_methods_shrink_their_steps_onto_the_domain_edge_and_report_it() {
    let span = Span {
        t0: 0.0,
        t1: 2.0,
        sample_interval: 0.1,
    };
    let x0 = Vector2::new(1.05, 0.0);
    let tolerances = Tolerances::new(1e-6, 1e-6);
    let ends = [
        run(
            &mut DormandPrince54::new(tolerances),
            &DomainExit,
            &mut no_inputs(),
            x0,
            span,
        )
        .1,
        run(
            &mut Ros34pw2::adaptive(tolerances),
            &DomainExit,
            &mut no_inputs(),
            x0,
            span,
        )
        .1,
    ];
    for end in ends {
        let Err(IntegrationError::StepSizeTooSmall { t, step, state }) = end else {
            panic!("expected the step size to collapse, got {end:?}")
        };
        assert!((t - 1.05).abs() < 1e-9, "stopped at {t}");
        assert!(step < 1e-12);
        assert!(state.iter().all(|value| value.is_finite()) && state[0] >= 0.0);
    }
}
