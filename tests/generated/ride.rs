//! Ride behaviour of generated models on roads: the quarter car's simulated
//! body-acceleration transmissibility equals its analytic frequency response from the
//! linearised model, and the 7-DOF ride model over a bump at 30 km/h dissipates in its
//! dampers exactly the work the road does on its tires.

use core::f64::consts::TAU;

use vehicle::integrate::{simulate, Rk4, Span};
use vehicle::nalgebra::SVector;
use vehicle::road::{EventShape, RoadEvent, RoadProfile, Track, Tracks};
use vehicle::sim::{RoadFeed, StateSpace};
use vehicle::Model;

use crate::models::{QuarterCar, Ride7};

/// Road amplitude of the sine runs, m.
const ROAD_AMPLITUDE_M: f64 = 0.01;

/// The amplitude and phase of the `frequency` component of `values` sampled at
/// `times` (a whole number of periods, uniformly sampled).
fn harmonic(times: &[f64], values: &[f64], frequency: f64) -> (f64, f64) {
    let omega = TAU * frequency;
    let n = values.len() as f64;
    let (sin, cos) = times.iter().zip(values).fold((0.0, 0.0), |(s, c), (t, y)| {
        (s + y * (omega * t).sin(), c + y * (omega * t).cos())
    });
    let (a, b) = (2.0 * sin / n, 2.0 * cos / n);
    (a.hypot(b), b.atan2(a))
}

#[test]
fn quarter_car_simulated_transmissibility_matches_the_linearised_frequency_response() {
    let model = QuarterCar::default();
    let x0 = SVector::<f64, 4>::zeros();
    let u0 = SVector::<f64, 1>::zeros();
    let linear = StateSpace::of(&model, &x0, &u0);
    for frequency in [0.7_f64, 1.1, 2.5, 6.0, 11.0, 20.0] {
        let period = 1.0 / frequency;
        let samples_per_period = 200;
        let settle_periods = (8.0 / period).ceil();
        let measured_periods = 10.0;
        let t_start = settle_periods * period;
        let span = Span {
            t0: 0.0,
            t1: t_start + measured_periods * period,
            sample_interval: period / samples_per_period as f64,
        };
        let mut road = |t: f64, _x: &SVector<f64, 4>| {
            SVector::<f64, 1>::new(ROAD_AMPLITUDE_M * (TAU * frequency * t).sin())
        };
        let (mut times, mut accel) = (Vec::new(), Vec::new());
        let mut rk4 = Rk4::new(span.sample_interval / 4.0);
        simulate(
            &mut rk4,
            &model,
            &mut road,
            x0,
            &span,
            |_, _| false,
            |t, x, u| {
                if t >= t_start - 1e-9
                    && times.len() < samples_per_period * measured_periods as usize
                {
                    times.push(t);
                    accel.push(model.outputs(t, x, u)[QuarterCar::OUT_BODY_ACCEL]);
                }
            },
        )
        .expect("the quarter car stays finite");
        let (amplitude, phase) = harmonic(&times, &accel, frequency);
        let analytic = linear
            .response(QuarterCar::OUT_BODY_ACCEL, QuarterCar::IN_ZR, frequency)
            .expect("no eigenvalue on the imaginary axis");
        let simulated = amplitude / ROAD_AMPLITUDE_M;
        assert!(
            (simulated / analytic.norm() - 1.0).abs() < 0.02,
            "{frequency} Hz: simulated {simulated}, analytic {}",
            analytic.norm()
        );
        let phase_error = (phase - analytic.arg() + TAU / 2.0).rem_euclid(TAU) - TAU / 2.0;
        assert!(
            phase_error.abs() < 0.02,
            "{frequency} Hz: phase error {phase_error} rad"
        );
    }
}

