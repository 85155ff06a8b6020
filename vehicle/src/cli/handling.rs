//! The handling commands of any model with roles (`vehicle::handling`): `trim` and
//! `test NAME` (`iso4138`, `iso4138-ramp`, `iso7401`, `iso7401-frequency`, `sine-dwell`,
//! `fishhook`, `j-turn`) as clap types with stated ranges,
//! and the commands, which print the metrics and write them as CSV/TOML beside a PNG.
//! [`main`] is a model's generic command line with these commands added; a program
//! with its own (the `hmmwv` program) flattens [`TrimOptions`] and [`TestCommand`].

use std::ffi::OsString;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand};
use nalgebra::{Const, DimMin, SVector};

use super::args::{GenericCli, GenericCommand};
use super::{load_params, println, Failure, OptionRange, OutputPaths, ParamArgs};
use crate::handling::{
    fishhook, frequency_response, ramp_steer_circle, sine_dwell, steady_state_circle, step_steer,
    trim, CircleSpec, FishhookSpec, FrequencyError, FrequencySpec, Handling, RampSteerSpec, Report,
    SineDwellSpec, StepSteerError, StepSteerSpec, TrimSpec, TrimTarget, STANDARD_GRAVITY,
};

/// Speeds of the handling commands, km/h.
pub const SPEED_KMH: OptionRange = OptionRange::new(1.0, 200.0, "km/h");
/// RK4 steps of the handling tests, s.
pub const STEP_DT_S: OptionRange = OptionRange::new(1e-5, 0.01, "s");

/// Lateral accelerations of `trim`, g.
pub const LATERAL_ACCEL_G: OptionRange = OptionRange::new(-1.5, 1.5, "g");
/// Turn radii of `trim`, m (negative: a right turn).
pub const RADIUS_M: OptionRange = OptionRange::new(-100000.0, 100000.0, "m");
/// Lateral-acceleration steps of `test iso4138`, g.
pub const STEP_G: OptionRange = OptionRange::new(0.005, 0.05, "g");
/// Highest lateral acceleration tried by `test iso4138`, g.
pub const MAX_G: OptionRange = OptionRange::new(0.4, 1.5, "g");

/// The options of `trim`.
#[derive(Debug, Args)]
pub struct TrimOptions {
    /// Speed, km/h, 1 to 200.
    #[arg(long, value_name = "KMH", value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: f64,
    /// Lateral acceleration, g, -1.5 to 1.5 (left turn positive).
    #[arg(long, value_name = "G", value_parser = |s: &str| LATERAL_ACCEL_G.parse(s), allow_negative_numbers = true, conflicts_with = "radius", required_unless_present = "radius")]
    pub lateral_accel_g: Option<f64>,
    /// Turn radius, m, non-zero, -100000 to 100000 (left turn positive).
    #[arg(long, value_name = "M", value_parser = |s: &str| RADIUS_M.parse(s).and_then(|r| if r == 0.0 { Err("the radius is non-zero".to_owned()) } else { Ok(r) }), allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Also write the trim's metrics to this TOML file.
    #[arg(long, value_name = "FILE.toml")]
    pub out: Option<PathBuf>,
}

/// The handling tests.
#[derive(Debug, Subcommand)]
pub enum TestCommand {
    /// ISO 4138 steady-state circular driving, constant speed, from trim point by point:
    /// understeer, sideslip and roll gradients over 0.1-0.4 g, limit lateral
    /// acceleration (where trim stops converging).
    Iso4138(Iso4138Options),
    /// ISO 4138 constant-speed, varied-steer method: a slow steer ramp at a stated rate,
    /// the speed held by a proportional drive; the same gradients over 0.1-0.4 g and the
    /// peak lateral acceleration as the limit.
    Iso4138Ramp(RampOptions),
    /// ISO 7401 step steer from straight running to the steer angle that trims to a
    /// steady lateral acceleration: response time (50 % steer to 90 % response), peak
    /// response time and overshoot of yaw rate and lateral acceleration.
    Iso7401(Iso7401Options),
    /// Sine with dwell (FMVSS 126 / UN R13-H): 0.7 Hz, 500 ms dwell, amplitudes as
    /// multiples of the steer angle of the 0.3 g trim; yaw-rate ratios 1.0 s and
    /// 1.75 s after completion of steer (limits 35 % and 20 %) and lateral displacement
    /// 1.07 s after the beginning of steer. The table is the report: exit 0 whether or
    /// not the criteria are met.
    SineDwell(SineDwellOptions),
    /// NHTSA fishhook: steer to a multiple of the 0.3 g trim's steer at a stated rate,
    /// dwell until the roll rate changes sign, counter-steer and hold 3 s: load transfer
    /// per axle, wheel lift, beside the static stability factor t/(2h). The report says
    /// when a run leaves the model's validity (a wheel lifts).
    Fishhook(FishhookOptions),
    /// NHTSA J-turn: steer to a multiple of the 0.3 g trim's steer at a stated rate and
    /// hold it 3 s; the fishhook's metrics.
    JTurn(JTurnOptions),
    /// ISO 7401 frequency response of the model linearised at straight running (exact
    /// Jacobians): yaw-rate and lateral-acceleration gain and phase per steer input,
    /// log-spaced, with the Bode plot.
    Iso7401Frequency(FrequencyOptions),
}

