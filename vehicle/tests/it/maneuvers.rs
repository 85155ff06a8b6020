//! The handwheel profiles of §5: values at known times, continuity, and the double
//! lane change's lateral-offset property.

use std::f64::consts::{PI, TAU};

use vehicle::integrate::{Rk4, Span};
use vehicle::maneuver::{DoubleLaneChange, HandwheelProfile, Slalom, StepSteer};
use vehicle::nalgebra::{Vector1, Vector2};

use crate::models::LateralPointMass;
use crate::run;

fn assert_close(actual: f64, expected: f64) {
    assert!((actual - expected).abs() < 1e-9, "{actual} != {expected}");
}

/// Spacing of the points continuity is checked on, seconds.
const SPACING_S: f64 = 1e-5;

/// The largest change of the profile between neighbouring points over `[from, to]`.
fn largest_jump(profile: &impl HandwheelProfile, from: f64, to: f64) -> f64 {
    let points = ((to - from) / SPACING_S) as u32;
    (0..points)
        .map(|index| from + f64::from(index) * SPACING_S)
        .map(|t| (profile.handwheel_deg(t + SPACING_S) - profile.handwheel_deg(t)).abs())
        .fold(0.0, f64::max)
}

/// Continuity with slope at most `max_slope_deg_per_s`: no jump larger than the slope
/// allows between neighbouring points.
fn assert_continuous(
    profile: &impl HandwheelProfile,
    from: f64,
    to: f64,
    max_slope_deg_per_s: f64,
) {
    let jump = largest_jump(profile, from, to);
    assert!(
        jump <= 1.001 * max_slope_deg_per_s * SPACING_S,
        "jump of {jump} deg"
    );
}

#[test]
fn step_steer_ramps_linearly_to_ninety_degrees_clockwise() {
    let step = StepSteer::default();
    assert_eq!(
        (step.amplitude_deg, step.start_s, step.ramp_s),
        (-90.0, 1.0, 0.2)
    );
    assert_close(step.handwheel_deg(0.5), 0.0);
    assert_close(step.handwheel_deg(1.0), 0.0);
    assert_close(step.handwheel_deg(1.05), -22.5);
    assert_close(step.handwheel_deg(1.1), -45.0);
    assert_close(step.handwheel_deg(1.2), -90.0);
    assert_close(step.handwheel_deg(8.0), -90.0);
    assert_close(step.handwheel_rad(8.0), -PI / 2.0);
}

#[test]
fn step_steer_is_continuous_and_an_ideal_step_is_not() {
    assert_continuous(&StepSteer::default(), 0.0, 2.0, 90.0 / 0.2);
    let ideal = StepSteer {
        ramp_s: 0.0,
        ..StepSteer::default()
    };
    assert_close(largest_jump(&ideal, 0.5, 1.5), 90.0);
}

#[test]
fn double_lane_change_is_two_opposite_sine_pulses_around_a_dwell() {
    let dlc = DoubleLaneChange::default();
    assert_eq!(
        (dlc.amplitude_deg, dlc.start_s, dlc.period_s, dlc.dwell_s),
        (30.0, 1.0, 2.5, 1.0)
    );
    assert_close(dlc.return_start_s(), 4.5);
    assert_close(dlc.end_s(), 7.0);
    let expected = [
        (0.5, 0.0),
        (1.0, 0.0),
        (1.0 + 2.5 / 4.0, 30.0),
        (1.0 + 2.5 / 2.0, 0.0),
        (1.0 + 3.0 * 2.5 / 4.0, -30.0),
        (4.0, 0.0),
        (4.5 + 2.5 / 4.0, -30.0),
        (4.5 + 3.0 * 2.5 / 4.0, 30.0),
        (7.0, 0.0),
        (9.0, 0.0),
    ];
    for (t, handwheel_deg) in expected {
        assert_close(dlc.handwheel_deg(t), handwheel_deg);
    }
    assert_continuous(&dlc, 0.0, 8.0, TAU * dlc.amplitude_deg / dlc.period_s);
}

#[test]
fn double_lane_change_shifts_the_path_by_the_full_sine_offset_and_back() {
    // Lateral acceleration following the handwheel with peak a_p: the first full sine
    // leaves zero lateral speed and an offset a_p T²/(2π); the second takes it back.
    let dlc = DoubleLaneChange::default();
    let peak_acceleration = 0.49 * 9.81;
    let model = LateralPointMass {
        gain: peak_acceleration / dlc.amplitude_deg,
    };
    let mut handwheel = |t: f64, _: &Vector2<f64>| Vector1::new(dlc.handwheel_deg(t));
    let span = Span {
        t0: 0.0,
        t1: dlc.end_s() + 1.0,
        sample_interval: 0.5,
    };
    let (samples, end) = run(
        &mut Rk4::new(1e-3),
        &model,
        &mut handwheel,
        Vector2::zeros(),
        span,
    );
    end.expect("the point mass stays finite");
    let state_at = |t: f64| {
        samples
            .iter()
            .find(|(t_sample, _)| (t_sample - t).abs() < 1e-9)
            .expect("a sample")
            .1
    };
    let offset = peak_acceleration * dlc.period_s * dlc.period_s / TAU;
    let after_first_pulse = state_at(dlc.start_s + dlc.period_s);
    assert!(
        (after_first_pulse[0] - offset).abs() < 1e-6,
        "offset {} != {offset}",
        after_first_pulse[0]
    );
    assert!(after_first_pulse[1].abs() < 1e-9);
    let after_return = state_at(dlc.end_s() + 1.0);
    assert!(
        after_return[0].abs() < 1e-6 && after_return[1].abs() < 1e-9,
        "{after_return}"
    );
}

#[test]
fn slalom_steers_at_the_cone_frequency_for_whole_cycles() {
    let slalom = Slalom::default();
    let frequency_hz = 50.0 / 3.6 / 36.0;
    assert_close(slalom.frequency_hz, frequency_hz);
    assert_eq!(
        (slalom.amplitude_deg, slalom.start_s, slalom.cycles),
        (60.0, 1.0, 5)
    );
    let period = 1.0 / frequency_hz;
    assert_close(slalom.end_s(), 1.0 + 5.0 * period);
    assert_close(slalom.handwheel_deg(0.9), 0.0);
    assert_close(slalom.handwheel_deg(1.0 + period / 4.0), 60.0);
    assert_close(slalom.handwheel_deg(1.0 + 4.75 * period), -60.0);
    assert_close(slalom.handwheel_deg(slalom.end_s() + 0.1), 0.0);
    assert_continuous(
        &slalom,
        0.0,
        slalom.end_s() + 1.0,
        TAU * frequency_hz * slalom.amplitude_deg,
    );
    let trucks = Slalom::for_cone_spacing(60.0, 50.0 / 3.6, 30.0);
    assert!((trucks.frequency_hz - 0.23).abs() < 0.002);
}
