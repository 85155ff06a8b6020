//! The study's manoeuvres against the expected bands of reference §5.4 (RK4 at 1 ms,
//! the study's setting), the agreement of RK4, Dormand–Prince and ROS34PW2, the default
//! RK4 step of `hmmwv run`, and the checks behind the rows that miss their band.
//!
//! Rows that miss their band (reported as FAIL by `hmmwv validate`; the bands are not
//! widened) are not asserted as bands: what explains them is asserted instead — the
//! suspension-only roll of a step is the band's roll, and the small-steer yaw gain is the
//! published form's.

use vehicle::hmmwv::study::{
    default_rk4_step, evaluate, linearize, run, straight_running_state, BandResult, DriverInputs,
    Quantity, RunOutcome, RunSettings, SpeedControl, StudyRun, StudySteering, RK4_STABILITY_MARGIN,
    STUDY_BANDS, STUDY_RUNS,
};
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::maneuver::StepSteer;
use vehicle::sim::Method;

type Model = Hmmwv14Published;

fn study_run(name: &str) -> StudyRun {
    *STUDY_RUNS
        .iter()
        .find(|run| run.name == name)
        .expect("a study run")
}

fn simulate(study_run: &StudyRun, method: Method, duration_s: f64) -> RunOutcome {
    let model = Model::default();
    let mut driver = DriverInputs::<Model>::new(
        study_run.steering.profile(),
        SpeedControl::hold(study_run.speed_mps(), 0.0),
    );
    let settings = RunSettings {
        method,
        duration_s,
        sample_s: 0.01,
        max_sideslip_rad: 30f64.to_radians(),
    };
    let x0 = straight_running_state(&model, study_run.speed_mps());
    run(&model, &mut driver, x0, &settings)
}

/// The band rows of run `name` for `quantities`, measured on an RK4 1 ms run.
fn rows(name: &str, quantities: &[Quantity]) -> Vec<BandResult> {
    let study_run = study_run(name);
    let outcome = simulate(&study_run, Method::RK4_STUDY, study_run.duration_s);
    let diverged = outcome.error.is_some();
    STUDY_BANDS
        .iter()
        .filter(|band| band.run == name && quantities.contains(&band.quantity))
        .map(|band| evaluate(band, &outcome.trajectory, diverged))
        .collect()
}

fn assert_in_bands(name: &str, quantities: &[Quantity]) {
    let results = rows(name, quantities);
    assert_eq!(results.len(), quantities.len());
    for result in results {
        assert!(
            result.pass,
            "{name} {}: {:?} outside {}..{}",
            result.band.quantity.label(),
            result.value,
            result.band.low,
            result.band.high
        );
    }
}

use Quantity::{LateralAccelG, RollDeg, YawRateDegS};

#[test]
fn the_double_lane_change_lands_in_its_bands() {
    assert_in_bands("double-lane-change", &[LateralAccelG, RollDeg, YawRateDegS]);
}

#[test]
fn the_slalom_lands_in_its_bands() {
    assert_in_bands("slalom", &[LateralAccelG, RollDeg, YawRateDegS]);
}

#[test]
fn the_saturated_step_settles_in_its_a_y_and_yaw_rate_bands() {
    assert_in_bands("step-90deg-120kmh", &[LateralAccelG, YawRateDegS]);
}

#[test]
fn the_linear_step_at_50_kmh_lands_in_its_a_y_and_yaw_rate_bands() {
    assert_in_bands("step-90deg-50kmh", &[LateralAccelG, YawRateDegS]);
}

#[test]
fn the_step_at_120_kmh_with_20_deg_lands_in_its_roll_band() {
    assert_in_bands("step-20deg-120kmh", &[RollDeg]);
}

/// Steady value of `value(x)` over the last second of a held step.
fn steady(outcome: &RunOutcome, value: impl Fn(&vehicle::hmmwv::study::Sample) -> f64) -> f64 {
    let samples = outcome.trajectory.samples();
    let end = samples.last().expect("samples").time_s;
    let window: Vec<f64> = samples
        .iter()
        .filter(|s| s.time_s >= end - 1.0)
        .map(value)
        .collect();
    window.iter().sum::<f64>() / window.len() as f64
}