/// Steer input rates of `test iso4138-ramp`, deg/s.
pub const RAMP_RATE_DEG_S: OptionRange = OptionRange::new(0.01, 100.0, "deg/s");
/// Steer input angles the ramp of `test iso4138-ramp` ends at, deg.
pub const RAMP_END_DEG: OptionRange = OptionRange::new(0.1, 1000.0, "deg");

/// The options of `test iso4138-ramp`.
#[derive(Debug, Args)]
pub struct RampOptions {
    /// Speed, km/h, 1 to 200.
    #[arg(long, value_name = "KMH", default_value_t = 80.0, value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: f64,
    /// Steer input rate, deg/s, 0.01 to 100 [default: 10, for a handwheel].
    #[arg(long, value_name = "DEG_S", default_value_t = 10.0, value_parser = |s: &str| RAMP_RATE_DEG_S.parse(s), allow_negative_numbers = true)]
    pub steer_rate_deg_s: f64,
    /// Steer input angle the ramp ends at, deg, 0.1 to 1000 [default: 180].
    #[arg(long, value_name = "DEG", default_value_t = 180.0, value_parser = |s: &str| RAMP_END_DEG.parse(s), allow_negative_numbers = true)]
    pub max_steer_deg: f64,
    /// RK4 step and sample interval, s, 1e-5 to 0.01.
    #[arg(long, value_name = "S", default_value_t = 2e-3, value_parser = |s: &str| STEP_DT_S.parse(s), allow_negative_numbers = true)]
    pub dt: f64,
    /// The curve's CSV, ending in `.csv`; the metrics (NAME.toml) and the plot
    /// (NAME.png) go beside it.
    #[arg(long, value_name = "FILE.csv", default_value = "out/iso4138-ramp.csv")]
    pub out: PathBuf,
}

/// The options of `test j-turn`.
#[derive(Debug, Args)]
pub struct JTurnOptions {
    /// Speed, km/h, 1 to 200.
    #[arg(long, value_name = "KMH", default_value_t = 72.0, value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: f64,
    /// Amplitude as a multiple of the 0.3 g trim's steer, 0.1 to 10 [default: 8].
    #[arg(long, value_name = "K", default_value_t = 8.0, value_parser = |s: &str| MULTIPLE.parse(s), allow_negative_numbers = true)]
    pub multiple: f64,
    /// Steer input rate, deg/s, 100 to 2000 [default: 1000].
    #[arg(long, value_name = "DEG_S", default_value_t = 1000.0, value_parser = |s: &str| FISHHOOK_RATE_DEG_S.parse(s), allow_negative_numbers = true)]
    pub steer_rate_deg_s: f64,
    /// RK4 step and sample interval, s, 1e-5 to 0.01.
    #[arg(long, value_name = "S", default_value_t = 1e-3, value_parser = |s: &str| STEP_DT_S.parse(s), allow_negative_numbers = true)]
    pub dt: f64,
    /// The time history's CSV, ending in `.csv`; the metrics (NAME.toml) and the plot
    /// (NAME.png) go beside it.
    #[arg(long, value_name = "FILE.csv", default_value = "out/j-turn.csv")]
    pub out: PathBuf,
}

