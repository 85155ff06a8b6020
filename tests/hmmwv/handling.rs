//! §6.5, §6.6 and §6.8: steady cornering, the linear yaw-rate gain of the published
//! form, and the signs of the responses to steering and braking.

use std::f64::consts::PI;

use vehicle::integrate::{simulate, DormandPrince54, Span, Tolerances};

use crate::support::{
    free_rolling, outputs, reference_params, run_at_held_speed, Hmmwv, Input, Output, State,
};

/// A handwheel ramp from 0 to `angle` (rad) over 0.2 s, then held.
fn ramp_to(angle: f64) -> impl Fn(f64) -> f64 {
    move |t: f64| angle * (t / 0.2).min(1.0)
}

/// The state and outputs at the end of `duration` seconds of a held steer at `speed`.
fn steady_state(model: &Hmmwv, speed: f64, handwheel: f64, duration: f64) -> (State, Output) {
    let mut last = None;
    run_at_held_speed(
        model,
        speed,
        ramp_to(handwheel),
        duration,
        0.1,
        |_, x, y| last = Some((*x, *y)),
    );
    last.expect("samples")
}

#[test]
fn steady_cornering_has_lateral_acceleration_v_squared_over_r() {
    let model = Hmmwv::default();
    let (x, y) = steady_state(&model, 50.0 / 3.6, 36f64.to_radians(), 8.0);
    let (vx, vy, r) = (x[Hmmwv::IDX_VX], x[Hmmwv::IDX_VY], x[Hmmwv::IDX_R]);
    let ay = y[Hmmwv::OUT_LATERAL_ACCEL];
    let speed = vx.hypot(vy);
    let radius = speed / r;
    assert!(ay > 0.15 * 9.81, "a meaningful lateral acceleration: {ay}");
    assert!(
        (ay - vx * r).abs() < 1e-3 * ay,
        "a_y {ay} vs v_x r {}",
        vx * r
    );
    assert!(
        (ay - speed * speed / radius).abs() < 5e-3 * ay,
        "a_y {ay} vs V²/R {}",
        speed * speed / radius
    );
}

/// Steady roll angle at lateral acceleration `ay` with the suspension springs and the
/// tire springs in series: each axle rolls on its tires by
/// `φ_u,i = (K_φs,i (φ − φ_u,i) + m_s,i a_y h_rc,i)/K_φt` (`K_φt = k_t t²/2`), and the body
/// balances `m_s h_φ (a_y + g φ) = Σ K_φs,i (φ − φ_u,i)`.
fn roll_with_tire_compliance(model: &Hmmwv, ay: f64) -> f64 {
    let p = reference_params(model.params());
    let axles = [
        (
            p.ksf * p.tf * p.tf / 2.0,
            p.kt * p.tf * p.tf / 2.0,
            p.ms * p.b / p.wheelbase(),
            p.hrcf,
        ),
        (
            p.ksr * p.tr * p.tr / 2.0,
            p.kt * p.tr * p.tr / 2.0,
            p.ms * p.a / p.wheelbase(),
            p.hrcr,
        ),
    ];
    let mut stiffness = -p.ms * p.g * p.roll_arm() * p.roll_gravity;
    let mut moment = p.ms * p.roll_arm() * ay;
    for (spring, tire, sprung_mass, roll_centre) in axles {
        stiffness += spring * tire / (spring + tire);
        moment += spring * sprung_mass * ay * roll_centre * p.link_forces / (spring + tire);
    }
    moment / stiffness
}

/// §6.5's roll gradient (2.44 °/g) takes the tires as rigid; the published model's
/// linear tire springs roll the axles too, which raises the gradient to 3.14 °/g. The
/// steady roll matches that series-spring prediction, and the total lateral load
/// transfer moment is `m_s a_y h_s + m_s g h_φ φ` (the handling body carries the
/// unsprung masses at the CG, so they add no transfer of their own).
#[test]
fn steady_roll_and_load_transfer_follow_the_springs_in_series() {
    let model = Hmmwv::default();
    let (x, y) = steady_state(&model, 50.0 / 3.6, 36f64.to_radians(), 8.0);
    let ay = y[Hmmwv::OUT_LATERAL_ACCEL];
    let phi = x[Hmmwv::IDX_PHI];
    let expected = roll_with_tire_compliance(&model, ay);
    assert!(
        (phi / expected - 1.0).abs() < 0.01,
        "roll {phi} vs {expected}"
    );
    let gradient = phi.to_degrees() / (ay / model.params().g);
    assert!(
        (3.12..3.16).contains(&gradient),
        "roll gradient {gradient} °/g"
    );

    let p = reference_params(model.params());
    let transfer = (y[Hmmwv::OUT_TIRE_LOAD_FR] - y[Hmmwv::OUT_TIRE_LOAD_FL]) * p.tf / 2.0
        + (y[Hmmwv::OUT_TIRE_LOAD_RR] - y[Hmmwv::OUT_TIRE_LOAD_RL]) * p.tr / 2.0;
    let expected_transfer = p.ms * ay * p.hs + p.ms * p.g * p.roll_arm() * phi;
    assert!(
        (transfer / expected_transfer - 1.0).abs() < 0.01,
        "load transfer moment {transfer} vs {expected_transfer}"
    );
}

