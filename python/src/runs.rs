//! `Model.simulate` and `Model.simulate_batch`: RK4 runs on the run path of
//! run-time-sized models ([`vehicle::sim::run_dyn`]), the adaptive methods on a
//! built-in model's own type ([`crate::static_run`]), inputs given as sampled arrays (linear
//! between samples, held outside, as the CLI's input tables) or constants, the result
//! as named columns; a batch is every parameter set × every input set, run through
//! [`vehicle::batch::Batch`] with the GIL released, stacked arrays back.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use vehicle::batch::Batch;
use vehicle::hmmwv::study::{method as study_method, parse_choice, IntegratorChoice};
use vehicle::integrate::Span;
use vehicle::sim::{interpolate_rows, run_dyn, DynDivergenceTest, DynStop, Method, RunSpec};
use vehicle::DynModel;

use crate::backend::Backend;
use crate::convert::{array1, array2, guarded, samples, value_error, vector};
use crate::model::{set_params_from, PyModel};
use crate::static_run::{is_builtin, run_builtin};
use crate::DivergedError;

/// Most samples one run may keep (as the CLI's CSV rows).
const MAX_SAMPLES: f64 = 2e6;
/// Most RK4 steps one run may take, so that no call runs unboundedly long.
const MAX_STEPS: f64 = 1e9;

/// Inputs of one run: constants, and columns sampled at common times.
pub struct SampledInputs {
    base: Vec<f64>,
    times: Vec<f64>,
    /// Which input each sampled column sets.
    columns: Vec<usize>,
    /// Row-major samples, `columns.len()` per time.
    values: Vec<f64>,
}

impl SampledInputs {
    /// From a dict `{input name: number or array}` and the sample times of the arrays.
    pub fn new(
        model: &dyn DynModel,
        inputs: Option<&Bound<'_, PyDict>>,
        time: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let names = model.input_names();
        let mut base = vec![0.0; model.nu()];
        let times = match time {
            Some(time) => samples(time, "time")?,
            None => Vec::new(),
        };
        if let Some(k) = times.windows(2).position(|pair| pair[1] <= pair[0]) {
            return Err(value_error(format!(
                "`time` must increase: time[{}] = {} does not follow {}",
                k + 1,
                times[k + 1],
                times[k]
            )));
        }
        let mut columns = Vec::new();
        let mut sampled: Vec<Vec<f64>> = Vec::new();
        for (key, value) in inputs.into_iter().flat_map(|d| d.iter()) {
            let name: String = key
                .extract()
                .map_err(|_| value_error("input names must be strings"))?;
            let index = names.iter().position(|n| *n == name).ok_or_else(|| {
                value_error(format!(
                    "`{name}` is not an input of the model; its inputs are {}",
                    names.join(", ")
                ))
            })?;
            if let Ok(number) = value.extract::<f64>() {
                if !number.is_finite() {
                    return Err(value_error(format!(
                        "input `{name}` = {number} is not finite"
                    )));
                }
                base[index] = number;
                continue;
            }
            let column = samples(&value, &name)?;
            if times.is_empty() {
                return Err(value_error(format!(
                    "input `{name}` is sampled: give its sample times as `time`"
                )));
            }
            if column.len() != times.len() {
                return Err(value_error(format!(
                    "input `{name}` has {} samples but `time` has {}",
                    column.len(),
                    times.len()
                )));
            }
            columns.push(index);
            sampled.push(column);
        }
        let values = (0..times.len())
            .flat_map(|k| sampled.iter().map(move |column| column[k]))
            .collect();
        Ok(Self {
            base,
            times,
            columns,
            values,
        })
    }

    /// The inputs at `t` into `u`.
    pub fn at(&self, t: f64, u: &mut [f64]) {
        u.copy_from_slice(&self.base);
        if !self.columns.is_empty() {
            interpolate_rows(&self.times, &self.values, t, |c, value| {
                u[self.columns[c]] = value;
            });
        }
    }
}

/// The RK4 step and, for the adaptive methods, the sample interval when not given, s.
const DEFAULT_DT_S: f64 = 1e-3;

