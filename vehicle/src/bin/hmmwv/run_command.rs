//! `hmmwv run`: one manoeuvre with the options of the command line.

use std::path::PathBuf;

use vehicle::maneuver::{
    DoubleLaneChange, HandwheelTable, IsoLaneChangeCourse, PurePursuit, Slalom, StepSteer,
    TableSample, DEFAULT_PREDICTION_S, DEFAULT_PREVIEW_S,
};
use vehicle::sim::{
    default_rk4_step, lane_excursions, plot_course_png, Method, RunOutcome, RunSettings,
    VehicleModel,
};

use crate::cli::{IntegratorChoice, Manoeuvre, RunArgs, SpeedControlChoice};
use crate::failure::Failure;
use crate::models::{load_model, with_model};
use crate::output::{outln, run_and_write, stop_summary, Setup};

/// The slalom's cone spacing, m (§5.3).
const CONE_SPACING_M: f64 = 18.0;
/// Straight running after the last sample of a steer file, s.
const STEER_FILE_TAIL_S: f64 = 1.0;
/// Straight running after the exit lane of the ISO course, m.
const COURSE_RUN_OUT_M: f64 = 30.0;

/// The steering chosen on the command line.
enum Steering {
    Step(StepSteer),
    LaneChange(DoubleLaneChange),
    Slalom(Slalom),
    Table(HandwheelTable<Vec<TableSample>>),
    Course(PurePursuit<IsoLaneChangeCourse>),
}

impl Steering {
    fn driver_steering(&self) -> vehicle::sim::Steering<'_> {
        use vehicle::sim::Steering::{Pose, Profile};
        match self {
            Self::Step(step) => Profile(step),
            Self::LaneChange(lane_change) => Profile(lane_change),
            Self::Slalom(slalom) => Profile(slalom),
            Self::Table(table) => Profile(table),
            Self::Course(driver) => Pose(driver),
        }
    }

    /// How long the manoeuvre runs at `speed_mps` when `--duration` is not given, s.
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

/// Refuses `flag` unless the manoeuvre is `only_for`.
fn only_for(args: &RunArgs, given: bool, flag: &str, only_for: Manoeuvre) -> Result<(), Failure> {
    if given && args.manoeuvre != only_for {
        return Err(Failure::BadInput(format!(
            "{flag} is only used by the `{}` manoeuvre",
            manoeuvre_name(only_for)
        )));
    }
    Ok(())
}

fn steering<M: VehicleModel>(
    args: &RunArgs,
    model: &M,
    speed_mps: f64,
) -> Result<Steering, Failure> {
    let amplitude = args.handwheel_deg;
    only_for(
        args,
        args.steer_file.is_some(),
        "--steer-file",
        Manoeuvre::SteerFile,
    )?;
    let course_flag =
        args.preview_s.is_some() || args.prediction_s.is_some() || args.course_scale.is_some();
    only_for(
        args,
        course_flag,
        "--preview-s/--prediction-s/--course-scale",
        Manoeuvre::IsoLaneChange,
    )?;
    Ok(match args.manoeuvre {
        Manoeuvre::StepSteer => Steering::Step(StepSteer {
            amplitude_deg: amplitude.unwrap_or(-90.0),
            ..StepSteer::default()
        }),
        Manoeuvre::DoubleLaneChange => Steering::LaneChange(DoubleLaneChange {
            amplitude_deg: amplitude.unwrap_or(30.0),
            ..DoubleLaneChange::default()
        }),
        Manoeuvre::Slalom => Steering::Slalom(Slalom::for_cone_spacing(
            amplitude.unwrap_or(60.0),
            speed_mps,
            CONE_SPACING_M,
        )),
        Manoeuvre::SteerFile => {
            if amplitude.is_some() {
                return Err(Failure::BadInput(
                    "--handwheel-deg does not apply to `steer-file`; the file gives the angle"
                        .into(),
                ));
            }
            let path = args
                .steer_file
                .as_ref()
                .ok_or_else(|| Failure::BadInput("`steer-file` needs --steer-file FILE".into()))?;
            let table = HandwheelTable::from_csv_file(path)
                .map_err(|error| Failure::BadInput(format!("{}: {error}", path.display())))?;
            Steering::Table(table)
        }
        Manoeuvre::IsoLaneChange => {
            if amplitude.is_some() {
                return Err(Failure::BadInput(
                    "--handwheel-deg does not apply to `iso-lane-change`; the driver steers".into(),
                ));
            }
            let course = IsoLaneChangeCourse {
                length_scale: args.course_scale.unwrap_or(1.0),
                ..IsoLaneChangeCourse::default()
            };
            Steering::Course(PurePursuit::new(
                course,
                model.steering_geometry(),
                args.preview_s.unwrap_or(DEFAULT_PREVIEW_S),
                args.prediction_s.unwrap_or(DEFAULT_PREDICTION_S),
            ))
        }
    })
}

