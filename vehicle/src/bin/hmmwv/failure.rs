//! How a command fails: the generic command line's [`Failure`] and its exit codes
//! (2 bad input, 1 diverged or an unmet `--strict`, 3 I/O, 130 Ctrl-C).

pub use vehicle::cli::Failure;
