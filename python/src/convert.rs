//! Between Python values and the slices the models take: vectors and matrices as
//! NumPy arrays (any sequence of numbers is accepted), errors as Python exceptions
//! naming what was wrong, and the guard that keeps a Rust panic from reaching Python.

use std::panic::{catch_unwind, AssertUnwindSafe};

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

/// Runs `body`, turning a panic into a `RuntimeError` instead of letting it unwind
/// into the interpreter.
pub fn guarded<T>(body: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(result) => result,
        Err(payload) => {
            let message = payload
                .downcast_ref::<&str>()
                .map(|text| (*text).to_owned())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".to_owned());
            Err(PyRuntimeError::new_err(format!(
                "internal error in vehicle_dynamics (please report): {message}"
            )))
        }
    }
}

/// A `ValueError` with `message`.
pub fn value_error(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

/// `value` as `len` floats (a 1-D array or any sequence of numbers), named `argument`
/// in the error.
pub fn vector(value: &Bound<'_, PyAny>, argument: &str, len: usize) -> PyResult<Vec<f64>> {
    let values = if let Ok(array) = value.extract::<PyReadonlyArray1<'_, f64>>() {
        array.as_array().to_vec()
    } else if let Ok(array) = value.extract::<numpy::PyReadonlyArrayDyn<'_, f64>>() {
        return Err(value_error(format!(
            "`{argument}` must be one-dimensional, not of shape {:?}",
            array.shape()
        )));
    } else {
        value
            .extract::<Vec<f64>>()
            .map_err(|_| value_error(format!("`{argument}` must be a sequence of numbers")))?
    };
    if values.len() != len {
        return Err(value_error(format!(
            "`{argument}` has {} values where the model needs {len}",
            values.len()
        )));
    }
    if let Some(k) = values.iter().position(|v| !v.is_finite()) {
        return Err(value_error(format!(
            "`{argument}[{k}]` = {} is not finite",
            values[k]
        )));
    }
    Ok(values)
}

/// `value` as a 1-D array of any length (for sampled times and inputs).
pub fn samples(value: &Bound<'_, PyAny>, argument: &str) -> PyResult<Vec<f64>> {
    let values = if let Ok(array) = value.extract::<PyReadonlyArray1<'_, f64>>() {
        array.as_array().to_vec()
    } else {
        value.extract::<Vec<f64>>().map_err(|_| {
            value_error(format!(
                "`{argument}` must be a number or a one-dimensional sequence of numbers"
            ))
        })?
    };
    if let Some(k) = values.iter().position(|v| !v.is_finite()) {
        return Err(value_error(format!(
            "`{argument}[{k}]` = {} is not finite",
            values[k]
        )));
    }
    Ok(values)
}

/// A 1-D array of `values`.
pub fn array1<'py>(py: Python<'py>, values: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    values.into_pyarray(py)
}

/// A `rows × columns` array of row-major `values`.
pub fn array2<'py>(
    py: Python<'py>,
    rows: usize,
    columns: usize,
    values: Vec<f64>,
) -> Bound<'py, PyArray2<f64>> {
    // the callers give rows · columns values
    Array2::from_shape_vec((rows, columns), values)
        .unwrap_or_else(|_| Array2::zeros((rows, columns)))
        .into_pyarray(py)
}
