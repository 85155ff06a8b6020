//! `model-fmu`: any model declared with `vehicle::model!` as an FMI 2.0 FMU for Model
//! Exchange and Co-Simulation, and the packager that zips a built library into a `.fmu`.
//!
//! A `cdylib` crate exports its model with one line, `model_fmu::export!(MyModel);`,
//! which defines the 44 `fmi2*` C functions as calls of the generic bodies in [`fmi2`]
//! (over [`DynModel`](vehicle::DynModel)), and `model_fmu_description`, which returns
//! the library's own `modelDescription.xml` ([`description`]). The packager
//! (`fmu-package`, [`package`]) loads the library, asks it for its description and zips
//! both, so a library and its description cannot disagree; it refuses a file that is
//! not a shared library exporting those functions ([`library`]).
//!
//! The same library also returns the files of the model's source-code FMU ([`source`]:
//! the C source `model!` printed for the model and the FMI functions in C), which
//! `fmu-package --source` zips.
//!
//! Modules: [`model`] (how an instance makes its model, the GUID, Co-Simulation's
//! internal step), [`layout`] (value references of parameters, states, derivatives,
//! inputs, outputs), [`description`], [`library`], [`package`], [`instance`] (one FMU
//! instance: FMI state machine, values, evaluation), [`fmi2`] (the bodies of the C
//! functions, logging), [`source`] (the source-code FMU's files).

pub mod description;
pub mod fmi2;
pub mod instance;
pub mod layout;
pub mod library;
pub mod model;
pub mod package;
pub mod source;

use std::ffi::{c_char, CString};
use std::sync::OnceLock;

/// The name of the function [`export!`] adds to the FMI functions: it returns the
/// library's `modelDescription.xml` as a NUL-terminated UTF-8 string owned by the
/// library (null if it cannot be written).
pub const DESCRIPTION_FUNCTION: &str = "model_fmu_description";

/// The body of [`DESCRIPTION_FUNCTION`]: the description of the model `new_model`
/// makes, written once.
pub fn description_text(new_model: model::NewModel) -> *const c_char {
    static TEXT: OnceLock<Option<CString>> = OnceLock::new();
    std::panic::catch_unwind(|| {
        TEXT.get_or_init(|| {
            description::model_description(new_model().as_ref())
                .ok()
                .and_then(|xml| CString::new(xml).ok())
        })
        .as_ref()
        .map_or(std::ptr::null(), |text| text.as_ptr())
    })
    .unwrap_or(std::ptr::null())
}

