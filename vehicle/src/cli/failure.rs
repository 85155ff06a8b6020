//! How a command fails, and the exit code each kind of failure gives: 2 for bad input
//! (an argument or input file; the message names the field and what is allowed), 1 for
//! a run that diverged (what was recorded is kept) or a check the user asked for that
//! failed, 3 for an I/O failure, 130 for a run stopped by Ctrl-C. Standard output
//! closed by its reader (`| head`) is not a failure: [`print`] drops the text, the
//! command finishes its files and ends with its own code. Messages on standard error
//! ([`eprint_line`]) are dropped the same way when standard error cannot be written:
//! the exit code still says what happened.

use std::fmt;
use std::io;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};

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
}

impl Failure {
    /// The process exit code.
    pub fn exit_code(&self) -> ExitCode {
        ExitCode::from(match self {
            Self::Diverged(_) | Self::Unmet(_) => 1,
            Self::BadInput(_) => 2,
            Self::Io(_) => 3,
            Self::Interrupted(_) => 130,
        })
    }

    /// Reports the failure on standard error and gives the exit code.
    pub fn report(&self) -> ExitCode {
        eprint_line(format_args!("error: {self}"));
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
        }
    }
}

impl std::error::Error for Failure {}

/// Writes `message` and a newline to standard error; a closed or full standard error
/// drops it instead of panicking as `eprintln!` would.
pub fn eprint_line(message: impl fmt::Display) {
    use io::Write as _;
    let _ = writeln!(io::stderr().lock(), "{message}");
}

/// Set once standard output's reader has gone.
static STDOUT_CLOSED: AtomicBool = AtomicBool::new(false);

/// Writes to standard output. A reader that has gone (`| head -1`) is not an error:
/// the text is dropped, and so is every later text, so the command finishes its
/// files and ends with its own exit code, silently. Any other write error is an I/O
/// failure.
pub fn print(text: impl fmt::Display) -> Result<(), Failure> {
    use io::Write as _;
    if STDOUT_CLOSED.load(Ordering::Relaxed) {
        return Ok(());
    }
    let mut stdout = io::stdout().lock();
    match write!(stdout, "{text}").and_then(|()| stdout.flush()) {
        Err(error) if error.kind() == io::ErrorKind::BrokenPipe => {
            STDOUT_CLOSED.store(true, Ordering::Relaxed);
            Ok(())
        }
        Err(error) => Err(Failure::Io(format!(
            "cannot write to standard output: {error}"
        ))),
        Ok(()) => Ok(()),
    }
}

/// [`print`] with a newline.
pub fn println(text: impl fmt::Display) -> Result<(), Failure> {
    print(format_args!("{text}\n"))
}
