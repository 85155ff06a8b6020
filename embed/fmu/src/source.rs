//! The files of a model's source-code FMU: the description with `SourceFiles`, the C
//! header and source `model!` printed for the model (`DynModel::c_source`), the FMI 2.0
//! functions written in C once for every model (`c/fmi2_source.c`), and
//! `model_config.h`, which names for them the model's functions, sizes, GUID and the
//! Co-Simulation step rule of [`crate::model`]. An importer compiles the sources with
//! its own FMI 2.0 headers (FMPy: `fmpy compile`).
//!
//! The library made by [`crate::export!`] returns the files ([`SOURCE_FILE_FUNCTION`]),
//! so that the packager zips what the library's own model gives, as for the binary FMU.

use std::ffi::{c_char, CString};
use std::fmt::Write as _;
use std::sync::OnceLock;

use vehicle::DynModel;

use crate::description::source_model_description;
use crate::model::{
    guid, NewModel, MAX_INTERNAL_STEP, MAX_SUBSTEPS, MIN_INTERNAL_STEP, STEP_PER_TIME_CONSTANT,
};

/// The name of the function [`crate::export!`] adds for the source-code FMU:
/// `model_fmu_source_file(index, part)` returns file `index`'s path in the FMU
/// (`part` 0) or its text (`part` 1) as a NUL-terminated string owned by the library,
/// null past the last file or if the files cannot be written.
pub const SOURCE_FILE_FUNCTION: &str = "model_fmu_source_file";

/// The FMI functions in C, the same for every model.
pub const FMI2_SOURCE: &str = include_str!("../c/fmi2_source.c");

/// The files of `model`'s source-code FMU: `(path in the FMU, text)`, the description
/// first.
///
/// # Errors
/// When the model has no C source (it was not declared with `model!`), or its
/// description cannot be written.
pub fn source_files(model: &dyn DynModel) -> Result<Vec<(String, String)>, String> {
    let c = model.c_source().ok_or_else(|| {
        format!(
            "{} has no C source: only models declared with model! have one",
            model.name()
        )
    })?;
    let header = format!("{}.h", c.stem);
    let source = format!("{}.c", c.stem);
    let files = [source.as_str(), "fmi2_source.c"];
    let description = source_model_description(model, &files)?;
    Ok(vec![
        ("modelDescription.xml".to_owned(), description),
        (format!("sources/{header}"), c.header.to_owned()),
        (format!("sources/{source}"), c.source.to_owned()),
        (
            "sources/model_config.h".to_owned(),
            config_header(model, c.stem),
        ),
        ("sources/fmi2_source.c".to_owned(), FMI2_SOURCE.to_owned()),
    ])
}

/// `model_config.h`: the `M_*` names `fmi2_source.c` uses for `model`'s C source.
fn config_header(model: &dyn DynModel, stem: &str) -> String {
    let up = stem.to_uppercase();
    let camel = model.name();
    let choices: Vec<String> = model
        .param_table()
        .iter()
        .map(|p| p.choices.len().to_string())
        .collect();
    let choices = if choices.is_empty() {
        "0".to_owned()
    } else {
        choices.join(", ")
    };
    let mut text = format!(
        "/* The model the FMI functions of fmi2_source.c wrap: {camel} (written by model-fmu's packager). */\n#ifndef MODEL_CONFIG_H\n#define MODEL_CONFIG_H\n\n#include \"{stem}.h\"\n\n"
    );
    let _ = writeln!(text, "#define M_GUID \"{}\"", guid(model));
    let _ = writeln!(
        text,
        "typedef {camel}Model MModel;\ntypedef {camel}Params MParams;"
    );
    for size in ["NX", "NU", "NY", "NP"] {
        let _ = writeln!(text, "#define M_{size} {up}_{size}");
    }
    for (name, function) in [
        ("INIT", "init"),
        ("RHS", "rhs"),
        ("OUTPUTS", "outputs"),
        ("JACOBIAN_X", "jacobian_x"),
        ("JACOBIAN_U", "jacobian_u"),
        ("OUTPUT_JACOBIAN_X", "output_jacobian_x"),
        ("OUTPUT_JACOBIAN_U", "output_jacobian_u"),
        ("RK4_STEP", "rk4_step"),
        ("DEFAULT_PARAMS", "default_params"),
        ("PARAM_NAMES", "param_names"),
        ("PARAM_MIN", "param_min"),
        ("PARAM_MAX", "param_max"),
        ("STATE_NAMES", "state_names"),
        ("INPUT_NAMES", "input_names"),
        ("OUTPUT_NAMES", "output_names"),
    ] {
        let _ = writeln!(text, "#define M_{name} {stem}_{function}");
    }
    let _ = writeln!(text, "/* the number of names of each choice parameter, 0 for a number */\n#define M_CHOICE_COUNTS {{ {choices} }}");
    let _ = writeln!(
        text,
        "/* Co-Simulation's internal RK4 step: M_STEP_PER_TIME_CONSTANT / |stiffest mode|, within\n * [M_MIN_INTERNAL_STEP, M_MAX_INTERNAL_STEP] s; at most M_MAX_SUBSTEPS per fmi2DoStep. */"
    );
    let _ = writeln!(
        text,
        "#define M_STEP_PER_TIME_CONSTANT {STEP_PER_TIME_CONSTANT:?}\n#define M_MIN_INTERNAL_STEP {MIN_INTERNAL_STEP:?}\n#define M_MAX_INTERNAL_STEP {MAX_INTERNAL_STEP:?}\n#define M_MAX_SUBSTEPS {MAX_SUBSTEPS}\n\n#endif"
    );
    text
}

/// The body of [`SOURCE_FILE_FUNCTION`] for the model `new_model` makes: the files are
/// written once and kept.
pub fn source_file_text(new_model: NewModel, index: u32, part: u32) -> *const c_char {
    static FILES: OnceLock<Option<Vec<(CString, CString)>>> = OnceLock::new();
    std::panic::catch_unwind(|| {
        let files = FILES.get_or_init(|| {
            let files = source_files(new_model().as_ref()).ok()?;
            files
                .into_iter()
                .map(|(path, text)| Some((CString::new(path).ok()?, CString::new(text).ok()?)))
                .collect()
        });
        let file = files.as_ref().and_then(|files| files.get(index as usize));
        match (file, part) {
            (Some((path, _)), 0) => path.as_ptr(),
            (Some((_, text)), 1) => text.as_ptr(),
            _ => std::ptr::null(),
        }
    })
    .unwrap_or(std::ptr::null())
}
