//! The FMI 2.0 functions common to Model Exchange and Co-Simulation. Choice parameters
//! are `Enumeration` variables, read and set as integers (their index); every other
//! variable is `Real`. The Boolean and String accessors accept empty requests and
//! refuse others. FMU states are not supported (`canGetAndSetFMUstate="false"`): those
//! functions log and return `fmi2Error`.

use std::ffi::{c_char, CStr, CString};

use super::types::*;
use super::{array, array_mut, call, call_and_log, log, static_text, Component, LOG_CATEGORIES};
use crate::instance::{Instance, Interface, Mode};
use crate::model::{guid, NewModel};

pub fn fmi2GetTypesPlatform() -> *const c_char {
    static_text(c"default")
}

pub fn fmi2GetVersion() -> *const c_char {
    static_text(c"2.0")
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; `categories` null or `n_categories` strings.
pub unsafe fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    if let Some(component) = c.cast::<Component>().as_mut() {
        component.logging_on = logging_on != 0;
    }
    call(c, "fmi2SetDebugLogging", |_| {
        for &category in array(categories, n_categories, "categories")? {
            if category.is_null() {
                return Err("a category is null".to_owned());
            }
            let name = CStr::from_ptr(category).to_string_lossy();
            if !LOG_CATEGORIES.iter().any(|(known, _)| *known == name) {
                return Err(format!(
                    "unknown log category `{name}` (known: logStatusError, logAll)"
                ));
            }
        }
        Ok(())
    })
}

/// Logs a refused instantiation through the importer's logger.
fn refuse(functions: &Fmi2CallbackFunctions, name: &CStr, message: &str) {
    log(
        functions.logger,
        functions.component_environment,
        name,
        Fmi2Status::Error,
        "logStatusError",
        &format!("fmi2Instantiate: {message}"),
    );
}

