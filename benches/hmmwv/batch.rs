//! Throughput of parameter studies: 1,000 variants of a 1 s step steer (90° at 120 km/h,
//! from 0.1 s over 0.2 s), the suspension spring and damper rates swept over ±30 % on a
//! 25 × 40 grid, run by `vehicle::batch` on 1 and on 2 threads. With 1 s per variant,
//! criterion's element rate is vehicle-seconds simulated per wall second.

use criterion::{Criterion, Throughput};
use vehicle::batch::Batch;
use vehicle::hmmwv::study::{StudyRun, StudySteering};
use vehicle::hmmwv::Hmmwv14PublishedParams;
use vehicle::maneuver::StepSteer;
use vehicle::sim::Method;
use vehicle_dynamics::reference::model_order::Hmmwv;

use crate::setting::simulate;

/// Spring-rate factors × damper-rate factors.
const SPRING_STEPS: usize = 25;
const DAMPER_STEPS: usize = 40;
const VARIANTS: usize = SPRING_STEPS * DAMPER_STEPS;

/// The step steer each variant runs.
const STEP: StudyRun = StudyRun {
    name: "batch-step",
    title: "step 90 deg, 120 km/h, 1 s",
    speed_kmh: 120.0,
    steering: StudySteering::Step(StepSteer {
        amplitude_deg: 90.0,
        start_s: 0.1,
        ramp_s: 0.2,
    }),
    duration_s: 1.0,
};

/// `0.7 ..= 1.3` in `steps` equal steps.
fn factor(i: usize, steps: usize) -> f64 {
    0.7 + 0.6 * i as f64 / (steps - 1) as f64
}

/// The swept models: front and rear spring rates by one factor, damper rates by another.
fn variants() -> Vec<Hmmwv> {
    let base = Hmmwv14PublishedParams::default();
    (0..VARIANTS)
        .map(|n| {
            let (spring, damper) = (
                factor(n / DAMPER_STEPS, SPRING_STEPS),
                factor(n % DAMPER_STEPS, DAMPER_STEPS),
            );
            Hmmwv::new(Hmmwv14PublishedParams {
                ksf: base.ksf * spring,
                ksr: base.ksr * spring,
                csf: base.csf * damper,
                csr: base.csr * damper,
                ..base
            })
        })
        .collect()
}

/// The largest |yaw rate| over all variants, deg/s (so no run can be optimised away).
fn run_all(batch: &Batch, models: &[Hmmwv]) -> f64 {
    let peaks = batch.map(models, |model| {
        let outcome = simulate(model, &STEP, Method::RK4_STUDY);
        outcome
            .trajectory
            .samples()
            .iter()
            .map(|s| s.yaw_rate_deg_s.abs())
            .fold(0.0, f64::max)
    });
    peaks.into_iter().fold(0.0, f64::max)
}

pub fn bench(c: &mut Criterion) {
    let models = variants();
    let mut group = c.benchmark_group("batch 1000 step steers");
    group.throughput(Throughput::Elements(VARIANTS as u64));
    for threads in [1, 2] {
        let batch = Batch::with_threads(threads).expect("the batch's threads start");
        group.bench_function(format!("{threads} thread(s)"), |b| {
            b.iter(|| run_all(&batch, &models))
        });
    }
    group.finish();
}
