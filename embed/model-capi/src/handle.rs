//! The model handle C code holds: creation with the default parameters, release, and
//! reading and setting parameters by their declared names, checked against the model's
//! parameter table.

use std::ffi::{c_char, CStr};

use vehicle::meta::ParamError;
use vehicle::DynModel;

use crate::status::{guarded, output_slice, reference, Status};

/// Makes the exported model with its default parameters (what `export!` passes in).
pub type NewModel = fn() -> Box<dyn DynModel>;

/// A model with its parameters; opaque to C (`<Prefix>Model`).
pub struct Handle {
    pub(crate) model: Box<dyn DynModel>,
}

/// `<prefix>_new`: creates a model with the default parameters and stores it in
/// `*out`.
///
/// # Safety
/// `out` must be null or point to writable storage for a pointer.
pub unsafe fn new(new_model: NewModel, out: *mut *mut Handle) -> Status {
    guarded(|| {
        let slot = output_slice(out, 1, 1)?;
        slot[0] = Box::into_raw(Box::new(Handle { model: new_model() }));
        Ok(())
    })
}

/// `<prefix>_free`: releases a model made by `<prefix>_new`; null is ignored.
///
/// # Safety
/// `model` must be null or a pointer from `<prefix>_new` not yet freed.
pub unsafe fn free(model: *mut Handle) {
    if !model.is_null() {
        drop(Box::from_raw(model));
    }
}

/// The parameter name `name` as UTF-8.
///
/// # Safety
/// A non-null `name` must be a NUL-terminated string.
unsafe fn parameter_name<'a>(name: *const c_char) -> Result<&'a str, Status> {
    if name.is_null() {
        return Err(Status::NullPointer);
    }
    CStr::from_ptr(name)
        .to_str()
        .map_err(|_| Status::UnknownParameter)
}

/// `<prefix>_set_param`: sets parameter `name` to `value` if the model's parameter
/// table allows it.
///
/// # Safety
/// `model` null or from `<prefix>_new`; `name` null or NUL-terminated.
pub unsafe fn set_param(model: *mut Handle, name: *const c_char, value: f64) -> Status {
    guarded(|| {
        let handle = model.as_mut().ok_or(Status::NullPointer)?;
        let name = parameter_name(name)?;
        handle
            .model
            .set_param_value(name, value)
            .map_err(|error| match error {
                ParamError::Unknown => Status::UnknownParameter,
                ParamError::NotFinite { .. } => Status::NotFinite,
                _ => Status::OutOfRange,
            })
    })
}

/// `<prefix>_get_param`: stores the value of parameter `name` in `*value`.
///
/// # Safety
/// `model` null or from `<prefix>_new`; `name` null or NUL-terminated; `value` null or
/// writable.
pub unsafe fn get_param(model: *const Handle, name: *const c_char, value: *mut f64) -> Status {
    guarded(|| {
        let handle = reference(model)?;
        let name = parameter_name(name)?;
        let slot = output_slice(value, 1, 1)?;
        slot[0] = handle
            .model
            .param_value(name)
            .ok_or(Status::UnknownParameter)?;
        Ok(())
    })
}

/// `<prefix>_param_range`: stores the declared range of parameter `name` in `*min` and
/// `*max` (±infinity for a parameter declared without a range).
///
/// # Safety
/// `name` null or NUL-terminated; `min` and `max` null or writable.
pub unsafe fn param_range(
    model: &'static dyn DynModel,
    name: *const c_char,
    min: *mut f64,
    max: *mut f64,
) -> Status {
    guarded(|| {
        let name = parameter_name(name)?;
        let param = model
            .param_table()
            .iter()
            .find(|p| p.name == name)
            .ok_or(Status::UnknownParameter)?;
        let min = output_slice(min, 1, 1)?;
        let max = output_slice(max, 1, 1)?;
        min[0] = param.range.min;
        max[0] = param.range.max;
        Ok(())
    })
}
