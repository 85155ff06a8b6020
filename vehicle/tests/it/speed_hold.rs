//! The PI speed hold: it reaches its target on a first-order longitudinal plant in
//! closed loop, splits the torque over four wheels and does not wind up.

use vehicle::integrate::{DormandPrince54, Inputs, SampleClock, Span, Tolerances};
use vehicle::maneuver::SpeedHold;
use vehicle::nalgebra::{SVector, Vector1};

use crate::models::LongitudinalPlant;
use crate::run;

const PLANT: LongitudinalPlant = LongitudinalPlant {
    mass_kg: 2500.0,
    wheel_radius_m: 0.47,
    drag_n_per_mps: 120.0,
};

/// The speed hold sampled every `clock` tick, driving the plant's four wheel torques.
struct SampledSpeedHold {
    hold: SpeedHold,
    clock: SampleClock,
}

impl Inputs<1, 4> for SampledSpeedHold {
    fn at(&self, _t: f64, _x: &Vector1<f64>) -> SVector<f64, 4> {
        SVector::from(self.hold.wheel_torques_nm())
    }

    fn next_update(&self) -> f64 {
        self.clock.next_tick()
    }

    fn update(&mut self, _t: f64, x: &Vector1<f64>) {
        self.hold.update(x[0], self.clock.period());
        self.clock.advance();
    }
}

#[test]
fn the_speed_hold_brings_the_plant_to_its_target_within_torque_limits() {
    let max_torque_nm = 4000.0;
    let hold =
        SpeedHold::new(800.0, 200.0, 33.33).with_torque_limits_nm(-max_torque_nm, max_torque_nm);
    let mut inputs = SampledSpeedHold {
        hold,
        clock: SampleClock::new(0.0, 0.01),
    };
    let span = Span {
        t0: 0.0,
        t1: 60.0,
        sample_interval: 0.1,
    };
    let mut dopri = DormandPrince54::new(Tolerances::new(1e-8, 1e-8));
    let (samples, end) = run(&mut dopri, &PLANT, &mut inputs, Vector1::new(25.0), span);
    let final_speed = end.expect("the plant stays finite")[0];
    assert!(
        (final_speed - 33.33).abs() < 1e-3,
        "final speed {final_speed}"
    );
    // The integral carries the torque that holds the speed against the drag.
    let holding = PLANT.holding_torque_nm(33.33);
    assert!(
        (inputs.hold.total_torque_nm() - holding).abs() < 0.01 * holding,
        "{}",
        inputs.hold.total_torque_nm()
    );
    // 8 m/s short at the start: the controller saturates, then comes off the limit.
    assert!(
        samples.iter().all(|(_, x)| x[0] < 33.33 + 0.2),
        "overshoot above 0.2 m/s"
    );
}

#[test]
fn the_torque_is_split_equally_and_clamped() {
    let mut hold = SpeedHold::new(100.0, 0.0, 10.0).with_torque_limits_nm(-200.0, 300.0);
    assert_eq!(hold.update(9.0, 0.01), 100.0);
    assert_eq!(hold.wheel_torques_nm(), [25.0; 4]);
    assert_eq!(hold.update(0.0, 0.01), 300.0);
    assert_eq!(hold.update(20.0, 0.01), -200.0);
    assert_eq!(hold.wheel_torques_nm(), [-50.0; 4]);
}

#[test]
fn the_integral_does_not_wind_up_while_the_torque_is_saturated() {
    let mut hold = SpeedHold::new(10.0, 50.0, 30.0).with_torque_limits_nm(0.0, 1000.0);
    // 100 s at 20 m/s short: an unclamped integral would reach 2000 m, twenty times
    // what saturates the torque.
    for _ in 0..10_000 {
        hold.update(10.0, 0.01);
    }
    // The integral stops where the torque reaches the limit.
    assert!(
        (hold.total_torque_nm() - 1000.0).abs() < 1.0,
        "{}",
        hold.total_torque_nm()
    );
    // Slightly above target: the torque comes off the limit at once.
    let torque = hold.update(30.5, 0.01);
    assert!(torque < 900.0, "still near the limit at {torque} N·m");
}
