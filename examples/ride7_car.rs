//! A 7-DOF ride-only car — heave, pitch and roll of the body and four wheel hops — the
//! model declared once in `tests/models/ride7.rs` (bodies, springs, dampers and tire
//! springs in the DSL) with passenger-car parameters.
//!
//! The program is the model's command line (`vehicle::cli`: `run` with road heights
//! from a CSV table of the `zr_*` inputs, `linearize` with `--response zr_fl:...`,
//! ...). Its test drives the car over ISO 8608 random roads (each axle on its track,
//! `RoadFeed`) through the generic run path, weighting the body's vertical acceleration
//! with ISO 2631-1 `W_k` as the samples arrive, and checks that the linear model's
//! comfort scales with the class's road amplitude (class D is exactly twice class C on
//! the same seed) and worsens with speed.
//!
//! `cargo run --release --example ride7_car -- linearize --response zr_fl:deflection_fl`

use std::process::ExitCode;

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

fn main() -> ExitCode {
    vehicle::cli::main(car())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io;
    use vehicle::nalgebra::SVector;
    use vehicle::road::{Iso8608Class, RandomRoad};
    use vehicle::signal::{rms, vibration_dose_value, Weighting, WeightingFilter};
    use vehicle::sim::{run, Method, Recorder, RoadFeed, RunSpec, SampleRef, Stops};
    use vehicle::Model;

    /// Simulated time and the start transient left out of the metrics, s.
    const DURATION_S: f64 = 20.0;
    const TRANSIENT_S: f64 = 3.0;
    /// Sample (and RK4) interval, s.
    const DT_S: f64 = 1e-3;

    /// Records the `W_k`-weighted body vertical acceleration of each sample after the
    /// start transient.
    struct WeightedHeave<'a> {
        model: &'a Ride7,
        filter: WeightingFilter,
        weighted: Vec<f64>,
    }

    impl Recorder<14, 4, 4> for WeightedHeave<'_> {
        fn record(&mut self, sample: &SampleRef<'_, 14, 4, 4>) -> io::Result<()> {
            let rates = self.model.rhs(sample.time_s, sample.state, sample.inputs);
            let value = self.filter.step(rates[Ride7::IDX_ZS_DOT]);
            if sample.time_s >= TRANSIENT_S {
                self.weighted.push(value);
            }
            Ok(())
        }
    }

    /// `W_k`-weighted RMS (m/s²) and VDV (m/s^1.75) of the body vertical acceleration at
    /// `speed` m/s on a road of `class` (seed 1, left/right coherence 0.5).
    fn comfort(model: &Ride7, class: Iso8608Class, speed: f64) -> (f64, f64) {
        let p = model.params();
        let road = RandomRoad::generate(class, speed * DURATION_S + 2.0 * p.b, 0.5, 1);
        let feed = RoadFeed::new(&road, [p.a, p.a, -p.b, -p.b]);
        let mut inputs =
            |t: f64, _: &SVector<f64, 14>| SVector::<f64, 4>::from(feed.heights_m(speed * t));
        let spec = RunSpec {
            method: Method::Rk4 { dt: DT_S },
            duration_s: DURATION_S,
            sample_s: DT_S,
        };
        let mut heave = WeightedHeave {
            model,
            filter: WeightingFilter::new(&Weighting::WK, 1.0 / DT_S),
            weighted: Vec::new(),
        };
        let report = run(
            model,
            &mut inputs,
            SVector::zeros(),
            &spec,
            Stops::default(),
            &mut heave,
        )
        .expect("a valid run spec");
        assert!(
            report.completed(),
            "the ride model stays finite: {:?}",
            report.end
        );
        (
            rms(&heave.weighted),
            vibration_dose_value(&heave.weighted, DT_S),
        )
    }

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
