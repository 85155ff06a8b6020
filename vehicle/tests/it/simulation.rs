//! The simulation driver: where samples fall, how inputs of time, state and discrete
//! updates reach the model, and how it stops.

use vehicle::integrate::{
    simulate, DormandPrince54, Inputs, IntegrationError, Integrator, Rk4, Ros34pw2, SampleClock,
    Span, Tolerances,
};
use vehicle::nalgebra::{SVector, Vector1, Vector2};

use crate::models::{HarmonicOscillator, Integrator1};
use crate::{no_inputs, run};

fn sample_times<G: Integrator<2>>(integrator: &mut G, span: Span) -> Vec<f64> {
    let (samples, end) = run(
        integrator,
        &HarmonicOscillator::new(1.0),
        &mut no_inputs(),
        Vector2::new(1.0, 0.0),
        span,
    );
    end.expect("the oscillator stays finite");
    samples.iter().map(|(t, _)| *t).collect()
}

#[test]
fn samples_fall_on_t0_every_interval_and_t1_whatever_the_method() {
    let span = Span {
        t0: 0.5,
        t1: 1.5,
        sample_interval: 0.3,
    };
    let expected = vec![0.5, 0.5 + 0.3, 0.5 + 2.0 * 0.3, 0.5 + 3.0 * 0.3, 1.5];
    let tolerances = Tolerances::new(1e-6, 1e-6);
    assert_eq!(sample_times(&mut Rk4::new(0.01), span), expected);
    assert_eq!(
        sample_times(&mut DormandPrince54::new(tolerances), span),
        expected
    );
    assert_eq!(sample_times(&mut Ros34pw2::fixed(0.01), span), expected);
    assert_eq!(
        sample_times(&mut Ros34pw2::adaptive(tolerances), span),
        expected
    );
}

#[test]
fn dense_output_leaves_the_steps_of_dopri5_alone() {
    let steps_with_samples_every = |sample_interval| {
        let mut dopri = DormandPrince54::new(Tolerances::new(1e-8, 1e-8));
        sample_times(
            &mut dopri,
            Span {
                t0: 0.0,
                t1: 10.0,
                sample_interval,
            },
        );
        dopri.stats()
    };
    assert_eq!(
        steps_with_samples_every(0.01),
        steps_with_samples_every(10.0)
    );
}

#[test]
fn an_invalid_span_is_an_error() {
    for (t0, t1, sample_interval) in [
        (1.0, 0.0, 0.1),
        (0.0, 1.0, 0.0),
        (0.0, 1.0, -0.1),
        (0.0, f64::NAN, 0.1),
    ] {
        let span = Span {
            t0,
            t1,
            sample_interval,
        };
        let (samples, end) = run(
            &mut Rk4::new(0.01),
            &HarmonicOscillator::new(1.0),
            &mut no_inputs(),
            Vector2::zeros(),
            span,
        );
        assert!(
            matches!(end, Err(IntegrationError::InvalidSpan { .. })),
            "{span:?} gave {end:?}"
        );
        assert!(samples.is_empty());
    }
}