/// Frequencies of `test iso7401-frequency`, Hz.
pub const FREQUENCY_HZ: OptionRange = OptionRange::new(0.001, 100.0, "Hz");
/// Points of `test iso7401-frequency`.
pub const FREQUENCY_POINTS: OptionRange = OptionRange::new(2.0, 10000.0, "");

/// The options of `test iso7401-frequency`.
#[derive(Debug, Args)]
pub struct FrequencyOptions {
    /// Speed, km/h, 1 to 200.
    #[arg(long, value_name = "KMH", default_value_t = 80.0, value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: f64,
    /// Lowest frequency, Hz, 0.001 to 100.
    #[arg(long, value_name = "HZ", default_value_t = 0.05, value_parser = |s: &str| FREQUENCY_HZ.parse(s), allow_negative_numbers = true)]
    pub min_hz: f64,
    /// Highest frequency, Hz, 0.001 to 100 (above --min-hz).
    #[arg(long, value_name = "HZ", default_value_t = 4.0, value_parser = |s: &str| FREQUENCY_HZ.parse(s), allow_negative_numbers = true)]
    pub max_hz: f64,
    /// Number of log-spaced frequencies, 2 to 10000.
    #[arg(long, value_name = "N", default_value_t = 200, value_parser = |s: &str| FREQUENCY_POINTS.parse(s).and_then(|n| if n.fract() == 0.0 { Ok(n as usize) } else { Err(format!("{n} is not a whole number")) }))]
    pub points: usize,
    /// The table's CSV, ending in `.csv`; the metrics (NAME.toml) and the Bode plot
    /// (NAME.png) go beside it.
    #[arg(
        long,
        value_name = "FILE.csv",
        default_value = "out/iso7401-frequency.csv"
    )]
    pub out: PathBuf,
}

/// Steer rates of `test fishhook`, deg/s.
pub const FISHHOOK_RATE_DEG_S: OptionRange = OptionRange::new(100.0, 2000.0, "deg/s");

/// The options of `test fishhook`.
#[derive(Debug, Args)]
pub struct FishhookOptions {
    /// Speed, km/h, 1 to 200 (NHTSA: 56 to 80).
    #[arg(long, value_name = "KMH", default_value_t = 72.0, value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: f64,
    /// Amplitude as a multiple of the 0.3 g trim's steer, 0.1 to 10 (NHTSA: 6.5).
    #[arg(long, value_name = "K", default_value_t = 6.5, value_parser = |s: &str| MULTIPLE.parse(s), allow_negative_numbers = true)]
    pub multiple: f64,
    /// Steer input rate (the handwheel's, for a model steered by one), deg/s, 100 to
    /// 2000 (NHTSA: 720).
    #[arg(long, value_name = "DEG_S", default_value_t = 720.0, value_parser = |s: &str| FISHHOOK_RATE_DEG_S.parse(s), allow_negative_numbers = true)]
    pub steer_rate_deg_s: f64,
    /// RK4 step and sample interval, s, 1e-5 to 0.01.
    #[arg(long, value_name = "S", default_value_t = 1e-3, value_parser = |s: &str| STEP_DT_S.parse(s), allow_negative_numbers = true)]
    pub dt: f64,
    /// The time history's CSV, ending in `.csv`; the metrics (NAME.toml) and the plot
    /// (NAME.png) go beside it.
    #[arg(long, value_name = "FILE.csv", default_value = "out/fishhook.csv")]
    pub out: PathBuf,
}

/// Amplitude multiples of `test sine-dwell`.
pub const MULTIPLE: OptionRange = OptionRange::new(0.1, 10.0, "");
/// Gross vehicle weight ratings, kg.
pub const GVWR_KG: OptionRange = OptionRange::new(100.0, 50000.0, "kg");

