//! The FMI 2.0 functions common to Model Exchange and Co-Simulation. Only `Real`
//! variables exist; the Integer, Boolean and String accessors accept empty requests and
//! refuse others. FMU states are not supported (`canGetAndSetFMUstate="false"`): those
//! functions log and return `fmi2Error`.

use std::ffi::{c_char, CStr, CString};

use super::types::*;
use super::{array, array_mut, call, log, static_text, Component};
use crate::exported::guid;
use crate::instance::{Instance, Interface, Mode};

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    static_text(c"default")
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    static_text(c"2.0")
}

/// The log categories of the description.
const CATEGORIES: [&str; 2] = ["logStatusError", "logAll"];

/// # Safety
/// `c` null or from `fmi2Instantiate`; `categories` null or `n_categories` strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    _logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    call(c, "fmi2SetDebugLogging", |_| {
        for &category in array(categories, n_categories, "categories")? {
            if category.is_null() {
                return Err("a category is null".to_owned());
            }
            let name = CStr::from_ptr(category).to_string_lossy();
            if !CATEGORIES.contains(&name.as_ref()) {
                return Err(format!(
                    "unknown log category `{name}` (known: {CATEGORIES:?})"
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

/// # Safety
/// Strings null or NUL-terminated; `functions` null or a valid callback table.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    fmu_guid: Fmi2String,
    _fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    _logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let outcome = std::panic::catch_unwind(|| {
        let functions = functions.as_ref()?;
        if instance_name.is_null() {
            return None;
        }
        let name = CStr::from_ptr(instance_name);
        let expected = guid();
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
            logger: functions.logger,
            environment: functions.component_environment,
            instance: Instance::new(interface),
        })))
    });
    match outcome {
        Ok(Some(component)) => component.cast(),
        _ => std::ptr::null_mut(),
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`, not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if !c.is_null() {
        drop(Box::from_raw(c.cast::<Component>()));
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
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
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2EnterInitializationMode", |instance| {
        instance.require("fmi2EnterInitializationMode", &[Mode::Instantiated])?;
        instance.enter(Mode::Initialization);
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2ExitInitializationMode", |instance| {
        instance.require("fmi2ExitInitializationMode", &[Mode::Initialization])?;
        instance.enter(match instance.interface {
            Interface::ModelExchange => Mode::Event,
            Interface::CoSimulation => Mode::StepComplete,
        });
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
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
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2Reset", |instance| {
        instance.reset();
        Ok(())
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; arrays null or of `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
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
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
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
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    call(c, "fmi2GetInteger", |_| no_variables_of("Integer", nvr))
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *mut Fmi2Boolean,
) -> Fmi2Status {
    call(c, "fmi2GetBoolean", |_| no_variables_of("Boolean", nvr))
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    call(c, "fmi2GetString", |_| no_variables_of("String", nvr))
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *const Fmi2Integer,
) -> Fmi2Status {
    call(c, "fmi2SetInteger", |_| no_variables_of("Integer", nvr))
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *const Fmi2Boolean,
) -> Fmi2Status {
    call(c, "fmi2SetBoolean", |_| no_variables_of("Boolean", nvr))
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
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
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: Fmi2Component,
    _state: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(c, "fmi2GetFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, _state: Fmi2FmuState) -> Fmi2Status {
    call(c, "fmi2SetFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    _state: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(c, "fmi2FreeFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    _state: Fmi2FmuState,
    _size: *mut usize,
) -> Fmi2Status {
    call(c, "fmi2SerializedFMUstateSize", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    _state: Fmi2FmuState,
    _bytes: *mut Fmi2Byte,
    _size: usize,
) -> Fmi2Status {
    call(c, "fmi2SerializeFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    _bytes: *const Fmi2Byte,
    _size: usize,
    _state: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(c, "fmi2DeSerializeFMUstate", no_fmu_state)
}

/// # Safety
/// `c` null or from `fmi2Instantiate`; arrays null or of the given lengths.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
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
