//! Ride analysis through the library API: ISO 8608 roads reproduce their class PSD and
//! are reproducible from their seed, the ISO 2631-1 weightings reproduce the standard's
//! weighting factors on sampled sines, the road events and profile files give the
//! heights they describe, and the HMMWV over a bump at 30 km/h.

use vehicle::hmmwv::study::{ride, RideMetrics, RideSettings, VehicleModel};
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::road::{
    EventShape, Iso8608Class, ProfileTable, RandomRoad, RoadEvent, RoadProfile, Track, Tracks,
    ISO8608_N0,
};
use vehicle::signal::{rms, welch_psd, Psd, Weighting, WeightingFilter};

/// Least-squares line through `ln G` against `ln(n / n0)` over `band`: the level at
/// `n0` and the slope.
fn fit_log_log(psd: &Psd, band: (f64, f64)) -> (f64, f64) {
    let points: Vec<(f64, f64)> = psd
        .frequency
        .iter()
        .zip(&psd.density)
        .filter(|(n, _)| (band.0..=band.1).contains(*n))
        .map(|(n, g)| ((n / ISO8608_N0).ln(), g.ln()))
        .collect();
    let count = points.len() as f64;
    let mean_x = points.iter().map(|p| p.0).sum::<f64>() / count;
    let mean_y = points.iter().map(|p| p.1).sum::<f64>() / count;
    let sxy: f64 = points.iter().map(|p| (p.0 - mean_x) * (p.1 - mean_y)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mean_x).powi(2)).sum();
    let slope = sxy / sxx;
    ((mean_y - slope * mean_x).exp(), slope)
}

#[test]
fn iso8608_roads_reproduce_their_class_level_at_n0_and_waviness_two() {
    for class in [Iso8608Class::A, Iso8608Class::D, Iso8608Class::H] {
        let road = RandomRoad::generate(class, 5_000.0, 0.5, 2026);
        for track in [Track::Left, Track::Right] {
            let psd = welch_psd(road.samples_m(track), 1.0 / road.spacing_m(), 4096);
            let (level, slope) = fit_log_log(&psd, (0.02, 2.0));
            let relative = level / class.gd_n0_m3() - 1.0;
            assert!(
                relative.abs() < 0.05,
                "class {} {track:?}: G_d(n0) {level:e} vs {:e}",
                class.letter(),
                class.gd_n0_m3()
            );
            assert!(
                (slope + 2.0).abs() < 0.1,
                "class {} {track:?}: slope {slope}",
                class.letter()
            );
        }
    }
}

#[test]
fn iso8608_classes_step_by_four_from_a_at_sixteen_micro_cubic_metres() {
    assert_eq!(Iso8608Class::A.gd_n0_m3(), 16e-6);
    for pair in Iso8608Class::ALL.windows(2) {
        assert!((pair[1].gd_n0_m3() / pair[0].gd_n0_m3() - 4.0).abs() < 1e-12);
    }
    assert_eq!(Iso8608Class::from_letter("c"), Some(Iso8608Class::C));
    assert_eq!(Iso8608Class::from_letter("I"), None);
}

#[test]
fn a_seed_gives_the_same_road_and_another_seed_another_road() {
    let road = |seed| RandomRoad::generate(Iso8608Class::C, 500.0, 0.5, seed);
    assert_eq!(road(42), road(42));
    assert_ne!(
        road(42).samples_m(Track::Left),
        road(43).samples_m(Track::Left)
    );
}

#[test]
fn coherence_one_gives_equal_tracks_and_zero_uncorrelated_ones() {
    let equal = RandomRoad::generate(Iso8608Class::C, 2_000.0, 1.0, 5);
    assert_eq!(equal.samples_m(Track::Left), equal.samples_m(Track::Right));
    let independent = RandomRoad::generate(Iso8608Class::C, 5_000.0, 0.0, 5);
    let (left, right) = (
        independent.samples_m(Track::Left),
        independent.samples_m(Track::Right),
    );
    let product: f64 = left.iter().zip(right).map(|(l, r)| l * r).sum();
    let correlation = product / (left.len() as f64 * rms(left) * rms(right));
    assert!(correlation.abs() < 0.1, "correlation {correlation}");
}

