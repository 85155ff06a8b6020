//! Return codes of the C functions and the checks that produce them: null pointers,
//! array lengths, and the guard that turns a panic into a code instead of unwinding
//! across the C boundary. The header names the codes `<PREFIX>_STATUS_<NAME>` in the
//! enum `<Prefix>Status` ([`Status::ALL`]).

use std::panic::{catch_unwind, AssertUnwindSafe};

/// The result of every C function.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Success.
    Ok = 0,
    /// A required pointer argument was null.
    NullPointer = 1,
    /// An array length differs from what the model needs (`<PREFIX>_NX`, ...).
    WrongLength = 2,
    /// No parameter has that name (or the name is not UTF-8).
    UnknownParameter = 3,
    /// A value that must be finite was not (a parameter value, a time, a time step, a
    /// state or an input).
    NotFinite = 4,
    /// An internal error; no output was written. Never expected.
    Panic = 5,
    /// A finite value outside what is allowed: a parameter outside the range the model
    /// declares (or not one of a choice parameter's indices; the parameter is unchanged),
    /// a time step that is not positive.
    OutOfRange = 6,
    /// The computation gave a non-finite result (e.g. a time step far too large for the
    /// model); no output was written.
    NonFiniteResult = 7,
}

impl Status {
    /// Every code with its name in the header (after `<PREFIX>_STATUS_`) and what it
    /// means, in value order.
    pub const ALL: [(Self, &'static str, &'static str); 8] = [
        (Self::Ok, "OK", "Success."),
        (Self::NullPointer, "NULL_POINTER", "A required pointer argument was null."),
        (
            Self::WrongLength,
            "WRONG_LENGTH",
            "An array length differs from what the model needs (`<PREFIX>_NX`, ...).",
        ),
        (
            Self::UnknownParameter,
            "UNKNOWN_PARAMETER",
            "No parameter has that name (or the name is not UTF-8).",
        ),
        (
            Self::NotFinite,
            "NOT_FINITE",
            "A value that must be finite was not (a parameter value, a time, a time step, a state or an input).",
        ),
        (
            Self::Panic,
            "PANIC",
            "An internal error; no output was written. Never expected.",
        ),
        (
            Self::OutOfRange,
            "OUT_OF_RANGE",
            "A finite value outside what is allowed: a parameter outside the range the model declares (or not one of a choice parameter's indices; the parameter is unchanged), a time step that is not positive.",
        ),
        (
            Self::NonFiniteResult,
            "NON_FINITE_RESULT",
            "The computation gave a non-finite result (e.g. a time step far too large for the model); no output was written.",
        ),
    ];
}

/// Runs `body` and returns its status; a panic inside becomes [`Status::Panic`].
pub fn guarded(body: impl FnOnce() -> Result<(), Status>) -> Status {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => Status::Ok,
        Ok(Err(status)) => status,
        Err(_) => Status::Panic,
    }
}

/// `ptr` as a reference, or [`Status::NullPointer`].
///
/// # Safety
/// A non-null `ptr` must point to a valid `T` for the returned lifetime.
pub unsafe fn reference<'a, T>(ptr: *const T) -> Result<&'a T, Status> {
    ptr.as_ref().ok_or(Status::NullPointer)
}

/// The `N` values at `ptr` (declared by the caller to hold `len`), or an error when `ptr`
/// is null or `len != N`.
///
/// # Safety
/// A non-null `ptr` must point to `len` readable `f64`s.
pub unsafe fn input_array<const N: usize>(ptr: *const f64, len: usize) -> Result<[f64; N], Status> {
    if ptr.is_null() {
        return Err(Status::NullPointer);
    }
    if len != N {
        return Err(Status::WrongLength);
    }
    let mut values = [0.0; N];
    values.copy_from_slice(std::slice::from_raw_parts(ptr, N));
    Ok(values)
}

/// `Ok` if every one of `values` is finite, else [`Status::NotFinite`].
pub fn finite(values: &[f64]) -> Result<(), Status> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Status::NotFinite)
    }
}

/// The `N` writable values at `ptr` (declared by the caller to hold `len`), or an error
/// when `ptr` is null or `len != N`.
///
/// # Safety
/// A non-null `ptr` must point to `len` writable `T`s not aliased for the lifetime.
pub unsafe fn output_slice<'a, T>(
    ptr: *mut T,
    len: usize,
    needed: usize,
) -> Result<&'a mut [T], Status> {
    if ptr.is_null() {
        return Err(Status::NullPointer);
    }
    if len != needed {
        return Err(Status::WrongLength);
    }
    Ok(std::slice::from_raw_parts_mut(ptr, needed))
}
