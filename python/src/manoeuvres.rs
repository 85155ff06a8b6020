//! The HMMWV manoeuvres of `hmmwv run` (`step-steer`, `double-lane-change`, `slalom`,
//! `steer-file`, `iso-lane-change`) with the same options and defaults, each run on
//! `vehicle::hmmwv::study::run_recorded` into the study's CSV recorder
//! ([`HmmwvCsvRecorder`]), whose columns come back as arrays: the signals of the CSV
//! `hmmwv run` writes, value for value. `manoeuvre_batch` runs one manoeuvre over many
//! parameter sets through `vehicle::batch` with the GIL released.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use vehicle::batch::{variants, Batch, ParamOverrides};
use vehicle::hmmwv::study::{
    default_rk4_step, run_recorded, straight_running_state, DriverInputs, HmmwvCsvRecorder,
    RunSettings, SpeedControl, Steering, VehicleModel, CSV_HEADER, NU, NX, NY, SPEED_HOLD_PERIOD_S,
};
use vehicle::hmmwv::{Hmmwv14, Hmmwv14Published};
use vehicle::maneuver::{
    DoubleLaneChange, HandwheelTable, IsoLaneChangeCourse, PurePursuit, Slalom, StepSteer,
    TableSample, DEFAULT_PREDICTION_S, DEFAULT_PREVIEW_S,
};
use vehicle::nalgebra::SVector;
use vehicle::sim::{Method, RunEnd};

use crate::convert::{array1, array2, guarded, value_error};
use crate::model::{param_info, param_value, PyModel};
use crate::runs::table;
use crate::DivergedError;

/// The slalom's cone spacing, m (as `hmmwv run`).
const CONE_SPACING_M: f64 = 18.0;
/// Straight running after the last sample of a steer file, s.
const STEER_FILE_TAIL_S: f64 = 1.0;
/// Straight running after the exit lane of the ISO course, m.
const COURSE_RUN_OUT_M: f64 = 30.0;

/// The steering of a manoeuvre.
enum Manoeuvre {
    Step(StepSteer),
    LaneChange(DoubleLaneChange),
    Slalom(Slalom),
    Table(HandwheelTable<Vec<TableSample>>),
    Course(PurePursuit<IsoLaneChangeCourse>),
}

impl Manoeuvre {
    fn steering(&self) -> Steering<'_> {
        match self {
            Self::Step(step) => Steering::Profile(step),
            Self::LaneChange(lane_change) => Steering::Profile(lane_change),
            Self::Slalom(slalom) => Steering::Profile(slalom),
            Self::Table(table) => Steering::Profile(table),
            Self::Course(driver) => Steering::Pose(driver),
        }
    }

    fn default_duration_s(&self, speed_mps: f64) -> f64 {
        match self {
            Self::Step(_) | Self::LaneChange(_) => 10.0,
            Self::Slalom(slalom) => slalom.end_s() + 1.0,
            Self::Table(table) => {
                table.samples().last().map_or(0.0, |s| s.time_s) + STEER_FILE_TAIL_S
            }
            Self::Course(driver) => (driver.path.end_m() + COURSE_RUN_OUT_M) / speed_mps,
        }
    }
}

/// The options of `hmmwv run`, as Python passes them.
pub struct Options {
    pub name: String,
    pub speed_kmh: Option<f64>,
    pub handwheel_deg: Option<f64>,
    pub steer_file: Option<std::path::PathBuf>,
    pub preview_s: Option<f64>,
    pub prediction_s: Option<f64>,
    pub course_scale: Option<f64>,
    pub duration: Option<f64>,
    pub dt: Option<f64>,
    pub sample: f64,
    pub integrator: String,
    pub speed_control: String,
    pub max_sideslip_deg: f64,
}

/// A manoeuvre ready to run on model `M`.
struct Plan {
    manoeuvre: Manoeuvre,
    speed_mps: f64,
    hold: bool,
    settings: RunSettings,
}

fn finite_positive(name: &str, value: f64) -> PyResult<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(value_error(format!(
            "`{name}` = {value} must be finite and positive"
        )))
    }
}