/// Largest deviation of `ẋ = u` driven by `inputs` from `solution` at the samples.
fn largest_deviation<G: Integrator<1>, I: Inputs<1, 1>>(
    mut integrator: G,
    mut inputs: I,
    solution: impl Fn(f64) -> f64,
) -> f64 {
    let span = Span {
        t0: 0.0,
        t1: 5.0,
        sample_interval: 0.1,
    };
    let (samples, end) = run(
        &mut integrator,
        &Integrator1,
        &mut inputs,
        Vector1::new(solution(0.0)),
        span,
    );
    end.expect("the run reaches t1");
    samples
        .iter()
        .map(|(t, x)| (x[0] - solution(*t)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn constant_inputs_hold_over_the_run() {
    assert!(largest_deviation(Rk4::new(0.01), Vector1::new(2.0), |t| 2.0 * t) < 1e-12);
}

#[test]
fn inputs_given_as_functions_of_time_drive_every_method() {
    let cosine = |t: f64, _: &Vector1<f64>| Vector1::new(t.cos());
    let tolerances = Tolerances::new(1e-8, 1e-8);
    assert!(largest_deviation(Rk4::new(0.01), cosine, f64::sin) < 1e-9);
    assert!(largest_deviation(DormandPrince54::new(tolerances), cosine, f64::sin) < 1e-7);
    assert!(largest_deviation(Ros34pw2::adaptive(tolerances), cosine, f64::sin) < 1e-7);
}

#[test]
fn inputs_may_feed_back_the_state() {
    let feedback = |_: f64, x: &Vector1<f64>| -x;
    let decay = |t: f64| (-t).exp();
    assert!(largest_deviation(Rk4::new(0.01), feedback, decay) < 1e-9);
    assert!(largest_deviation(Ros34pw2::fixed(0.01), feedback, decay) < 1e-6);
}

/// A staircase input: 1 until the first update after t0, then 2, 3, …; records when
/// each update happened.
struct Staircase {
    clock: SampleClock,
    level: f64,
    update_times: Vec<f64>,
}

impl Inputs<1, 1> for Staircase {
    fn at(&self, _t: f64, _x: &Vector1<f64>) -> Vector1<f64> {
        Vector1::new(self.level)
    }

    fn next_update(&self) -> f64 {
        self.clock.next_tick()
    }

    fn update(&mut self, t: f64, _x: &Vector1<f64>) {
        self.update_times.push(t);
        self.level += 1.0;
        self.clock.advance();
    }
}

#[test]
fn steps_end_on_discrete_updates_so_a_staircase_integrates_exactly() {
    let mut staircase = Staircase {
        clock: SampleClock::new(0.0, 0.25),
        level: 0.0,
        update_times: Vec::new(),
    };
    // One sample interval for the whole run: only the updates can end DOPRI5's steps.
    let span = Span {
        t0: 0.0,
        t1: 1.0,
        sample_interval: 1.0,
    };
    let mut dopri = DormandPrince54::new(Tolerances::new(1e-3, 1e-3));
    let (_, end) = run(
        &mut dopri,
        &Integrator1,
        &mut staircase,
        Vector1::zeros(),
        span,
    );
    // Levels 1, 2, 3, 4 for a quarter second each.
    assert!((end.expect("the run reaches t1")[0] - 2.5).abs() < 1e-12);
    assert_eq!(staircase.update_times, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
}

#[test]
fn the_divergence_test_stops_the_run_at_the_first_flagged_step() {
    let dt = 0.01;
    let span = Span {
        t0: 0.0,
        t1: 10.0,
        sample_interval: 0.1,
    };
    let end = simulate(
        &mut Rk4::new(dt),
        &HarmonicOscillator::new(1.0),
        &mut no_inputs(),
        Vector2::new(1.0, 0.0),
        &span,
        |_, x: &SVector<f64, 2>| x[0] < 0.0,
        |_, _, _| {},
    );
    // q = cos t first turns negative at π/2.
    let Err(IntegrationError::Diverged { t, state }) = end else {
        panic!("expected divergence, got {end:?}")
    };
    assert!(
        t > std::f64::consts::FRAC_PI_2 && t <= std::f64::consts::FRAC_PI_2 + dt,
        "stopped at {t}"
    );
    assert!(state[0] < 0.0);
}

#[test]
fn errors_say_when_and_in_which_state_the_run_stopped() {
    let error = IntegrationError::NonFiniteState {
        t: 1.25,
        state: Vector2::new(0.5, f64::NAN),
        last_t: 1.0,
        last_state: Vector2::new(0.25, 2.0),
    };
    assert_eq!(
        error.to_string(),
        "the state became non-finite at t = 1.25 s: x = [0.5, NaN]; the last finite state, at t = 1 s: x = [0.25, 2]"
    );
    let error: Box<dyn std::error::Error> = Box::new(IntegrationError::<1>::InvalidSpan {
        t0: 1.0,
        t1: 0.0,
        sample_interval: 0.1,
    });
    assert!(error.to_string().contains("t0 = 1 s, t1 = 0 s"), "{error}");
}
