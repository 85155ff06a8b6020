//! The manifest of a run: a TOML file beside its CSV (`NAME.run.toml` for `NAME.csv`)
//! recording what produced it: program and version, command line, model name and the
//! hash of its declaration, the parameter file, the values set over it and the
//! parameters left at their defaults, the integrator with the step requested and the
//! steps actually taken, the seed, and whether the run completed. It is written as
//! `incomplete` before the run starts and rewritten when it ends, so a run killed
//! half-way leaves a manifest that says so.

use std::collections::BTreeMap;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::run::{RunEnd, RunReport};

/// How far a run got.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RunStatus {
    /// Started, not (yet) ended: the program was killed or is still running.
    Incomplete,
    /// Reached its end time.
    Complete,
    /// Stopped by a divergence; what was recorded is in the CSV.
    Diverged,
    /// Stopped by the user (Ctrl-C); what was recorded is in the CSV.
    Interrupted,
    /// The CSV could not be written to the end.
    Failed,
}

/// The steps an integrator took, s.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StepRecord {
    /// Shortest accepted step.
    pub smallest_s: f64,
    /// Longest accepted step.
    pub largest_s: f64,
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected trial steps (adaptive methods).
    pub rejected: u64,
}

/// Everything a manifest records.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Manifest {
    /// The program (`hmmwv`, or a user's binary).
    pub program: String,
    /// Its version.
    pub version: String,
    /// The command line, one argument per entry.
    pub command_line: Vec<String>,
    /// The model's declared name.
    pub model: String,
    /// Hash of the model's declaration, hexadecimal.
    pub model_source_hash: String,
    /// The parameter file read, if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parameter_file: Option<PathBuf>,
    /// Values set over the file (`--set`, or a choice such as a tire law), by name.
    pub parameter_overrides: BTreeMap<String, f64>,
    /// Parameters neither the file nor an override set (at their defaults).
    pub parameters_defaulted: Vec<String>,
    /// The integrator as configured.
    pub integrator: String,
    /// The RK4 step asked for, s (fixed-step methods only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub requested_step_s: Option<f64>,
    /// The steps taken (filled in when the run ends).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps: Option<StepRecord>,
    /// Simulated time asked for, s.
    pub duration_s: f64,
    /// Time between CSV rows, s.
    pub sample_s: f64,
    /// Seed of random inputs, if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The CSV the run wrote.
    pub csv: PathBuf,
    /// Further settings of the program (manoeuvre, speed, tire law, ...).
    pub settings: BTreeMap<String, String>,
    /// How far the run got.
    pub status: RunStatus,
    /// Rows written after the header.
    pub samples: u64,
    /// Time of the last row, s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub end_time_s: Option<f64>,
    /// Why the run stopped early.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stop_reason: Option<String>,
    /// Where the run left the model's range of validity (also printed on standard
    /// error; the run itself counts as done).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

/// The manifest path of `csv`: `NAME.run.toml` beside `NAME.csv`.
pub fn manifest_path(csv: &Path) -> PathBuf {
    csv.with_extension("run.toml")
}

impl Manifest {
    /// Fills in how `report` ended (`stop_reason` explains an early stop).
    pub fn record_end<const NX: usize>(
        &mut self,
        report: &RunReport<NX>,
        stop_reason: Option<String>,
    ) {
        self.status = match report.end {
            RunEnd::Completed { .. } => RunStatus::Complete,
            RunEnd::Diverged(_) => RunStatus::Diverged,
            RunEnd::Interrupted { .. } => RunStatus::Interrupted,
            RunEnd::RecorderFailed(_) => RunStatus::Failed,
        };
        self.samples = report.samples;
        self.end_time_s = report
            .last_sample_s
            .is_finite()
            .then_some(report.last_sample_s);
        self.steps = report.steps.largest_s.is_finite().then_some(StepRecord {
            smallest_s: report.steps.smallest_s,
            largest_s: report.steps.largest_s,
            accepted: report.stats.accepted_steps,
            rejected: report.stats.rejected_steps,
        });
        self.stop_reason = stop_reason;
    }

    /// The manifest as TOML.
    pub fn to_toml(&self) -> String {
        // Every field is a string, number, list or string-keyed table: always TOML.
        toml::to_string(self).unwrap_or_default()
    }

    /// Writes the manifest to `path` (through a temporary file renamed into place, so
    /// a reader never sees half of it).
    pub fn write(&self, path: &Path) -> io::Result<()> {
        let temporary = path.with_extension("toml.partial");
        fs::write(&temporary, self.to_toml())?;
        fs::rename(&temporary, path)
    }
}
