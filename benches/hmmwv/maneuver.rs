//! The whole 10 s double lane change at 120 km/h, as `hmmwv run double-lane-change`
//! runs it (speed held, samples every 10 ms), with RK4 at the step `hmmwv run` takes by
//! default (`default_rk4_step`: 10 ms here, the speed hold's period, the longest step the
//! driver allows) and at the study's 1 ms, adaptive Dormand–Prince 5(4) and implicit
//! ROS34PW2 at their default tolerances.
//!
//! Printed before timing, per integrator: steps, right-hand-side evaluations per step,
//! Jacobian evaluations, and the largest yaw-rate difference from a converged solution
//! (RK4 at 0.1 ms) over the recorded samples, relative to its peak. Criterion's time per
//! iteration is the wall time of 10 simulated seconds.

use criterion::Criterion;
use vehicle::hmmwv::study::{default_rk4_step, RunOutcome};
use vehicle::sim::Method;
use vehicle_dynamics::reference::model_order::Hmmwv;

use crate::setting::{double_lane_change, simulate};

/// The converged solution the integrators are compared with.
const CONVERGED: Method = Method::Rk4 { dt: 1e-4 };

/// The integrators timed, with their names: first the default of `hmmwv run`.
fn methods(model: &Hmmwv, speed_mps: f64) -> [(String, Method); 4] {
    let dt = default_rk4_step(model, speed_mps).expect("the default model's modes");
    [
        (format!("rk4 {} ms (default)", dt * 1e3), Method::Rk4 { dt }),
        ("rk4 1 ms (the study's)".to_owned(), Method::RK4_STUDY),
        ("dp54 adaptive".to_owned(), Method::DP54_DEFAULT),
        ("ros34pw2 implicit".to_owned(), Method::IMPLICIT_DEFAULT),
    ]
}

/// Largest |yaw rate − converged yaw rate| over the common samples, relative to the
/// converged peak |yaw rate|.
fn yaw_rate_error(outcome: &RunOutcome, converged: &RunOutcome) -> f64 {
    let (samples, exact) = (outcome.trajectory.samples(), converged.trajectory.samples());
    assert_eq!(samples.len(), exact.len(), "both runs sample every 10 ms");
    let peak = exact
        .iter()
        .map(|s| s.yaw_rate_deg_s.abs())
        .fold(0.0, f64::max);
    let largest = samples
        .iter()
        .zip(exact)
        .map(|(s, e)| (s.yaw_rate_deg_s - e.yaw_rate_deg_s).abs())
        .fold(0.0, f64::max);
    largest / peak
}

pub fn bench(c: &mut Criterion) {
    let model = Hmmwv::default();
    let study_run = double_lane_change();
    let converged = simulate(&model, &study_run, CONVERGED);
    let methods = methods(&model, study_run.speed_mps());
    eprintln!("double lane change, 10 s at 120 km/h:");
    for (name, method) in &methods {
        let method = *method;
        let outcome = simulate(&model, &study_run, method);
        let stats = outcome.stats;
        eprintln!(
            "  {name}: {} steps ({} rejected), {:.2} rhs/step, {} Jacobians, \
             yaw-rate error {:.1e} of peak",
            stats.accepted_steps,
            stats.rejected_steps,
            stats.rhs_evaluations_per_step(),
            stats.jacobian_evaluations,
            yaw_rate_error(&outcome, &converged)
        );
    }

    let mut group = c.benchmark_group("maneuver double lane change 10 s");
    for (name, method) in &methods {
        group.bench_function(name.as_str(), |b| {
            b.iter(|| simulate(&model, &study_run, *method))
        });
    }
    group.finish();
}
