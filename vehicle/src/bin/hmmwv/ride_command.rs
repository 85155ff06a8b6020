//! `hmmwv ride`: a ride study — the model driven straight ahead at a held speed over a
//! road (`--road`, see [`crate::road_spec`]) — writing `ride.csv`, `ride.png` (time
//! histories) and `ride-psd.png` (PSD of the body vertical acceleration) into `--out`,
//! printing the ride metrics, and warning on standard error when the run left the
//! model's validity (too much suspension travel, a wheel off the ground too long). The
//! CSV and the metrics are computed as the run goes; the plots get an evenly thinned
//! copy of the samples, so memory is flat in the run's duration (but for the body
//! vertical acceleration the PSD needs: 8 bytes a sample).

use std::fs::File;
use std::io::BufWriter;
use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};

use clap::Args;
use vehicle::hmmwv::study::{
    plot_psd_png, plot_ride_png, ride_recorded, RideChannels, RideCsvRecorder, RideMeter,
    RideMetrics, RideSettings, TrajectoryRecorder, CORNERS, NU, NX, NY,
};
use vehicle::road::{ProfileTable, RandomRoad, RoadProfile, ISO8608_N_MAX};
use vehicle::signal::welch_psd;
use vehicle::sim::{manifest_path, Method, RunEnd};

use crate::cli::{ModelArgs, ParamsFileArgs};
use crate::failure::Failure;
use crate::models::{load_model, with_model};
use crate::output::{outln, output_dir, stop_summary};
use crate::road_spec::{parse_road, RoadSpec, EVENT_START_M, ROAD_FORMS};

/// Allowed speeds, km/h.
const SPEED_RANGE_KMH: RangeInclusive<f64> = 1.0..=150.0;
/// Allowed durations, s.
const DURATION_RANGE_S: RangeInclusive<f64> = 0.1..=600.0;
/// Allowed RK4 steps, s.
const DT_RANGE_S: RangeInclusive<f64> = 1e-5..=2e-3;
/// Default duration on a random road or a profile file, s.
const DEFAULT_DURATION_S: f64 = 10.0;
/// After a single event, the run goes on this long once the rear axle has passed it, s.
const SETTLE_TIME_S: f64 = 3.0;
/// Welch segment of the acceleration PSD, samples (4.1 s at 1000 samples/s).
const PSD_SEGMENT: usize = 4096;
/// Most samples the time-history plot gets (evenly thinned beyond).
const PLOT_SAMPLES: usize = 20_000;
/// Seed of the ISO 8608 road when `--seed` is not given.
const DEFAULT_SEED: u64 = 1;
/// Left/right coherence of the ISO 8608 road when `--coherence` is not given.
const DEFAULT_COHERENCE: f64 = 0.5;

#[derive(Debug, Args)]
pub struct RideArgs {
    /// The road: bump:H,L | half-sine:H,L | pothole:D,L | step:H (metres; events start
    /// 10 m ahead) | iso8608:A..H | file:PATH (CSV `distance_m,left_m,right_m`).
    #[arg(long, value_name = "ROAD")]
    pub road: String,
    /// Held speed, km/h (1 to 150).
    #[arg(long, value_name = "KMH", allow_negative_numbers = true)]
    pub speed: f64,
    /// Simulated time, s (0.1 to 600) [default: events until 3 s after the rear axle
    /// has passed, otherwise 10].
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Seed of the ISO 8608 road, 0 to 2^64-1 [default: 1]; iso8608 roads only.
    #[arg(long, value_name = "N", value_parser = seed, allow_negative_numbers = true)]
    pub seed: Option<u64>,
    /// Left/right coherence of the ISO 8608 road, 0 (independent tracks) to 1 (equal)
    /// [default: 0.5]; iso8608 roads only.
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub coherence: Option<f64>,
    /// RK4 step, s (1e-5 to 2e-3).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1e-3,
        allow_negative_numbers = true
    )]
    pub dt: f64,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub params: ParamsFileArgs,
    /// Directory for ride.csv, ride.png and ride-psd.png.
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
}

/// A road seed: an integer from 0 to 2^64-1.
fn seed(text: &str) -> Result<u64, String> {
    text.trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a seed: an integer from 0 to {}", u64::MAX))
}

fn in_range(
    name: &str,
    value: f64,
    range: &RangeInclusive<f64>,
    unit: &str,
) -> Result<f64, Failure> {
    if range.contains(&value) {
        Ok(value)
    } else {
        let allowed = format!("{}..={} {unit}", range.start(), range.end());
        Err(Failure::BadInput(format!(
            "{name} {value} is outside {}",
            allowed.trim_end()
        )))
    }
}

