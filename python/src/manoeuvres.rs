//! The HMMWV manoeuvres of `hmmwv run`, every one with every option: Python's keyword
//! arguments converted to the library's [`ManoeuvreOptions`] (named by the library's
//! option table, [`vehicle::hmmwv::study::OPTIONS`]), the run planned by
//! [`Plan`] exactly as `hmmwv run` plans it (same defaults, ranges and checks, the
//! messages naming the Python keywords) and run into the study's CSV recorder
//! ([`HmmwvCsvRecorder`]), whose columns come back as arrays: the signals of the CSV
//! `hmmwv run` writes, value for value. `manoeuvre_batch` runs one manoeuvre over many
//! parameter sets through `vehicle::batch` with the GIL released, each run planned on
//! its own parameters as each run of `hmmwv sweep` is.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};

use vehicle::batch::{variants, Batch, ParamOverrides};
use vehicle::hmmwv::study::{
    choice_names, parse_choice, HmmwvCsvRecorder, Manoeuvre, ManoeuvreOptions, OptionName, Plan,
    Spelling, TireChoice, VehicleModel, CSV_HEADER, NU, NX, NY, OPTIONS,
};
use vehicle::hmmwv::{Hmmwv14, Hmmwv14Published};
use vehicle::nalgebra::SVector;
use vehicle::sim::RunEnd;
use vehicle::Model;

use crate::convert::{array1, array2, guarded, value_error};
use crate::model::{param_info, param_value, PyModel};
use crate::runs::table;
use crate::static_run::error_state;
use crate::DivergedError;