#[test]
fn the_suspension_roll_of_the_linear_step_is_the_bands_roll() {
    // The 50 km/h band (1.2 deg) is m_s a_y h_phi / (K_phi - m_s g h_phi): the roll of
    // the body relative to the axles. Removing the axles' roll from the tires'
    // deflection brings the model's roll into the band.
    let outcome = simulate(&study_run("step-90deg-50kmh"), Method::RK4_STUDY, 10.0);
    assert!(outcome.error.is_none());
    let p = *Model::default().params();
    let suspension_roll_deg = steady(&outcome, |s| {
        let x = &s.state;
        let axle_roll = 0.5
            * ((x[Model::IDX_ZU_FL] - x[Model::IDX_ZU_FR]) / p.tf
                + (x[Model::IDX_ZU_RL] - x[Model::IDX_ZU_RR]) / p.tr);
        (x[Model::IDX_PHI] - axle_roll).to_degrees()
    });
    let a_y = steady(&outcome, |s| s.lateral_accel_g);
    // 2.44 deg/g (§6.5) at the measured a_y, within 5 %.
    let expected = 2.44 * a_y;
    assert!(
        (suspension_roll_deg - expected).abs() < 0.05 * expected.abs(),
        "suspension roll {suspension_roll_deg} deg, expected {expected} deg"
    );
    assert!((1.08..=1.32).contains(&suspension_roll_deg.abs()));
}

#[test]
fn the_small_steer_yaw_gain_at_120_kmh_is_the_published_forms() {
    // §6.6: the published form's linear yaw-rate gain at 120 km/h is 8.92 1/s.
    let small = StudyRun {
        steering: StudySteering::Step(StepSteer {
            amplitude_deg: -3.6,
            ..StepSteer::default()
        }),
        ..study_run("step-20deg-120kmh")
    };
    let outcome = simulate(&small, Method::RK4_STUDY, 8.0);
    assert!(outcome.error.is_none());
    let gain = steady(&outcome, |s| s.yaw_rate_deg_s / s.road_wheel_deg);
    assert!((gain - 8.92).abs() < 0.02 * 8.92, "gain {gain} 1/s");
}

#[test]
fn rk4_dormand_prince_and_ros34pw2_agree_on_the_lane_change() {
    // The first pulse and the dwell: 4 s covers the largest a_y and roll.
    let lane_change = study_run("double-lane-change");
    let runs: Vec<RunOutcome> = [
        Method::RK4_STUDY,
        Method::DP54_DEFAULT,
        Method::IMPLICIT_DEFAULT,
    ]
    .into_iter()
    .map(|method| simulate(&lane_change, method, 4.0))
    .collect();
    let reference = runs[0].trajectory.samples();
    for other in &runs[1..] {
        assert!(other.error.is_none());
        let samples = other.trajectory.samples();
        assert_eq!(samples.len(), reference.len());
        let worst = |value: fn(&vehicle::hmmwv::study::Sample) -> f64| {
            reference
                .iter()
                .zip(samples)
                .map(|(a, b)| (value(a) - value(b)).abs())
                .fold(0.0, f64::max)
        };
        // Stated tolerances: 1e-5 g, 1e-5 deg, 1e-4 deg/s over every 10 ms sample (seen:
        // 1e-9 g for Dormand–Prince, 5e-8 g for ROS34PW2).
        let (a_y, roll, yaw) = (
            worst(|s| s.lateral_accel_g),
            worst(|s| s.roll_deg),
            worst(|s| s.yaw_rate_deg_s),
        );
        eprintln!("worst difference: {a_y:.2e} g, {roll:.2e} deg, {yaw:.2e} deg/s");
        assert!(a_y < 1e-5 && roll < 1e-5 && yaw < 1e-4);
    }
}

#[test]
fn the_default_rk4_step_follows_the_speed_and_keeps_the_yaw_rate_within_0_1_percent() {
    let model = Model::default();
    // The stiffest modes are the wheel spins, |λ| ≈ 116 1/s at 120 km/h and 274 1/s at
    // 50 km/h: the speed hold's 10 ms, and half of it.
    for (name, expected_dt) in [("double-lane-change", 1e-2), ("slalom", 5e-3)] {
        let study_run = study_run(name);
        let dt = default_rk4_step(&model, study_run.speed_mps()).expect("modes");
        assert_eq!(dt, expected_dt, "{name}");
        let stiffest = linearize(&model, study_run.speed_mps())
            .expect("modes")
            .iter()
            .map(|mode| mode.eigenvalue.norm())
            .fold(0.0, f64::max);
        assert!(
            dt * stiffest <= RK4_STABILITY_MARGIN && 2.0 * dt * stiffest > RK4_STABILITY_MARGIN
        );
        // Against RK4 at 1 ms, which is within 1e-10 of the peak of RK4 at 0.1 ms here.
        let default = simulate(&study_run, Method::Rk4 { dt }, 6.0);
        let fine = simulate(&study_run, Method::RK4_STUDY, 6.0);
        assert!(default.error.is_none());
        let (samples, exact) = (default.trajectory.samples(), fine.trajectory.samples());
        assert_eq!(samples.len(), exact.len());
        let peak = exact
            .iter()
            .map(|s| s.yaw_rate_deg_s.abs())
            .fold(0.0, f64::max);
        let worst = samples
            .iter()
            .zip(exact)
            .map(|(a, b)| (a.yaw_rate_deg_s - b.yaw_rate_deg_s).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-3 * peak, "{name}: {worst} deg/s of {peak}");
    }
}