impl Plan {
    fn new<M: VehicleModel>(model: &M, options: &Options) -> PyResult<Self> {
        let name = options.name.as_str();
        let speed_kmh = options
            .speed_kmh
            .unwrap_or(if name == "slalom" { 50.0 } else { 120.0 });
        let speed_mps = finite_positive("speed_kmh", speed_kmh)? / 3.6;
        let only = |given: bool, option: &str, manoeuvre: &str| {
            if given && name != manoeuvre {
                Err(value_error(format!(
                    "`{option}` is only used by the `{manoeuvre}` manoeuvre"
                )))
            } else {
                Ok(())
            }
        };
        only(options.steer_file.is_some(), "steer_file", "steer-file")?;
        let course_option = options.preview_s.is_some()
            || options.prediction_s.is_some()
            || options.course_scale.is_some();
        only(
            course_option,
            "preview_s/prediction_s/course_scale",
            "iso-lane-change",
        )?;
        let amplitude = options.handwheel_deg;
        if let Some(amplitude) = amplitude {
            if !amplitude.is_finite() {
                return Err(value_error(format!(
                    "`handwheel_deg` = {amplitude} is not finite"
                )));
            }
            if name == "steer-file" || name == "iso-lane-change" {
                return Err(value_error(format!(
                    "`handwheel_deg` does not apply to `{name}`"
                )));
            }
        }
        let manoeuvre = match name {
            "step-steer" => Manoeuvre::Step(StepSteer {
                amplitude_deg: amplitude.unwrap_or(-90.0),
                ..StepSteer::default()
            }),
            "double-lane-change" => Manoeuvre::LaneChange(DoubleLaneChange {
                amplitude_deg: amplitude.unwrap_or(30.0),
                ..DoubleLaneChange::default()
            }),
            "slalom" => Manoeuvre::Slalom(Slalom::for_cone_spacing(
                amplitude.unwrap_or(60.0),
                speed_mps,
                CONE_SPACING_M,
            )),
            "steer-file" => {
                let path = options
                    .steer_file
                    .as_ref()
                    .ok_or_else(|| value_error("`steer-file` needs `steer_file`"))?;
                let table = HandwheelTable::from_csv_file(path)
                    .map_err(|error| value_error(format!("{}: {error}", path.display())))?;
                Manoeuvre::Table(table)
            }
            "iso-lane-change" => {
                let course = IsoLaneChangeCourse {
                    length_scale: finite_positive(
                        "course_scale",
                        options.course_scale.unwrap_or(1.0),
                    )?,
                    ..IsoLaneChangeCourse::default()
                };
                Manoeuvre::Course(PurePursuit::new(
                    course,
                    model.steering_geometry(),
                    finite_positive("preview_s", options.preview_s.unwrap_or(DEFAULT_PREVIEW_S))?,
                    options.prediction_s.unwrap_or(DEFAULT_PREDICTION_S),
                ))
            }
            other => {
                return Err(value_error(format!(
                    "no manoeuvre `{other}`; the manoeuvres are step-steer, double-lane-change, slalom, steer-file, iso-lane-change"
                )))
            }
        };
        let hold = match options.speed_control.as_str() {
            "hold" => true,
            "coast" => false,
            other => {
                return Err(value_error(format!(
                    "`speed_control` = {other:?} must be \"hold\" or \"coast\""
                )))
            }
        };
        let sample = finite_positive("sample", options.sample)?;
        let method = match (options.integrator.as_str(), options.dt) {
            ("rk4", Some(dt)) => {
                let dt = finite_positive("dt", dt)?;
                if dt > sample {
                    return Err(value_error(format!(
                        "`dt` {dt} s is longer than `sample` {sample} s; use dt <= sample"
                    )));
                }
                if hold && dt > SPEED_HOLD_PERIOD_S {
                    return Err(value_error(format!(
                        "`dt` {dt} s is longer than the speed hold's {SPEED_HOLD_PERIOD_S} s period"
                    )));
                }
                Method::Rk4 { dt }
            }
            ("rk4", None) => {
                let dt = default_rk4_step(model, speed_mps)
                    .map_err(|error| value_error(format!("choosing the RK4 step: {error}")))?;
                Method::Rk4 { dt: dt.min(sample) }
            }
            ("dp54", None) => Method::DP54_DEFAULT,
            ("implicit", None) => Method::IMPLICIT_DEFAULT,
            ("dp54" | "implicit", Some(_)) => {
                return Err(value_error(
                    "`dt` applies to integrator=\"rk4\" only; the others choose their steps",
                ))
            }
            (other, _) => {
                return Err(value_error(format!(
                    "`integrator` = {other:?} must be \"rk4\", \"dp54\" or \"implicit\""
                )))
            }
        };
        let duration_s = match options.duration {
            Some(duration) => finite_positive("duration", duration)?,
            None => manoeuvre.default_duration_s(speed_mps),
        };
        let max_sideslip_deg = finite_positive("max_sideslip_deg", options.max_sideslip_deg)?;
        let settings = RunSettings {
            method,
            duration_s,
            sample_s: sample,
            max_sideslip_rad: max_sideslip_deg.to_radians(),
        };
        settings
            .spec()
            .check()
            .map_err(|error| value_error(error.to_string()))?;
        let step = match method {
            Method::Rk4 { dt } => dt,
            // the adaptive methods' steps are bounded below by the time resolution
            _ => sample,
        };
        if duration_s / step > crate::runs::MAX_STEPS {
            return Err(value_error(format!(
                "`duration` {duration_s} s would take more than {:e} steps",
                crate::runs::MAX_STEPS
            )));
        }
        if duration_s / sample > 2e6 {
            return Err(value_error(format!(
                "`duration` {duration_s} s at `sample` {sample} s would keep more than 2e6 samples"
            )));
        }
        Ok(Self {
            manoeuvre,
            speed_mps,
            hold,
            settings,
        })
    }
}

