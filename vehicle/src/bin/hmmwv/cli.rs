//! The command line, as clap derive types.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

use vehicle::sim::TireChoice;

use crate::models::ModelChoice;

/// The 14-DOF HMMWV ride and handling model: study manoeuvres, parameters, equations
/// and modes.
#[derive(Debug, Parser)]
#[command(name = "hmmwv", version)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Runs the study's manoeuvres, writes CSV and PNG per run and compares peaks and
    /// steady values with the expected bands of the model reference (§5.4). The table is
    /// the report: the exit code is 0 whether or not every row passes, unless --strict.
    Validate(ValidateArgs),
    /// Runs one manoeuvre and writes its CSV (and a PNG beside it).
    Run(RunArgs),
    /// Prints the default parameter file (TOML) with units, sources and ranges.
    Params(ModelArgs),
    /// Prints the derived equations of motion and the operation counts.
    Eom(EomArgs),
    /// Prints the eigenvalues of the model linearised at straight running.
    Linearize(LinearizeArgs),
    /// Drives straight over a road at a held speed: CSV, PNG plots and ride metrics
    /// (ISO 2631-1 weighted RMS, VDV, travel, dynamic tire load, wheel lift).
    Ride(crate::ride_command::RideArgs),
}

/// Which model, with which parameters.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Model variant.
    #[arg(long, value_enum, default_value_t = ModelChoice::Published)]
    pub model: ModelChoice,
}

#[derive(Debug, Args)]
pub struct ParamsFileArgs {
    /// Parameter file (TOML, as `hmmwv params` prints); defaults otherwise.
    #[arg(long, value_name = "FILE.toml")]
    pub params: Option<PathBuf>,
    /// Tire law and coefficient set (applied over the parameter file).
    #[arg(long, value_enum)]
    pub tire: Option<TireChoice>,
}

#[derive(Debug, Args)]
pub struct ValidateArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub params: ParamsFileArgs,
    /// Directory for the CSV and PNG files.
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// Integrator.
    #[arg(long, value_enum, default_value_t = IntegratorChoice::Rk4)]
    pub integrator: IntegratorChoice,
    /// Exit with code 1 when a row is outside its band (for scripts that gate on the
    /// bands; the known misses are explained in the README).
    #[arg(long)]
    pub strict: bool,
}

/// The manoeuvres `run` knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Manoeuvre {
    /// Ramp to a held handwheel angle from t = 1 s over 0.2 s (§5.1).
    StepSteer,
    /// Open-loop double lane change, T = 2.5 s, 1 s dwell (§5.2).
    DoubleLaneChange,
    /// Sinusoidal slalom through cones 18 m apart, 5 cycles (§5.3).
    Slalom,
    /// Handwheel angle from a CSV file `time_s,handwheel_deg`.
    SteerFile,
    /// The ISO 3888-1 double-lane-change course (cones 50 m ahead), driven by a
    /// pure-pursuit driver; reports how far the vehicle left each lane.
    IsoLaneChange,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum IntegratorChoice {
    /// Fixed-step RK4.
    Rk4,
    /// Adaptive Dormand-Prince 5(4), rtol 1e-6.
    Dp54,
    /// Adaptive implicit ROS34PW2, rtol 1e-5.
    Implicit,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SpeedControlChoice {
    /// PI speed hold on the drive torque.
    Hold,
    /// No drive torque.
    Coast,
}

#[derive(Debug, Args)]
pub struct RunArgs {
    /// The manoeuvre.
    #[arg(value_enum)]
    pub manoeuvre: Manoeuvre,
    /// Initial (and held) speed, km/h [default: 120, slalom 50].
    #[arg(long, value_name = "KMH", value_parser = positive, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Handwheel amplitude, degrees, ISO sign (left positive) [default: step -90,
    /// lane change 30, slalom 60].
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub handwheel_deg: Option<f64>,
    /// Handwheel CSV file for `steer-file`.
    #[arg(long, value_name = "FILE")]
    pub steer_file: Option<PathBuf>,
    /// Preview time of the path-following driver of `iso-lane-change`, s [default: 0.2].
    #[arg(long, value_name = "S", value_parser = positive, allow_negative_numbers = true)]
    pub preview_s: Option<f64>,
    /// How far ahead that driver predicts its own pose, s [default: 0.7].
    #[arg(long, value_name = "S", value_parser = non_negative, allow_negative_numbers = true)]
    pub prediction_s: Option<f64>,
    /// Factor on every section length of the `iso-lane-change` course [default: 1].
    #[arg(long, value_name = "K", value_parser = positive, allow_negative_numbers = true)]
    pub course_scale: Option<f64>,
    /// Simulated time, s [default: 10, slalom 15, steer file: its last time + 1 s].
    #[arg(long, value_name = "S", value_parser = positive, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// RK4 step, s [default: the speed hold's 10 ms, halved until the stiffest mode at
    /// the starting speed has |lambda|*dt <= 1.4: 10 ms at 120 km/h, 5 ms at 50 km/h].
    #[arg(long, value_name = "S", value_parser = positive, allow_negative_numbers = true)]
    pub dt: Option<f64>,
    /// Time between CSV rows, s.
    #[arg(long, value_name = "S", default_value_t = 0.01, value_parser = positive, allow_negative_numbers = true)]
    pub sample: f64,
    /// Integrator.
    #[arg(long, value_enum, default_value_t = IntegratorChoice::Rk4)]
    pub integrator: IntegratorChoice,
    /// Speed control.
    #[arg(long, value_enum, default_value_t = SpeedControlChoice::Hold)]
    pub speed_control: SpeedControlChoice,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub params: ParamsFileArgs,
    /// CSV output file [default: out/MANOEUVRE.csv]; the PNG goes beside it.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Largest |sideslip| before the run counts as diverged, degrees.
    #[arg(long, value_name = "DEG", default_value_t = 30.0, value_parser = positive, allow_negative_numbers = true)]
    pub max_sideslip_deg: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum EquationFormat {
    Markdown,
    Latex,
}

#[derive(Debug, Args)]
pub struct EomArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = EquationFormat::Markdown)]
    pub format: EquationFormat,
}

#[derive(Debug, Args)]
pub struct LinearizeArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub params: ParamsFileArgs,
    /// Straight-running speed, km/h.
    #[arg(long, value_name = "KMH", value_parser = positive, allow_negative_numbers = true)]
    pub speed: f64,
    /// Also draw the ride transmissibility (road to body acceleration and tire load,
    /// per corner) into this PNG.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
}

/// A finite positive number.
fn positive(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(value) if value.is_finite() && value > 0.0 => Ok(value),
        Ok(value) => Err(format!("{value} is not a finite positive number")),
        Err(error) => Err(format!("`{text}` is not a number: {error}")),
    }
}

/// A finite number, zero or more.
fn non_negative(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(value) if value.is_finite() && value >= 0.0 => Ok(value),
        Ok(value) => Err(format!("{value} is not a finite number >= 0")),
        Err(error) => Err(format!("`{text}` is not a number: {error}")),
    }
}
