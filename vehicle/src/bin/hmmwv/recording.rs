//! Running a manoeuvre on the generic run path and writing what it produces as it goes:
//! the study CSV streamed to disk, a thinned trajectory in bounded memory for the PNG
//! and the course check, exact peaks of every sample, and the manifest (written as
//! `incomplete` before the run, rewritten with how it ended). Ctrl-C stops the run with
//! everything written so far flushed.

use std::io;

use vehicle::cli::{run_to_files, Finished, OutputPaths};
use vehicle::hmmwv::study::{
    plot_png, sideslip_exceeded, Band, HmmwvCsvRecorder, RunSettings, RunSetup, Sample, Trajectory,
    TrajectoryRecorder, VehicleModel, NU, NX, NY,
};
use vehicle::nalgebra::SVector;
use vehicle::sim::{Manifest, Marker, Recorder, RunEnd, SampleRef, Stops};

use crate::failure::Failure;
use crate::output::stop_summary;

/// Samples kept in memory for the plots and the course check (thinned evenly beyond).
const KEPT_SAMPLES: usize = 20_000;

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
    /// How it ended, its samples, steps and stop reason.
    pub finished: Finished<NX>,
    /// The samples kept in memory (all of them for runs up to [`KEPT_SAMPLES`]).
    pub trajectory: Trajectory,
    /// Peaks over every sample.
    pub peaks: Peaks,
}

/// Runs `setup` on `model`, streaming the CSV to `paths.csv` with `manifest` beside it
/// (`vehicle::cli::run_to_files`), then draws the PNG (with `bands` shaded). A divergence or an interruption
/// is in the result, not an error, since the files are written either way; an output
/// that cannot be written is an error (exit 3).
pub fn run_and_write<M: VehicleModel>(
    model: &M,
    setup: &RunSetup<'_>,
    settings: &RunSettings,
    paths: &OutputPaths,
    title: &str,
    bands: &[Band],
    mut manifest: Manifest,
) -> Result<Written, Failure> {
    let mut driver = setup.driver(model);
    let x0 = setup.x0(model);
    let mut kept = (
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
    );
    let diverged =
        |_t: f64, x: &SVector<f64, NX>| sideslip_exceeded::<M>(settings.max_sideslip_rad, x);
    let stopped = |t: f64, x: &SVector<f64, NX>| setup.stopped::<M>(t, x);
    let finished = run_to_files(
        model,
        &mut driver,
        x0,
        &settings.spec(),
        Stops {
            diverged: Some(&diverged),
            finished: Some(&stopped),
            cancel: None,
        },
        paths,
        &mut manifest,
        |file| HmmwvCsvRecorder::<_, M>::new(file, settings.sample_s),
        &mut kept,
        |error| stop_summary::<M>(error),
    )?;
    let (trajectory, peaks) = kept;
    let trajectory = trajectory.into_trajectory();
    if !matches!(finished.report.end, RunEnd::RecorderFailed(_)) {
        // Where a run stopped early, the plot says so at its last sample.
        let markers: Vec<Marker> = match (&finished.report.end, &finished.stop_reason) {
            (RunEnd::Completed { .. }, _) | (_, None) => Vec::new(),
            (_, Some(reason)) => vec![Marker {
                x: finished.report.last_sample_s,
                note: format!(
                    "stopped: {}",
                    reason.split("; state").next().unwrap_or(reason)
                ),
            }],
        };
        plot_png(&trajectory, title, &markers, bands, &paths.plot).map_err(|error| {
            Failure::Io(format!("cannot write `{}`: {error}", paths.plot.display()))
        })?;
    }
    Ok(Written {
        finished,
        trajectory,
        peaks: peaks.peaks,
    })
}
