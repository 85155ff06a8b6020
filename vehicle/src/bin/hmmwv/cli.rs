//! The command line, as clap derive types.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

// the options' choices and ranges are the library's plan's (`vehicle::hmmwv::study`)
pub use vehicle::hmmwv::study::{IntegratorChoice, Manoeuvre, SpeedControlChoice};
use vehicle::hmmwv::study::{
    BRAKE_AT_S, BRAKE_TORQUE_NM, COURSE_SCALE, DEFAULT_MAX_SIDESLIP_DEG, DEFAULT_SAMPLE_S, DT_S,
    DURATION_S, HANDWHEEL_DEG, MAX_SIDESLIP_DEG, PREDICTION_S, PREVIEW_S, SAMPLE_S, SPEED_KMH,
};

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
    /// Prints the parameter file (TOML) with units, sources and ranges: the defaults, or
    /// the values of --params/--tire/--set.
    Params(ParamsArgs),
    /// Prints the derived equations of motion and the operation counts.
    Eom(EomArgs),
    /// Prints the eigenvalues of the model linearised at straight running.
    Linearize(LinearizeArgs),
    /// Drives straight over a road at a held speed: CSV, PNG plots and ride metrics
    /// (ISO 2631-1 weighted RMS, VDV, travel, dynamic tire load, wheel lift).
    Ride(crate::ride_command::RideArgs),
    /// The generic command line of the chosen model (`vehicle::cli`): `run` with
    /// constant or table inputs and every state, input and output in SI, `linearize`,
    /// `equilibrium`, `params`, `eom`, `plot`, `export-c` (the model's C99 source); e.g.
    /// `hmmwv generic run --input handwheel=0.1`.
    Generic(GenericArgs),
    /// Steady cornering trim at a speed and a lateral acceleration or radius (Newton on
    /// the exact Jacobians): steer, drive torque, sideslip, roll, wheel loads. The
    /// static equilibrium is `hmmwv generic equilibrium`.
    Trim(TrimArgs),
    /// A standard handling test: metrics printed and written to CSV/TOML beside a PNG
    /// (`--model`, `--params`, `--tire`, `--set` go before the test's name).
    Test(TestArgs),
    /// Overlays signals of runs' CSVs (this program's, the generic CSV, or measured
    /// data) read by column name, and prints each run's NRMSE, peak and phase error
    /// against the first; e.g. `hmmwv plot a.csv b.csv --signals yaw_rate,roll`.
    Plot(vehicle::cli::CompareArgs),
    /// Runs one manoeuvre over parameter values (a grid, or random sets from a seed)
    /// on every core: a CSV, manifest and PNG per run, a summary of each run's peaks,
    /// and one overlay plot; e.g. `hmmwv sweep double-lane-change --sweep
    /// ms=1800:2400:4 --sweep hs=0.9:1.3:3`.
    Sweep(SweepArgs),
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The manoeuvre and its options, as for `run` (except --out).
    #[command(flatten)]
    pub run: RunArgs,
    /// A swept parameter (repeatable; several make a full-factorial grid):
    /// NAME=FROM:TO:COUNT gives COUNT evenly spaced values, ends included; NAME=FROM:TO
    /// with --random draws uniformly. Both ends must be in the parameter's range.
    #[arg(
        long = "sweep",
        required = true,
        value_name = "NAME=FROM:TO[:COUNT]",
        allow_hyphen_values = true
    )]
    pub sweeps: Vec<String>,
    /// Draws this many random parameter sets instead of a grid, 1 to 10000.
    #[arg(long, value_name = "N")]
    pub random: Option<usize>,
    /// Seed of --random.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Directory for run_NNNN.csv (with manifest and PNG), summary.csv and overlay.png.
    #[arg(long, value_name = "DIR", default_value = "out/sweep")]
    pub out_dir: PathBuf,
    /// Threads to run on, 1 to 256 [default: every core].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..=256))]
    pub threads: Option<u16>,
}

#[derive(Debug, Args)]
pub struct TrimArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub params: ParamsFileArgs,
    #[command(flatten)]
    pub options: vehicle::cli::TrimOptions,
}

/// `hmmwv test [MODEL AND PARAMETER OPTIONS] NAME [TEST OPTIONS]`.
#[derive(Debug, Args)]
pub struct TestArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub params: ParamsFileArgs,
    #[command(subcommand)]
    pub test: vehicle::cli::TestCommand,
}

#[derive(Debug, Args)]
pub struct GenericArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// The generic command and its options (`hmmwv generic help` lists them).
    #[arg(
        trailing_var_arg = true,
        allow_hyphen_values = true,
        value_name = "COMMAND"
    )]
    pub command: Vec<std::ffi::OsString>,
}

/// Which model, with which parameters.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Model variant.
    #[arg(long, value_enum, default_value_t = ModelChoice::Published)]
    pub model: ModelChoice,
}

#[derive(Debug, Args)]
pub struct ParamsArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub params: ParamsFileArgs,
}

