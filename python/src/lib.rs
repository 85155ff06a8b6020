//! `vehicle_dynamics._native`: the models of the `vehicle` crate in Python (PyO3).
//! One class, [`model::PyModel`], for every model: the built-in HMMWV forms and bicycle
//! ([`backend`]) and models loaded at run time from their C library ([`clib`]);
//! parameters, evaluation, equilibrium and linearisation ([`model`]), runs and batches
//! ([`runs`]), the HMMWV manoeuvres of `hmmwv run` ([`manoeuvres`]); conversions, errors
//! and the panic guard ([`convert`]).

mod backend;
mod clib;
mod convert;
mod manoeuvres;
mod model;
mod runs;

use pyo3::create_exception;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;

use convert::{guarded, value_error};
use model::PyModel;

create_exception!(
    vehicle_dynamics,
    DivergedError,
    PyRuntimeError,
    "A run stopped early: the state became non-finite or a divergence test fired; `t` is the time and `state` the state then."
);

/// A built-in model: `"published"` (or `"hmmwv"`: the published 14-DOF HMMWV),
/// `"coupled"` (the consistent HMMWV derivation) or `"bicycle"`.
#[pyfunction]
fn builtin(name: &str) -> PyResult<PyModel> {
    guarded(|| {
        backend::builtin(name)
            .map(|backend| PyModel { backend })
            .ok_or_else(|| {
                value_error(format!(
                    "no built-in model `{name}`; the models are published, coupled, bicycle"
                ))
            })
    })
}

/// Loads a model from its C library (built by `model_capi::export!`), whose functions
/// are named `prefix_…` (by default the file name without `lib` and extension:
/// `libmy_vehicle.so` → `my_vehicle`). Raises `OSError` for a file that cannot be
/// loaded or is not such a library.
#[pyfunction]
#[pyo3(signature = (path, prefix=None))]
fn load(path: std::path::PathBuf, prefix: Option<String>) -> PyResult<PyModel> {
    guarded(|| {
        let prefix = prefix
            .or_else(|| clib::default_prefix(&path))
            .ok_or_else(|| {
                value_error(format!(
                    "no prefix in `{}`: pass prefix=...",
                    path.display()
                ))
            })?;
        let model =
            clib::CLibModel::load(&path, &prefix).map_err(pyo3::exceptions::PyOSError::new_err)?;
        Ok(PyModel {
            backend: Box::new(model),
        })
    })
}

/// Runs a manoeuvre of `hmmwv run` on an HMMWV model with the same options and
/// defaults; returns the columns of the CSV `hmmwv run` writes.
#[pyfunction]
#[pyo3(signature = (model, name, speed_kmh=None, handwheel_deg=None, duration=None, dt=None, sample=0.01, integrator="rk4", speed_control="hold", max_sideslip_deg=30.0, steer_file=None, preview_s=None, prediction_s=None, course_scale=None, frame=None))]
#[allow(clippy::too_many_arguments)]
fn manoeuvre<'py>(
    py: Python<'py>,
    model: &PyModel,
    name: String,
    speed_kmh: Option<f64>,
    handwheel_deg: Option<f64>,
    duration: Option<f64>,
    dt: Option<f64>,
    sample: f64,
    integrator: &str,
    speed_control: &str,
    max_sideslip_deg: f64,
    steer_file: Option<std::path::PathBuf>,
    preview_s: Option<f64>,
    prediction_s: Option<f64>,
    course_scale: Option<f64>,
    frame: Option<bool>,
) -> PyResult<Bound<'py, PyAny>> {
    let options = manoeuvres::Options {
        name,
        speed_kmh,
        handwheel_deg,
        steer_file,
        preview_s,
        prediction_s,
        course_scale,
        duration,
        dt,
        sample,
        integrator: integrator.to_owned(),
        speed_control: speed_control.to_owned(),
        max_sideslip_deg,
    };
    manoeuvres::manoeuvre(py, model, &options, frame)
}

/// `manoeuvre` over many parameter sets (a list of dicts) through `vehicle::batch`
/// with the GIL released: every CSV column stacked to (runs, samples).
#[pyfunction]
#[pyo3(signature = (model, name, params, speed_kmh=None, handwheel_deg=None, duration=None, dt=None, sample=0.01, integrator="rk4", speed_control="hold", max_sideslip_deg=30.0, steer_file=None, preview_s=None, prediction_s=None, course_scale=None, threads=None))]
#[allow(clippy::too_many_arguments)]
fn manoeuvre_batch<'py>(
    py: Python<'py>,
    model: &PyModel,
    name: String,
    params: &Bound<'py, pyo3::types::PyList>,
    speed_kmh: Option<f64>,
    handwheel_deg: Option<f64>,
    duration: Option<f64>,
    dt: Option<f64>,
    sample: f64,
    integrator: &str,
    speed_control: &str,
    max_sideslip_deg: f64,
    steer_file: Option<std::path::PathBuf>,
    preview_s: Option<f64>,
    prediction_s: Option<f64>,
    course_scale: Option<f64>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    let options = manoeuvres::Options {
        name,
        speed_kmh,
        handwheel_deg,
        steer_file,
        preview_s,
        prediction_s,
        course_scale,
        duration,
        dt,
        sample,
        integrator: integrator.to_owned(),
        speed_control: speed_control.to_owned(),
        max_sideslip_deg,
    };
    manoeuvres::manoeuvre_batch(py, model, &options, params, threads)
}

#[pymodule]
fn _native(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_class::<PyModel>()?;
    module.add_function(wrap_pyfunction!(builtin, module)?)?;
    module.add_function(wrap_pyfunction!(load, module)?)?;
    module.add_function(wrap_pyfunction!(manoeuvre, module)?)?;
    module.add_function(wrap_pyfunction!(manoeuvre_batch, module)?)?;
    module.add("DivergedError", module.py().get_type::<DivergedError>())?;
    Ok(())
}