/// Runs `hmmwv ride`.
pub fn ride_command(args: &RideArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => ride_model::<M>(args))
}

/// Refuses `--seed` and `--coherence` for a road they do not shape.
fn random_road_options_apply(args: &RideArgs, spec: &RoadSpec) -> Result<(), Failure> {
    if matches!(spec, RoadSpec::Random(_)) {
        return Ok(());
    }
    let given = [
        ("--seed", args.seed.is_some()),
        ("--coherence", args.coherence.is_some()),
    ];
    match given.iter().find(|(_, given)| *given) {
        Some((option, _)) => Err(Failure::BadInput(format!(
            "{option} shapes only iso8608 roads; `--road {}` does not use it",
            args.road
        ))),
        None => Ok(()),
    }
}

/// Refuses a profile that lies wholly ahead of where the front axle gets to or behind
/// where the rear axle starts: the run would see one constant height.
fn check_profile_reach(
    path: &Path,
    table: &ProfileTable,
    rear_start_m: f64,
    front_end_m: f64,
) -> Result<(), Failure> {
    let (start, end) = (table.start_m(), table.end_m());
    let problem = if start > front_end_m {
        format!("starts at {start} m, beyond the {front_end_m:.1} m the front axle reaches")
    } else if end < rear_start_m {
        format!("ends at {end} m, before the rear axle's start at {rear_start_m:.1} m")
    } else {
        return Ok(());
    };
    Err(Failure::BadInput(format!(
        "--road file `{}` {problem}: the run would see a constant height (drive longer with \
         --duration, or shift the profile's distances)",
        path.display()
    )))
}