/// The manoeuvre `name` with the options of `kwargs` (Python keywords; `None` is the
/// default), and the tire choice of `tire=`.
pub fn options(
    name: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<(ManoeuvreOptions, Option<TireChoice>)> {
    let manoeuvre = parse_choice::<Manoeuvre>("name", name).map_err(|_| {
        value_error(format!(
            "no manoeuvre `{name}`; the manoeuvres are {}",
            choice_names::<Manoeuvre>().join(", ")
        ))
    })?;
    let mut options = ManoeuvreOptions::new(manoeuvre);
    let mut tire = None;
    for (key, value) in kwargs.into_iter().flat_map(|d| d.iter()) {
        let keyword: String = key.extract()?;
        if value.is_none() {
            continue;
        }
        if keyword == "tire" {
            let text: String = value
                .extract()
                .map_err(|_| value_error("`tire` must be a tire choice's name"))?;
            tire = Some(parse_choice::<TireChoice>("tire", &text).map_err(value_error)?);
            continue;
        }
        let option = Spelling::option_of_keyword(&keyword).ok_or_else(|| {
            let known: Vec<&str> = OPTIONS.iter().map(|row| row.2).collect();
            PyTypeError::new_err(format!(
                "unexpected keyword argument `{keyword}`; the options are {}, tire",
                known.join(", ")
            ))
        })?;
        set_option(&mut options, option, &keyword, &value)?;
    }
    Ok((options, tire))
}

/// Sets `option` (given as `keyword`) to `value`.
fn set_option(
    options: &mut ManoeuvreOptions,
    option: OptionName,
    keyword: &str,
    value: &Bound<'_, PyAny>,
) -> PyResult<()> {
    use OptionName as O;
    let number = || -> PyResult<f64> {
        value
            .extract::<f64>()
            .map_err(|_| value_error(format!("`{keyword}` must be a number")))
    };
    let text = || -> PyResult<String> {
        value
            .extract::<String>()
            .map_err(|_| value_error(format!("`{keyword}` must be a string")))
    };
    match option {
        O::Speed => options.speed_kmh = Some(number()?),
        O::HandwheelDeg => options.handwheel_deg = Some(number()?),
        O::PreviewS => options.preview_s = Some(number()?),
        O::PredictionS => options.prediction_s = Some(number()?),
        O::CourseScale => options.course_scale = Some(number()?),
        O::Duration => options.duration_s = Some(number()?),
        O::Dt => options.dt_s = Some(number()?),
        O::Sample => options.sample_s = number()?,
        O::BrakeAt => options.brake_at_s = Some(number()?),
        O::BrakeTorqueFront => options.brake_torque_front_nm = Some(number()?),
        O::BrakeTorqueRear => options.brake_torque_rear_nm = Some(number()?),
        O::MaxSideslipDeg => options.max_sideslip_deg = number()?,
        O::SteerFile => {
            options.steer_file = Some(
                value
                    .extract()
                    .map_err(|_| value_error(format!("`{keyword}` must be a path")))?,
            )
        }
        O::Integrator => {
            options.integrator = Some(parse_choice(keyword, &text()?).map_err(value_error)?)
        }
        O::SpeedControl => {
            options.speed_control = parse_choice(keyword, &text()?).map_err(value_error)?
        }
        O::RoadMu => options.road_mu = Some(road_mu_text(keyword, value)?),
    }
    Ok(())
}

/// `road_mu` as `hmmwv run --road-mu` takes it: a number (uniform), a pair
/// `(left, right)` (split-μ), or a string / path (`"0.9:0.3"`, a CSV file).
fn road_mu_text(keyword: &str, value: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(text) = value.cast::<PyString>() {
        return Ok(text.to_cow()?.into_owned());
    }
    if let Ok(pair) = value.cast::<PyTuple>() {
        let (left, right): (f64, f64) = pair
            .extract()
            .map_err(|_| value_error(format!("`{keyword}` as a pair is (left, right) μ")))?;
        return Ok(format!("{left}:{right}"));
    }
    if let Ok(mu) = value.extract::<f64>() {
        return Ok(mu.to_string());
    }
    let path: std::path::PathBuf = value.extract().map_err(|_| {
        value_error(format!(
            "`{keyword}` must be a number, a (left, right) pair, a string or a path"
        ))
    })?;
    Ok(path.to_string_lossy().into_owned())
}

/// One run: the study CSV's text and, if it stopped early, the time and state.
struct Outcome {
    csv: Vec<u8>,
    stop: Option<(f64, SVector<f64, NX>, String)>,
}

fn run_one<M: VehicleModel>(model: &M, plan: &Plan) -> Outcome {
    let mut csv = Vec::new();
    let mut recorder = HmmwvCsvRecorder::<_, M>::new(&mut csv, plan.settings.sample_s);
    let report = plan.run_recorded(model, None, &mut recorder);
    drop(recorder);
    let stop = match report.map(|report| report.end) {
        Ok(RunEnd::Diverged(error)) => Some((
            vehicle::sim::error_time(&error),
            error_state(&error),
            vehicle::sim::describe_stop::<M, NX, NU, NY>(&error),
        )),
        Ok(_) => None,
        // the spec was checked in Plan::new
        Err(error) => Some((0.0, SVector::zeros(), error.to_string())),
    };
    Outcome { csv, stop }
}

/// The CSV's columns: names from its header, values parsed (the CSV's shortest
/// round-trip text gives the very values written).
fn columns(csv: &[u8]) -> Vec<Vec<f64>> {
    let text = String::from_utf8_lossy(csv);
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); CSV_HEADER.len()];
    for line in text.lines().skip(1) {
        for (column, field) in columns.iter_mut().zip(line.split(',')) {
            column.push(field.parse().unwrap_or(f64::NAN));
        }
    }
    columns
}

/// The model of a `PyModel` as an HMMWV (a copy with the tire choice applied), for
/// `body`.
macro_rules! with_hmmwv {
    ($model:expr, $tire:expr, $m:ident => $body:expr) => {{
        let any = $model.backend.as_any();
        if let Some(m) = any.downcast_ref::<Hmmwv14Published>() {
            let $m = &with_tire(m, $tire)?;
            $body
        } else if let Some(m) = any.downcast_ref::<Hmmwv14>() {
            let $m = &with_tire(m, $tire)?;
            $body
        } else {
            Err(value_error(format!(
                "the manoeuvres of `hmmwv run` need an HMMWV model, not `{}`",
                $model.backend.name()
            )))
        }
    }};
}

/// `model` with the tire law and coefficients of `tire`, as `hmmwv run --tire` sets
/// them.
fn with_tire<M: VehicleModel>(model: &M, tire: Option<TireChoice>) -> PyResult<M> {
    let mut model = model.clone();
    if let Some(tire) = tire {
        for (name, value) in tire.values() {
            Model::set_param(&mut model, name, value)
                .map_err(|error| value_error(format!("`tire`: {name}: {error}")))?;
        }
    }
    Ok(model)
}