/// Makes the crate it is invoked in (a `cdylib`) the FMU library of `$model`, a model
/// declared with `vehicle::model!`: defines the 44 FMI 2.0 functions and
/// [`DESCRIPTION_FUNCTION`]. One model per library, as FMI 2.0 has one set of function
/// names.
///
/// ```ignore
/// model_fmu::export!(my_vehicle::QuarterCar);
/// ```
#[macro_export]
macro_rules! export {
    ($model:ty) => {
        const _: () = {
            use $crate::fmi2::types::*;

            fn __new_model() -> ::std::boxed::Box<dyn $crate::__vehicle::DynModel> {
                ::std::boxed::Box::new(<$model as ::core::default::Default>::default())
            }

            /// The library's `modelDescription.xml`.
            #[no_mangle]
            pub extern "C" fn model_fmu_description() -> *const ::core::ffi::c_char {
                $crate::description_text(__new_model)
            }

            /// The files of the model's source-code FMU
            /// ([`SOURCE_FILE_FUNCTION`]($crate::source::SOURCE_FILE_FUNCTION)).
            #[no_mangle]
            pub extern "C" fn model_fmu_source_file(
                index: u32,
                part: u32,
            ) -> *const ::core::ffi::c_char {
                $crate::source::source_file_text(__new_model, index, part)
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::core::ffi::c_char {
                $crate::fmi2::common::fmi2GetTypesPlatform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const ::core::ffi::c_char {
                $crate::fmi2::common::fmi2GetVersion()
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Fmi2Component,
                logging_on: Fmi2Boolean,
                n_categories: usize,
                categories: *const Fmi2String,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2SetDebugLogging(c, logging_on, n_categories, categories)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: Fmi2String,
                fmu_type: Fmi2Type,
                fmu_guid: Fmi2String,
                fmu_resource_location: Fmi2String,
                functions: *const Fmi2CallbackFunctions,
                visible: Fmi2Boolean,
                logging_on: Fmi2Boolean,
            ) -> Fmi2Component {
                $crate::fmi2::common::fmi2Instantiate(
                    __new_model,
                    instance_name,
                    fmu_type,
                    fmu_guid,
                    fmu_resource_location,
                    functions,
                    visible,
                    logging_on,
                )
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
                $crate::fmi2::common::fmi2FreeInstance(c)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Fmi2Component,
                tolerance_defined: Fmi2Boolean,
                tolerance: Fmi2Real,
                start_time: Fmi2Real,
                stop_time_defined: Fmi2Boolean,
                stop_time: Fmi2Real,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2SetupExperiment(
                    c,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                $crate::fmi2::common::fmi2EnterInitializationMode(c)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                $crate::fmi2::common::fmi2ExitInitializationMode(c)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                $crate::fmi2::common::fmi2Terminate(c)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                $crate::fmi2::common::fmi2Reset(c)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *mut Fmi2Real,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2GetReal(c, vr, nvr, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *const Fmi2Real,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2SetReal(c, vr, nvr, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *mut Fmi2Integer,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2GetInteger(c, vr, nvr, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2GetBoolean(c, vr, nvr, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *mut Fmi2String,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2GetString(c, vr, nvr, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *const Fmi2Integer,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2SetInteger(c, vr, nvr, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *const Fmi2Boolean,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2SetBoolean(c, vr, nvr, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *const Fmi2String,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2SetString(c, vr, nvr, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: Fmi2Component,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2GetFMUstate(c, state)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: Fmi2Component,
                state: Fmi2FmuState,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2SetFMUstate(c, state)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: Fmi2Component,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2FreeFMUstate(c, state)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                state: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2SerializedFMUstateSize(c, state, size)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                state: Fmi2FmuState,
                bytes: *mut Fmi2Byte,
                size: usize,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2SerializeFMUstate(c, state, bytes, size)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                bytes: *const Fmi2Byte,
                size: usize,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                $crate::fmi2::common::fmi2DeSerializeFMUstate(c, bytes, size, state)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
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
                $crate::fmi2::common::fmi2GetDirectionalDerivative(
                    c,
                    v_unknown_ref,
                    n_unknown,
                    v_known_ref,
                    n_known,
                    dv_known,
                    dv_unknown,
                )
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2EnterEventMode(c)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: Fmi2Component,
                event_info: *mut Fmi2EventInfo,
            ) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2NewDiscreteStates(c, event_info)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2EnterContinuousTimeMode(c)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: Fmi2Component,
                no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
                enter_event_mode: *mut Fmi2Boolean,
                terminate_simulation: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2CompletedIntegratorStep(
                    c,
                    no_set_fmu_state_prior_to_current_point,
                    enter_event_mode,
                    terminate_simulation,
                )
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2SetTime(c, time)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: Fmi2Component,
                x: *const Fmi2Real,
                nx: usize,
            ) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2SetContinuousStates(c, x, nx)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: Fmi2Component,
                derivatives: *mut Fmi2Real,
                nx: usize,
            ) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2GetDerivatives(c, derivatives, nx)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: Fmi2Component,
                event_indicators: *mut Fmi2Real,
                ni: usize,
            ) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2GetEventIndicators(c, event_indicators, ni)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: Fmi2Component,
                x: *mut Fmi2Real,
                nx: usize,
            ) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2GetContinuousStates(c, x, nx)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: Fmi2Component,
                x_nominal: *mut Fmi2Real,
                nx: usize,
            ) -> Fmi2Status {
                $crate::fmi2::model_exchange::fmi2GetNominalsOfContinuousStates(c, x_nominal, nx)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                order: *const Fmi2Integer,
                value: *const Fmi2Real,
            ) -> Fmi2Status {
                $crate::fmi2::co_simulation::fmi2SetRealInputDerivatives(c, vr, nvr, order, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                order: *const Fmi2Integer,
                value: *mut Fmi2Real,
            ) -> Fmi2Status {
                $crate::fmi2::co_simulation::fmi2GetRealOutputDerivatives(c, vr, nvr, order, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Fmi2Component,
                current_communication_point: Fmi2Real,
                communication_step_size: Fmi2Real,
                no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
            ) -> Fmi2Status {
                $crate::fmi2::co_simulation::fmi2DoStep(
                    c,
                    current_communication_point,
                    communication_step_size,
                    no_set_fmu_state_prior_to_current_point,
                )
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                $crate::fmi2::co_simulation::fmi2CancelStep(c)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2Status,
            ) -> Fmi2Status {
                $crate::fmi2::co_simulation::fmi2GetStatus(c, kind, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2Real,
            ) -> Fmi2Status {
                $crate::fmi2::co_simulation::fmi2GetRealStatus(c, kind, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2Integer,
            ) -> Fmi2Status {
                $crate::fmi2::co_simulation::fmi2GetIntegerStatus(c, kind, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                $crate::fmi2::co_simulation::fmi2GetBooleanStatus(c, kind, value)
            }
            /// # Safety
            /// The arguments FMI 2.0 specifies for this function.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2String,
            ) -> Fmi2Status {
                $crate::fmi2::co_simulation::fmi2GetStringStatus(c, kind, value)
            }
        };
    };
}

#[doc(hidden)]
pub use vehicle as __vehicle;