fn ride_model<M: RideChannels>(args: &RideArgs) -> Result<(), Failure> {
    let speed_kmh = in_range("--speed", args.speed, &SPEED_RANGE_KMH, "km/h")?;
    let dt = in_range("--dt", args.dt, &DT_RANGE_S, "s")?;
    let coherence = in_range(
        "--coherence",
        args.coherence.unwrap_or(DEFAULT_COHERENCE),
        &(0.0..=1.0),
        "",
    )?;
    let spec = parse_road(&args.road).map_err(Failure::BadInput)?;
    random_road_options_apply(args, &spec)?;
    let loaded = load_model::<M>(&args.params)?;
    let model = &loaded.model;
    let speed_mps = speed_kmh / 3.6;
    let rear_offset = -model.corner_offsets_m()[2];
    let default_duration = match &spec {
        RoadSpec::Event(event) => {
            (EVENT_START_M + event.length_m + rear_offset) / speed_mps + SETTLE_TIME_S
        }
        RoadSpec::Random(_) | RoadSpec::File(_) => DEFAULT_DURATION_S,
    };
    let duration = match args.duration {
        Some(duration) => in_range("--duration", duration, &DURATION_RANGE_S, "s")?,
        None => default_duration.min(*DURATION_RANGE_S.end()),
    };
    let front_offset = model.corner_offsets_m()[0];
    let road: Box<dyn RoadProfile> = match &spec {
        RoadSpec::Event(event) => Box::new(*event),
        RoadSpec::Random(class) => Box::new(RandomRoad::generate(
            *class,
            speed_mps * duration + 2.0 * rear_offset,
            coherence,
            args.seed.unwrap_or(DEFAULT_SEED),
        )),
        RoadSpec::File(path) => {
            let table = ProfileTable::from_csv_file(path).map_err(|error| {
                Failure::BadInput(format!(
                    "--road file `{}`: {error} ({ROAD_FORMS})",
                    path.display()
                ))
            })?;
            check_profile_reach(
                path,
                &table,
                -rear_offset,
                front_offset + speed_mps * duration,
            )?;
            Box::new(table)
        }
    };
    output_dir("--out", &args.out)?;
    let settings = RideSettings {
        method: Method::Rk4 { dt },
        ..RideSettings::new(speed_mps, duration)
    };
    let title = format!("{} ride, {}, {speed_kmh} km/h", M::NAME, args.road);
    let io_error = |path: &Path, error: &dyn std::fmt::Display| {
        Failure::Io(format!("cannot write `{}`: {error}", path.display()))
    };
    let csv_path = args.out.join("ride.csv");
    let mut manifest =
        loaded.manifest::<NX, NU, NY>("hmmwv ride", &csv_path, duration, settings.sample_s);
    manifest.integrator = settings.method.to_string();
    manifest.requested_step_s = Some(dt);
    manifest.seed = matches!(spec, RoadSpec::Random(_)).then(|| args.seed.unwrap_or(DEFAULT_SEED));
    manifest.settings.insert("road".into(), args.road.clone());
    manifest
        .settings
        .insert("speed_kmh".into(), speed_kmh.to_string());
    let manifest_file = manifest_path(&csv_path);
    manifest
        .write(&manifest_file)
        .map_err(|e| io_error(&manifest_file, &e))?;
    let file = File::create(&csv_path).map_err(|e| io_error(&csv_path, &e))?;
    let mut csv = RideCsvRecorder::<_, M>::new(BufWriter::new(file), settings.sample_s);
    let mut meter = RideMeter::<M>::new(settings.sample_s);
    let mut plotted = TrajectoryRecorder::<M>::with_capacity(PLOT_SAMPLES);
    let report = ride_recorded(
        model,
        road.as_ref(),
        &settings,
        &mut (&mut csv, (&mut meter, &mut plotted)),
    )
    .map_err(|error| Failure::BadInput(error.to_string()))?;
    if let RunEnd::RecorderFailed(error) = &report.end {
        return Err(io_error(&csv_path, error));
    }
    let trajectory = plotted.into_trajectory();
    let png_path = args.out.join("ride.png");
    plot_ride_png::<M>(&trajectory, &title, &png_path).map_err(|e| io_error(&png_path, &e))?;
    if meter.vertical_accel().len() > 1 {
        let psd = welch_psd(meter.vertical_accel(), 1.0 / settings.sample_s, PSD_SEGMENT);
        let psd_path = args.out.join("ride-psd.png");
        // An ISO 8608 road has no wavelengths shorter than 1 / n_max: nothing above
        // n_max v reaches the body from the road.
        let cutoff = matches!(spec, RoadSpec::Random(_)).then(|| ISO8608_N_MAX * speed_mps);
        plot_psd_png(&psd, cutoff, &title, &psd_path).map_err(|e| io_error(&psd_path, &e))?;
    }
    let metrics = meter.metrics();
    manifest.record_end(&report, None);
    manifest.warnings = metrics.validity_warnings();
    manifest
        .write(&manifest_file)
        .map_err(|e| io_error(&manifest_file, &e))?;
    print_metrics(&metrics, &title, &args.out)?;
    for warning in &manifest.warnings {
        vehicle::cli::eprint_line(format_args!(
            "warning: outside the model's validity: {warning}"
        ));
    }
    match &report.end {
        RunEnd::Diverged(error) => Err(Failure::Diverged(format!(
            "the ride run stopped early: {}; what was recorded is in {}",
            stop_summary::<M>(error),
            args.out.display()
        ))),
        _ => Ok(()),
    }
}

/// `value` in m/s² with three decimals, or `n/a` for a channel the model lacks.
fn acceleration(value: Option<f64>) -> String {
    value.map_or_else(|| "n/a".to_owned(), |value| format!("{value:.3} m/s^2"))
}

fn print_metrics(metrics: &RideMetrics, title: &str, out: &Path) -> Result<(), Failure> {
    outln!(
        "{title}: ride.csv, ride.png, ride-psd.png in {}",
        out.display()
    )?;
    outln!(
        "body vertical acceleration: RMS {:.3} m/s^2, peak {:.3} m/s^2",
        metrics.vertical_accel_rms,
        metrics.vertical_accel_peak
    )?;
    outln!(
        "ISO 2631-1 weighted RMS: a_wz (Wk) {:.3} m/s^2, a_wx (Wd) {}, a_wy (Wd) {}; VDV_z {:.3} m/s^1.75",
        metrics.weighted_rms_z,
        acceleration(metrics.weighted_rms_x),
        acceleration(metrics.weighted_rms_y),
        metrics.vdv_z
    )?;
    outln!(
        "{:<7} {:>18} {:>20} {:>22} {:>14}",
        "corner",
        "max extension [mm]",
        "max compression [mm]",
        "dynamic load coeff.",
        "wheel lift [s]"
    )?;
    for (corner, name) in CORNERS.iter().enumerate() {
        let (extension, compression) = metrics.travel_peak_m[corner];
        outln!(
            "{:<7} {:>18.1} {:>20.1} {:>22.4} {:>14.3}",
            name,
            1e3 * extension,
            1e3 * compression,
            metrics.dynamic_load_coefficient[corner],
            metrics.wheel_lift_s[corner]
        )?;
    }
    Ok(())
}
