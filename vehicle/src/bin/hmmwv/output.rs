//! What the commands write: lines on standard output ([`outln!`], which ends quietly
//! when the reader has gone), output directories, running a manoeuvre into its CSV file
//! and the PNG beside it, and a summary of the state when the run stopped early.

use std::fmt;
use std::fs;
use std::io::{ErrorKind, Write};
use std::path::Path;

use vehicle::integrate::IntegrationError;
use vehicle::sim::{
    plot_png, run, straight_running_state, write_csv_file, DriverInputs, RunOutcome, RunSettings,
    SpeedControl, Steering, VehicleModel, NX,
};

use crate::failure::Failure;

/// `println!` for the commands: writes one line to standard output through
/// [`write_stdout`] and evaluates to its `Result<(), Failure>`, so `outln!(...)?` ends
/// the command on a write error.
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::output::write_stdout(format_args!("{}\n", format_args!($($arg)*)))
    };
}
pub(crate) use outln;

/// Writes `text` to standard output. A reader that has gone (`| head -1`, a closed
/// pipe) is not an error: the write is dropped, and so is every later one, so the
/// command finishes its files and ends with its own exit code, silently. Any other
/// write error fails the command.
pub fn write_stdout(text: fmt::Arguments<'_>) -> Result<(), Failure> {
    match std::io::stdout().lock().write_fmt(text) {
        Err(error) if error.kind() != ErrorKind::BrokenPipe => Err(Failure::Output(format!(
            "cannot write to standard output: {error}"
        ))),
        _ => Ok(()),
    }
}

/// Creates the output directory `dir` (named by the option `option`) if it does not
/// exist; an existing file there is bad input, not an I/O failure.
pub fn output_dir(option: &str, dir: &Path) -> Result<(), Failure> {
    if dir.exists() && !dir.is_dir() {
        return Err(Failure::BadInput(format!(
            "{option} `{}` is an existing file, not a directory: give a directory for the outputs",
            dir.display()
        )));
    }
    fs::create_dir_all(dir)
        .map_err(|error| Failure::Output(format!("cannot create `{}`: {error}", dir.display())))
}

/// What to run: steering, speed and speed control.
pub struct Setup<'a> {
    /// How the handwheel is steered.
    pub steering: Steering<'a>,
    /// Initial (and held) speed, m/s.
    pub speed_mps: f64,
    /// Whether the speed is held (else coasting).
    pub hold_speed: bool,
}

/// Runs `setup` on `model`, writes the CSV to `csv_path` and the PNG beside it
/// (titled `title`), and returns the outcome; a divergence is in the outcome, not an
/// error, since the files are written either way.
pub fn run_and_write<M: VehicleModel>(
    model: &M,
    setup: &Setup<'_>,
    settings: &RunSettings,
    csv_path: &Path,
    title: &str,
) -> Result<RunOutcome, Failure> {
    let speed = if setup.hold_speed {
        SpeedControl::hold(setup.speed_mps, 0.0)
    } else {
        SpeedControl::Coast
    };
    let mut driver = DriverInputs::<M>::with_steering(setup.steering, speed);
    let x0 = straight_running_state(model, setup.speed_mps);
    let outcome = run(model, &mut driver, x0, settings);
    if let Some(parent) = csv_path.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(parent).map_err(|error| {
            Failure::Output(format!("cannot create `{}`: {error}", parent.display()))
        })?;
    }
    write_csv_file(&outcome.trajectory, csv_path).map_err(|error| {
        Failure::Output(format!("cannot write `{}`: {error}", csv_path.display()))
    })?;
    let png_path = csv_path.with_extension("png");
    plot_png(&outcome.trajectory, title, &png_path)
        .map_err(|error| Failure::Output(format!("`{}`: {error}", png_path.display())))?;
    Ok(outcome)
}

/// Why a run stopped, with the time and the named states.
pub fn stop_summary<M: VehicleModel>(error: &IntegrationError<NX>) -> String {
    let (t, state) = match error {
        IntegrationError::NonFiniteState { t, state }
        | IntegrationError::Diverged { t, state }
        | IntegrationError::StepSizeTooSmall { t, state, .. }
        | IntegrationError::SingularIterationMatrix { t, state, .. } => (*t, state),
        IntegrationError::InvalidSpan { .. } => return error.to_string(),
    };
    let reason = match error {
        IntegrationError::NonFiniteState { .. } => "the state became non-finite",
        IntegrationError::Diverged { .. } => "the sideslip exceeded its limit",
        IntegrationError::StepSizeTooSmall { .. } => "the step size collapsed",
        _ => "the iteration matrix became singular",
    };
    let states: Vec<String> = M::STATE_NAMES
        .iter()
        .zip(state.iter())
        .map(|(name, value)| format!("{name}={value:.4}"))
        .collect();
    format!("{reason} at t = {t:.4} s; state: {}", states.join(" "))
}