#[test]
fn ride7_over_a_bump_at_30_kmh_dissipates_the_work_the_road_does() {
    let model = Ride7::default();
    let p = model.params();
    let bump = RoadEvent {
        shape: EventShape::Cosine,
        height_m: 0.05,
        length_m: 3.0,
        start_m: 5.0,
        tracks: Tracks::Both,
    };
    let speed = 30.0 / 3.6;
    let offsets = [p.a, p.a, -p.b, -p.b];
    let feed = RoadFeed::new(&bump, offsets);
    let zr_index = [
        Ride7::IN_ZR_FL,
        Ride7::IN_ZR_FR,
        Ride7::IN_ZR_RL,
        Ride7::IN_ZR_RR,
    ];
    let mut road = |t: f64, _x: &SVector<f64, 14>| {
        let mut u = SVector::<f64, 4>::zeros();
        for (index, height) in zr_index.into_iter().zip(feed.heights_m(speed * t)) {
            u[index] = height;
        }
        u
    };
    // Road velocity under each corner: the profile's slope times the speed.
    let road_rate = |t: f64| -> [f64; 4] {
        let h = 1e-5;
        core::array::from_fn(|corner| {
            let s = speed * t + offsets[corner];
            speed * (bump.height_m(Track::Left, s + h) - bump.height_m(Track::Left, s - h))
                / (2.0 * h)
        })
    };
    let x = [p.a, p.a, -p.b, -p.b];
    let y = [p.tf / 2.0, -p.tf / 2.0, p.tr / 2.0, -p.tr / 2.0];
    let mu = [p.muf, p.muf, p.mur, p.mur];
    let ks = [p.ksf, p.ksf, p.ksr, p.ksr];
    let cs = [p.csf, p.csf, p.csr, p.csr];
    let zu = [
        Ride7::IDX_ZU_FL,
        Ride7::IDX_ZU_FR,
        Ride7::IDX_ZU_RL,
        Ride7::IDX_ZU_RR,
    ];
    let zu_dot = [
        Ride7::IDX_ZU_FL_DOT,
        Ride7::IDX_ZU_FR_DOT,
        Ride7::IDX_ZU_RL_DOT,
        Ride7::IDX_ZU_RR_DOT,
    ];
    // The suspension stretch and its rate, first order in pitch and roll as in the
    // derived (small-angle) equations.
    let stretch = |s: &SVector<f64, 14>, k: usize, rate: bool| {
        let (z, th, ph, u) = if rate {
            (
                Ride7::IDX_ZS_DOT,
                Ride7::IDX_THETA_DOT,
                Ride7::IDX_PHI_DOT,
                zu_dot[k],
            )
        } else {
            (Ride7::IDX_ZS, Ride7::IDX_THETA, Ride7::IDX_PHI, zu[k])
        };
        s[z] - x[k] * s[th] + y[k] * s[ph] - s[u]
    };
    let energy = |s: &SVector<f64, 14>, zr: &SVector<f64, 4>| {
        let kinetic = 0.5 * p.ms * s[Ride7::IDX_ZS_DOT].powi(2)
            + 0.5 * p.iyy * s[Ride7::IDX_THETA_DOT].powi(2)
            + 0.5 * p.ixx * s[Ride7::IDX_PHI_DOT].powi(2)
            + (0..4)
                .map(|k| 0.5 * mu[k] * s[zu_dot[k]].powi(2))
                .sum::<f64>();
        let potential: f64 = (0..4)
            .map(|k| {
                0.5 * ks[k] * stretch(s, k, false).powi(2)
                    + 0.5 * p.kt * (s[zu[k]] - zr[zr_index[k]]).powi(2)
            })
            .sum();
        kinetic + potential
    };
    let dt = 2.5e-4;
    let span = Span {
        t0: 0.0,
        t1: 6.0,
        sample_interval: dt,
    };
    let (mut dissipated, mut work) = (0.0, 0.0);
    let mut previous: Option<(f64, f64)> = None;
    let mut energies = Vec::new();
    simulate(
        &mut Rk4::new(dt),
        &model,
        &mut road,
        SVector::zeros(),
        &span,
        |_, _| false,
        |t, s, u| {
            let damper_power: f64 = (0..4).map(|k| cs[k] * stretch(s, k, true).powi(2)).sum();
            let rates = road_rate(t);
            let road_power: f64 = (0..4)
                .map(|k| p.kt * (u[zr_index[k]] - s[zu[k]]) * rates[k])
                .sum();
            if let Some((last_damper, last_road)) = previous {
                dissipated += 0.5 * dt * (damper_power + last_damper);
                work += 0.5 * dt * (road_power + last_road);
            }
            previous = Some((damper_power, road_power));
            energies.push(energy(s, u));
        },
    )
    .expect("the ride model stays finite");
    let final_energy = *energies.last().expect("samples");
    let peak_energy = energies.iter().copied().fold(0.0, f64::max);
    assert!(work > 10.0, "the bump does work: {work} J");
    assert!(
        final_energy < 1e-3 * peak_energy,
        "settled: {final_energy} J left"
    );
    let imbalance = work - dissipated - (final_energy - energies[0]);
    assert!(
        imbalance.abs() < 1e-4 * work,
        "work {work} J, dissipated {dissipated} J, stored {final_energy} J: imbalance {imbalance} J"
    );
}
