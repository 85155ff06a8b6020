//! §6.7: Calspan unit checks, through the generated model: straight running at δ = 0,
//! r = 0, so that all four tires see the same slip, and the model's accelerations give
//! the sum of the tire forces (`m_t a_y = ΣF_y`, `m_t a_x = ΣF_x`); plus the bound
//! `|F| ≤ μ0 F_z` over random combined slips through the hand-written Calspan
//! implementation (which task 1 shows the model agrees with).

use vehicle_dynamics::reference::hmmwv::{calspan, tire_slip};
use vehicle_dynamics::rng::Rng;

use crate::support::{outputs, reference_params, state, Hmmwv, Input};

const SPEED: f64 = 20.0;

/// Sum over the four tires of `per_tire(F_z)` at the static loads.
fn sum_over_static_loads(model: &Hmmwv, per_tire: impl Fn(f64) -> f64) -> f64 {
    reference_params(model.params())
        .static_loads()
        .iter()
        .map(|&fz| per_tire(fz))
        .sum()
}

/// `(ΣF_x, ΣF_y)` in straight running at `SPEED` with side slip `tan α` and braking slip
/// `slip` on every tire.
fn total_tire_forces(model: &Hmmwv, tan_alpha: f64, slip: f64) -> (f64, f64) {
    let p = model.params();
    let guarded_speed = SPEED.hypot(p.speed_guard);
    let omega = (SPEED - slip * guarded_speed) / p.re;
    let x = state(&[
        ("vx", SPEED),
        ("vy", -tan_alpha * guarded_speed),
        ("omega_fl", omega),
        ("omega_fr", omega),
        ("omega_rl", omega),
        ("omega_rr", omega),
    ]);
    let y = outputs(model, &x, &Input::zeros());
    let mass = p.ms + 2.0 * p.muf + 2.0 * p.mur;
    (
        mass * y[Hmmwv::OUT_LONGITUDINAL_ACCEL],
        mass * y[Hmmwv::OUT_LATERAL_ACCEL],
    )
}

#[test]
fn small_slip_angle_gives_cornering_stiffness_times_tan_alpha() {
    let model = Hmmwv::default();
    let p = reference_params(model.params());
    let tan_alpha = 0.5f64.to_radians().tan();
    let (_, fy) = total_tire_forces(&model, tan_alpha, 0.0);
    let linear = sum_over_static_loads(&model, |fz| p.cornering_stiffness(fz) * tan_alpha);
    assert!(
        (fy / linear - 1.0).abs() < 0.02,
        "F_y/(C_α tan α) = {}",
        fy / linear
    );
}

#[test]
fn small_braking_slip_gives_slip_stiffness_times_slip() {
    let model = Hmmwv::default();
    let p = reference_params(model.params());
    let (fx, _) = total_tire_forces(&model, 0.0, 0.01);
    let linear = sum_over_static_loads(&model, |fz| p.slip_stiffness(fz) * 0.01);
    assert!(
        (-fx / linear - 1.0).abs() < 0.02,
        "F_x/(C_s S) = {}",
        -fx / linear
    );
}

#[test]
fn large_slip_angle_saturates_at_the_reduced_friction() {
    let model = Hmmwv::default();
    let alpha = 60f64.to_radians();
    let (_, fy) = total_tire_forces(&model, alpha.tan(), 0.0);
    let p = model.params();
    let reduced = sum_over_static_loads(&model, |fz| {
        p.mu0 * (1.0 - p.calspan_kmu * alpha.sin()) * fz
    });
    assert!(
        (fy / reduced - 1.0).abs() < 0.02,
        "F_y/(μ F_z) = {}",
        fy / reduced
    );
    assert!(fy < sum_over_static_loads(&model, |fz| p.mu0 * fz));
}

#[test]
fn locked_wheel_slip_saturates_at_the_sliding_friction() {
    let model = Hmmwv::default();
    let (fx, _) = total_tire_forces(&model, 0.0, 0.99);
    let p = model.params();
    let sliding = sum_over_static_loads(&model, |fz| p.mu0 * (1.0 - p.calspan_kmu * 0.99) * fz);
    assert!(
        (-fx / sliding - 1.0).abs() < 0.02,
        "F_x/(μ F_z) = {}",
        -fx / sliding
    );
}

#[test]
fn the_resultant_never_exceeds_mu_fz_on_any_road() {
    let p = reference_params(Hmmwv::default().params());
    let mut rng = Rng::new(67);
    for _ in 0..2000 {
        let speed = rng.uniform(1.0, 40.0);
        let slip = tire_slip(
            &p,
            speed,
            rng.uniform(-2.0, 2.0) * speed,
            0.0,
            speed / p.re * rng.uniform(0.0, 1.5),
        );
        let fz = rng.uniform(500.0, 15_000.0);
        let mu = rng.uniform(0.05, 1.5);
        let force = calspan(&p, &slip, fz, mu);
        let resultant = force.fx.hypot(force.fy);
        assert!(
            resultant <= mu * fz,
            "|F| = {resultant} > μ F_z = {}",
            mu * fz
        );
    }
}