fn diverged(py: Python<'_>, stop: &(f64, SVector<f64, NX>, String), run: Option<usize>) -> PyErr {
    let which = run.map_or(String::new(), |k| format!("run {k}: "));
    let error = DivergedError::new_err(format!("{which}{}", stop.2));
    let value = error.value(py);
    let _ = value.setattr("t", stop.0);
    let _ = value.setattr("state", array1(py, stop.1.as_slice().to_vec()));
    let _ = value.setattr("run", run);
    error
}

/// Runs manoeuvre `name` with `kwargs` on `model` (an HMMWV): the CSV's columns.
pub fn manoeuvre<'py>(
    py: Python<'py>,
    model: &PyModel,
    name: &str,
    kwargs: Option<&Bound<'py, PyDict>>,
    frame: Option<bool>,
) -> PyResult<Bound<'py, PyAny>> {
    guarded(|| {
        let (options, tire) = options(name, kwargs)?;
        with_hmmwv!(model, tire, m => {
            let plan = Plan::new(&options, m, Spelling::Keywords).map_err(value_error)?;
            let outcome = py.detach(|| run_one(m, &plan));
            let data: Vec<(&str, Bound<'py, PyAny>)> = CSV_HEADER
                .iter()
                .zip(columns(&outcome.csv))
                .map(|(name, values)| (*name, array1(py, values).into_any()))
                .collect();
            let data = table(py, data, frame)?;
            if let Some(stop) = &outcome.stop {
                let error = diverged(py, stop, None);
                let _ = error.value(py).setattr("columns", data);
                return Err(error);
            }
            Ok(data)
        })
    })
}

/// The parameter sets of `params` (a list of dicts), every value checked.
fn parameter_sets(model: &PyModel, params: &Bound<'_, PyList>) -> PyResult<Vec<ParamOverrides>> {
    let mut sets = Vec::new();
    for (k, set) in params.iter().enumerate() {
        let set = set
            .cast::<PyDict>()
            .map_err(|_| value_error(format!("parameter set {k} is not a dict")))?;
        let mut overrides = Vec::new();
        for (key, value) in set.iter() {
            let name: String = key
                .extract()
                .map_err(|_| value_error("parameter names must be strings"))?;
            let info = param_info(&*model.backend, &name)
                .map_err(|error| value_error(format!("parameter set {k}: {error}")))?;
            let number = param_value(info, &value)
                .map_err(|error| value_error(format!("parameter set {k}: {error}")))?;
            overrides.push((name, number));
        }
        sets.push(overrides);
    }
    Ok(sets)
}

/// Runs manoeuvre `name` with `kwargs` on `model` with each parameter set of `params`:
/// every CSV column stacked to (runs, samples), NaN after a run's early stop, and
/// `diverged_at` (NaN for runs that did not diverge).
pub fn manoeuvre_batch<'py>(
    py: Python<'py>,
    model: &PyModel,
    name: &str,
    params: &Bound<'py, PyList>,
    threads: Option<usize>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let (options, tire) = options(name, kwargs)?;
        let sets = parameter_sets(model, params)?;
        let batch = match threads {
            None => Batch::new(),
            Some(threads) => {
                Batch::with_threads(threads).map_err(|error| value_error(error.to_string()))?
            }
        };
        with_hmmwv!(model, tire, m => {
            // every option is checked on the base model before anything runs
            let base = Plan::new(&options, m, Spelling::Keywords).map_err(value_error)?;
            let models = variants(m, &sets).map_err(|error| value_error(error.to_string()))?;
            let outcomes = py.detach(|| {
                batch.map(&models, |one| {
                    Plan::new(&options, one, Spelling::Keywords).map(|plan| run_one(one, &plan))
                })
            });
            let samples = base.samples();
            let runs = outcomes.len();
            let mut parsed = Vec::with_capacity(runs);
            let mut diverged_at = Vec::with_capacity(runs);
            for (k, outcome) in outcomes.into_iter().enumerate() {
                let outcome =
                    outcome.map_err(|error| value_error(format!("run {k}: {error}")))?;
                diverged_at.push(outcome.stop.as_ref().map_or(f64::NAN, |stop| stop.0));
                parsed.push(columns(&outcome.csv));
            }
            let out = PyDict::new(py);
            for (c, name) in CSV_HEADER.iter().enumerate() {
                let mut values = Vec::with_capacity(runs * samples);
                for run in &parsed {
                    let column = &run[c];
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
        })
    })
}
