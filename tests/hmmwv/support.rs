//! Shared test support: the generated model, its parameters and state/input orders in
//! the hand-written reference's terms (`vehicle_dynamics::reference::model_order`), states built from
//! named values, random states in physically sensible ranges, and the input glue for
//! simulations (handwheel profile plus a sampled PI speed hold).

use vehicle::integrate::{simulate, DormandPrince54, Inputs, SampleClock, Span, Tolerances};
use vehicle::maneuver::SpeedHold;
use vehicle::nalgebra::SVector;
use vehicle::Model;
use vehicle_dynamics::rng::Rng;

pub use vehicle_dynamics::reference::model_order::{
    input_map, reference_params, state_index, state_map, state_names, to_model_input,
    to_model_state, to_reference_input, to_reference_state, Hmmwv, Input, State, NU, NX, NY,
};

pub type Output = SVector<f64, NY>;

/// A model state from `(name, value)` pairs, zero elsewhere.
pub fn state(values: &[(&str, f64)]) -> State {
    let mut x = State::zeros();
    for (name, value) in values {
        x[state_index(name)] = *value;
    }
    x
}

/// Straight running at `speed` with free-rolling wheels: `ω = v/R_e`, and `v_x` taken
/// as `ω R_e` so that the slip is exactly zero in floating point.
pub fn free_rolling(model: &Hmmwv, speed: f64) -> State {
    let re = model.params().re;
    let omega = speed / re;
    let mut x = state(&[("vx", omega * re)]);
    for corner in ["fl", "fr", "rl", "rr"] {
        x[state_index(&format!("omega_{corner}"))] = omega;
    }
    x
}

/// A model input vector with handwheel angle `handwheel` (rad) and all else zero.
pub fn steer(handwheel: f64) -> Input {
    let mut u = Input::zeros();
    u[Hmmwv::IN_HANDWHEEL] = handwheel;
    u
}

/// A random model state and input (reference order mapped to the model's): v_x 5–40
/// m/s, v_y ±2, r ±0.5, body ±0.03 m or rad, ride velocities ±0.3, wheel speeds within ±10 % of v_x/R_e,
/// handwheel ±90°, drive and brake torques up to 1 kN·m, wheel and road heights
/// ±8 mm and ±4 mm (tire load within ±5 kN of static: the wheels stay on the ground).
pub fn random_state_and_input(rng: &mut Rng, re: f64) -> (State, Input) {
    let mut reference_x = [0.0; NX];
    let mut reference_u = [0.0; NU];
    for k in 0..3 {
        reference_x[k] = rng.uniform(-0.03, 0.03);
    }
    for k in 3..7 {
        reference_x[k] = rng.uniform(-0.008, 0.008);
    }
    for k in 7..14 {
        reference_x[k] = rng.uniform(-0.3, 0.3);
    }
    let vx = rng.uniform(5.0, 40.0);
    let planar = [
        rng.uniform(-100.0, 100.0),
        rng.uniform(-100.0, 100.0),
        rng.uniform(-3.0, 3.0),
        vx,
        rng.uniform(-2.0, 2.0),
        rng.uniform(-0.5, 0.5),
    ];
    reference_x[14..20].copy_from_slice(&planar);
    for k in 20..24 {
        reference_x[k] = rng.uniform(-10.0, 10.0);
        reference_x[k + 4] = vx / re * rng.uniform(0.9, 1.1);
    }
    reference_u[0] = rng.uniform(-90.0, 90.0).to_radians();
    for k in 1..9 {
        reference_u[k] = rng.uniform(0.0, 1000.0);
    }
    for k in 9..13 {
        reference_u[k] = rng.uniform(-0.004, 0.004);
    }
    // Road friction from 0.45 to 0.75 or 0.95 to 1.25 (μ0 = 0.85): away from zero, so
    // that a relative difference step is not lost in rounding.
    for k in 13..17 {
        let change = rng.uniform(0.1, 0.4);
        reference_u[k] = if rng.uniform(0.0, 1.0) < 0.5 {
            -change
        } else {
            change
        };
    }
    (to_model_state(&reference_x), to_model_input(&reference_u))
}

/// Inputs of a constant-speed manoeuvre: a handwheel angle (rad) as a function of time
/// and a PI speed hold sampled every `period` seconds, its torque split over the wheels.
pub struct HeldSpeed<F> {
    handwheel: F,
    hold: SpeedHold,
    clock: SampleClock,
}

/// Sample period of the speed hold.
const HOLD_PERIOD: f64 = 0.01;

impl<F: Fn(f64) -> f64> HeldSpeed<F> {
    /// Holds `speed` (m/s) while steering by `handwheel(t)`.
    pub fn new(speed: f64, handwheel: F) -> Self {
        Self {
            handwheel,
            hold: SpeedHold::new(4000.0, 4000.0, speed).with_torque_limits_nm(-8000.0, 8000.0),
            clock: SampleClock::new(0.0, HOLD_PERIOD),
        }
    }
}

impl<F: Fn(f64) -> f64> Inputs<NX, NU> for HeldSpeed<F> {
    fn at(&self, t: f64, _x: &State) -> Input {
        let mut u = steer((self.handwheel)(t));
        for (k, torque) in self.hold.wheel_torques_nm().iter().enumerate() {
            u[Hmmwv::IN_DRIVE_FL + k] = *torque;
        }
        u
    }

    fn next_update(&self) -> f64 {
        self.clock.next_tick()
    }

    fn update(&mut self, _t: f64, x: &State) {
        self.hold.update(x[Hmmwv::IDX_VX], self.clock.period());
        self.clock.advance();
    }
}

/// The model's outputs at `(x, u)`.
pub fn outputs(model: &Hmmwv, x: &State, u: &Input) -> Output {
    model.outputs(0.0, x, u)
}

/// Simulates `duration` seconds from free rolling at `speed` with the speed held and
/// the handwheel at `handwheel(t)`, with Dormand–Prince 5(4); `on_sample(t, x, y)` sees
/// every `sample_interval`. Returns the final state.
pub fn run_at_held_speed(
    model: &Hmmwv,
    speed: f64,
    handwheel: impl Fn(f64) -> f64,
    duration: f64,
    sample_interval: f64,
    mut on_sample: impl FnMut(f64, &State, &Output),
) -> State {
    let mut inputs = HeldSpeed::new(speed, handwheel);
    let span = Span {
        t0: 0.0,
        t1: duration,
        sample_interval,
    };
    let mut integrator = DormandPrince54::new(Tolerances::new(1e-8, 1e-10));
    simulate(
        &mut integrator,
        model,
        &mut inputs,
        free_rolling(model, speed),
        &span,
        |_, _| false,
        |t, x, u| on_sample(t, x, &outputs(model, x, u)),
    )
    .expect("the simulation runs")
}
