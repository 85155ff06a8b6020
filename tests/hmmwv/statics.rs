//! §6.1–6.2: static loads at rest, no drift at rest or in straight free-rolling running,
//! and exactly zero tire forces when the wheels roll freely.

use vehicle::integrate::{simulate, Rk4, Span};
use vehicle::Model;

use crate::support::{
    free_rolling, outputs, run_at_held_speed, state_index, Hmmwv, Input, State, NU, NX, NY,
};

/// Index of the first tire-load output (fl, fr, rl, rr follow).
const TIRE_LOAD_FL: usize = Hmmwv::OUT_TIRE_LOAD_FL;

#[test]
fn static_tire_loads_are_6541_and_6223_newtons() {
    let model = Hmmwv::default();
    let y = outputs(&model, &State::zeros(), &Input::zeros());
    let loads = [0, 1, 2, 3].map(|k| y[TIRE_LOAD_FL + k]);
    for front in &loads[..2] {
        assert!((front - 6541.0).abs() < 1.0, "front load {front}");
    }
    for rear in &loads[2..] {
        assert!((rear - 6223.0).abs() < 1.0, "rear load {rear}");
    }
    let p = model.params();
    let weight = (p.ms + 2.0 * p.muf + 2.0 * p.mur) * p.g;
    assert!((loads.iter().sum::<f64>() - weight).abs() < 1e-3 * weight);
    // §6.1 rounds m_t to 2602 kg: 25 527 N; the exact parameters give 25 528.6 N.
    assert!((weight - 25_527.0).abs() < 2.0, "total weight {weight}");
}

#[test]
fn free_rolling_gives_zero_tire_forces_and_constant_speed() {
    let model = Hmmwv::default();
    let x = free_rolling(&model, 20.0);
    let dx = model.rhs(0.0, &x, &Input::zeros());
    let speed = x[Hmmwv::IDX_VX];
    for (k, name) in <Hmmwv as Model<NX, NU, NY>>::STATE_NAMES.iter().enumerate() {
        let expected = match *name {
            "xg" => speed,
            _ if name.starts_with("spin_") => x[state_index(&name.replace("spin", "omega"))],
            _ => 0.0,
        };
        assert_eq!(dx[k], expected, "d{name}/dt");
    }
    let y = outputs(&model, &x, &Input::zeros());
    assert_eq!(y[Hmmwv::OUT_LONGITUDINAL_ACCEL], 0.0);
    assert_eq!(y[Hmmwv::OUT_LATERAL_ACCEL], 0.0);
}

/// Largest |φ| and |θ| over 60 s from `x0` with no inputs.
fn largest_roll_and_pitch(model: &Hmmwv, x0: State) -> (f64, f64, State) {
    let mut largest = (0.0_f64, 0.0_f64);
    let span = Span {
        t0: 0.0,
        t1: 60.0,
        sample_interval: 0.1,
    };
    let mut inputs = Input::zeros();
    let end = simulate(
        &mut Rk4::new(0.01),
        model,
        &mut inputs,
        x0,
        &span,
        |_, _| false,
        |_, x, _| {
            largest.0 = largest.0.max(x[Hmmwv::IDX_PHI].abs());
            largest.1 = largest.1.max(x[Hmmwv::IDX_THETA].abs());
        },
    )
    .expect("the simulation runs");
    (largest.0, largest.1, end)
}

#[test]
fn roll_and_pitch_do_not_drift_at_rest_over_60_s() {
    let (roll, pitch, end) = largest_roll_and_pitch(&Hmmwv::default(), State::zeros());
    assert!(roll < 1e-12 && pitch < 1e-12, "roll {roll}, pitch {pitch}");
    assert!(end.amax() < 1e-12, "state after 60 s {}", end.transpose());
}

#[test]
fn roll_pitch_and_speed_do_not_drift_at_constant_speed_over_60_s() {
    let model = Hmmwv::default();
    let x0 = free_rolling(&model, 25.0);
    let (roll, pitch, end) = largest_roll_and_pitch(&model, x0);
    assert!(roll < 1e-12 && pitch < 1e-12, "roll {roll}, pitch {pitch}");
    assert_eq!(end[Hmmwv::IDX_VX], x0[Hmmwv::IDX_VX]);
    assert_eq!(end[Hmmwv::IDX_VY], 0.0);
    assert_eq!(end[Hmmwv::IDX_R], 0.0);
}

/// With rolling resistance on (0.015), the speed hold keeps the speed, and at steady
/// running the pitch returns to zero (`Σ F_x = 0` ⇒ `a_x = 0`).
#[test]
fn speed_hold_keeps_speed_against_rolling_resistance() {
    let mut model = Hmmwv::default();
    model.update_params(|p| p.frr = 0.015);
    let end = run_at_held_speed(&model, 25.0, |_| 0.0, 20.0, 1.0, |_, _, _| {});
    assert!(
        (end[Hmmwv::IDX_VX] - 25.0).abs() < 1e-3,
        "speed {}",
        end[Hmmwv::IDX_VX]
    );
    assert!(
        end[Hmmwv::IDX_THETA].abs() < 1e-5,
        "pitch {}",
        end[Hmmwv::IDX_THETA]
    );
    assert!(
        end[Hmmwv::IDX_PHI].abs() < 1e-12,
        "roll {}",
        end[Hmmwv::IDX_PHI]
    );
}
