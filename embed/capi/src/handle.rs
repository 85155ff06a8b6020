//! The model handle C code holds: creation with the default parameters, release,
//! reading and setting parameters by their declared names, and each parameter's allowed
//! range (the model's generated parameter table, which `hmmwv_set_param` enforces).

use std::ffi::{c_char, CStr};

use vehicle::hmmwv::Hmmwv14Published;
use vehicle::meta::ParamError;
use vehicle::Model;

use crate::status::{guarded, output_slice, reference, HmmwvStatus};
use crate::{HMMWV_NU, HMMWV_NX, HMMWV_NY};

/// An HMMWV model (published form) with its parameters; opaque to C.
pub struct HmmwvModel {
    pub(crate) model: Hmmwv14Published,
}

/// Creates a model with the default parameters and stores it in `*out`; free it with
/// `hmmwv_free`.
///
/// # Safety
/// `out` must be null or point to writable storage for a pointer.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_new(out: *mut *mut HmmwvModel) -> HmmwvStatus {
    guarded(|| {
        let slot = output_slice(out, 1, 1)?;
        slot[0] = Box::into_raw(Box::new(HmmwvModel {
            model: Hmmwv14Published::default(),
        }));
        Ok(())
    })
}

/// Releases a model made by `hmmwv_new`; null is ignored.
///
/// # Safety
/// `model` must be null or a pointer from `hmmwv_new` not yet freed.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_free(model: *mut HmmwvModel) {
    if !model.is_null() {
        drop(Box::from_raw(model));
    }
}

/// The parameter name `name` as UTF-8.
///
/// # Safety
/// A non-null `name` must be a NUL-terminated string.
unsafe fn parameter_name<'a>(name: *const c_char) -> Result<&'a str, HmmwvStatus> {
    if name.is_null() {
        return Err(HmmwvStatus::NullPointer);
    }
    CStr::from_ptr(name)
        .to_str()
        .map_err(|_| HmmwvStatus::UnknownParameter)
}

/// Sets parameter `name` (as declared, e.g. `"ms"`) to `value` if the model's parameter
/// table allows it: `HMMWV_STATUS_NOT_FINITE` for NaN or infinity,
/// `HMMWV_STATUS_OUT_OF_RANGE` outside the declared range.
///
/// # Safety
/// `model` must be null or from `hmmwv_new`; `name` null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_set_param(
    model: *mut HmmwvModel,
    name: *const c_char,
    value: f64,
) -> HmmwvStatus {
    guarded(|| {
        let handle = model.as_mut().ok_or(HmmwvStatus::NullPointer)?;
        let name = parameter_name(name)?;
        handle
            .model
            .set_param(name, value)
            .map_err(|error| match error {
                ParamError::Unknown => HmmwvStatus::UnknownParameter,
                ParamError::NotFinite { .. } => HmmwvStatus::NotFinite,
                _ => HmmwvStatus::OutOfRange,
            })
    })
}

/// Stores the value of parameter `name` in `*value`.
///
/// # Safety
/// `model` must be null or from `hmmwv_new`; `name` null or NUL-terminated; `value`
/// null or writable.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_get_param(
    model: *const HmmwvModel,
    name: *const c_char,
    value: *mut f64,
) -> HmmwvStatus {
    guarded(|| {
        let handle = reference(model)?;
        let name = parameter_name(name)?;
        let slot = output_slice(value, 1, 1)?;
        slot[0] = handle
            .model
            .params()
            .get(name)
            .ok_or(HmmwvStatus::UnknownParameter)?;
        Ok(())
    })
}

/// Stores the smallest and largest value parameter `name` allows in `*min` and `*max`
/// (both included; `-INFINITY`/`INFINITY` for an open end), as `hmmwv_set_param`
/// checks them. A choice parameter's range spans its indices `0, 1, ...`.
///
/// # Safety
/// `name` null or NUL-terminated; `min` and `max` null or writable.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_param_range(
    name: *const c_char,
    min: *mut f64,
    max: *mut f64,
) -> HmmwvStatus {
    guarded(|| {
        let name = parameter_name(name)?;
        let min = output_slice(min, 1, 1)?;
        let max = output_slice(max, 1, 1)?;
        let info = <Hmmwv14Published as Model<HMMWV_NX, HMMWV_NU, HMMWV_NY>>::PARAMS
            .iter()
            .find(|info| info.name == name)
            .ok_or(HmmwvStatus::UnknownParameter)?;
        min[0] = info.range.min;
        max[0] = info.range.max;
        Ok(())
    })
}
