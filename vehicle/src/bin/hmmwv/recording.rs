//! Running a manoeuvre on the generic run path and writing what it produces as it goes:
//! the study CSV streamed to disk, a thinned trajectory in bounded memory for the PNG
//! and the course check, exact peaks of every sample, and the manifest (written as
//! `incomplete` before the run, rewritten with how it ended). Ctrl-C stops the run with
//! everything written so far flushed.

use std::fs::File;
use std::io::{self, BufWriter};

use vehicle::cli::{ctrl_c_flag, OutputPaths};
use vehicle::hmmwv::study::{
    plot_png, run_recorded, straight_running_state, DriverInputs, HmmwvCsvRecorder, RunSettings,
    Sample, SpeedControl, Steering, Trajectory, TrajectoryRecorder, VehicleModel, NU, NX, NY,
};
use vehicle::sim::{Manifest, Method, Recorder, RunEnd, RunReport, SampleRef};

use crate::failure::Failure;
use crate::output::stop_summary;

/// Samples kept in memory for the plots and the course check (thinned evenly beyond).
const KEPT_SAMPLES: usize = 20_000;

/// What to run: steering, speed and speed control.
pub struct Setup<'a> {
    /// How the handwheel is steered.
    pub steering: Steering<'a>,
    /// Initial (and held) speed, m/s.
    pub speed_mps: f64,
    /// Whether the speed is held (else coasting).
    pub hold_speed: bool,
}

/// The largest magnitudes over every sample of a run, signed, and the last speed.
#[derive(Clone, Copy, Debug)]
pub struct Peaks {
    /// Lateral acceleration, g.
    pub lateral_accel_g: f64,
    /// Roll, degrees.
    pub roll_deg: f64,
    /// Yaw rate, degrees per second.
    pub yaw_rate_deg_s: f64,
    /// Longitudinal speed at the last sample, m/s.
    pub final_vx_mps: f64,
}

/// Records [`Peaks`] of a run of model `M`.
struct PeakRecorder<M> {
    peaks: Peaks,
    model: std::marker::PhantomData<fn() -> M>,
}

impl<M: VehicleModel> Recorder<NX, NU, NY> for PeakRecorder<M> {
    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        let s = Sample::new::<M>(
            sample.time_s,
            *sample.state,
            *sample.inputs,
            *sample.outputs,
        );
        let larger = |kept: f64, value: f64| {
            if kept.is_nan() || value.abs() > kept.abs() {
                value
            } else {
                kept
            }
        };
        let peaks = &mut self.peaks;
        peaks.lateral_accel_g = larger(peaks.lateral_accel_g, s.lateral_accel_g);
        peaks.roll_deg = larger(peaks.roll_deg, s.roll_deg);
        peaks.yaw_rate_deg_s = larger(peaks.yaw_rate_deg_s, s.yaw_rate_deg_s);
        peaks.final_vx_mps = s.vx_mps;
        Ok(())
    }
}

/// What a written run produced.
pub struct Written {
    /// How it ended, its samples and steps.
    pub report: RunReport<NX>,
    /// The samples kept in memory (all of them for runs up to [`KEPT_SAMPLES`]).
    pub trajectory: Trajectory,
    /// Peaks over every sample.
    pub peaks: Peaks,
}

impl Written {
    /// The run's failure, if it did not complete: diverged (exit 1), interrupted
    /// (exit 130); `what` says where the samples are.
    pub fn failure<M: VehicleModel>(&self, what: &str) -> Option<Failure> {
        match &self.report.end {
            RunEnd::Completed { .. } => None,
            RunEnd::Diverged(error) => Some(Failure::Diverged(format!(
                "the run stopped early: {}; the {} samples recorded are in {what}",
                stop_summary::<M>(error),
                self.report.samples
            ))),
            RunEnd::Interrupted { t } => Some(Failure::Interrupted(format!(
                "interrupted at t = {t} s; the {} samples recorded are in {what}",
                self.report.samples
            ))),
            RunEnd::RecorderFailed(error) => {
                Some(Failure::Io(format!("cannot write {what}: {error}")))
            }
        }
    }
}

/// Runs `setup` on `model`, streaming the CSV to `paths.csv`, then draws the PNG and
/// completes `manifest`. A divergence or an interruption is in the result, not an
/// error, since the files are written either way; an output that cannot be written is
/// an error (exit 3).
pub fn run_and_write<M: VehicleModel>(
    model: &M,
    setup: &Setup<'_>,
    settings: &RunSettings,
    paths: &OutputPaths,
    title: &str,
    mut manifest: Manifest,
) -> Result<Written, Failure> {
    let speed = if setup.hold_speed {
        SpeedControl::hold(setup.speed_mps, 0.0)
    } else {
        SpeedControl::Coast
    };
    let mut driver = DriverInputs::<M>::with_steering(setup.steering, speed);
    let x0 = straight_running_state(model, setup.speed_mps);
    let io_error = |path: &std::path::Path, error: &dyn std::fmt::Display| {
        Failure::Io(format!("cannot write `{}`: {error}", path.display()))
    };
    manifest.integrator = settings.method.to_string();
    manifest.requested_step_s = match settings.method {
        Method::Rk4 { dt } => Some(dt),
        _ => None,
    };
    manifest
        .write(&paths.manifest)
        .map_err(|error| io_error(&paths.manifest, &error))?;
    let file = File::create(&paths.csv).map_err(|error| io_error(&paths.csv, &error))?;
    let mut csv = HmmwvCsvRecorder::<_, M>::new(BufWriter::new(file), settings.sample_s);
    csv.write_header()
        .map_err(|error| io_error(&paths.csv, &error))?;
    let mut recorders = (
        csv,
        (
            TrajectoryRecorder::<M>::with_capacity(KEPT_SAMPLES),
            PeakRecorder::<M> {
                peaks: Peaks {
                    lateral_accel_g: f64::NAN,
                    roll_deg: f64::NAN,
                    yaw_rate_deg_s: f64::NAN,
                    final_vx_mps: f64::NAN,
                },
                model: std::marker::PhantomData,
            },
        ),
    );
    let report = run_recorded(
        model,
        &mut driver,
        x0,
        settings,
        ctrl_c_flag(),
        &mut recorders,
    )
    .map_err(|error| Failure::BadInput(error.to_string()))?;
    let (_, (trajectory, peaks)) = recorders;
    let trajectory = trajectory.into_trajectory();
    let stop_reason = match &report.end {
        RunEnd::Diverged(error) => Some(stop_summary::<M>(error)),
        RunEnd::Interrupted { t } => Some(format!("interrupted (Ctrl-C) at t = {t} s")),
        RunEnd::RecorderFailed(error) => Some(format!("the CSV could not be written: {error}")),
        RunEnd::Completed { .. } => None,
    };
    manifest.record_end(&report, stop_reason);
    manifest
        .write(&paths.manifest)
        .map_err(|error| io_error(&paths.manifest, &error))?;
    if !matches!(report.end, RunEnd::RecorderFailed(_)) {
        plot_png(&trajectory, title, &paths.plot).map_err(|error| io_error(&paths.plot, &error))?;
    }
    Ok(Written {
        report,
        trajectory,
        peaks: peaks.peaks,
    })
}
