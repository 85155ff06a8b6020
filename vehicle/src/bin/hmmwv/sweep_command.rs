//! `hmmwv sweep`: one manoeuvre of `run` over parameter sets (a grid, or random sets
//! from a seed; `vehicle::cli::sweep_sets`), run through `vehicle::batch` on the
//! machine's cores. Each run writes what `run` writes (CSV, manifest with its
//! parameters, PNG) as `run_NNNN`; `summary.csv` lists every run's parameters, peaks
//! and how it ended, and `overlay.png` draws yaw rate, roll and lateral acceleration of
//! the first [`OVERLAY_RUNS`] runs. A diverged run is a result: it is in the summary
//! with its time, and the command exits 1 after every run is written.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::atomic::Ordering;

use vehicle::batch::{variants, Batch, ParamOverrides};
use vehicle::cli::{ctrl_c_flag, println, sweep_sets, Loaded, OutputPaths, SweepAxis};
use vehicle::hmmwv::study::VehicleModel;
use vehicle::sim::{plot_overlay, value_text, Line, Panel, RunEnd};

use crate::cli::SweepArgs;
use crate::failure::Failure;
use crate::models::{load_model, with_model};
use crate::output::output_dir;
use crate::recording::Peaks;
use crate::run_command::prepare;

/// Runs drawn in the overlay plot (the summary has every run).
const OVERLAY_RUNS: usize = 50;
/// Points kept per run and signal for the overlay.
const OVERLAY_POINTS: usize = 1_000;

/// What one run of the sweep gave.
struct RunResult {
    peaks: Peaks,
    /// How it ended: `completed`, or the stop and its time.
    end: String,
    diverged: bool,
    /// Time against yaw rate, roll and lateral acceleration, thinned (overlay runs only).
    traces: Option<[Vec<(f64, f64)>; 3]>,
}

/// Runs `hmmwv sweep`.
pub fn sweep(args: &SweepArgs) -> Result<(), Failure> {
    with_model!(args.run.model.model, M => sweep_model::<M>(args))
}

fn sweep_model<M: VehicleModel + Send + Sync>(args: &SweepArgs) -> Result<(), Failure> {
    if args.run.out.is_some() {
        return Err(Failure::BadInput(
            "--out names one run's CSV; a sweep writes into --out-dir DIR".into(),
        ));
    }
    let base = load_model::<M>(&args.run.params)?;
    let axes = args
        .sweeps
        .iter()
        .map(|text| SweepAxis::parse(text, &base.model))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(repeated) = axes
        .iter()
        .enumerate()
        .find(|(i, axis)| axes[..*i].iter().any(|other| other.name == axis.name))
    {
        return Err(Failure::BadInput(format!(
            "--sweep: `{}` is swept twice",
            repeated.1.name
        )));
    }
    let sets = sweep_sets(&axes, args.random, args.seed)?;
    let models =
        variants(&base.model, &sets).map_err(|error| Failure::BadInput(error.to_string()))?;
    // Every option is checked on the base model before anything runs.
    let prepared = prepare(&args.run, &base.model)?;
    output_dir("--out-dir", &args.out_dir)?;
    let batch = match args.threads {
        Some(threads) => {
            Batch::with_threads(threads.into()).map_err(|error| Failure::Io(error.to_string()))?
        }
        None => Batch::new(),
    };
    let interrupted = ctrl_c_flag();
    let jobs: Vec<usize> = (0..sets.len()).collect();
    let results = batch.map(&jobs, |&index| {
        if interrupted.is_some_and(|flag| flag.load(Ordering::SeqCst)) {
            return Err(Failure::Interrupted(
                "stopped by Ctrl-C before it started".into(),
            ));
        }
        let loaded = run_loaded(&base, models[index].clone(), &sets[index]);
        run_one(args, &loaded, index)
    });
    let swept: Vec<&str> = axes.iter().map(|axis| axis.name.as_str()).collect();
    let title = format!("{}: sweep of {}", prepared.title::<M>(), swept.join(", "));
    write_summary(args, &title, &axes, &sets, &results)?;
    let diverged = results
        .iter()
        .filter(|r| r.as_ref().is_ok_and(|r| r.diverged))
        .count();
    println(format_args!(
        "{}: {} runs of {} in {} (summary.csv, overlay.png)",
        M::NAME,
        results.len(),
        prepared.name,
        args.out_dir.display()
    ))?;
    // The first failure that is not a divergence (I/O, Ctrl-C) is the command's.
    if let Some(Err(failure)) = results.into_iter().find(Result::is_err) {
        return Err(failure);
    }
    if diverged > 0 {
        return Err(Failure::Diverged(format!(
            "{diverged} of {} runs stopped early; summary.csv gives when",
            sets.len()
        )));
    }
    Ok(())
}