/// The options of `test sine-dwell`.
#[derive(Debug, Args)]
pub struct SineDwellOptions {
    /// Speed, km/h, 1 to 200.
    #[arg(long, value_name = "KMH", default_value_t = 80.0, value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: f64,
    /// Amplitudes as multiples of the 0.3 g steer angle, comma-separated, each 0.1
    /// to 10 [default: 1.5 to 6.5 in steps of 0.5].
    #[arg(long, value_name = "LIST", value_delimiter = ',', value_parser = |s: &str| MULTIPLE.parse(s))]
    pub multiples: Vec<f64>,
    /// Gross vehicle weight rating, kg, 100 to 50000 (the displacement limit is 1.83 m
    /// up to 3500 kg, 1.52 m above; the M998 HMMWV's is 3493 kg, 7700 lb).
    #[arg(long, value_name = "KG", value_parser = |s: &str| GVWR_KG.parse(s), allow_negative_numbers = true)]
    pub gvwr_kg: f64,
    /// RK4 step and sample interval, s, 1e-5 to 0.01.
    #[arg(long, value_name = "S", default_value_t = 2e-3, value_parser = |s: &str| STEP_DT_S.parse(s), allow_negative_numbers = true)]
    pub dt: f64,
    /// The table's CSV (a row per amplitude), ending in `.csv`; the metrics
    /// (NAME.toml) and the plot (NAME.png) go beside it.
    #[arg(long, value_name = "FILE.csv", default_value = "out/sine-dwell.csv")]
    pub out: PathBuf,
}

/// Steady lateral accelerations of `test iso7401`, m/s².
pub const STEP_LATERAL_ACCEL: OptionRange = OptionRange::new(0.5, 8.0, "m/s^2");
/// Handwheel rates of `test iso7401` (ISO 7401: at least 200 deg/s), deg/s.
pub const STEER_RATE_DEG_S: OptionRange = OptionRange::new(200.0, 2000.0, "deg/s");
/// Times simulated after the step, s.
pub const STEP_DURATION_S: OptionRange = OptionRange::new(0.5, 30.0, "s");

/// The options of `test iso7401`.
#[derive(Debug, Args)]
pub struct Iso7401Options {
    /// Speed, km/h, 1 to 200.
    #[arg(long, value_name = "KMH", default_value_t = 80.0, value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: f64,
    /// Steady lateral acceleration the steer amplitude trims to, m/s², 0.5 to 8.
    #[arg(long, value_name = "MPS2", default_value_t = 4.0, value_parser = |s: &str| STEP_LATERAL_ACCEL.parse(s), allow_negative_numbers = true)]
    pub lateral_accel: f64,
    /// Steer input rate of the step (the handwheel's, for a model steered by one),
    /// deg/s, 200 to 2000.
    #[arg(long, value_name = "DEG_S", default_value_t = 400.0, value_parser = |s: &str| STEER_RATE_DEG_S.parse(s), allow_negative_numbers = true)]
    pub steer_rate_deg_s: f64,
    /// Time simulated after the step starts, s, 0.5 to 30.
    #[arg(long, value_name = "S", default_value_t = 4.0, value_parser = |s: &str| STEP_DURATION_S.parse(s), allow_negative_numbers = true)]
    pub duration: f64,
    /// RK4 step and sample interval, s, 1e-5 to 0.01.
    #[arg(long, value_name = "S", default_value_t = 1e-3, value_parser = |s: &str| STEP_DT_S.parse(s), allow_negative_numbers = true)]
    pub dt: f64,
    /// The time history's CSV, ending in `.csv`; the metrics (NAME.toml) and the plot
    /// (NAME.png) go beside it.
    #[arg(long, value_name = "FILE.csv", default_value = "out/iso7401.csv")]
    pub out: PathBuf,
}

/// The options of `test iso4138`.
#[derive(Debug, Args)]
pub struct Iso4138Options {
    /// Speed, km/h, 1 to 200.
    #[arg(long, value_name = "KMH", default_value_t = 80.0, value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: f64,
    /// Lateral-acceleration step between points, g, 0.005 to 0.05.
    #[arg(long, value_name = "G", default_value_t = 0.02, value_parser = |s: &str| STEP_G.parse(s), allow_negative_numbers = true)]
    pub step_g: f64,
    /// Highest lateral acceleration tried, g, 0.4 to 1.5.
    #[arg(long, value_name = "G", default_value_t = 1.2, value_parser = |s: &str| MAX_G.parse(s), allow_negative_numbers = true)]
    pub max_g: f64,
    /// The curve's CSV, ending in `.csv`; the metrics (NAME.toml) and the plot
    /// (NAME.png) go beside it.
    #[arg(long, value_name = "FILE.csv", default_value = "out/iso4138.csv")]
    pub out: PathBuf,
}