#[derive(Debug, Args)]
pub struct ParamsFileArgs {
    #[command(flatten)]
    pub file: vehicle::cli::ParamArgs,
    /// Tire law and coefficient set: calspan-hmmwv, calspan-thesis, dugoff, or
    /// mf:FILE.tir, a Magic Formula property file for --model mf (applied over the
    /// parameter file, before --set).
    #[arg(long, value_name = "TIRE", value_parser = crate::tire_arg::parse_tire)]
    pub tire: Option<crate::tire_arg::TireArg>,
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

#[derive(Debug, Args)]
pub struct RunArgs {
    /// The manoeuvre.
    #[arg(value_enum)]
    pub manoeuvre: Manoeuvre,
    /// Initial (and held) speed, km/h, 1 to 200 [default: 120, slalom 50].
    #[arg(long, value_name = "KMH", value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Handwheel amplitude, degrees, ISO sign (left positive) [default: step -90,
    /// lane change 30, slalom 60]; -720 to 720.
    #[arg(long, value_name = "DEG", value_parser = |s: &str| HANDWHEEL_DEG.parse(s), allow_negative_numbers = true)]
    pub handwheel_deg: Option<f64>,
    /// Handwheel CSV file for `steer-file`.
    #[arg(long, value_name = "FILE")]
    pub steer_file: Option<PathBuf>,
    /// Preview time of the path-following driver of `iso-lane-change`, s, 0.01 to 2
    /// [default: 0.2].
    #[arg(long, value_name = "S", value_parser = |s: &str| PREVIEW_S.parse(s), allow_negative_numbers = true)]
    pub preview_s: Option<f64>,
    /// How far ahead that driver predicts its own pose, s, 0 to 2 [default: 0.7].
    #[arg(long, value_name = "S", value_parser = |s: &str| PREDICTION_S.parse(s), allow_negative_numbers = true)]
    pub prediction_s: Option<f64>,
    /// Factor on every section length of the `iso-lane-change` course, 0.5 to 4
    /// [default: 1].
    #[arg(long, value_name = "K", value_parser = |s: &str| COURSE_SCALE.parse(s), allow_negative_numbers = true)]
    pub course_scale: Option<f64>,
    /// Simulated time, s, 0.01 to 3600 [default: 10, slalom 15, steer file: its last
    /// time + 1 s].
    #[arg(long, value_name = "S", value_parser = |s: &str| DURATION_S.parse(s), allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// RK4 step, s, 1e-5 to 0.01, at most --sample (a step ends on every CSV row and
    /// every 10 ms update of the speed hold) [default: 10 ms, halved until the stiffest
    /// mode at the starting speed has |lambda|*dt <= 1.4: 10 ms at 120 km/h, 5 ms at
    /// 50 km/h]. Only for `--integrator rk4`.
    #[arg(long, value_name = "S", value_parser = |s: &str| DT_S.parse(s), allow_negative_numbers = true)]
    pub dt: Option<f64>,
    /// Time between CSV rows, s, 1e-4 to 1.
    #[arg(long, value_name = "S", default_value_t = DEFAULT_SAMPLE_S, value_parser = |s: &str| SAMPLE_S.parse(s), allow_negative_numbers = true)]
    pub sample: f64,
    /// Integrator [default: rk4; dp54 for the braking manoeuvres, whose slow end is
    /// stiffer than a fixed step chosen at their speed].
    #[arg(long, value_enum)]
    pub integrator: Option<IntegratorChoice>,
    /// Speed control.
    #[arg(long, value_enum, default_value_t = SpeedControlChoice::Hold)]
    pub speed_control: SpeedControlChoice,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub params: ParamsFileArgs,
    /// CSV output file, ending in `.csv` [default: out/MANOEUVRE.csv]; the manifest
    /// (NAME.run.toml) and the PNG (NAME.png) go beside it.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// When the brakes are applied in `straight-braking` and `brake-in-turn`, s
    /// [default: 1 s, brake in turn 4 s].
    #[arg(long, value_name = "S", value_parser = |s: &str| BRAKE_AT_S.parse(s), allow_negative_numbers = true)]
    pub brake_at: Option<f64>,
    /// Brake torque per front wheel, N·m, 0 to 4000, reached 0.2 s after --brake-at
    /// [default: 4000, brake in turn 1000].
    #[arg(long, value_name = "NM", value_parser = |s: &str| BRAKE_TORQUE_NM.parse(s), allow_negative_numbers = true)]
    pub brake_torque_front: Option<f64>,
    /// Brake torque per rear wheel, N·m, 0 to 4000 [default: 4000, brake in turn 500].
    #[arg(long, value_name = "NM", value_parser = |s: &str| BRAKE_TORQUE_NM.parse(s), allow_negative_numbers = true)]
    pub brake_torque_rear: Option<f64>,
    /// The road's friction for any manoeuvre: MU (uniform), LEFT:RIGHT (split-μ), or a
    /// CSV file `distance_m,mu_left,mu_right` along X; each μ within the range of the
    /// model's `mu0` [default: the nominal road, μ = mu0].
    #[arg(long, value_name = "MU|LEFT:RIGHT|FILE.csv")]
    pub road_mu: Option<String>,
    /// Largest |sideslip| before the run counts as diverged, degrees, 0.1 to 90.
    #[arg(long, value_name = "DEG", default_value_t = DEFAULT_MAX_SIDESLIP_DEG, value_parser = |s: &str| MAX_SIDESLIP_DEG.parse(s), allow_negative_numbers = true)]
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
    /// Straight-running speed, km/h, 1 to 200.
    #[arg(long, value_name = "KMH", value_parser = |s: &str| SPEED_KMH.parse(s), allow_negative_numbers = true)]
    pub speed: f64,
    /// Also draw the ride transmissibility (road to body acceleration and tire load,
    /// per corner) into this PNG.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// The plan's messages name the options by the flags `run` really has.
    #[test]
    fn every_option_of_the_plan_is_a_flag_of_run() {
        let cli = super::Cli::command();
        let run = cli.find_subcommand("run").expect("`run` is a command");
        for (_, flag, _, _) in vehicle::hmmwv::study::OPTIONS {
            let long = flag.trim_start_matches("--");
            assert!(
                run.get_arguments().any(|arg| arg.get_long() == Some(long)),
                "{flag}"
            );
        }
    }
}
