//! How a command fails, and the exit code each kind of failure gives.

use std::fmt;
use std::process::ExitCode;

/// A failed command.
#[derive(Debug)]
pub enum Failure {
    /// A bad argument or input file (exit code 2).
    BadInput(String),
    /// A run diverged (exit code 1); what was recorded has been written.
    Diverged(String),
    /// An output could not be written (exit code 1).
    Output(String),
    /// `validate --strict`: a result lies outside its expected band (exit code 1).
    OutOfBand(String),
}

impl Failure {
    /// The process exit code.
    pub fn exit_code(&self) -> ExitCode {
        match self {
            Self::BadInput(_) => ExitCode::from(2),
            Self::Diverged(_) | Self::Output(_) | Self::OutOfBand(_) => ExitCode::from(1),
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadInput(message)
            | Self::Diverged(message)
            | Self::Output(message)
            | Self::OutOfBand(message) => f.write_str(message),
        }
    }
}
