//! What the commands write: lines on standard output ([`outln!`], which ends quietly
//! when the reader has gone), output directories, and a summary of the state when a
//! run stopped early (the runs themselves are written by `recording`).

use std::fmt;
use std::fs;
use std::path::Path;

use vehicle::hmmwv::study::{VehicleModel, NX};
use vehicle::integrate::IntegrationError;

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

/// Writes `text` to standard output ([`vehicle::cli::print`]): a reader that has gone
/// (`| head -1`, a closed pipe) is not an error; the write is dropped, and so is every
/// later one, so the command finishes its files and ends with its own exit code,
/// silently. Any other write error fails the command.
pub fn write_stdout(text: fmt::Arguments<'_>) -> Result<(), Failure> {
    vehicle::cli::print(text)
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
        .map_err(|error| Failure::Io(format!("cannot create `{}`: {error}", dir.display())))
}

/// Why a run stopped, with the time and the named states (for a state that became
/// non-finite, the last finite one and its time).
pub fn stop_summary<M: VehicleModel>(error: &IntegrationError<NX>) -> String {
    let (reason, t, state) = match error {
        IntegrationError::NonFiniteState {
            t,
            last_t,
            last_state,
            ..
        } => (
            format!("the state became non-finite at t = {t:.4} s; the last finite state was"),
            *last_t,
            last_state,
        ),
        IntegrationError::Diverged { t, state } => {
            ("the sideslip exceeded its limit".to_owned(), *t, state)
        }
        IntegrationError::StepSizeTooSmall { t, state, .. } => {
            ("the step size collapsed".to_owned(), *t, state)
        }
        IntegrationError::SingularIterationMatrix { t, state, .. } => {
            ("the iteration matrix became singular".to_owned(), *t, state)
        }
        IntegrationError::InvalidSpan { .. } => return error.to_string(),
    };
    let states: Vec<String> = M::STATE_NAMES
        .iter()
        .zip(state.iter())
        .map(|(name, value)| format!("{name}={value:.4}"))
        .collect();
    format!("{reason} at t = {t:.4} s; state: {}", states.join(" "))
}