/// `trim` on `model`: prints the steady turn's metrics, and writes them to `--out`.
pub fn trim_command<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    options: &TrimOptions,
) -> Result<(), Failure>
where
    M: Handling<NX, NU, NY>,
{
    let speed = options.speed / 3.6;
    let target = match (options.lateral_accel_g, options.radius) {
        (Some(g), None) => TrimTarget::LateralAccel(g * STANDARD_GRAVITY),
        (None, Some(radius)) => TrimTarget::Radius(radius),
        _ => {
            return Err(Failure::BadInput(
                "trim: give one of --lateral-accel-g and --radius".to_owned(),
            ))
        }
    };
    if let Some(path) = &options.out {
        if path.extension().is_none_or(|extension| extension != "toml") {
            return Err(Failure::BadInput(format!(
                "--out `{}`: the trim is written as TOML; the path must end in `.toml`",
                path.display()
            )));
        }
    }
    let spec = TrimSpec { speed, target };
    let found = trim(
        model,
        &spec,
        model.straight_running(speed),
        SVector::zeros(),
    )
    .map_err(|error| Failure::Unmet(error.to_string()))?;
    let report = Report {
        title: format!(
            "{}: steady cornering trim at {} km/h",
            M::NAME,
            options.speed
        ),
        metrics: found.metrics(model),
        columns: Vec::new(),
        rows: Vec::new(),
        plot_x: (0, String::new()),
        plot_y: Vec::new(),
    };
    println(&report)?;
    if let Some(path) = &options.out {
        std::fs::write(path, report.metrics_toml())
            .map_err(|error| Failure::Io(format!("`{}`: {error}", path.display())))?;
        println(format_args!("trim: {}", path.display()))?;
    }
    Ok(())
}

/// `test NAME` on `model`: runs the test, prints its metrics and writes its CSV, TOML
/// and PNG. A test that cannot start (no trim) exits 1, a step run that diverged too.
pub fn test_command<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    test: &TestCommand,
) -> Result<(), Failure>
where
    M: Handling<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let unmet = |error: &dyn std::fmt::Display| Failure::Unmet(error.to_string());
    match test {
        TestCommand::Iso4138(options) => {
            let paths = OutputPaths::for_csv("--out", &options.out)?;
            let spec = CircleSpec {
                speed: options.speed / 3.6,
                step: options.step_g * STANDARD_GRAVITY,
                max_lateral_accel: options.max_g * STANDARD_GRAVITY,
            };
            let circle = steady_state_circle(model, &spec).map_err(|e| unmet(&e))?;
            write_report(&circle.report(M::NAME, spec.speed), &paths)
        }
        TestCommand::Iso4138Ramp(options) => {
            let paths = OutputPaths::for_csv("--out", &options.out)?;
            let spec = RampSteerSpec {
                speed: options.speed / 3.6,
                steer_rate: options.steer_rate_deg_s.to_radians(),
                max_steer: options.max_steer_deg.to_radians(),
                dt: options.dt,
            };
            let circle = ramp_steer_circle(model, &spec).map_err(|e| unmet(&e))?;
            write_report(&circle.report(M::NAME, spec.speed), &paths)
        }
        TestCommand::Iso7401(options) => {
            let paths = OutputPaths::for_csv("--out", &options.out)?;
            let spec = StepSteerSpec {
                speed: options.speed / 3.6,
                lateral_accel: options.lateral_accel,
                steer_rate: options.steer_rate_deg_s.to_radians(),
                start: STEP_START_S,
                duration: options.duration,
                dt: options.dt,
            };
            let step = step_steer(model, &spec).map_err(|error| match error {
                StepSteerError::Run(_) => Failure::Diverged(error.to_string()),
                _ => unmet(&error),
            })?;
            write_report(&step.report(M::NAME, &spec), &paths)
        }
        TestCommand::SineDwell(options) => {
            let paths = OutputPaths::for_csv("--out", &options.out)?;
            let multiples = if options.multiples.is_empty() {
                (3..=13).map(|k| 0.5 * f64::from(k)).collect()
            } else {
                options.multiples.clone()
            };
            let spec = SineDwellSpec {
                speed: options.speed / 3.6,
                multiples,
                gvwr_kg: options.gvwr_kg,
                dt: options.dt,
            };
            let result = sine_dwell(model, &spec).map_err(|e| unmet(&e))?;
            write_report(&result.report(M::NAME, &spec), &paths)
        }
        TestCommand::Iso7401Frequency(options) => {
            let paths = OutputPaths::for_csv("--out", &options.out)?;
            let spec = FrequencySpec {
                speed: options.speed / 3.6,
                min_hz: options.min_hz,
                max_hz: options.max_hz,
                points: options.points,
            };
            let response = frequency_response(model, &spec).map_err(|error| match error {
                FrequencyError::BadRange(_) => Failure::BadInput(error.to_string()),
                FrequencyError::Trim(_) => unmet(&error),
            })?;
            write_report(&response.report(M::NAME, &spec), &paths)
        }
        TestCommand::Fishhook(options) => {
            let paths = OutputPaths::for_csv("--out", &options.out)?;
            let spec = FishhookSpec {
                speed: options.speed / 3.6,
                multiple: options.multiple,
                steer_rate: options.steer_rate_deg_s.to_radians(),
                dt: options.dt,
                counter_steer: true,
            };
            let result = fishhook(model, &spec).map_err(|e| unmet(&e))?;
            write_report(&result.report(M::NAME, &spec, M::ROLES.axles.len()), &paths)
        }
        TestCommand::JTurn(options) => {
            let paths = OutputPaths::for_csv("--out", &options.out)?;
            let spec = FishhookSpec {
                speed: options.speed / 3.6,
                multiple: options.multiple,
                steer_rate: options.steer_rate_deg_s.to_radians(),
                dt: options.dt,
                counter_steer: false,
            };
            let result = fishhook(model, &spec).map_err(|e| unmet(&e))?;
            write_report(&result.report(M::NAME, &spec, M::ROLES.axles.len()), &paths)
        }
    }
}

