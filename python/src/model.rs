//! The Python class `Model`: one class for every model (built-in or loaded from a C
//! library), on the [`DynModel`] view its [`Backend`] gives: names and units, the
//! parameter table, parameters by name, from a dict or a TOML file, `rhs`, the
//! Jacobians and outputs on NumPy arrays, the static equilibrium and the
//! linearisation.

use std::collections::BTreeMap;

use pyo3::exceptions::{PyOSError, PyRuntimeError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

use vehicle::meta::{ParamError, ParamInfo};
use vehicle::sim::{equilibrium_dyn, parse_params_toml, EquilibriumTolerance};
use vehicle::{DynModel, SizeError};

use crate::backend::Backend;
use crate::convert::{array1, array2, guarded, value_error, vector};

/// A vehicle model: see the package documentation.
#[pyclass(name = "Model", module = "vehicle_dynamics")]
pub struct PyModel {
    pub backend: Box<dyn Backend>,
}

/// The `ValueError` of a refused parameter `name`.
pub fn param_error(name: &str, error: ParamError) -> PyErr {
    match error {
        ParamError::Unknown => value_error(format!("the model has no parameter `{name}`")),
        error => value_error(format!("parameter {error}")),
    }
}

fn size_error(error: SizeError) -> PyErr {
    value_error(error.to_string())
}

/// A parameter value from Python: a number, or a choice's name.
pub fn param_value(info: &'static ParamInfo, value: &Bound<'_, PyAny>) -> PyResult<f64> {
    if let Ok(text) = value.cast::<PyString>() {
        return info
            .parse_value(&text.to_cow()?)
            .map_err(|error| param_error(info.name, error));
    }
    let number: f64 = value.extract().map_err(|_| {
        value_error(format!(
            "parameter `{}` must be a number{}",
            info.name,
            if info.is_choice() {
                " or a choice's name"
            } else {
                ""
            }
        ))
    })?;
    Ok(number)
}

/// The row of parameter `name`.
pub fn param_info(model: &dyn DynModel, name: &str) -> PyResult<&'static ParamInfo> {
    model
        .param_table()
        .iter()
        .find(|info| info.name == name)
        .ok_or_else(|| param_error(name, ParamError::Unknown))
}

/// Sets every `name: value` of `values` on `model`, all checked before any is set.
pub fn set_params_from(model: &mut dyn DynModel, values: &Bound<'_, PyDict>) -> PyResult<()> {
    let mut checked = Vec::new();
    for (key, value) in values.iter() {
        let name: String = key
            .extract()
            .map_err(|_| value_error("parameter names must be strings"))?;
        let info = param_info(model, &name)?;
        let number = param_value(info, &value)?;
        info.check(number)
            .map_err(|error| param_error(&name, error))?;
        checked.push((info.name, number));
    }
    for (name, number) in checked {
        model
            .set_param_value(name, number)
            .map_err(|error| param_error(name, error))?;
    }
    Ok(())
}

impl PyModel {
    fn model(&self) -> &dyn DynModel {
        &*self.backend
    }

    /// `f(t, x, u)`-shaped evaluation into `len` values.
    fn evaluate(
        &self,
        x: &Bound<'_, PyAny>,
        u: Option<&Bound<'_, PyAny>>,
        len: usize,
        function: impl Fn(&dyn DynModel, &[f64], &[f64], &mut [f64]) -> Result<(), SizeError>,
    ) -> PyResult<Vec<f64>> {
        let model = self.model();
        let x = vector(x, "x", model.nx())?;
        let u = match u {
            Some(u) => vector(u, "u", model.nu())?,
            None => vec![0.0; model.nu()],
        };
        let mut out = vec![0.0; len];
        function(model, &x, &u, &mut out).map_err(size_error)?;
        if let Some(k) = out.iter().position(|v| !v.is_finite()) {
            return Err(value_error(format!(
                "the result is not finite at this state (entry {k}); the model is outside its domain"
            )));
        }
        Ok(out)
    }
}

fn names(py: Python<'_>, names: &[&str]) -> PyResult<Py<PyList>> {
    Ok(PyList::new(py, names)?.unbind())
}