/// `fmi2Instantiate` of the model `new_model` makes.
///
/// # Safety
/// Strings null or NUL-terminated; `functions` null or a valid callback table.
// the C function's arguments, and the model
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi2Instantiate(
    new_model: NewModel,
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    fmu_guid: Fmi2String,
    _fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let outcome = std::panic::catch_unwind(|| {
        let functions = functions.as_ref()?;
        if instance_name.is_null() {
            return None;
        }
        let name = CStr::from_ptr(instance_name);
        let expected = guid(new_model().as_ref());
        let given = (!fmu_guid.is_null()).then(|| CStr::from_ptr(fmu_guid).to_string_lossy());
        if given.as_deref() != Some(expected.as_str()) {
            refuse(
                functions,
                name,
                &format!("GUID {given:?} is not this FMU's {expected}"),
            );
            return None;
        }
        let interface = match fmu_type {
            0 => Interface::ModelExchange,
            1 => Interface::CoSimulation,
            other => {
                refuse(functions, name, &format!("unknown fmuType {other}"));
                return None;
            }
        };
        Some(Box::into_raw(Box::new(Component {
            name: CString::from(name),
            logging_on: logging_on != 0,
            logger: functions.logger,
            environment: functions.component_environment,
            instance: Instance::new(interface, new_model),
        })))
    });
    match outcome {
        Ok(Some(component)) => component.cast(),
        _ => std::ptr::null_mut(),
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`, not yet freed.
pub unsafe fn fmi2FreeInstance(c: Fmi2Component) {
    if !c.is_null() {
        drop(Box::from_raw(c.cast::<Component>()));
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    _stop_time_defined: Fmi2Boolean,
    _stop_time: Fmi2Real,
) -> Fmi2Status {
    call(c, "fmi2SetupExperiment", |instance| {
        instance.require("fmi2SetupExperiment", &[Mode::Instantiated])?;
        instance.set_time(start_time)
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2EnterInitializationMode", |instance| {
        instance.require("fmi2EnterInitializationMode", &[Mode::Instantiated])?;
        instance.enter(Mode::Initialization);
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    call_and_log(c, "fmi2ExitInitializationMode", |instance| {
        instance.require("fmi2ExitInitializationMode", &[Mode::Initialization])?;
        instance.exit_initialization()
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2Terminate", |instance| {
        instance.require(
            "fmi2Terminate",
            &[Mode::Event, Mode::ContinuousTime, Mode::StepComplete],
        )?;
        instance.enter(Mode::Terminated);
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2Reset", |instance| {
        instance.reset();
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; arrays null or of `nvr` elements.
pub unsafe fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    call(c, "fmi2GetReal", |instance| {
        let references = array(vr, nvr, "vr")?;
        let values = array_mut(value, nvr, "value")?;
        instance.get_real(references, values)
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; arrays null or of `nvr` elements.
pub unsafe fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    call(c, "fmi2SetReal", |instance| {
        let references = array(vr, nvr, "vr")?;
        let values = array(value, nvr, "value")?;
        instance.set_real(references, values)
    })
}

/// Refuses a request for `nvr > 0` variables of a type the model has none of.
fn no_variables_of(type_name: &str, nvr: usize) -> crate::instance::Outcome {
    if nvr == 0 {
        Ok(())
    } else {
        Err(format!("the model has no {type_name} variables"))
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    call(c, "fmi2GetInteger", |instance| {
        let references = array(vr, nvr, "vr")?;
        let values = array_mut(value, nvr, "value")?;
        instance.get_choices(references, values)
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2GetBoolean(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *mut Fmi2Boolean,
) -> Fmi2Status {
    call(c, "fmi2GetBoolean", |_| no_variables_of("Boolean", nvr))
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2GetString(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    call(c, "fmi2GetString", |_| no_variables_of("String", nvr))
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    call(c, "fmi2SetInteger", |instance| {
        let references = array(vr, nvr, "vr")?;
        let values = array(value, nvr, "value")?;
        instance.set_choices(references, values)
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2SetBoolean(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *const Fmi2Boolean,
) -> Fmi2Status {
    call(c, "fmi2SetBoolean", |_| no_variables_of("Boolean", nvr))
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2SetString(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *const Fmi2String,
) -> Fmi2Status {
    call(c, "fmi2SetString", |_| no_variables_of("String", nvr))
}

/// The refusal of every FMU-state function.
fn no_fmu_state(_: &mut Instance) -> crate::instance::Outcome {
    Err("FMU states are not supported (canGetAndSetFMUstate=\"false\")".to_owned())
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2GetFMUstate(c: Fmi2Component, _state: *mut Fmi2FmuState) -> Fmi2Status {
    call(c, "fmi2GetFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2SetFMUstate(c: Fmi2Component, _state: Fmi2FmuState) -> Fmi2Status {
    call(c, "fmi2SetFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2FreeFMUstate(c: Fmi2Component, _state: *mut Fmi2FmuState) -> Fmi2Status {
    call(c, "fmi2FreeFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    _state: Fmi2FmuState,
    _size: *mut usize,
) -> Fmi2Status {
    call(c, "fmi2SerializedFMUstateSize", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    _state: Fmi2FmuState,
    _bytes: *mut Fmi2Byte,
    _size: usize,
) -> Fmi2Status {
    call(c, "fmi2SerializeFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    _bytes: *const Fmi2Byte,
    _size: usize,
    _state: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(c, "fmi2DeSerializeFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; arrays null or of the given lengths.
pub unsafe fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    v_unknown_ref: *const Fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const Fmi2ValueReference,
    n_known: usize,
    dv_known: *const Fmi2Real,
    dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    call(c, "fmi2GetDirectionalDerivative", |instance| {
        let unknowns = array(v_unknown_ref, n_unknown, "vUnknown_ref")?;
        let knowns = array(v_known_ref, n_known, "vKnown_ref")?;
        let seed = array(dv_known, n_known, "dvKnown")?;
        let result = array_mut(dv_unknown, n_unknown, "dvUnknown")?;
        instance.directional_derivative(unknowns, knowns, seed, result)
    })
}