/// The method of `integrator` (`"rk4"` at step `dt`, `"dp54"`, `"implicit"` with the
/// tolerances of `hmmwv run`'s choices), refused where `backend` cannot run it.
fn method(backend: &dyn Backend, integrator: &str, dt: Option<f64>) -> PyResult<Method> {
    let choice: IntegratorChoice = parse_choice("integrator", integrator).map_err(value_error)?;
    if choice == IntegratorChoice::Rk4 {
        return Ok(Method::Rk4 {
            dt: dt.unwrap_or(DEFAULT_DT_S),
        });
    }
    if dt.is_some() {
        return Err(value_error(format!(
            "`dt` applies to integrator=\"rk4\" only; `{integrator}` chooses its own steps from its tolerances"
        )));
    }
    if !is_builtin(backend) {
        return Err(value_error(format!(
            "integrator=\"{integrator}\" needs the model's sizes at compile time: a model \
             loaded from a C library runs with integrator=\"rk4\""
        )));
    }
    Ok(study_method(choice, DEFAULT_DT_S))
}

/// How long, how finely and from where a run goes.
pub struct RunPlan {
    pub spec: RunSpec,
    pub x0: Vec<f64>,
    pub samples: usize,
    /// Its sample times.
    pub span: Span,
    /// Largest |state| before the run counts as diverged (none: only non-finite).
    pub max_abs_state: Option<f64>,
}

impl RunPlan {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        backend: &dyn Backend,
        duration: f64,
        integrator: &str,
        dt: Option<f64>,
        sample: Option<f64>,
        x0: Option<&Bound<'_, PyAny>>,
        max_abs_state: Option<f64>,
    ) -> PyResult<Self> {
        let model: &dyn DynModel = backend;
        let method = method(backend, integrator, dt)?;
        let dt = match method {
            Method::Rk4 { dt } => dt,
            _ => DEFAULT_DT_S,
        };
        let sample = sample.unwrap_or(dt);
        let spec = RunSpec {
            method,
            duration_s: duration,
            sample_s: sample,
        };
        spec.check().map_err(|error| {
            // the Python arguments' names
            let argument = error.field.trim_end_matches("_s");
            value_error(format!(
                "`{argument}` = {} is not allowed: it must be {}",
                error.value, error.allowed
            ))
        })?;
        let span = Span {
            t0: 0.0,
            t1: duration,
            sample_interval: sample,
        };
        let rows = span.last_sample() as f64 + 1.0;
        if rows > MAX_SAMPLES {
            return Err(value_error(format!(
                "`duration` {duration} s at `sample` {sample} s would keep {rows:.3e} samples; at most {MAX_SAMPLES:e} (raise `sample`)"
            )));
        }
        // the adaptive methods' steps end on no sample; RK4's on every one
        let steps = duration / dt.min(sample);
        if matches!(method, Method::Rk4 { .. }) && steps > MAX_STEPS {
            return Err(value_error(format!(
                "`duration` {duration} s at `dt` {dt} s would take {steps:.3e} steps; at most {MAX_STEPS:e}"
            )));
        }
        if let Some(limit) = max_abs_state {
            if !(limit.is_finite() && limit > 0.0) {
                return Err(value_error(format!(
                    "`max_abs_state` = {limit} must be finite and positive"
                )));
            }
        }
        let x0 = match x0 {
            Some(x0) => state_from(model, x0)?,
            None => vec![0.0; model.nx()],
        };
        Ok(Self {
            spec,
            x0,
            samples: rows as usize,
            span,
            max_abs_state,
        })
    }
}

/// A state from an array of `nx` values or a dict of state names (the others 0).
fn state_from(model: &dyn DynModel, value: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let Ok(dict) = value.cast::<PyDict>() else {
        return vector(value, "x0", model.nx());
    };
    let names = model.state_names();
    let mut x = vec![0.0; model.nx()];
    for (key, value) in dict.iter() {
        let name: String = key
            .extract()
            .map_err(|_| value_error("state names must be strings"))?;
        let index = names
            .iter()
            .position(|n| *n == name)
            .ok_or_else(|| value_error(format!("`{name}` is not a state of the model")))?;
        let number: f64 = value
            .extract()
            .map_err(|_| value_error(format!("state `{name}` must be a number")))?;
        if !number.is_finite() {
            return Err(value_error(format!(
                "state `{name}` = {number} is not finite"
            )));
        }
        x[index] = number;
    }
    Ok(x)
}

