//! §6.9 and §5.2–5.4: no wheel lifts in the study's manoeuvres (open-loop double lane
//! change at 120 km/h, slalom at 50 km/h, speed held), and their peaks fall in the
//! derived expectation bands of §5.4.

use vehicle::maneuver::{DoubleLaneChange, HandwheelProfile, Slalom};

use crate::support::{run_at_held_speed, Hmmwv};

/// Smallest tire load and peak |a_y| (g), |φ| (°), |r| (°/s) of a manoeuvre.
#[derive(Debug, Default)]
struct Peaks {
    min_tire_load: f64,
    lateral_accel_g: f64,
    roll_deg: f64,
    yaw_rate_deg_s: f64,
}

fn peaks(speed: f64, profile: &impl HandwheelProfile, duration: f64) -> Peaks {
    let model = Hmmwv::default();
    let mut peaks = Peaks {
        min_tire_load: f64::INFINITY,
        ..Peaks::default()
    };
    let handwheel = |t: f64| profile.handwheel_rad(t);
    run_at_held_speed(&model, speed, handwheel, duration, 0.005, |_, x, y| {
        for k in 0..4 {
            peaks.min_tire_load = peaks.min_tire_load.min(y[Hmmwv::OUT_TIRE_LOAD_FL + k]);
        }
        let ay_g = y[Hmmwv::OUT_LATERAL_ACCEL].abs() / model.params().g;
        peaks.lateral_accel_g = peaks.lateral_accel_g.max(ay_g);
        peaks.roll_deg = peaks.roll_deg.max(x[Hmmwv::IDX_PHI].abs().to_degrees());
        peaks.yaw_rate_deg_s = peaks.yaw_rate_deg_s.max(x[Hmmwv::IDX_R].abs().to_degrees());
    });
    peaks
}

fn assert_in(value: f64, low: f64, high: f64, what: &str) {
    assert!(
        (low..=high).contains(&value),
        "{what} = {value}, expected {low}–{high}"
    );
}

#[test]
fn double_lane_change_at_120_kmh_lifts_no_wheel() {
    let dlc = DoubleLaneChange::default();
    let p = peaks(120.0 / 3.6, &dlc, dlc.end_s() + 1.0);
    assert!(p.min_tire_load > 1000.0, "{p:?}");
    assert_in(p.lateral_accel_g, 0.45, 0.50, "peak a_y [g]");
    assert_in(p.roll_deg, 1.1, 1.6, "peak roll [°]");
    assert_in(p.yaw_rate_deg_s, 11.0, 13.0, "peak yaw rate [°/s]");
}

#[test]
fn slalom_at_50_kmh_lifts_no_wheel() {
    let slalom = Slalom::default();
    let p = peaks(50.0 / 3.6, &slalom, slalom.end_s());
    assert!(p.min_tire_load > 1000.0, "{p:?}");
    assert_in(p.lateral_accel_g, 0.25, 0.27, "peak a_y [g]");
    assert_in(p.roll_deg, 0.6, 0.9, "peak roll [°]");
    assert_in(p.yaw_rate_deg_s, 12.0, 13.0, "peak yaw rate [°/s]");
}
