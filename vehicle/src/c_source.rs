//! The C99 source `model!` prints for a model (`model_dsl::emit_c`): from the same
//! schedules as its Rust functions, returning bitwise the same values with the
//! platform's `<math.h>`. `vehicle::cli`'s `export-c` writes it, `export-fmu-source`
//! wraps it in a source-code FMU.

/// A model's C header and source.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CSource {
    /// The file stem (the model's name in snake case): the files are `<stem>.h` and
    /// `<stem>.c`, every C name starts with `<stem>_`.
    pub stem: &'static str,
    /// `<stem>.h`.
    pub header: &'static str,
    /// `<stem>.c`, which includes `<stem>.h` and `<math.h>` only.
    pub source: &'static str,
}
