//! First-order `state` items in generated code: a lag of an input follows its analytic
//! solution, and a state whose rate reads the kinematics (`vel_x`) and drives a force
//! gives the equations written by hand, with their exact Jacobian; a number with a unit
//! is the number.

use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::SVector;
use vehicle::Model;
use vehicle_dynamics::rng::Rng;

use super::models::LagCar;

const NX: usize = LagCar::NX;
const NU: usize = LagCar::NU;

#[test]
fn states_follow_the_coordinates_and_speeds_in_the_state_vector() {
    assert_eq!(LagCar::STATE_NAMES, ["x", "v_lag", "y", "x_dot"]);
    assert_eq!(LagCar::STATE_UNITS, ["m", "m/s", "m", "m/s"]);
}

#[test]
fn a_number_with_a_unit_is_that_number_with_the_unit_checked() {
    let model = LagCar::default();
    let (x, u) = (SVector::<f64, NX>::zeros(), SVector::<f64, NU>::zeros());
    let y = model.outputs(0.0, &x, &u);
    assert_eq!(y[LagCar::OUT_PRELOAD_ACCEL], 20.0 / model.params().m);
    assert_eq!(LagCar::OUTPUT_UNITS[LagCar::OUT_PRELOAD_ACCEL], "m/s^2");
}

#[test]
fn a_first_order_lag_follows_its_analytic_solution() {
    let model = LagCar::default();
    let mut u = SVector::<f64, NU>::zeros();
    u[LagCar::IN_TARGET] = 0.3;
    let driven = Driven::new(&model, &u);
    let (dt, tau) = (1e-3, model.params().tau_y);
    let mut x = SVector::<f64, NX>::zeros();
    for step in 1..=1000 {
        x = rk4_step(&driven, (step - 1) as f64 * dt, &x, dt);
        let t = step as f64 * dt;
        let exact = 0.3 * (1.0 - (-t / tau).exp());
        assert!(
            (x[LagCar::IDX_Y] - exact).abs() < 1e-10,
            "at {t}: {} vs {exact}",
            x[LagCar::IDX_Y]
        );
    }
    let y = model.outputs(1.0, &x, &u)[LagCar::OUT_Y_RATE];
    assert!(
        (y - (0.3 - x[LagCar::IDX_Y]) / tau).abs() < 1e-12,
        "der(y) is the rate"
    );
}

#[test]
fn a_state_of_the_kinematics_gives_the_hand_written_equations() {
    let model = LagCar::default();
    let p = *model.params();
    let mut rng = Rng::new(2);
    for _ in 0..50 {
        let x = SVector::<f64, NX>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let u = SVector::<f64, NU>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let (q, v_lag, y, v) = (
            x[LagCar::IDX_X],
            x[LagCar::IDX_V_LAG],
            x[LagCar::IDX_Y],
            x[LagCar::IDX_X_DOT],
        );
        // m v̇ = -k x - c v_lag + 20 N, v̇_lag = (v - v_lag)/τ, ẏ = (target - y)/τ_y
        let expected = [
            (LagCar::IDX_X, v),
            (LagCar::IDX_V_LAG, (v - v_lag) / p.tau),
            (LagCar::IDX_Y, (u[LagCar::IN_TARGET] - y) / p.tau_y),
            (LagCar::IDX_X_DOT, (-p.k * q - p.c * v_lag + 20.0) / p.m),
        ];
        let rhs = model.rhs(0.0, &x, &u);
        for (i, e) in expected {
            assert!(
                (rhs[i] - e).abs() < 1e-12 * (1.0 + e.abs()),
                "rhs[{i}]: {} vs {e}",
                rhs[i]
            );
        }
        let j = model.jacobian_x(0.0, &x, &u);
        let entries = [
            (LagCar::IDX_V_LAG, LagCar::IDX_X_DOT, 1.0 / p.tau),
            (LagCar::IDX_V_LAG, LagCar::IDX_V_LAG, -1.0 / p.tau),
            (LagCar::IDX_Y, LagCar::IDX_Y, -1.0 / p.tau_y),
            (LagCar::IDX_X_DOT, LagCar::IDX_X, -p.k / p.m),
            (LagCar::IDX_X_DOT, LagCar::IDX_V_LAG, -p.c / p.m),
            (LagCar::IDX_X_DOT, LagCar::IDX_X_DOT, 0.0),
        ];
        for (r, col, e) in entries {
            assert!(
                (j[(r, col)] - e).abs() < 1e-12 * (1.0 + e.abs()),
                "J[{r}, {col}]"
            );
        }
    }
}
