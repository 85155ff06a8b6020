//! The check the packager makes of the shared library it zips: an ELF shared object for
//! the FMU's platform (x86-64, 64-bit: `binaries/linux64`) whose dynamic symbol table
//! defines every function of FMI 2.0 for Model Exchange and Co-Simulation and the
//! description function of `model_fmu::export!`. It reads the file with the `object`
//! crate and runs none of it.

use object::{Architecture, BinaryFormat, Object, ObjectKind, ObjectSymbol};

/// The C functions an FMI 2.0 FMU for Model Exchange and Co-Simulation exports
/// (`fmi2Functions.h`).
pub const FMI2_FUNCTIONS: [&str; 44] = [
    // common
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    // Model Exchange
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    // Co-Simulation
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// `Ok` if `bytes` are a shared library the FMU can ship; otherwise what it is not.
///
/// # Errors
/// Not an ELF file, not a shared object, not x86-64, or functions of
/// [`FMI2_FUNCTIONS`] missing from its dynamic symbol table (the first few named).
pub fn check_fmu_library(bytes: &[u8]) -> Result<(), String> {
    let file = object::File::parse(bytes).map_err(|error| {
        format!(
            "it is not an ELF shared library ({error}); build the cdylib crate that invokes `model_fmu::export!`"
        )
    })?;
    if file.format() != BinaryFormat::Elf || file.kind() != ObjectKind::Dynamic {
        return Err(format!(
            "it is a {:?} {:?} file, not an ELF shared object",
            file.format(),
            file.kind()
        ));
    }
    if file.architecture() != Architecture::X86_64 || !file.is_64() {
        return Err(format!(
            "it is built for {:?}, not the x86-64 of the FMU's binaries/linux64",
            file.architecture()
        ));
    }
    let defined: Vec<&str> = file
        .dynamic_symbols()
        .filter(|symbol| symbol.is_definition() && symbol.is_global())
        .filter_map(|symbol| symbol.name().ok())
        .collect();
    let missing: Vec<&str> = FMI2_FUNCTIONS
        .iter()
        .copied()
        .chain([crate::DESCRIPTION_FUNCTION])
        .filter(|function| !defined.contains(function))
        .collect();
    match missing.as_slice() {
        [] => Ok(()),
        _ => Err(format!(
            "its dynamic symbol table lacks {} of the {} FMI 2.0 functions and {} ({}{}): it is not an FMU library made by model_fmu::export!",
            missing.len(),
            FMI2_FUNCTIONS.len(),
            crate::DESCRIPTION_FUNCTION,
            missing[..missing.len().min(3)].join(", "),
            if missing.len() > 3 { ", ..." } else { "" }
        )),
    }
}
