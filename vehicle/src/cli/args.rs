//! The generic command line as clap types: `run`, `linearize`, `equilibrium`, `eom`,
//! with the stated ranges of their numeric options.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

use super::{OptionRange, ParamArgs};

/// Simulated times, s.
pub const DURATION_S: OptionRange = OptionRange::new(1e-6, 1e6, "s");
/// Times between CSV rows, s.
pub const SAMPLE_S: OptionRange = OptionRange::new(1e-6, 1e3, "s");
/// RK4 steps, s.
pub const DT_S: OptionRange = OptionRange::new(1e-9, 1.0, "s");
/// Relative and absolute tolerances of the adaptive methods.
pub const TOLERANCE: OptionRange = OptionRange::new(1e-14, 0.1, "");
/// Most CSV rows a run may write (`--duration / --sample`).
pub const MAX_ROWS: f64 = 1e7;

/// A model's command line.
#[derive(Debug, Parser)]
pub struct GenericCli {
    #[command(subcommand)]
    pub command: GenericCommand,
}

#[derive(Debug, Subcommand)]
pub enum GenericCommand {
    /// Runs the model and streams every state, input and output to a CSV (SI units,
    /// `name[unit]` header) with a manifest NAME.run.toml beside it.
    Run(RunArgs),
    /// Prints the modes of the model linearised at the static equilibrium (every
    /// eigenvalue once).
    Linearize(PointArgs),
    /// Prints the static equilibrium at the given inputs.
    Equilibrium(PointArgs),
    /// Prints the states, inputs and outputs with their units, and the declaration.
    Eom,
    /// Prints the parameter file (TOML) of every parameter with unit, doc and allowed
    /// values: the defaults, or those of --params/--set.
    Params(ParamArgs),
    /// Writes the model's C99 header and source, DIR/<name>.h and DIR/<name>.c
    /// (<name> is the model's name in snake case), printed from the same derivation as
    /// its Rust functions.
    ExportC {
        /// Directory to write into (created if needed).
        #[arg(value_name = "DIR")]
        dir: PathBuf,
    },
    /// Overlays signals of runs' CSVs (any model's, or measured data) read by column
    /// name, and prints each run's NRMSE, peak and phase error against the first.
    Plot(super::CompareArgs),
}

/// Constant inputs, `name=value` in the model's units (repeatable); the others are 0.
#[derive(Debug, Args)]
pub struct InputArgs {
    /// A constant input, NAME=VALUE in the model's unit (repeatable); inputs not given
    /// are 0, or the table's where --inputs names them.
    #[arg(long = "input", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub inputs: Vec<String>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum IntegratorChoice {
    /// Fixed-step RK4 (step --dt).
    Rk4,
    /// Adaptive Dormand-Prince 5(4) (--rtol, --atol).
    Dp54,
    /// Adaptive implicit ROS34PW2 (--rtol, --atol).
    Implicit,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum InitialState {
    /// The static equilibrium at the inputs at t = 0 (Newton on the exact Jacobian,
    /// starting from the --state values).
    Equilibrium,
    /// The --state values, the other states zero (a moving start: `--state vx=20`).
    Given,
    /// Every state zero.
    Zero,
}

#[derive(Debug, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub inputs: InputArgs,
    /// Inputs from a CSV table: `time[s]` then columns named by the model's inputs
    /// (`name` or `name[unit]`), linear between rows, held before the first and after
    /// the last.
    #[arg(long = "inputs", value_name = "FILE.csv")]
    pub table: Option<PathBuf>,
    /// Simulated time, s, 1e-6 to 1e6 [default: 10, or the table's last time].
    #[arg(long, value_name = "S", value_parser = |s: &str| DURATION_S.parse(s))]
    pub duration: Option<f64>,
    /// Time between CSV rows, s, 1e-6 to 1000.
    #[arg(long, value_name = "S", default_value_t = 0.01, value_parser = |s: &str| SAMPLE_S.parse(s))]
    pub sample: f64,
    /// Integrator.
    #[arg(long, value_enum, default_value_t = IntegratorChoice::Rk4)]
    pub integrator: IntegratorChoice,
    /// RK4 step, s, 1e-9 to 1, at most --sample [default: 1 ms or --sample if shorter].
    /// Only for `--integrator rk4`.
    #[arg(long, value_name = "S", value_parser = |s: &str| DT_S.parse(s))]
    pub dt: Option<f64>,
    /// Relative tolerance of dp54/implicit, 1e-14 to 0.1 [default: 1e-6].
    #[arg(long, value_parser = |s: &str| TOLERANCE.parse(s))]
    pub rtol: Option<f64>,
    /// Absolute tolerance of dp54/implicit, 1e-14 to 0.1 [default: 1e-8].
    #[arg(long, value_parser = |s: &str| TOLERANCE.parse(s))]
    pub atol: Option<f64>,
    /// Initial state.
    #[arg(long, value_enum, default_value_t = InitialState::Equilibrium)]
    pub initial: InitialState,
    /// A state value at t = 0, NAME=VALUE in the model's unit (repeatable): the initial
    /// state with `--initial given`, the equilibrium's starting guess with
    /// `--initial equilibrium`.
    #[arg(long = "state", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub states: Vec<String>,
    /// CSV output file, ending in `.csv`; the manifest goes beside it.
    #[arg(long, value_name = "FILE.csv", default_value = "out/run.csv")]
    pub out: PathBuf,
    /// Signals to plot against time into NAME.png beside the CSV (state, input or
    /// output names, comma-separated).
    #[arg(long, value_name = "NAMES", value_delimiter = ',')]
    pub plot: Vec<String>,
}

#[derive(Debug, Args)]
pub struct PointArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub inputs: InputArgs,
    /// A state value, NAME=VALUE in the model's unit (repeatable). `linearize` then
    /// linearises at this point (unnamed states 0) instead of the equilibrium;
    /// `equilibrium` starts its Newton iteration there.
    #[arg(long = "state", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub states: Vec<String>,
    /// `linearize`: also print the gain |H(j2πf)| from an input to an output at the
    /// third-octave frequencies 0.5 to 31.5 Hz (repeatable).
    #[arg(long, value_name = "INPUT:OUTPUT")]
    pub response: Vec<String>,
}
