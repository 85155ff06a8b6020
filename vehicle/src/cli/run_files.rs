//! A run written to its files as it goes: the manifest first (`incomplete`), then the
//! CSV streamed through the program's CSV recorder beside any other recorders, Ctrl-C
//! polled after every step, and the manifest rewritten with how the run ended. What a
//! program prints and plots afterwards is its own.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use nalgebra::{Const, DimMin, SVector};

use super::{ctrl_c_flag, Failure, OutputPaths};
use crate::integrate::{Inputs, IntegrationError};
use crate::sim::{run, Manifest, Method, Recorder, RunEnd, RunReport, RunSpec, Stops};
use crate::Model;

/// What a run written to files did.
#[derive(Debug)]
pub struct Finished<const NX: usize> {
    /// How it ended, its samples and steps.
    pub report: RunReport<NX>,
    /// Why it stopped early, as the manifest says it.
    pub stop_reason: Option<String>,
}

impl<const NX: usize> Finished<NX> {
    /// The run's failure, if it did not complete: diverged (exit 1), interrupted
    /// (exit 130), the CSV not written (exit 3); `csv` names where the samples are.
    pub fn failure(&self, csv: &Path) -> Option<Failure> {
        let reason = self.stop_reason.clone().unwrap_or_default();
        let samples = self.report.samples;
        let kept = format!("the {samples} samples recorded are in {}", csv.display());
        match &self.report.end {
            RunEnd::Completed { .. } => None,
            RunEnd::Diverged(_) => Some(Failure::Diverged(format!(
                "the run stopped early: {reason}; {kept}"
            ))),
            RunEnd::Interrupted { .. } => Some(Failure::Interrupted(format!("{reason}; {kept}"))),
            RunEnd::RecorderFailed(error) => Some(Failure::Io(format!(
                "cannot write `{}`: {error}",
                csv.display()
            ))),
        }
    }
}

/// Writes `manifest` to its path, an I/O failure naming it.
fn write_manifest(manifest: &Manifest, path: &Path) -> Result<(), Failure> {
    manifest
        .write(path)
        .map_err(|error| Failure::Io(format!("cannot write `{}`: {error}", path.display())))
}

/// Runs `model` into the files of `paths`: `csv` makes the CSV recorder on the opened
/// file, `others` record beside it, `describe` words a divergence; `stops` are the
/// caller's divergence test and end condition (Ctrl-C is added here). `manifest` gets
/// the integrator, then how the run ended.
#[allow(clippy::too_many_arguments)]
pub fn run_to_files<M, I, C, E, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    inputs: &mut I,
    x0: SVector<f64, NX>,
    spec: &RunSpec,
    stops: Stops<'_, NX>,
    paths: &OutputPaths,
    manifest: &mut Manifest,
    csv: impl FnOnce(BufWriter<File>) -> C,
    others: &mut E,
    describe: impl Fn(&IntegrationError<NX>) -> String,
) -> Result<Finished<NX>, Failure>
where
    M: Model<NX, NU, NY>,
    I: Inputs<NX, NU>,
    C: Recorder<NX, NU, NY>,
    E: Recorder<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    spec.check()
        .map_err(|error| Failure::BadInput(error.to_string()))?;
    manifest.integrator = spec.method.to_string();
    manifest.requested_step_s = match spec.method {
        Method::Rk4 { dt } => Some(dt),
        _ => None,
    };
    write_manifest(manifest, &paths.manifest)?;
    let file = File::create(&paths.csv)
        .map_err(|error| Failure::Io(format!("cannot write `{}`: {error}", paths.csv.display())))?;
    let mut recorders = (csv(BufWriter::new(file)), others);
    let stops = Stops {
        cancel: ctrl_c_flag(),
        ..stops
    };
    let report = run(model, inputs, x0, spec, stops, &mut recorders)
        .map_err(|error| Failure::BadInput(error.to_string()))?;
    let stop_reason = match &report.end {
        RunEnd::Completed { .. } => None,
        RunEnd::Diverged(error) => Some(describe(error)),
        RunEnd::Interrupted { t } => Some(format!("interrupted (Ctrl-C) at t = {t} s")),
        RunEnd::RecorderFailed(error) => Some(format!("the CSV could not be written: {error}")),
    };
    manifest.record_end(&report, stop_reason.clone());
    write_manifest(manifest, &paths.manifest)?;
    Ok(Finished {
        report,
        stop_reason,
    })
}
