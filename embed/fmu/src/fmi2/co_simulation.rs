//! The FMI 2.0 Co-Simulation functions: `fmi2DoStep` integrates with fixed-step RK4
//! ([`Instance::do_step`](crate::instance::Instance::do_step)) and returns when done, so
//! there is nothing to cancel and no pending status; input and output derivatives are
//! not supported (`canInterpolateInputs` and `maxOutputDerivativeOrder` are absent).

use super::types::*;
use super::{array_mut, call};
use crate::instance::{Instance, Interface, Mode, Outcome};

/// Refuses a status query outside Co-Simulation or before initialisation.
fn require_status(instance: &Instance, function: &str) -> Outcome {
    instance.require_interface(function, Interface::CoSimulation)?;
    instance.require(function, &[Mode::StepComplete, Mode::Terminated])
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    call(c, "fmi2SetRealInputDerivatives", |_| {
        Err("input derivatives are not supported (canInterpolateInputs is false)".to_owned())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    call(c, "fmi2GetRealOutputDerivatives", |_| {
        Err("output derivatives are not supported (maxOutputDerivativeOrder is 0)".to_owned())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    call(c, "fmi2DoStep", |instance| {
        instance.do_step(current_communication_point, communication_step_size)
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2CancelStep", |_| {
        Err("fmi2DoStep never returns fmi2Pending, so there is no step to cancel".to_owned())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; `value` null or writable.
pub unsafe fn fmi2GetStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2Status,
) -> Fmi2Status {
    call(c, "fmi2GetStatus", |instance| {
        require_status(instance, "fmi2GetStatus")?;
        Err(format!(
            "status kind {kind} has no fmi2Status value: steps never pend"
        ))
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; `value` null or writable.
pub unsafe fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    call(c, "fmi2GetRealStatus", |instance| {
        require_status(instance, "fmi2GetRealStatus")?;
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return Err(format!("status kind {kind} has no Real value"));
        }
        array_mut(value, 1, "value")?[0] = instance.time();
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    call(c, "fmi2GetIntegerStatus", |_| {
        Err(format!("status kind {kind} has no Integer value"))
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; `value` null or writable.
pub unsafe fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    call(c, "fmi2GetBooleanStatus", |instance| {
        require_status(instance, "fmi2GetBooleanStatus")?;
        if kind != FMI2_TERMINATED {
            return Err(format!("status kind {kind} has no Boolean value"));
        }
        // the FMU never asks to end the simulation
        array_mut(value, 1, "value")?[0] = 0;
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    call(c, "fmi2GetStringStatus", |_| {
        Err(format!("status kind {kind} has no String value"))
    })
}
