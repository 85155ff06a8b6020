//! `vehicle_dynamics._native`: the models of the `vehicle` crate in Python (PyO3).
//! One class, [`model::PyModel`], for every model: the built-in HMMWV forms and bicycle
//! ([`backend`]) and models loaded at run time from their C library ([`clib`]);
//! parameters, evaluation, equilibrium and linearisation ([`model`]), runs and batches
//! ([`runs`]; the adaptive methods on a built-in model's own type, [`static_run`]), the HMMWV manoeuvres of `hmmwv run` ([`manoeuvres`]); conversions, errors
//! and the panic guard ([`convert`]).

mod backend;
mod clib;
mod convert;
mod manoeuvres;
mod model;
mod runs;
mod static_run;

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

/// Runs a manoeuvre of `hmmwv run` on an HMMWV model with the same options (as
/// keywords: `speed_kmh`, `handwheel_deg`, ..., `road_mu`, `tire`), defaults and
/// ranges; returns the columns of the CSV `hmmwv run` writes.
#[pyfunction]
#[pyo3(signature = (model, name, *, frame=None, **options))]
fn manoeuvre<'py>(
    py: Python<'py>,
    model: &PyModel,
    name: &str,
    frame: Option<bool>,
    options: Option<&Bound<'py, pyo3::types::PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    manoeuvres::manoeuvre(py, model, name, options, frame)
}

/// `manoeuvre` over many parameter sets (a list of dicts) through `vehicle::batch`
/// with the GIL released: every CSV column stacked to (runs, samples).
#[pyfunction]
#[pyo3(signature = (model, name, params, *, threads=None, **options))]
fn manoeuvre_batch<'py>(
    py: Python<'py>,
    model: &PyModel,
    name: &str,
    params: &Bound<'py, pyo3::types::PyList>,
    threads: Option<usize>,
    options: Option<&Bound<'py, pyo3::types::PyDict>>,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    manoeuvres::manoeuvre_batch(py, model, name, params, threads, options)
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
