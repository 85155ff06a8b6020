//! The HMMWV as an ammunition carrier, declared as a parameter file only
//! (`examples/ammunition_carrier.toml`, made with `hmmwv params` and edited): a 1000 kg
//! payload raises the sprung mass and CG and enlarges the inertias. The program prints
//! the roll gradient of the empty HMMWV and of the carrier in the same steady turn; its
//! test checks that the payload raises it.
//!
//! `cargo run --release --example ammunition_carrier`

use vehicle::hmmwv::study::{run, straight_running_state, DriverInputs, RunSettings, SpeedControl};
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::maneuver::StepSteer;
use vehicle::sim::{params_from_toml, Method};

/// The carrier's parameter file.
const CARRIER_PARAMS: &str = include_str!("ammunition_carrier.toml");
/// Speed of the steady turn, m/s.
const SPEED_MPS: f64 = 50.0 / 3.6;

/// The carrier model.
fn carrier() -> Hmmwv14Published {
    let mut model = Hmmwv14Published::default();
    params_from_toml(&mut model, CARRIER_PARAMS).expect("the example's parameter file is valid");
    model
}

/// Steady roll over steady lateral acceleration after a 40° handwheel step at 50 km/h,
/// degrees per g.
fn roll_gradient_deg_per_g(model: &Hmmwv14Published) -> f64 {
    let steer = StepSteer {
        amplitude_deg: 40.0,
        ..StepSteer::default()
    };
    let mut driver =
        DriverInputs::<Hmmwv14Published>::new(&steer, SpeedControl::hold(SPEED_MPS, 0.0));
    let settings = RunSettings {
        method: Method::RK4_STUDY,
        duration_s: 6.0,
        sample_s: 0.1,
        max_sideslip_rad: 0.5,
    };
    let outcome = run(
        model,
        &mut driver,
        straight_running_state(model, SPEED_MPS),
        &settings,
    );
    let last = outcome
        .trajectory
        .samples()
        .last()
        .expect("the run records samples");
    last.roll_deg / last.lateral_accel_g
}

fn main() {
    let empty = roll_gradient_deg_per_g(&Hmmwv14Published::default());
    let loaded = roll_gradient_deg_per_g(&carrier());
    println!("roll gradient, 40 deg handwheel at 50 km/h: empty {empty:.2} deg/g, ammunition carrier {loaded:.2} deg/g");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_payload_raises_the_roll_gradient() {
        let empty = roll_gradient_deg_per_g(&Hmmwv14Published::default());
        let loaded = roll_gradient_deg_per_g(&carrier());
        assert!(empty > 2.0, "empty {empty} deg/g");
        assert!(
            loaded > 1.5 * empty,
            "carrier {loaded} vs empty {empty} deg/g"
        );
    }
}