#[test]
fn the_random_road_is_periodic_and_interpolates_between_its_samples() {
    let road = RandomRoad::generate(Iso8608Class::B, 300.0, 0.5, 9);
    let samples = road.samples_m(Track::Left);
    let spacing = road.spacing_m();
    assert_eq!(road.height_m(Track::Left, 3.0 * spacing), samples[3]);
    let midpoint = road.height_m(Track::Left, 3.5 * spacing);
    assert!((midpoint - 0.5 * (samples[3] + samples[4])).abs() < 1e-15);
    let shifted = road.height_m(Track::Left, 3.0 * spacing + road.period_m());
    assert!((shifted - samples[3]).abs() < 1e-12);
}

/// ISO 2631-1:1997 Table 3 weighting factors at one-third-octave band centres
/// (frequency `10^(k/10)` Hz).
const WK_FACTORS: [(f64, f64); 5] = [
    (0.501, 0.418),
    (1.0, 0.482),
    (3.981, 0.967),
    (7.943, 1.036),
    (10.0, 0.988),
];
const WD_FACTORS: [(f64, f64); 4] = [(0.501, 0.853), (1.0, 1.011), (1.995, 0.890), (3.981, 0.512)];

#[test]
fn weighted_rms_of_a_pure_sine_is_the_standard_weighting_factor() {
    let sample_rate = 1000.0;
    for (weighting, factors) in [
        (Weighting::WK, &WK_FACTORS[..]),
        (Weighting::WD, &WD_FACTORS[..]),
    ] {
        for &(frequency, factor) in factors {
            let mut filter = WeightingFilter::new(&weighting, sample_rate);
            let weighted: Vec<f64> = (0..40_000)
                .map(|i| {
                    let t = i as f64 / sample_rate;
                    filter.step((core::f64::consts::TAU * frequency * t).sin())
                })
                .collect();
            // After 10 s the 0.4 Hz high-pass has settled; the sine's RMS is 1/√2.
            let ratio = rms(&weighted[10_000..]) * core::f64::consts::SQRT_2;
            assert!(
                (ratio / factor - 1.0).abs() < 0.02,
                "{weighting:?} at {frequency} Hz: {ratio} vs {factor}"
            );
            assert!((weighting.gain(frequency) / factor - 1.0).abs() < 0.02);
        }
    }
}

#[test]
fn road_events_have_their_shape_on_their_tracks() {
    let bump = RoadEvent {
        shape: EventShape::Cosine,
        height_m: 0.1,
        length_m: 2.0,
        start_m: 5.0,
        tracks: Tracks::Only(Track::Left),
    };
    assert_eq!(bump.height_m(Track::Left, 4.9), 0.0);
    assert!((bump.height_m(Track::Left, 6.0) - 0.1).abs() < 1e-15);
    assert!((bump.height_m(Track::Left, 5.5) - 0.05).abs() < 1e-15);
    assert_eq!(bump.height_m(Track::Right, 6.0), 0.0);
    let half_sine = RoadEvent {
        shape: EventShape::HalfSine,
        tracks: Tracks::Both,
        ..bump
    };
    assert!((half_sine.height_m(Track::Right, 5.5) - 0.1 * 0.5_f64.sqrt()).abs() < 1e-15);
    let pothole = RoadEvent {
        shape: EventShape::Pothole,
        ..half_sine
    };
    assert_eq!(pothole.height_m(Track::Right, 5.1), -0.1);
    assert_eq!(pothole.height_m(Track::Right, 7.1), 0.0);
    let step = RoadEvent {
        shape: EventShape::Step,
        ..half_sine
    };
    assert_eq!(step.height_m(Track::Left, 4.99), 0.0);
    assert_eq!(step.height_m(Track::Left, 500.0), 0.1);
}