/// One run: the study CSV's text and, if it stopped early, the time and state.
struct Outcome {
    csv: Vec<u8>,
    stop: Option<(f64, SVector<f64, NX>, String)>,
}

fn run_one<M: VehicleModel>(model: &M, plan: &Plan) -> Outcome {
    let speed = if plan.hold {
        SpeedControl::hold(plan.speed_mps, 0.0)
    } else {
        SpeedControl::Coast
    };
    let mut driver = DriverInputs::<M>::with_steering(plan.manoeuvre.steering(), speed);
    let x0 = straight_running_state(model, plan.speed_mps);
    let mut csv = Vec::new();
    let mut recorder = HmmwvCsvRecorder::<_, M>::new(&mut csv, plan.settings.sample_s);
    let report = run_recorded(model, &mut driver, x0, &plan.settings, None, &mut recorder);
    drop(recorder);
    let stop = match report.map(|report| report.end) {
        Ok(RunEnd::Diverged(error)) => {
            let t = vehicle::sim::error_time(&error);
            let state = match &error {
                vehicle::integrate::IntegrationError::NonFiniteState { state, .. }
                | vehicle::integrate::IntegrationError::Diverged { state, .. }
                | vehicle::integrate::IntegrationError::StepSizeTooSmall { state, .. }
                | vehicle::integrate::IntegrationError::SingularIterationMatrix { state, .. } => {
                    *state
                }
                vehicle::integrate::IntegrationError::InvalidSpan { .. } => SVector::zeros(),
            };
            Some((
                t,
                state,
                vehicle::sim::describe_stop::<M, NX, NU, NY>(&error),
            ))
        }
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

/// The model of a `PyModel` as an HMMWV, for `body`.
macro_rules! with_hmmwv {
    ($model:expr, $m:ident => $body:expr) => {{
        let any = $model.backend.as_any();
        if let Some($m) = any.downcast_ref::<Hmmwv14Published>() {
            $body
        } else if let Some($m) = any.downcast_ref::<Hmmwv14>() {
            $body
        } else {
            Err(value_error(format!(
                "the manoeuvres of `hmmwv run` need an HMMWV model, not `{}`",
                $model.backend.name()
            )))
        }
    }};
}

fn diverged<'py>(
    py: Python<'py>,
    stop: &(f64, SVector<f64, NX>, String),
    run: Option<usize>,
) -> PyErr {
    let which = run.map_or(String::new(), |k| format!("run {k}: "));
    let error = DivergedError::new_err(format!("{which}{}", stop.2));
    let value = error.value(py);
    let _ = value.setattr("t", stop.0);
    let _ = value.setattr("state", array1(py, stop.1.as_slice().to_vec()));
    let _ = value.setattr("run", run);
    error
}

/// Runs manoeuvre `options.name` on `model` (an HMMWV): the CSV's columns.
pub fn manoeuvre<'py>(
    py: Python<'py>,
    model: &PyModel,
    options: &Options,
    frame: Option<bool>,
) -> PyResult<Bound<'py, PyAny>> {
    guarded(|| {
        with_hmmwv!(model, m => {
            let plan = Plan::new(m, options)?;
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

/// Runs manoeuvre `options.name` on `model` with each parameter set of `params`:
/// every CSV column stacked to (runs, samples), NaN after a run's early stop, and
/// `diverged_at` (NaN for completed runs).
pub fn manoeuvre_batch<'py>(
    py: Python<'py>,
    model: &PyModel,
    options: &Options,
    params: &Bound<'py, PyList>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let mut sets: Vec<ParamOverrides> = Vec::new();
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
        let batch = match threads {
            None => Batch::new(),
            Some(threads) => {
                Batch::with_threads(threads).map_err(|error| value_error(error.to_string()))?
            }
        };
        with_hmmwv!(model, m => {
            let plan = Plan::new(m, options)?;
            let models = variants(m, &sets).map_err(|error| value_error(error.to_string()))?;
            let outcomes = py.detach(|| batch.map(&models, |one| run_one(one, &plan)));
            let samples = plan.settings.duration_s / plan.settings.sample_s;
            let samples = (samples - 1e-9).ceil() as usize + 1;
            let runs = outcomes.len();
            let parsed: Vec<Vec<Vec<f64>>> = outcomes.iter().map(|o| columns(&o.csv)).collect();
            let out = PyDict::new(py);
            for (c, name) in CSV_HEADER.iter().enumerate() {
                let mut values = Vec::with_capacity(runs * samples);
                for run in &parsed {
                    let column = &run[c];
                    values.extend_from_slice(&column[..column.len().min(samples)]);
                    values.extend(std::iter::repeat_n(f64::NAN, samples.saturating_sub(column.len())));
                }
                out.set_item(*name, array2(py, runs, samples, values))?;
            }
            let diverged_at: Vec<f64> = outcomes
                .iter()
                .map(|o| o.stop.as_ref().map_or(f64::NAN, |stop| stop.0))
                .collect();
            out.set_item("diverged_at", array1(py, diverged_at))?;
            Ok(out)
        })
    })
}
