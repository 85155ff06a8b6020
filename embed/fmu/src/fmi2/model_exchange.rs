//! The FMI 2.0 Model Exchange functions. The model has no events: event mode only
//! passes through, `fmi2NewDiscreteStates` reports nothing new, and there are no event
//! indicators.

use super::types::*;
use super::{array, array_mut, call, require_count};
use crate::instance::{Instance, Interface, Mode, Outcome};

/// Refuses `function` unless the instance is Model Exchange and in one of `allowed`.
fn require(instance: &Instance, function: &str, allowed: &[Mode]) -> Outcome {
    instance.require_interface(function, Interface::ModelExchange)?;
    instance.require(function, allowed)
}

/// Modes in which the model can be evaluated.
const EVALUATING: &[Mode] = &[
    Mode::Initialization,
    Mode::Event,
    Mode::ContinuousTime,
    Mode::Terminated,
];

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2EnterEventMode", |instance| {
        require(
            instance,
            "fmi2EnterEventMode",
            &[Mode::Event, Mode::ContinuousTime],
        )?;
        instance.enter(Mode::Event);
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; `event_info` null or writable.
pub unsafe fn fmi2NewDiscreteStates(
    c: Fmi2Component,
    event_info: *mut Fmi2EventInfo,
) -> Fmi2Status {
    call(c, "fmi2NewDiscreteStates", |instance| {
        require(instance, "fmi2NewDiscreteStates", &[Mode::Event])?;
        let info = array_mut(event_info, 1, "fmi2eventInfo")?;
        info[0] = Fmi2EventInfo {
            new_discrete_states_needed: 0,
            terminate_simulation: 0,
            nominals_of_continuous_states_changed: 0,
            values_of_continuous_states_changed: 0,
            next_event_time_defined: 0,
            next_event_time: 0.0,
        };
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2EnterContinuousTimeMode", |instance| {
        require(instance, "fmi2EnterContinuousTimeMode", &[Mode::Event])?;
        instance.enter(Mode::ContinuousTime);
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; the flags null or writable.
pub unsafe fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    call(c, "fmi2CompletedIntegratorStep", |instance| {
        require(
            instance,
            "fmi2CompletedIntegratorStep",
            &[Mode::ContinuousTime],
        )?;
        array_mut(enter_event_mode, 1, "enterEventMode")?[0] = 0;
        array_mut(terminate_simulation, 1, "terminateSimulation")?[0] = 0;
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
    call(c, "fmi2SetTime", |instance| {
        require(
            instance,
            "fmi2SetTime",
            &[Mode::Event, Mode::ContinuousTime],
        )?;
        instance.set_time(time)
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; `x` null or `nx` values.
pub unsafe fn fmi2SetContinuousStates(
    c: Fmi2Component,
    x: *const Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    call(c, "fmi2SetContinuousStates", |instance| {
        require(instance, "fmi2SetContinuousStates", &[Mode::ContinuousTime])?;
        require_count("fmi2SetContinuousStates", nx, instance.layout().nx)?;
        instance.set_states(array(x, nx, "x")?)
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; `derivatives` null or `nx` writable values.
pub unsafe fn fmi2GetDerivatives(
    c: Fmi2Component,
    derivatives: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    call(c, "fmi2GetDerivatives", |instance| {
        require(instance, "fmi2GetDerivatives", EVALUATING)?;
        require_count("fmi2GetDerivatives", nx, instance.layout().nx)?;
        let out = array_mut(derivatives, nx, "derivatives")?;
        out.copy_from_slice(&instance.derivatives()?);
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2GetEventIndicators(
    c: Fmi2Component,
    _event_indicators: *mut Fmi2Real,
    ni: usize,
) -> Fmi2Status {
    call(c, "fmi2GetEventIndicators", |instance| {
        require(instance, "fmi2GetEventIndicators", EVALUATING)?;
        require_count("fmi2GetEventIndicators", ni, 0)
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; `x` null or `nx` writable values.
pub unsafe fn fmi2GetContinuousStates(c: Fmi2Component, x: *mut Fmi2Real, nx: usize) -> Fmi2Status {
    call(c, "fmi2GetContinuousStates", |instance| {
        require(instance, "fmi2GetContinuousStates", EVALUATING)?;
        require_count("fmi2GetContinuousStates", nx, instance.layout().nx)?;
        array_mut(x, nx, "x")?.copy_from_slice(instance.states());
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; `x_nominal` null or `nx` writable values.
pub unsafe fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x_nominal: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    call(c, "fmi2GetNominalsOfContinuousStates", |instance| {
        instance.require_interface(
            "fmi2GetNominalsOfContinuousStates",
            Interface::ModelExchange,
        )?;
        require_count(
            "fmi2GetNominalsOfContinuousStates",
            nx,
            instance.layout().nx,
        )?;
        array_mut(x_nominal, nx, "x_nominal")?.fill(1.0);
        Ok(())
    })
}