/// Steady `r/δ` at `speed` for a 0.2° road-wheel steer, speed held.
fn yaw_rate_gain(speed_kmh: f64) -> f64 {
    let model = Hmmwv::default();
    let delta = 0.2 * PI / 180.0;
    let (x, _) = steady_state(
        &model,
        speed_kmh / 3.6,
        delta * model.params().steering_ratio,
        6.0,
    );
    x[Hmmwv::IDX_R] / delta
}

#[test]
fn yaw_rate_gain_at_50_kmh_is_that_of_the_published_form() {
    let gain = yaw_rate_gain(50.0);
    assert!(
        (gain / 4.04 - 1.0).abs() < 0.02,
        "r/δ = {gain} 1/s at 50 km/h"
    );
}

#[test]
fn yaw_rate_gain_at_120_kmh_is_that_of_the_published_form() {
    let gain = yaw_rate_gain(120.0);
    assert!(
        (gain / 8.92 - 1.0).abs() < 0.02,
        "r/δ = {gain} 1/s at 120 km/h"
    );
}

#[test]
fn left_steer_turns_left_and_rolls_the_right_side_down() {
    let model = Hmmwv::default();
    let (x, y) = steady_state(&model, 50.0 / 3.6, 45f64.to_radians(), 3.0);
    assert!(x[Hmmwv::IDX_R] > 0.0, "yaw rate {}", x[Hmmwv::IDX_R]);
    assert!(y[Hmmwv::OUT_LATERAL_ACCEL] > 0.0);
    assert!(x[Hmmwv::IDX_PHI] > 0.0, "roll {}", x[Hmmwv::IDX_PHI]);
    assert!(
        y[Hmmwv::OUT_TIRE_LOAD_FR] > y[Hmmwv::OUT_TIRE_LOAD_FL],
        "outer front load {} vs inner {}",
        y[Hmmwv::OUT_TIRE_LOAD_FR],
        y[Hmmwv::OUT_TIRE_LOAD_FL]
    );
}

#[test]
fn braking_decelerates_pitches_nose_down_and_loads_the_front() {
    let model = Hmmwv::default();
    let mut braking = Input::zeros();
    for k in 0..4 {
        braking[Hmmwv::IN_BRAKE_FL + k] = 600.0;
    }
    let span = Span {
        t0: 0.0,
        t1: 1.0,
        sample_interval: 1.0,
    };
    let x = simulate(
        &mut DormandPrince54::new(Tolerances::new(1e-8, 1e-10)),
        &model,
        &mut braking,
        free_rolling(&model, 20.0),
        &span,
        |_, _| false,
        |_, _, _| {},
    )
    .expect("the simulation runs");
    let y = outputs(&model, &x, &braking);
    let at_rest = outputs(&model, &State::zeros(), &Input::zeros());
    assert!(
        y[Hmmwv::OUT_LONGITUDINAL_ACCEL] < -1.0,
        "a_x {}",
        y[Hmmwv::OUT_LONGITUDINAL_ACCEL]
    );
    assert!(x[Hmmwv::IDX_THETA] > 0.0, "pitch {}", x[Hmmwv::IDX_THETA]);
    for load in [Hmmwv::OUT_TIRE_LOAD_FL, Hmmwv::OUT_TIRE_LOAD_FR] {
        assert!(
            y[load] > at_rest[load] + 100.0,
            "front load {} vs static {}",
            y[load],
            at_rest[load]
        );
    }
    for load in [Hmmwv::OUT_TIRE_LOAD_RL, Hmmwv::OUT_TIRE_LOAD_RR] {
        assert!(
            y[load] < at_rest[load] - 100.0,
            "rear load {} vs static {}",
            y[load],
            at_rest[load]
        );
    }
}
