//! How a command fails, and the exit code each kind of failure gives: 2 for bad input
//! (an argument or input file; the message names the field and what is allowed), 1 for
//! a run that diverged (what was recorded is kept) or a check the user asked for that
//! failed, 3 for an I/O failure, 130 for a run stopped by Ctrl-C, and 0 without a
//! message when standard output was closed by its reader (`| head`).

use std::fmt;
use std::io;
use std::process::ExitCode;

/// A failed command.
#[derive(Debug)]
pub enum Failure {
    /// A bad argument or input file (exit code 2).
    BadInput(String),
    /// A run diverged (exit code 1); what was recorded has been written.
    Diverged(String),
    /// A check the user asked for failed, e.g. `--strict` bands (exit code 1).
    Unmet(String),
    /// An output could not be written, or an input file not read (exit code 3).
    Io(String),
    /// Ctrl-C stopped the run; what was recorded has been written (exit code 130).
    Interrupted(String),
    /// Standard output was closed by its reader: stop quietly (exit code 0).
    StdoutClosed,
}

impl Failure {
    /// The process exit code.
    pub fn exit_code(&self) -> ExitCode {
        ExitCode::from(match self {
            Self::StdoutClosed => 0,
            Self::Diverged(_) | Self::Unmet(_) => 1,
            Self::BadInput(_) => 2,
            Self::Io(_) => 3,
            Self::Interrupted(_) => 130,
        })
    }

    /// The failure of writing to standard output: quiet if the reader went away.
    pub fn stdout(error: io::Error) -> Self {
        if error.kind() == io::ErrorKind::BrokenPipe {
            Self::StdoutClosed
        } else {
            Self::Io(format!("cannot write to standard output: {error}"))
        }
    }

    /// Reports the failure on standard error (nothing for a closed standard output)
    /// and gives the exit code.
    pub fn report(&self) -> ExitCode {
        if !matches!(self, Self::StdoutClosed) {
            eprintln!("error: {self}");
        }
        self.exit_code()
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadInput(message)
            | Self::Diverged(message)
            | Self::Unmet(message)
            | Self::Io(message)
            | Self::Interrupted(message) => f.write_str(message),
            Self::StdoutClosed => f.write_str("standard output was closed"),
        }
    }
}

impl std::error::Error for Failure {}

/// Writes to standard output; a closed one becomes [`Failure::StdoutClosed`].
pub fn print(text: impl fmt::Display) -> Result<(), Failure> {
    use io::Write as _;
    let mut stdout = io::stdout().lock();
    write!(stdout, "{text}").map_err(Failure::stdout)?;
    stdout.flush().map_err(Failure::stdout)
}

/// [`print`] with a newline.
pub fn println(text: impl fmt::Display) -> Result<(), Failure> {
    print(format_args!("{text}\n"))
}
