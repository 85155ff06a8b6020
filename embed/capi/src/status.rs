//! Return codes of the C functions and the checks that produce them: null pointers,
//! array lengths, and the guard that turns a panic into a code instead of unwinding
//! across the C boundary.

use std::panic::{catch_unwind, AssertUnwindSafe};

/// The result of every C function.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HmmwvStatus {
    /// Success.
    Ok = 0,
    /// A required pointer argument was null.
    NullPointer = 1,
    /// An array length differs from what the model needs (`HMMWV_NX`, ...).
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

/// Runs `body` and returns its status; a panic inside becomes [`HmmwvStatus::Panic`].
pub fn guarded(body: impl FnOnce() -> Result<(), HmmwvStatus>) -> HmmwvStatus {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => HmmwvStatus::Ok,
        Ok(Err(status)) => status,
        Err(_) => HmmwvStatus::Panic,
    }
}

/// `ptr` as a reference, or [`HmmwvStatus::NullPointer`].
///
/// # Safety
/// A non-null `ptr` must point to a valid `T` for the returned lifetime.
pub unsafe fn reference<'a, T>(ptr: *const T) -> Result<&'a T, HmmwvStatus> {
    ptr.as_ref().ok_or(HmmwvStatus::NullPointer)
}

/// The `N` values at `ptr` (declared by the caller to hold `len`), or an error when `ptr`
/// is null or `len != N`.
///
/// # Safety
/// A non-null `ptr` must point to `len` readable `f64`s.
pub unsafe fn input_array<const N: usize>(
    ptr: *const f64,
    len: usize,
) -> Result<[f64; N], HmmwvStatus> {
    if ptr.is_null() {
        return Err(HmmwvStatus::NullPointer);
    }
    if len != N {
        return Err(HmmwvStatus::WrongLength);
    }
    let mut values = [0.0; N];
    values.copy_from_slice(std::slice::from_raw_parts(ptr, N));
    Ok(values)
}

/// `Ok` if every one of `values` is finite, else [`HmmwvStatus::NotFinite`].
pub fn finite(values: &[f64]) -> Result<(), HmmwvStatus> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(HmmwvStatus::NotFinite)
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
) -> Result<&'a mut [T], HmmwvStatus> {
    if ptr.is_null() {
        return Err(HmmwvStatus::NullPointer);
    }
    if len != needed {
        return Err(HmmwvStatus::WrongLength);
    }
    Ok(std::slice::from_raw_parts_mut(ptr, needed))
}
