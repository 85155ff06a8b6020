//! `hmmwv trim` and `hmmwv test NAME` (`iso4138`, `iso7401`, `sine-dwell`): the generic handling procedures of
//! `vehicle::handling` on the chosen HMMWV variant (its roles are declared in
//! `vehicle::hmmwv`), metrics printed and written as CSV/TOML/PNG side by side.

use vehicle::cli::{println, Failure, OutputPaths};
use vehicle::handling::{
    sine_dwell, steady_state_circle, step_steer, trim, CircleSpec, Handling, Report, SineDwellSpec,
    StepSteerError, StepSteerSpec, TrimSpec, TrimTarget, STANDARD_GRAVITY,
};
use vehicle::hmmwv::study::{VehicleModel, NU, NX, NY};
use vehicle::nalgebra::SVector;

use crate::cli::{Iso4138Args, Iso7401Args, SineDwellArgs, TestArgs, TestName, TrimArgs};
use crate::models::{load_model, with_model};

/// Runs `hmmwv trim`.
pub fn trim_command(args: &TrimArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => trim_of::<M>(args))
}

fn trim_of<M: VehicleModel + Handling<NX, NU, NY>>(args: &TrimArgs) -> Result<(), Failure> {
    let model: M = load_model::<M>(&args.params)?.model;
    let speed = args.speed / 3.6;
    let target = match (args.lateral_accel_g, args.radius) {
        (Some(g), None) => TrimTarget::LateralAccel(g * STANDARD_GRAVITY),
        (None, Some(radius)) => TrimTarget::Radius(radius),
        _ => {
            return Err(Failure::BadInput(
                "trim: give one of --lateral-accel-g and --radius".to_owned(),
            ))
        }
    };
    let spec = TrimSpec { speed, target };
    let found = trim(
        &model,
        &spec,
        model.straight_running(speed),
        SVector::zeros(),
    )
    .map_err(|error| Failure::Unmet(error.to_string()))?;
    let report = Report {
        title: format!("{}: steady cornering trim at {} km/h", M::NAME, args.speed),
        metrics: found.metrics(&model),
        columns: Vec::new(),
        rows: Vec::new(),
        plot_x: (0, String::new()),
        plot_y: Vec::new(),
    };
    println(&report)?;
    if let Some(path) = &args.out {
        if path.extension().is_none_or(|extension| extension != "toml") {
            return Err(Failure::BadInput(format!(
                "--out `{}`: the trim is written as TOML; the path must end in `.toml`",
                path.display()
            )));
        }
        std::fs::write(path, report.metrics_toml())
            .map_err(|error| Failure::Io(format!("`{}`: {error}", path.display())))?;
        println(format_args!("trim: {}", path.display()))?;
    }
    Ok(())
}

/// Runs `hmmwv test NAME`.
pub fn test_command(args: &TestArgs) -> Result<(), Failure> {
    match &args.test {
        TestName::Iso4138(test) => with_model!(test.model.model, M => iso4138::<M>(test)),
        TestName::Iso7401(test) => with_model!(test.model.model, M => iso7401::<M>(test)),
        TestName::SineDwell(test) => with_model!(test.model.model, M => sine_dwell_of::<M>(test)),
    }
}

fn iso4138<M: VehicleModel + Handling<NX, NU, NY>>(args: &Iso4138Args) -> Result<(), Failure> {
    let model: M = load_model::<M>(&args.params)?.model;
    let paths = OutputPaths::for_csv("--out", &args.out)?;
    let spec = CircleSpec {
        speed: args.speed / 3.6,
        step: args.step_g * STANDARD_GRAVITY,
        max_lateral_accel: args.max_g * STANDARD_GRAVITY,
    };
    let circle =
        steady_state_circle(&model, &spec).map_err(|error| Failure::Unmet(error.to_string()))?;
    write_report(&circle.report(M::NAME, &spec), &paths)
}

fn iso7401<M: VehicleModel + Handling<NX, NU, NY>>(args: &Iso7401Args) -> Result<(), Failure> {
    let model: M = load_model::<M>(&args.params)?.model;
    let paths = OutputPaths::for_csv("--out", &args.out)?;
    let spec = StepSteerSpec {
        speed: args.speed / 3.6,
        lateral_accel: args.lateral_accel,
        steer_rate: args.steer_rate_deg_s.to_radians(),
        start: STEP_START_S,
        duration: args.duration,
        dt: args.dt,
    };
    let step = step_steer(&model, &spec).map_err(|error| match error {
        StepSteerError::Run(_) => Failure::Diverged(error.to_string()),
        _ => Failure::Unmet(error.to_string()),
    })?;
    write_report(&step.report(M::NAME, &spec), &paths)
}

fn sine_dwell_of<M: VehicleModel + Handling<NX, NU, NY>>(
    args: &SineDwellArgs,
) -> Result<(), Failure> {
    let model: M = load_model::<M>(&args.params)?.model;
    let paths = OutputPaths::for_csv("--out", &args.out)?;
    let multiples = if args.multiples.is_empty() {
        (3..=13).map(|k| 0.5 * f64::from(k)).collect()
    } else {
        args.multiples.clone()
    };
    let spec = SineDwellSpec {
        speed: args.speed / 3.6,
        multiples,
        gvwr_kg: args.gvwr_kg,
        dt: args.dt,
    };
    let test = sine_dwell(&model, &spec).map_err(|error| Failure::Unmet(error.to_string()))?;
    write_report(&test.report(M::NAME, &spec), &paths)
}

/// Straight running before the step, s.
const STEP_START_S: f64 = 0.5;

/// Prints `report` and writes its CSV, TOML and PNG.
fn write_report(report: &Report, paths: &OutputPaths) -> Result<(), Failure> {
    println(report)?;
    let [csv, toml, png] = report
        .write(&paths.csv)
        .map_err(|error| Failure::Io(error.to_string()))?;
    println(format_args!(
        "curve: {}, metrics: {}, plot: {}",
        csv.display(),
        toml.display(),
        png.display()
    ))
}