/// Straight running before the step of `test iso7401`, s.
const STEP_START_S: f64 = 0.5;

/// Prints `report` and writes its CSV, TOML and PNG.
fn write_report(report: &Report, paths: &OutputPaths) -> Result<(), Failure> {
    println(report)?;
    let [csv, toml, png] = report
        .write(&paths.csv)
        .map_err(|error| Failure::Io(error.to_string()))?;
    println(format_args!(
        "table: {}, metrics: {}, plot: {}",
        csv.display(),
        toml.display(),
        png.display()
    ))
}

/// A model's command line with the handling commands: the generic commands
/// ([`super::main`]) and `trim` and `test NAME`.
#[derive(Debug, Parser)]
struct HandlingCli {
    #[command(subcommand)]
    command: HandlingCommand,
}

#[derive(Debug, Subcommand)]
enum HandlingCommand {
    #[command(flatten)]
    Generic(GenericCommand),
    /// Steady cornering trim at a speed and a lateral acceleration or radius (Newton on
    /// the exact Jacobians): steer, drive, sideslip, roll, wheel loads.
    Trim {
        #[command(flatten)]
        params: ParamArgs,
        #[command(flatten)]
        options: TrimOptions,
    },
    /// A standard handling test: metrics printed and written to CSV/TOML beside a PNG
    /// (`--params` and `--set` go before the test's name).
    Test {
        #[command(flatten)]
        params: ParamArgs,
        #[command(subcommand)]
        test: TestCommand,
    },
}

/// The command line of a model with roles: the generic commands and the handling
/// commands; returns the exit code.
pub fn main<M, const NX: usize, const NU: usize, const NY: usize>(model: M) -> ExitCode
where
    M: Handling<NX, NU, NY> + Clone,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    match main_with_args(&model, std::env::args_os()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}

/// [`main`] with the arguments given (the first is the program name).
pub fn main_with_args<M, I, T, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    args: I,
) -> Result<(), Failure>
where
    M: Handling<NX, NU, NY> + Clone,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let command = HandlingCli::command().name(M::NAME).about(format!(
        "Runs, linearises, trims and tests the handling of the {} model",
        M::NAME
    ));
    let matches = super::parse(command, args)?;
    let Some(matches) = matches else {
        return Ok(());
    };
    let cli = HandlingCli::from_arg_matches(&matches)
        .map_err(|error| Failure::BadInput(error.to_string()))?;
    let load = |params: &ParamArgs| load_params(model.clone(), params, "", &[]);
    match cli.command {
        HandlingCommand::Generic(command) => {
            super::commands::execute(model, M::NAME, &GenericCli { command })
        }
        HandlingCommand::Trim { params, options } => trim_command(&load(&params)?.model, &options),
        HandlingCommand::Test { params, test } => test_command(&load(&params)?.model, &test),
    }
}