/// Why a run stopped early: time, state and the message naming the states.
pub struct Stop {
    pub t: f64,
    pub state: Vec<f64>,
    pub message: String,
}

impl Stop {
    /// The stop of a run of `model` on the run-time-sized path.
    fn of_dyn(model: &dyn DynModel, stop: DynStop) -> Self {
        let (t, state) = stop.time_and_state();
        let named: Vec<String> = model
            .state_names()
            .iter()
            .zip(state)
            .map(|(name, value)| format!("{name}={value:.6}"))
            .collect();
        Self {
            t,
            state: state.to_vec(),
            message: format!("{stop}; state: {}", named.join(" ")),
        }
    }
}

/// One run's samples: time, then states, inputs and outputs, column by column.
pub struct Columns {
    pub time: Vec<f64>,
    /// `nx + nu + ny` columns.
    pub signals: Vec<Vec<f64>>,
    /// How the run stopped early, if it did.
    pub stop: Option<Stop>,
}

impl Columns {
    /// `width` empty columns with room for `samples`.
    pub fn with_capacity(width: usize, samples: usize) -> Self {
        Self {
            time: Vec::with_capacity(samples),
            signals: (0..width).map(|_| Vec::with_capacity(samples)).collect(),
            stop: None,
        }
    }
}

/// Runs `backend` as `plan` says with `inputs`: RK4 on the run-time-sized path, the
/// adaptive methods on a built-in model's own type (checked in [`RunPlan::new`]).
pub fn run_columns(backend: &dyn Backend, inputs: &SampledInputs, plan: &RunPlan) -> Columns {
    if !matches!(plan.spec.method, Method::Rk4 { .. }) {
        if let Some(columns) = run_builtin(backend, inputs, plan) {
            return columns;
        }
    }
    let model: &dyn DynModel = backend;
    let width = model.nx() + model.nu() + model.ny();
    let Columns {
        mut time,
        mut signals,
        ..
    } = Columns::with_capacity(width, plan.samples);
    let input_fn = |t: f64, _x: &[f64], u: &mut [f64]| inputs.at(t, u);
    let limit = plan.max_abs_state;
    let diverged = move |_t: f64, x: &[f64]| limit.is_some_and(|l| x.iter().any(|v| v.abs() > l));
    let test: Option<DynDivergenceTest<'_>> = if limit.is_some() {
        Some(&diverged)
    } else {
        None
    };
    let result = run_dyn(
        model,
        &input_fn,
        &plan.x0,
        &plan.spec,
        test,
        &mut |sample| {
            time.push(sample.time_s);
            let values = sample
                .state
                .iter()
                .chain(sample.inputs)
                .chain(sample.outputs);
            for (column, value) in signals.iter_mut().zip(values) {
                column.push(*value);
            }
        },
    );
    let stop = match result {
        Ok(Ok(_)) => None,
        Ok(Err(stop)) => Some(Stop::of_dyn(model, stop)),
        // the plan was checked and x0 has nx values
        Err(error) => unreachable!("{error}"),
    };
    Columns {
        time,
        signals,
        stop,
    }
}

/// The column names: `time`, states, inputs, outputs.
pub fn column_names(model: &dyn DynModel) -> Vec<&'static str> {
    let mut names = vec!["time"];
    names.extend(model.state_names());
    names.extend(model.input_names());
    names.extend(model.output_names());
    names
}

/// The `DivergedError` of a stopped run.
pub fn diverged_error(py: Python<'_>, stop: &Stop, run: Option<usize>) -> PyErr {
    let which = run.map_or(String::new(), |k| format!("run {k}: "));
    let error = DivergedError::new_err(format!("{which}{}", stop.message));
    let value = error.value(py);
    let _ = value.setattr("t", stop.t);
    let _ = value.setattr("state", array1(py, stop.state.clone()));
    let _ = value.setattr("run", run);
    error
}