/// `base` with the sweep's values as overrides (for the run's manifest).
fn run_loaded<M: VehicleModel>(base: &Loaded<M>, model: M, set: &ParamOverrides) -> Loaded<M> {
    let mut overrides = base.overrides.clone();
    overrides.extend(set.iter().cloned());
    Loaded {
        model,
        file: base.file.clone(),
        defaulted: base
            .defaulted
            .iter()
            .filter(|name| !overrides.contains_key(*name))
            .cloned()
            .collect(),
        overrides,
    }
}

/// Runs sweep run `index` on `loaded`.
fn run_one<M: VehicleModel>(
    args: &SweepArgs,
    loaded: &Loaded<M>,
    index: usize,
) -> Result<RunResult, Failure> {
    let prepared = prepare(&args.run, &loaded.model)?;
    let csv = args.out_dir.join(format!("run_{index:04}.csv"));
    let paths = OutputPaths::for_csv("--out-dir", &csv)?;
    let written = prepared.execute(loaded, &args.run, &paths)?;
    let report = &written.finished.report;
    let (end, diverged) = match &report.end {
        RunEnd::Completed { .. } => ("completed".to_owned(), false),
        RunEnd::Interrupted { .. } => {
            return Err(written
                .finished
                .failure(&paths.csv)
                .unwrap_or(Failure::Interrupted(String::new())))
        }
        RunEnd::RecorderFailed(error) => {
            return Err(Failure::Io(format!(
                "cannot write `{}`: {error}",
                csv.display()
            )))
        }
        RunEnd::Diverged(_) => (
            written
                .finished
                .stop_reason
                .clone()
                .unwrap_or_else(|| "diverged".into()),
            true,
        ),
    };
    let traces = (index < OVERLAY_RUNS).then(|| {
        let samples = written.trajectory.samples();
        let stride = samples.len().div_ceil(OVERLAY_POINTS).max(1);
        let trace = |value: fn(&vehicle::hmmwv::study::Sample) -> f64| {
            samples
                .iter()
                .step_by(stride)
                .map(|s| (s.time_s, value(s)))
                .collect()
        };
        [
            trace(|s| s.yaw_rate_deg_s),
            trace(|s| s.roll_deg),
            trace(|s| s.lateral_accel_g),
        ]
    });
    Ok(RunResult {
        peaks: written.peaks,
        end,
        diverged,
        traces,
    })
}

/// Writes `summary.csv` and `overlay.png`.
fn write_summary(
    args: &SweepArgs,
    title: &str,
    axes: &[SweepAxis],
    sets: &[ParamOverrides],
    results: &[Result<RunResult, Failure>],
) -> Result<(), Failure> {
    let mut text = String::from("run,csv");
    for axis in axes {
        let _ = write!(text, ",{}", axis.name);
    }
    text.push_str(",peak_lateral_accel_g,peak_roll_deg,peak_yaw_rate_deg_s,final_vx_mps,end\n");
    let mut lines: [Vec<Line>; 3] = Default::default();
    for (index, (set, result)) in sets.iter().zip(results).enumerate() {
        let _ = write!(text, "{index},run_{index:04}.csv");
        for (_, value) in set {
            let _ = write!(text, ",{}", value_text(*value));
        }
        match result {
            Ok(run) => {
                let p = &run.peaks;
                let _ = writeln!(
                    text,
                    ",{},{},{},{},\"{}\"",
                    value_text(p.lateral_accel_g),
                    value_text(p.roll_deg),
                    value_text(p.yaw_rate_deg_s),
                    value_text(p.final_vx_mps),
                    run.end.replace('"', "'")
                );
                if let Some(traces) = &run.traces {
                    let name = set
                        .iter()
                        .map(|(name, value)| format!("{name}={}", value_text(*value)))
                        .collect::<Vec<_>>()
                        .join(" ");
                    for (line, points) in lines.iter_mut().zip(traces) {
                        line.push(Line {
                            name: name.clone(),
                            points: points.clone(),
                        });
                    }
                }
            }
            Err(failure) => {
                let _ = writeln!(text, ",,,,,\"{}\"", failure.to_string().replace('"', "'"));
            }
        }
    }
    let summary = args.out_dir.join("summary.csv");
    write_file(&summary, &text)?;
    let labels = ["yaw rate [deg/s]", "roll [deg]", "lateral acceleration [g]"];
    let legend = lines[0].len() <= 10;
    let panels: Vec<Panel> = labels
        .iter()
        .zip(lines)
        .map(|(label, mut lines)| {
            if !legend {
                lines.iter_mut().for_each(|line| line.name.clear());
            }
            Panel {
                label: (*label).to_owned(),
                lines,
                bands: Vec::new(),
            }
        })
        .collect();
    let overlay = args.out_dir.join("overlay.png");
    plot_overlay(&panels, &[], "time [s]", title, &overlay)
        .map_err(|error| Failure::Io(format!("`{}`: {error}", overlay.display())))
}

fn write_file(path: &Path, text: &str) -> Result<(), Failure> {
    std::fs::write(path, text)
        .map_err(|error| Failure::Io(format!("cannot write `{}`: {error}", path.display())))
}
