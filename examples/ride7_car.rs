//! A 7-DOF ride-only car — heave, pitch and roll of the body and four wheel hops — the
//! model declared once in `tests/models/ride7.rs` (bodies, springs, dampers and tire
//! springs in the DSL) with passenger-car parameters, driven over an ISO 8608 random
//! road with each axle on its track (`RoadFeed`). The program prints the ISO 2631-1
//! weighted RMS vertical acceleration and VDV at two speeds and on two road classes; the
//! test checks that the linear model's comfort scales with the class's road amplitude
//! (class D is exactly twice class C on the same seed) and worsens with speed.
//!
//! `cargo run --release --example ride7_car`

use vehicle::integrate::{simulate, Rk4, Span};
use vehicle::nalgebra::SVector;
use vehicle::road::{Iso8608Class, RandomRoad};
use vehicle::signal::{rms, vibration_dose_value, Weighting, WeightingFilter};
use vehicle::sim::RoadFeed;
use vehicle::Model;

include!("../tests/models/ride7.rs");

/// A mid-size passenger car.
fn car() -> Ride7 {
    Ride7::new(Ride7Params {
        ms: 1200.0,
        ixx: 400.0,
        iyy: 1800.0,
        muf: 40.0,
        mur: 35.0,
        a: 1.1,
        b: 1.5,
        tf: 1.5,
        tr: 1.5,
        ksf: 25_000.0,
        ksr: 22_000.0,
        csf: 1800.0,
        csr: 1600.0,
        kt: 200_000.0,
    })
}

/// Simulated time and the start transient left out of the metrics, s.
const DURATION_S: f64 = 20.0;
const TRANSIENT_S: f64 = 3.0;
/// Sample (and RK4) interval, s.
const DT_S: f64 = 1e-3;

/// `W_k`-weighted RMS (m/s²) and VDV (m/s^1.75) of the body vertical acceleration at
/// `speed` m/s on a road of `class` (seed 1, left/right coherence 0.5).
fn comfort(model: &Ride7, class: Iso8608Class, speed: f64) -> (f64, f64) {
    let p = model.params();
    let road = RandomRoad::generate(class, speed * DURATION_S + 2.0 * p.b, 0.5, 1);
    let feed = RoadFeed::new(&road, [p.a, p.a, -p.b, -p.b]);
    let mut inputs =
        |t: f64, _: &SVector<f64, 14>| SVector::<f64, 4>::from(feed.heights_m(speed * t));
    let span = Span {
        t0: 0.0,
        t1: DURATION_S,
        sample_interval: DT_S,
    };
    let mut filter = WeightingFilter::new(&Weighting::WK, 1.0 / DT_S);
    let mut weighted = Vec::new();
    simulate(
        &mut Rk4::new(DT_S),
        model,
        &mut inputs,
        SVector::zeros(),
        &span,
        |_, _| false,
        |t, x, u| {
            let accel = model.rhs(t, x, u)[Ride7::IDX_ZS_DOT];
            let value = filter.step(accel);
            if t >= TRANSIENT_S {
                weighted.push(value);
            }
        },
    )
    .expect("the ride model stays finite");
    (rms(&weighted), vibration_dose_value(&weighted, DT_S))
}

fn main() {
    let model = car();
    for class in [Iso8608Class::C, Iso8608Class::D] {
        for speed_kmh in [60.0, 90.0] {
            let (a_wz, vdv) = comfort(&model, class, speed_kmh / 3.6);
            println!(
                "class {} at {speed_kmh} km/h: a_wz {a_wz:.3} m/s^2, VDV {vdv:.3} m/s^1.75",
                class.letter()
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comfort_scales_with_road_amplitude_and_worsens_with_speed() {
        let model = car();
        let (class_c, _) = comfort(&model, Iso8608Class::C, 60.0 / 3.6);
        let (class_d, _) = comfort(&model, Iso8608Class::D, 60.0 / 3.6);
        assert!(
            (class_d / class_c - 2.0).abs() < 1e-9,
            "D/C {}",
            class_d / class_c
        );
        let (faster, _) = comfort(&model, Iso8608Class::C, 90.0 / 3.6);
        assert!(
            faster > 1.1 * class_c,
            "90 km/h {faster} vs 60 km/h {class_c}"
        );
    }
}
