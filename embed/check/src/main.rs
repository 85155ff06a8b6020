//! `embed-reference --out DIR`: the native runs that `embed/fmu/tests/check-fmu.sh`
//! compares every exported model's FMU (through FMPy) and C library (through
//! `any_model.c`) with. For each model it writes `DIR/<Model>.csv` (time, every state,
//! output and input by name, a row every [`INTERVAL`]) and `DIR/<Model>.json` (the
//! internal RK4 step and the interval).
//!
//! The run is the model's own `Model` implementation stepped by `vehicle::integrate::
//! rk4_step` with the inputs held, at the internal step the FMU's Co-Simulation chooses
//! from the same start (`model_fmu::model::internal_step`), so Co-Simulation must match
//! it to rounding and Model Exchange to the solvers' accuracy. The models are declared
//! once (`tests/models/*.rs`, the template's `src/model.rs`) and included here.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::SVector;
use vehicle::{DynModel, Model};

/// Rows of the reference (the FMU checks' output and communication interval), s.
const INTERVAL: f64 = 0.01;

mod bicycle {
    include!("../../../tests/models/bicycle.rs");
}
mod ride7 {
    include!("../../../tests/models/ride7.rs");
}
mod template {
    include!("../../../templates/my-vehicle/src/model.rs");
}

/// One reference run: start values of states (by name), held inputs, duration.
struct Case {
    start: Vec<(&'static str, f64)>,
    inputs: Vec<(&'static str, f64)>,
    duration: f64,
}

/// The index of `name` in `names`, or what the case got wrong.
fn index(names: &[&str], name: &str, what: &str) -> Result<usize, String> {
    names
        .iter()
        .position(|&n| n == name)
        .ok_or_else(|| format!("the model has no {what} `{name}`"))
}

/// Runs `case` on `model` and writes its CSV and JSON into `out`.
fn reference<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    case: &Case,
    out: &Path,
) -> Result<(), String>
where
    M: Model<NX, NU, NY> + DynModel,
{
    let mut x = SVector::<f64, NX>::zeros();
    let mut u = SVector::<f64, NU>::zeros();
    for &(name, value) in &case.start {
        x[index(&M::STATE_NAMES, name, "state")?] = value;
    }
    for &(name, value) in &case.inputs {
        u[index(&M::INPUT_NAMES, name, "input")?] = value;
    }
    let lambda = model_fmu::model::stiffest_mode(model, 0.0, x.as_slice(), u.as_slice())?;
    let internal = model_fmu::model::internal_step(lambda);
    let substeps = model_fmu::model::substeps(INTERVAL, internal);
    let dt = INTERVAL / substeps;
    let header: Vec<&str> = ["time"]
        .into_iter()
        .chain(M::STATE_NAMES)
        .chain(M::OUTPUT_NAMES)
        .chain(M::INPUT_NAMES)
        .collect();
    let mut csv = header.join(",") + "\n";
    let rows = (case.duration / INTERVAL).round() as u64;
    for row in 0..=rows {
        let t = row as f64 * INTERVAL;
        let y = model.outputs(t, &x, &u);
        let values: Vec<String> = [t]
            .iter()
            .chain(x.iter())
            .chain(y.iter())
            .chain(u.iter())
            .map(|v| format!("{v:?}"))
            .collect();
        csv += &(values.join(",") + "\n");
        for k in 0..substeps as u64 {
            x = rk4_step(&Driven::new(model, &u), t + k as f64 * dt, &x, dt);
        }
        if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "{}: state `{}` became non-finite after t = {t}",
                M::NAME,
                M::STATE_NAMES[bad]
            ));
        }
    }
    let write = |path: PathBuf, text: String| {
        std::fs::write(&path, text).map_err(|error| format!("{}: {error}", path.display()))
    };
    write(out.join(format!("{}.csv", M::NAME)), csv)?;
    write(
        out.join(format!("{}.json", M::NAME)),
        format!("{{\"internal_step\": {dt:?}, \"interval\": {INTERVAL:?}, \"stiffest_mode\": {lambda:?}}}\n"),
    )
}

/// An HMMWV run: 120 km/h, the wheels rolling freely, a -45° handwheel step held from
/// t = 0 with no drive torque (coasting).
fn hmmwv_case(model: &dyn DynModel) -> Case {
    let vx = 120.0 / 3.6;
    let re = model.param_value("re").unwrap_or(f64::NAN);
    let mut start = vec![("vx", vx)];
    for wheel in ["omega_fl", "omega_fr", "omega_rl", "omega_rr"] {
        start.push((wheel, vx / re));
    }
    Case {
        start,
        inputs: vec![("handwheel", (-45.0f64).to_radians())],
        duration: 3.0,
    }
}

fn run(out: &Path) -> Result<(), String> {
    std::fs::create_dir_all(out).map_err(|error| format!("{}: {error}", out.display()))?;
    let published = vehicle::hmmwv::Hmmwv14Published::default();
    reference(&published, &hmmwv_case(&published), out)?;
    let coupled = vehicle::hmmwv::Hmmwv14::default();
    reference(&coupled, &hmmwv_case(&coupled), out)?;
    let bicycle_case = Case {
        start: vec![("vx", 20.0)],
        inputs: vec![("delta", 0.02)],
        duration: 3.0,
    };
    reference(&bicycle::Bicycle::default(), &bicycle_case, out)?;
    let bump = Case {
        start: vec![],
        inputs: vec![("zr_fl", 0.02)],
        duration: 2.0,
    };
    reference(&ride7::Ride7::default(), &bump, out)?;
    let step = Case {
        start: vec![],
        inputs: vec![("zr", 0.05)],
        duration: 2.0,
    };
    reference(&template::MyQuarterCar::default(), &step, out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let [_, flag, out] = args.as_slice() else {
        eprintln!("usage: embed-reference --out DIR");
        return ExitCode::from(2);
    };
    if flag != "--out" {
        eprintln!("usage: embed-reference --out DIR");
        return ExitCode::from(2);
    }
    match run(Path::new(out)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::FAILURE
        }
    }
}