#[pymethods]
impl PyModel {
    /// The model's name as declared.
    #[getter]
    fn name(&self) -> &'static str {
        self.model().name()
    }

    /// Number of states.
    #[getter]
    fn nx(&self) -> usize {
        self.model().nx()
    }

    /// Number of inputs.
    #[getter]
    fn nu(&self) -> usize {
        self.model().nu()
    }

    /// Number of outputs.
    #[getter]
    fn ny(&self) -> usize {
        self.model().ny()
    }

    #[getter]
    fn state_names(&self, py: Python<'_>) -> PyResult<Py<PyList>> {
        names(py, self.model().state_names())
    }

    #[getter]
    fn state_units(&self, py: Python<'_>) -> PyResult<Py<PyList>> {
        names(py, self.model().state_units())
    }

    #[getter]
    fn input_names(&self, py: Python<'_>) -> PyResult<Py<PyList>> {
        names(py, self.model().input_names())
    }

    #[getter]
    fn input_units(&self, py: Python<'_>) -> PyResult<Py<PyList>> {
        names(py, self.model().input_units())
    }

    #[getter]
    fn output_names(&self, py: Python<'_>) -> PyResult<Py<PyList>> {
        names(py, self.model().output_names())
    }

    #[getter]
    fn output_units(&self, py: Python<'_>) -> PyResult<Py<PyList>> {
        names(py, self.model().output_units())
    }

    #[getter]
    fn param_names(&self, py: Python<'_>) -> PyResult<Py<PyList>> {
        let table: Vec<&str> = self.model().param_table().iter().map(|p| p.name).collect();
        names(py, &table)
    }

    /// The parameter table: one dict per parameter (name, unit, doc, default, min,
    /// max, choices).
    fn param_table(&self, py: Python<'_>) -> PyResult<Py<PyList>> {
        guarded(|| {
            let rows = PyList::empty(py);
            for info in self.model().param_table() {
                let row = PyDict::new(py);
                row.set_item("name", info.name)?;
                row.set_item("unit", info.unit)?;
                row.set_item("doc", info.doc)?;
                row.set_item("default", info.default)?;
                row.set_item("min", info.range.min)?;
                row.set_item("max", info.range.max)?;
                row.set_item("choices", PyList::new(py, info.choices)?)?;
                rows.append(row)?;
            }
            Ok(rows.unbind())
        })
    }

    /// The value of parameter `name`.
    fn param(&self, name: &str) -> PyResult<f64> {
        guarded(|| {
            self.model()
                .param_value(name)
                .ok_or_else(|| param_error(name, ParamError::Unknown))
        })
    }

    /// Every parameter's value by name.
    fn params(&self) -> PyResult<BTreeMap<&'static str, f64>> {
        guarded(|| {
            let model = self.model();
            Ok(model
                .param_table()
                .iter()
                .map(|info| (info.name, model.param_value(info.name).unwrap_or(f64::NAN)))
                .collect())
        })
    }

    /// Sets parameter `name` to `value` (a number, or a choice's name); a value outside
    /// the parameter's range raises `ValueError` naming it and the range.
    fn set_param(&mut self, name: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        guarded(|| {
            let info = param_info(self.model(), name)?;
            let number = param_value(info, value)?;
            self.backend
                .set_param_value(info.name, number)
                .map_err(|error| param_error(name, error))
        })
    }

    /// Sets every parameter of the dict; all are checked before any is set.
    fn set_params(&mut self, values: &Bound<'_, PyDict>) -> PyResult<()> {
        guarded(|| set_params_from(&mut *self.backend, values))
    }

    /// Reads a (possibly partial) TOML parameter file, as `--params FILE` does; every
    /// problem of the file is reported at once and nothing is set then. Returns the
    /// names set.
    fn load_params(&mut self, path: std::path::PathBuf) -> PyResult<Vec<&'static str>> {
        guarded(|| {
            let text = std::fs::read_to_string(&path)
                .map_err(|error| PyOSError::new_err(format!("`{}`: {error}", path.display())))?;
            let model = self.model();
            let values = parse_params_toml(model.param_table(), model.name(), &text)
                .map_err(|error| value_error(format!("`{}`: {error}", path.display())))?;
            for &(name, value) in &values {
                self.backend
                    .set_param_value(name, value)
                    .map_err(|error| param_error(name, error))?;
            }
            Ok(values.into_iter().map(|(name, _)| name).collect())
        })
    }

    /// A copy with the same parameter values.
    fn copy(&self) -> PyModel {
        PyModel {
            backend: self.backend.clone_box(),
        }
    }

    /// `ẋ = f(t, x, u)`; `u` defaults to zeros.
    #[pyo3(signature = (x, u=None, t=0.0))]
    fn rhs<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: Option<&Bound<'py, PyAny>>,
        t: f64,
    ) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
        guarded(|| {
            let nx = self.model().nx();
            let out = self.evaluate(x, u, nx, |m, x, u, out| m.rhs_into(t, x, u, out))?;
            Ok(array1(py, out))
        })
    }

    /// `∂f/∂x` (`nx × nx`), exact.
    #[pyo3(signature = (x, u=None, t=0.0))]
    fn jacobian_x<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: Option<&Bound<'py, PyAny>>,
        t: f64,
    ) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        guarded(|| {
            let nx = self.model().nx();
            let out = self.evaluate(x, u, nx * nx, |m, x, u, out| {
                m.jacobian_x_into(t, x, u, out)
            })?;
            Ok(array2(py, nx, nx, out))
        })
    }

    /// `∂f/∂u` (`nx × nu`), exact.
    #[pyo3(signature = (x, u=None, t=0.0))]
    fn jacobian_u<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: Option<&Bound<'py, PyAny>>,
        t: f64,
    ) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        guarded(|| {
            let (nx, nu) = (self.model().nx(), self.model().nu());
            let out = self.evaluate(x, u, nx * nu, |m, x, u, out| {
                m.jacobian_u_into(t, x, u, out)
            })?;
            Ok(array2(py, nx, nu, out))
        })
    }

    /// `∂f/∂p` (`nx × np`, a column per parameter in the order of `param_names`), exact.
    #[pyo3(signature = (x, u=None, t=0.0))]
    fn jacobian_p<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: Option<&Bound<'py, PyAny>>,
        t: f64,
    ) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        guarded(|| {
            let (nx, np) = (self.model().nx(), self.model().param_table().len());
            let out = self.evaluate(x, u, nx * np, |m, x, u, out| {
                m.jacobian_p_into(t, x, u, out)
            })?;
            Ok(array2(py, nx, np, out))
        })
    }

    /// `∂g/∂p` (`ny × np`), exact.
    #[pyo3(signature = (x, u=None, t=0.0))]
    fn output_jacobian_p<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: Option<&Bound<'py, PyAny>>,
        t: f64,
    ) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        guarded(|| {
            let (ny, np) = (self.model().ny(), self.model().param_table().len());
            let out = self.evaluate(x, u, ny * np, |m, x, u, out| {
                m.output_jacobian_p_into(t, x, u, out)
            })?;
            Ok(array2(py, ny, np, out))
        })
    }

    /// `y = g(t, x, u)`.
    #[pyo3(signature = (x, u=None, t=0.0))]
    fn outputs<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: Option<&Bound<'py, PyAny>>,
        t: f64,
    ) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
        guarded(|| {
            let ny = self.model().ny();
            let out = self.evaluate(x, u, ny, |m, x, u, out| m.outputs_into(t, x, u, out))?;
            Ok(array1(py, out))
        })
    }

    /// The static equilibrium at inputs `u` (zeros by default) from `guess` (zeros by
    /// default): Newton on the exact Jacobian with least-norm steps, as the CLI's
    /// `equilibrium`. Raises `RuntimeError` naming the derivative that stays off zero.
    #[pyo3(signature = (u=None, guess=None, tolerance=1e-9))]
    fn equilibrium<'py>(
        &self,
        py: Python<'py>,
        u: Option<&Bound<'py, PyAny>>,
        guess: Option<&Bound<'py, PyAny>>,
        tolerance: f64,
    ) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
        guarded(|| {
            let model = self.model();
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(value_error(format!(
                    "`tolerance` = {tolerance} must be finite and positive"
                )));
            }
            let u = match u {
                Some(u) => vector(u, "u", model.nu())?,
                None => vec![0.0; model.nu()],
            };
            let guess = match guess {
                Some(guess) => vector(guess, "guess", model.nx())?,
                None => vec![0.0; model.nx()],
            };
            let x = equilibrium_dyn(model, &u, &guess, EquilibriumTolerance { abs: tolerance })
                .map_err(|error| PyRuntimeError::new_err(error.to_string()))?;
            Ok(array1(py, x))
        })
    }

    /// The exact linearisation at `(x, u)`: a dict of `A` (`∂f/∂x`), `B` (`∂f/∂u`),
    /// `C` (`∂g/∂x`) and `D` (`∂g/∂u`).
    #[pyo3(signature = (x, u=None, t=0.0))]
    fn linearize<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: Option<&Bound<'py, PyAny>>,
        t: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        guarded(|| {
            let model = self.model();
            let (nx, nu, ny) = (model.nx(), model.nu(), model.ny());
            let a = self.evaluate(x, u, nx * nx, |m, x, u, o| m.jacobian_x_into(t, x, u, o))?;
            let b = self.evaluate(x, u, nx * nu, |m, x, u, o| m.jacobian_u_into(t, x, u, o))?;
            let c = self.evaluate(x, u, ny * nx, |m, x, u, o| {
                m.output_jacobian_x_into(t, x, u, o)
            })?;
            let d = self.evaluate(x, u, ny * nu, |m, x, u, o| {
                m.output_jacobian_u_into(t, x, u, o)
            })?;
            let out = PyDict::new(py);
            out.set_item("A", array2(py, nx, nx, a))?;
            out.set_item("B", array2(py, nx, nu, b))?;
            out.set_item("C", array2(py, ny, nx, c))?;
            out.set_item("D", array2(py, ny, nu, d))?;
            Ok(out)
        })
    }

    /// Integrates the model from `x0` (array or dict of states; zeros by default) for
    /// `duration` s with `integrator`: `"rk4"` at step `dt` (1 ms by default), or the
    /// adaptive `"dp54"` / `"implicit"` (built-in models), sampled every `sample` s
    /// (`dt`, or 1 ms, by default).
    /// `inputs` maps input names to constants or to arrays sampled at `time` (linear
    /// between samples, held outside). Returns the columns `time`, states, inputs and
    /// outputs by name: a pandas DataFrame when pandas is installed (or `frame=True`),
    /// else a dict of arrays. Raises `DivergedError` (with `t` and `state`) when the
    /// state becomes non-finite or some |state| exceeds `max_abs_state`.
    #[pyo3(signature = (duration, dt=None, sample=None, x0=None, inputs=None, time=None, max_abs_state=None, frame=None, integrator="rk4"))]
    #[allow(clippy::too_many_arguments)]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        duration: f64,
        dt: Option<f64>,
        sample: Option<f64>,
        x0: Option<&Bound<'py, PyAny>>,
        inputs: Option<&Bound<'py, PyDict>>,
        time: Option<&Bound<'py, PyAny>>,
        max_abs_state: Option<f64>,
        frame: Option<bool>,
        integrator: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.run_simulate(
            py,
            duration,
            integrator,
            dt,
            sample,
            x0,
            inputs,
            time,
            max_abs_state,
            frame,
        )
    }

    /// Many runs in one call through `vehicle::batch`, with the GIL released: every
    /// parameter set of `params` (a list of dicts; the model as it is when `None`) ×
    /// every input set of `inputs` (a list of dicts as `simulate` takes, sampled at the
    /// common `time`, or one dict), parameter sets outer, on `threads` threads (all
    /// cores by default). Every value is checked before anything runs. Returns a dict:
    /// `time` (one array), every signal as an array of shape (runs, samples) and
    /// `diverged_at` (NaN for a completed run); a run that stops early raises
    /// `DivergedError` naming it (`on_diverged="raise"`) or is NaN from there on
    /// (`on_diverged="nan"`). `integrator` and `dt` as for `simulate`.
    #[pyo3(signature = (duration, dt=None, sample=None, params=None, inputs=None, time=None, x0=None, max_abs_state=None, threads=None, on_diverged="raise", integrator="rk4"))]
    #[allow(clippy::too_many_arguments)]
    fn simulate_batch<'py>(
        &self,
        py: Python<'py>,
        duration: f64,
        dt: Option<f64>,
        sample: Option<f64>,
        params: Option<&Bound<'py, PyList>>,
        inputs: Option<&Bound<'py, PyAny>>,
        time: Option<&Bound<'py, PyAny>>,
        x0: Option<&Bound<'py, PyAny>>,
        max_abs_state: Option<f64>,
        threads: Option<usize>,
        on_diverged: &str,
        integrator: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.run_simulate_batch(
            py,
            duration,
            integrator,
            dt,
            sample,
            params,
            inputs,
            time,
            x0,
            max_abs_state,
            threads,
            on_diverged,
        )
    }

    fn __repr__(&self) -> String {
        let model = self.model();
        format!(
            "<vehicle_dynamics.Model {} ({} states, {} inputs, {} outputs)>",
            model.name(),
            model.nx(),
            model.nu(),
            model.ny()
        )
    }
}