/// A dict of columns, or a pandas DataFrame when `frame` says so (by default when
/// pandas can be imported).
pub fn table<'py>(
    py: Python<'py>,
    columns: Vec<(&str, Bound<'py, PyAny>)>,
    frame: Option<bool>,
) -> PyResult<Bound<'py, PyAny>> {
    let dict = PyDict::new(py);
    for (name, values) in columns {
        dict.set_item(name, values)?;
    }
    let pandas = match frame {
        Some(false) => None,
        Some(true) => Some(py.import("pandas")?),
        None => py.import("pandas").ok(),
    };
    match pandas {
        Some(pandas) => pandas.getattr("DataFrame")?.call1((dict,)),
        None => Ok(dict.into_any()),
    }
}

impl PyModel {
    /// Integrates the model from `x0` (array or dict of states; zeros by default) for
    /// `duration` s with `integrator`: `"rk4"` at step `dt` (1 ms by default), or the
    /// adaptive `"dp54"` / `"implicit"` (built-in models), sampled every `sample` s
    /// (`dt`, or 1 ms, by default).
    /// `inputs` maps input names to constants or to arrays sampled at `time` (linear
    /// between samples, held outside). Returns the columns `time`, states, inputs and
    /// outputs by name: a pandas DataFrame when pandas is installed (or `frame=True`),
    /// else a dict of arrays. Raises `DivergedError` (with `t` and `state`) when the
    /// state becomes non-finite or some |state| exceeds `max_abs_state`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn run_simulate<'py>(
        &self,
        py: Python<'py>,
        duration: f64,
        integrator: &str,
        dt: Option<f64>,
        sample: Option<f64>,
        x0: Option<&Bound<'py, PyAny>>,
        inputs: Option<&Bound<'py, PyDict>>,
        time: Option<&Bound<'py, PyAny>>,
        max_abs_state: Option<f64>,
        frame: Option<bool>,
    ) -> PyResult<Bound<'py, PyAny>> {
        guarded(|| {
            let model: &dyn DynModel = &*self.backend;
            let plan = RunPlan::new(
                &*self.backend,
                duration,
                integrator,
                dt,
                sample,
                x0,
                max_abs_state,
            )?;
            let inputs = SampledInputs::new(model, inputs, time)?;
            let backend = &self.backend;
            let columns = py.detach(|| run_columns(&**backend, &inputs, &plan));
            if let Some(stop) = &columns.stop {
                return Err(diverged_error(py, stop, None));
            }
            let names = column_names(model);
            let mut out = vec![(names[0], array1(py, columns.time).into_any())];
            for (name, values) in names[1..].iter().zip(columns.signals) {
                out.push((*name, array1(py, values).into_any()));
            }
            table(py, out, frame)
        })
    }

    /// Many runs in one call: every parameter set of `params` (a list of dicts; one
    /// run of the model as it is when `None`) × every input set of `inputs` (a list of
    /// dicts as `simulate` takes, sampled at the common `time`; or one dict), in that
    /// order (parameter sets outer), on `threads` threads (all cores by default) with
    /// the GIL released. Every value is checked before anything runs. Returns a dict:
    /// `time` (one array) and every signal as an array of shape (runs, samples); with
    /// `on_diverged="nan"` a run that stops early is NaN from there on and
    /// `diverged_at` gives its time (NaN for completed runs), with `"raise"` (the
    /// default) the first such run raises `DivergedError` naming it.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn run_simulate_batch<'py>(
        &self,
        py: Python<'py>,
        duration: f64,
        integrator: &str,
        dt: Option<f64>,
        sample: Option<f64>,
        params: Option<&Bound<'py, PyList>>,
        inputs: Option<&Bound<'py, PyAny>>,
        time: Option<&Bound<'py, PyAny>>,
        x0: Option<&Bound<'py, PyAny>>,
        max_abs_state: Option<f64>,
        threads: Option<usize>,
        on_diverged: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        guarded(|| {
            let raise = match on_diverged {
                "raise" => true,
                "nan" => false,
                other => {
                    return Err(value_error(format!(
                        "`on_diverged` = {other:?} must be \"raise\" or \"nan\""
                    )))
                }
            };
            let model: &dyn DynModel = &*self.backend;
            let plan = RunPlan::new(
                &*self.backend,
                duration,
                integrator,
                dt,
                sample,
                x0,
                max_abs_state,
            )?;
            let models = variants(&*self.backend, params)?;
            let input_sets = input_sets(model, inputs, time)?;
            let batch = match threads {
                None => Batch::new(),
                Some(threads) => {
                    Batch::with_threads(threads).map_err(|error| value_error(error.to_string()))?
                }
            };
            let jobs: Vec<(usize, usize)> = (0..models.len())
                .flat_map(|m| (0..input_sets.len()).map(move |i| (m, i)))
                .collect();
            let results = py.detach(|| {
                batch.map(&jobs, |&(m, i)| {
                    run_columns(&*models[m], &input_sets[i], &plan)
                })
            });
            stack(py, model, &plan, results, raise)
        })
    }
}

