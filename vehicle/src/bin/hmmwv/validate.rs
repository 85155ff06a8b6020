//! `hmmwv validate`: the study's runs, their CSV and PNG files, and the table of
//! measured peaks and steady values beside the expected bands.

use std::time::Instant;

use vehicle::hmmwv::study::{
    evaluate, method, BandResult, RunSettings, RunSetup, Steering, VehicleModel, STUDY_BANDS,
    STUDY_RUNS,
};

use vehicle::cli::OutputPaths;
use vehicle::sim::RunEnd;

use crate::cli::ValidateArgs;
use crate::failure::Failure;
use crate::models::{load_model, with_model};
use crate::output::{outln, output_dir};
use crate::recording::run_and_write;

/// RK4 step of the study, s.
const STUDY_DT_S: f64 = 1e-3;
/// Time between CSV rows, s.
const SAMPLE_S: f64 = 0.01;
/// The divergence limit on |sideslip|, degrees.
const MAX_SIDESLIP_DEG: f64 = 30.0;

/// Runs `hmmwv validate`.
pub fn validate(args: &ValidateArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => validate_model::<M>(args))
}

fn validate_model<M: VehicleModel>(args: &ValidateArgs) -> Result<(), Failure> {
    let loaded = load_model::<M>(&args.params)?;
    let model = &loaded.model;
    output_dir("--out", &args.out)?;
    let started = Instant::now();
    let mut results: Vec<BandResult> = Vec::new();
    for study_run in &STUDY_RUNS {
        let settings = RunSettings {
            method: method(args.integrator, STUDY_DT_S),
            duration_s: study_run.duration_s,
            sample_s: SAMPLE_S,
            max_sideslip_rad: MAX_SIDESLIP_DEG.to_radians(),
        };
        let setup = RunSetup {
            steering: Steering::Profile(study_run.steering.profile()),
            speed_mps: study_run.speed_mps(),
            hold_speed: true,
            braking: None,
            friction: None,
        };
        let csv_path = args.out.join(format!("{}.csv", study_run.name));
        let title = format!("{} {}; expected bands shaded", M::NAME, study_run.title);
        let paths = OutputPaths::for_csv("--out", &csv_path)?;
        let mut manifest =
            loaded.manifest("hmmwv", &paths.csv, settings.duration_s, settings.sample_s);
        manifest
            .settings
            .insert("study_run".to_owned(), study_run.name.to_owned());
        let bands: Vec<_> = STUDY_BANDS
            .iter()
            .filter(|band| band.run == study_run.name)
            .copied()
            .collect();
        let outcome = run_and_write(model, &setup, &settings, &paths, &title, &bands, manifest)?;
        let finished = &outcome.finished;
        match (&finished.report.end, finished.failure(&paths.csv)) {
            (RunEnd::Diverged(_), _) => {
                let reason = finished.stop_reason.as_deref().unwrap_or_default();
                outln!("{}: {reason}", study_run.name)?;
            }
            (_, Some(failure)) => return Err(failure),
            (_, None) => {}
        }
        let diverged = !finished.report.completed();
        results.extend(
            STUDY_BANDS
                .iter()
                .filter(|band| band.run == study_run.name)
                .map(|band| evaluate(band, &outcome.trajectory, diverged)),
        );
    }
    print_table(&results)?;
    let passed = results.iter().filter(|result| result.pass).count();
    outln!(
        "{passed} of {} rows in their bands; {} runs in {:.1} s; files in {}",
        results.len(),
        STUDY_RUNS.len(),
        started.elapsed().as_secs_f64(),
        args.out.display()
    )?;
    if args.strict && passed < results.len() {
        return Err(Failure::Unmet(format!(
            "--strict: {} of {} rows are outside their bands",
            results.len() - passed,
            results.len()
        )));
    }
    Ok(())
}

fn print_table(results: &[BandResult]) -> Result<(), Failure> {
    outln!(
        "{:<20} {:<17} {:<7} {:>9}  {:<15} {:<26} result",
        "run",
        "quantity",
        "measure",
        "value",
        "expected |x|",
        "basis"
    )?;
    for result in results {
        let band = &result.band;
        let value = result
            .value
            .map_or_else(|| "diverged".to_owned(), |value| format!("{value:.3}"));
        outln!(
            "{:<20} {:<17} {:<7} {:>9}  {:<15} {:<26} {}",
            band.run,
            band.quantity.label(),
            format!("{:?}", band.measure).to_lowercase(),
            value,
            format!("{}-{}", band.low, band.high),
            band.basis,
            if result.pass { "pass" } else { "FAIL" }
        )?;
    }
    Ok(())
}