#[test]
fn a_profile_file_is_interpolated_and_held_at_its_ends() {
    let text = "distance_m,left_m,right_m\n# measured\n0,0,0\n2,0.02,-0.01\n4,0,0.03\n";
    let table = ProfileTable::from_csv(text.as_bytes()).expect("valid profile");
    assert!((table.height_m(Track::Left, 1.0) - 0.01).abs() < 1e-15);
    assert!((table.height_m(Track::Right, 3.0) - 0.01).abs() < 1e-15);
    assert_eq!(table.height_m(Track::Right, 10.0), 0.03);
    assert_eq!(table.height_m(Track::Left, -1.0), 0.0);
    let backwards = "distance_m,left_m,right_m\n0,0,0\n0,0.1,0\n";
    let error = ProfileTable::from_csv(backwards.as_bytes()).expect_err("not increasing");
    assert_eq!(error.line, 3, "{error}");
    assert!(error.to_string().contains("distance_m"), "{error}");
    let header = ProfileTable::from_csv("s,l,r\n0,0,0\n".as_bytes()).expect_err("bad header");
    assert!(
        header.to_string().contains("distance_m,left_m,right_m"),
        "{header}"
    );
}

#[test]
fn a_bump_at_30_kmh_is_felt_by_the_rear_axle_a_wheelbase_later_and_settles_without_wheel_lift() {
    type Model = Hmmwv14Published;
    let model = Model::default();
    let bump = RoadEvent {
        shape: EventShape::Cosine,
        height_m: 0.05,
        length_m: 3.0,
        start_m: 10.0,
        tracks: Tracks::Both,
    };
    let speed = 30.0 / 3.6;
    let settings = RideSettings::new(speed, 7.0);
    let outcome = ride(&model, &bump, &settings);
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    let samples = outcome.trajectory.samples();
    let first_on_bump = |corner: usize| {
        samples
            .iter()
            .find(|s| s.inputs[Model::IN_ROAD[corner]] > 1e-6)
            .expect("the corner reaches the bump")
            .time_s
    };
    let wheelbase = model.params().a + model.params().b;
    let delay = first_on_bump(2) - first_on_bump(0);
    assert!(
        (delay - wheelbase / speed).abs() <= settings.sample_s + 1e-9,
        "delay {delay} s"
    );
    let metrics = RideMetrics::of::<Model>(&outcome.trajectory);
    assert_eq!(metrics.wheel_lift_s, [0.0; 4]);
    assert!(samples
        .iter()
        .all(|s| s.tire_load_n.iter().all(|&load| load > 1000.0)));
    assert!(metrics.vertical_accel_peak > 1.0, "{metrics:?}");
    // Settled: the last second is quiet against the peak, the suspension back at static.
    let tail: Vec<f64> = samples[samples.len() - 1000..]
        .iter()
        .map(|s| s.outputs[Model::OUT_BODY_ACCEL[0]])
        .collect();
    assert!(
        rms(&tail) < 0.01 * metrics.vertical_accel_peak,
        "tail RMS {}",
        rms(&tail)
    );
    let last = samples.last().expect("samples");
    for index in Model::OUT_SUSPENSION_TRAVEL {
        assert!(last.outputs[index].abs() < 1e-3, "{}", last.outputs[index]);
    }
}

#[test]
fn hmmwv_transmissibility_is_symmetric_and_tends_to_the_tire_rate_above_wheel_hop() {
    let model = Hmmwv14Published::default();
    let gains = vehicle::hmmwv::study::transmissibility(&model, 60.0 / 3.6, &[1.0, 10.0, 300.0]);
    for row in 0..3 {
        let left_right = |gain: &[Vec<f64>; 4], front: usize| {
            (gain[front][row] / gain[front + 1][row] - 1.0).abs()
        };
        assert!(left_right(&gains.body_accel, 0) < 1e-6 && left_right(&gains.body_accel, 2) < 1e-6);
        assert!(left_right(&gains.tire_load, 0) < 1e-6 && left_right(&gains.tire_load, 2) < 1e-6);
    }
    // Far above wheel hop the wheel stands still: the load follows the road through k_t.
    for corner in 0..4 {
        let high = gains.tire_load[corner][2];
        assert!(
            (high / model.params().kt - 1.0).abs() < 0.02,
            "corner {corner}: {high} N/m"
        );
    }
    // Wheel hop (~10 Hz) transmits far more to the body than 1 Hz does per metre of road.
    assert!(gains.body_accel[0][1] > 5.0 * gains.body_accel[0][0]);
}