/// The base model with each parameter set applied (all checked first).
pub fn variants(
    base: &dyn Backend,
    params: Option<&Bound<'_, PyList>>,
) -> PyResult<Vec<Box<dyn Backend>>> {
    let Some(params) = params else {
        return Ok(vec![base.clone_box()]);
    };
    params
        .iter()
        .enumerate()
        .map(|(set, values)| {
            let values = values
                .cast::<PyDict>()
                .map_err(|_| value_error(format!("parameter set {set} is not a dict")))?;
            let mut model = base.clone_box();
            set_params_from(&mut *model, values)
                .map_err(|error| value_error(format!("parameter set {set}: {}", error)))?;
            Ok(model)
        })
        .collect()
}

fn input_sets(
    model: &dyn DynModel,
    inputs: Option<&Bound<'_, PyAny>>,
    time: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<SampledInputs>> {
    let Some(inputs) = inputs else {
        return Ok(vec![SampledInputs::new(model, None, time)?]);
    };
    if let Ok(one) = inputs.cast::<PyDict>() {
        return Ok(vec![SampledInputs::new(model, Some(one), time)?]);
    }
    let list = inputs
        .cast::<PyList>()
        .map_err(|_| value_error("`inputs` must be a dict or a list of dicts"))?;
    list.iter()
        .enumerate()
        .map(|(k, one)| {
            let one = one
                .cast::<PyDict>()
                .map_err(|_| value_error(format!("input set {k} is not a dict")))?;
            SampledInputs::new(model, Some(one), time)
                .map_err(|error| value_error(format!("input set {k}: {error}")))
        })
        .collect()
}

/// The runs' columns stacked into arrays of shape (runs, samples).
pub fn stack<'py>(
    py: Python<'py>,
    model: &dyn DynModel,
    plan: &RunPlan,
    results: Vec<Columns>,
    raise: bool,
) -> PyResult<Bound<'py, PyDict>> {
    if raise {
        if let Some((k, stop)) = results
            .iter()
            .enumerate()
            .find_map(|(k, run)| run.stop.as_ref().map(|stop| (k, stop)))
        {
            return Err(diverged_error(py, stop, Some(k)));
        }
    }
    let runs = results.len();
    let samples = plan.samples;
    let names = column_names(model);
    let out = PyDict::new(py);
    let time = results
        .iter()
        .find(|run| run.stop.is_none())
        .map(|run| run.time.clone())
        .unwrap_or_else(|| {
            (0..samples as u64)
                .map(|k| plan.span.sample_time(k))
                .collect()
        });
    out.set_item("time", array1(py, time))?;
    let diverged_at: Vec<f64> = results
        .iter()
        .map(|run| run.stop.as_ref().map_or(f64::NAN, |stop| stop.t))
        .collect();
    for (c, name) in names[1..].iter().enumerate() {
        let mut values = Vec::with_capacity(runs * samples);
        for run in &results {
            let column = &run.signals[c];
            values.extend_from_slice(&column[..column.len().min(samples)]);
            values.extend(std::iter::repeat_n(
                f64::NAN,
                samples.saturating_sub(column.len()),
            ));
        }
        out.set_item(*name, array2(py, runs, samples, values))?;
    }
    out.set_item("diverged_at", array1(py, diverged_at))?;
    Ok(out)
}
