//! The bodies of the FMI 2.0 C functions (`fmi2Functions.h`), for any model, one file
//! per group: [`common`] (version, instantiation, initialisation, values, directional
//! derivatives, FMU state), [`model_exchange`] and [`co_simulation`]. Each has the C
//! function's name and signature; [`export!`](crate::export) defines the `#[no_mangle]`
//! C functions of a model's library as calls of these (`fmi2Instantiate` also passes how
//! to make the model).
//!
//! Every function that takes an `fmi2Component` goes through [`call`]: a null component
//! is `fmi2Error`; the body runs under `catch_unwind`, so nothing unwinds into the
//! importer; a refused call is logged through the importer's logger with the reason
//! and returns `fmi2Error`, leaving the instance as it was.

#[allow(non_snake_case)] // the C functions' names
pub mod co_simulation;
#[allow(non_snake_case)] // the C functions' names
pub mod common;
#[allow(non_snake_case)] // the C functions' names
pub mod model_exchange;
pub mod types;

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::instance::{Instance, Outcome};
use types::{Fmi2CallbackLogger, Fmi2Component, Fmi2ComponentEnvironment, Fmi2Status};

/// What `fmi2Component` points to: the instance and how to reach the importer's logger.
pub struct Component {
    name: CString,
    /// Whether the importer asked for the `logAll` messages (`loggingOn`).
    logging_on: bool,
    logger: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    instance: Instance,
}

impl Component {
    /// Logs `message` with `status` through the importer's logger, if it gave one.
    fn log(&self, status: Fmi2Status, category: &str, message: &str) {
        log(
            self.logger,
            self.environment,
            &self.name,
            status,
            category,
            message,
        );
    }
}

/// Calls the importer's `logger` (if any) for instance `name`.
fn log(
    logger: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    name: &CStr,
    status: Fmi2Status,
    category: &str,
    message: &str,
) {
    let Some(logger) = logger else { return };
    // the message is a printf format for the importer: escape `%`
    let text = CString::new(message.replace('%', "%%").replace('\0', " ")).unwrap_or_default();
    let category = CString::new(category).unwrap_or_default();
    // SAFETY: the logger is the importer's, called with NUL-terminated strings that
    // outlive the call and a format without conversions
    unsafe {
        logger(
            environment,
            name.as_ptr(),
            status,
            category.as_ptr(),
            text.as_ptr(),
        );
    }
}

/// The log categories of the description, with what each logs.
pub const LOG_CATEGORIES: [(&str, &str); 2] = [
    (
        "logStatusError",
        "Calls that return fmi2Error, with the reason",
    ),
    (
        "logAll",
        "Everything the FMU logs, such as the internal step Co-Simulation chooses",
    ),
];

/// Runs `body` on the instance behind `c`, as [`call`], and logs the message it
/// returns under `logAll` when the importer turned logging on.
///
/// # Safety
/// `c` must be null or a component from `fmi2Instantiate` not yet freed.
unsafe fn call_and_log(
    c: Fmi2Component,
    function: &str,
    body: impl FnOnce(&mut Instance) -> Outcome<String>,
) -> Fmi2Status {
    let mut message = None;
    let status = call(c, function, |instance| {
        message = Some(body(instance)?);
        Ok(())
    });
    if let (Some(component), Some(message)) = (c.cast::<Component>().as_ref(), message) {
        if component.logging_on {
            component.log(Fmi2Status::Ok, "logAll", &format!("{function}: {message}"));
        }
    }
    status
}

/// Runs `body` on the instance behind `c`; see the module documentation.
///
/// # Safety
/// `c` must be null or a component from `fmi2Instantiate` not yet freed.
unsafe fn call(
    c: Fmi2Component,
    function: &str,
    body: impl FnOnce(&mut Instance) -> Outcome,
) -> Fmi2Status {
    let Some(component) = c.cast::<Component>().as_mut() else {
        return Fmi2Status::Error;
    };
    match catch_unwind(AssertUnwindSafe(|| body(&mut component.instance))) {
        Ok(Ok(())) => Fmi2Status::Ok,
        Ok(Err(reason)) => {
            component.log(
                Fmi2Status::Error,
                "logStatusError",
                &format!("{function}: {reason}"),
            );
            Fmi2Status::Error
        }
        Err(_) => {
            component.log(
                Fmi2Status::Fatal,
                "logStatusError",
                &format!("{function}: internal error"),
            );
            Fmi2Status::Fatal
        }
    }
}

/// The `n` values at `ptr` (none when `n == 0`, whatever `ptr` is).
///
/// # Safety
/// A non-null `ptr` must point to `n` readable values that outlive the use.
unsafe fn array<'a, T>(ptr: *const T, n: usize, what: &str) -> Outcome<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(format!("`{what}` is null with {n} elements"))
    } else {
        Ok(std::slice::from_raw_parts(ptr, n))
    }
}

/// The `n` writable values at `ptr` (none when `n == 0`).
///
/// # Safety
/// A non-null `ptr` must point to `n` writable values that outlive the use.
unsafe fn array_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Outcome<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(format!("`{what}` is null with {n} elements"))
    } else {
        Ok(std::slice::from_raw_parts_mut(ptr, n))
    }
}

/// Refuses a call whose count differs from the model's number of states.
fn require_count(function: &str, n: usize, expected: usize) -> Outcome {
    if n == expected {
        Ok(())
    } else {
        Err(format!(
            "{function} got {n} values, the model has {expected}"
        ))
    }
}

/// A string for the importer that lives as long as the library.
fn static_text(text: &'static std::ffi::CStr) -> *const c_char {
    text.as_ptr()
}