/// The integration method of a command-line choice (`dt` for RK4).
pub fn method(choice: IntegratorChoice, dt: f64) -> Method {
    match choice {
        IntegratorChoice::Rk4 => Method::Rk4 { dt },
        IntegratorChoice::Dp54 => Method::DP54_DEFAULT,
        IntegratorChoice::Implicit => Method::IMPLICIT_DEFAULT,
    }
}

fn manoeuvre_name(manoeuvre: Manoeuvre) -> &'static str {
    match manoeuvre {
        Manoeuvre::StepSteer => "step-steer",
        Manoeuvre::DoubleLaneChange => "double-lane-change",
        Manoeuvre::Slalom => "slalom",
        Manoeuvre::SteerFile => "steer-file",
        Manoeuvre::IsoLaneChange => "iso-lane-change",
    }
}

/// Runs `hmmwv run`.
pub fn run(args: &RunArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => run_model::<M>(args))
}

fn run_model<M: VehicleModel>(args: &RunArgs) -> Result<(), Failure> {
    let model: M = load_model(args.params.params.as_deref(), args.params.tire)?;
    let default_speed_kmh = if args.manoeuvre == Manoeuvre::Slalom {
        50.0
    } else {
        120.0
    };
    let speed_kmh = args.speed.unwrap_or(default_speed_kmh);
    let steering = steering(args, &model, speed_kmh / 3.6)?;
    let dt = args
        .dt
        .unwrap_or_else(|| default_rk4_step(&model, speed_kmh / 3.6));
    let settings = RunSettings {
        method: method(args.integrator, dt),
        duration_s: args
            .duration
            .unwrap_or_else(|| steering.default_duration_s(speed_kmh / 3.6)),
        sample_s: args.sample,
        max_sideslip_rad: args.max_sideslip_deg.to_radians(),
    };
    let name = manoeuvre_name(args.manoeuvre);
    let csv_path = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{name}.csv")));
    let setup = Setup {
        steering: steering.driver_steering(),
        speed_mps: speed_kmh / 3.6,
        hold_speed: args.speed_control == SpeedControlChoice::Hold,
    };
    let title = format!("{} {name}, {speed_kmh} km/h", M::NAME);
    let outcome = run_and_write(&model, &setup, &settings, &csv_path, &title)?;
    let samples = outcome.trajectory.samples();
    let peak = |value: fn(&vehicle::sim::Sample) -> f64| {
        samples
            .iter()
            .map(value)
            .max_by(|a, b| a.abs().total_cmp(&b.abs()))
            .unwrap_or(f64::NAN)
    };
    outln!(
        "{name}: {} samples to {} (and .png); peak a_y {:.3} g, roll {:.2} deg, yaw rate {:.2} deg/s; final vx {:.2} m/s",
        samples.len(),
        csv_path.display(),
        peak(|s| s.lateral_accel_g),
        peak(|s| s.roll_deg),
        peak(|s| s.yaw_rate_deg_s),
        samples.last().map_or(f64::NAN, |s| s.vx_mps),
    )?;
    outln!("  integrator: {}", settings.method)?;
    if let Steering::Course(driver) = &steering {
        let plan_path = csv_path.with_extension("course.png");
        plot_course_png(&outcome.trajectory, &driver.path, &title, &plan_path)
            .map_err(|error| Failure::Output(format!("`{}`: {error}", plan_path.display())))?;
        outln!("  plan view of the course: {}", plan_path.display())?;
        print_lane_excursions(&model, &driver.path, &outcome)?;
    }
    match &outcome.error {
        None => Ok(()),
        Some(error) => Err(Failure::Diverged(format!(
            "the run stopped early: {}; the {} samples recorded are in {}",
            stop_summary::<M>(error),
            samples.len(),
            csv_path.display()
        ))),
    }
}

/// Prints how far the vehicle's footprint left each lane of `course`.
fn print_lane_excursions<M: VehicleModel>(
    model: &M,
    course: &IsoLaneChangeCourse,
    outcome: &RunOutcome,
) -> Result<(), Failure> {
    let names = ["entry", "offset", "exit"];
    for (name, lane) in names
        .iter()
        .zip(lane_excursions(model, course, &outcome.trajectory))
    {
        let verdict = match (lane.reached, lane.max_excursion_m > 0.0) {
            (false, _) => "not reached".to_owned(),
            (true, false) => "clean".to_owned(),
            (true, true) => format!("cones struck, {:.2} m outside", lane.max_excursion_m),
        };
        outln!(
            "  {name} lane (X {:.1}-{:.1} m, width {:.2} m): {verdict}",
            lane.lane.start_m,
            lane.lane.end_m,
            lane.lane.width_m
        )?;
    }
    Ok(())
}
