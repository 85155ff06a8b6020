//! `hmmwv run`: one manoeuvre with the options of the command line, on the generic
//! run path: options checked against their stated ranges and against each other
//! before anything runs, output paths checked, the CSV streamed, the manifest beside
//! it, and the step actually taken reported.

use std::path::{Path, PathBuf};

use vehicle::cli::{println, Loaded, OutputPaths};
use vehicle::hmmwv::study::{
    brake_in_turn, default_rk4_step, lane_excursions, lane_verdict, plot_course_png,
    straight_braking, BrakeApplication, LaneExcursion, RunSettings, Trajectory, VehicleModel,
    LANE_NAMES, NX, SPEED_HOLD_PERIOD_S, TURN_READING_S,
};
use vehicle::maneuver::{
    DoubleLaneChange, HandwheelTable, IsoLaneChangeCourse, PurePursuit, Slalom, StepSteer,
    TableSample, DEFAULT_PREDICTION_S, DEFAULT_PREVIEW_S,
};
use vehicle::road::{FrictionTable, RoadFriction, SplitFriction, UniformFriction};
use vehicle::sim::{value_text, Method, RunReport};

use crate::cli::{IntegratorChoice, Manoeuvre, RunArgs, SpeedControlChoice, DURATION_S};
use crate::failure::Failure;
use crate::models::{load_model, with_model};
use crate::recording::{run_and_write, Setup, Written};

/// The slalom's cone spacing, m (§5.3).
const CONE_SPACING_M: f64 = 18.0;
/// Straight running after the last sample of a steer file, s.
const STEER_FILE_TAIL_S: f64 = 1.0;
/// Straight running after the exit lane of the ISO course, m.
const COURSE_RUN_OUT_M: f64 = 30.0;
/// Handwheel angle of `brake-in-turn`, degrees (about 0.4 g at 80 km/h).
const BRAKE_IN_TURN_HANDWHEEL_DEG: f64 = 30.0;
/// Time from the brakes to full brake torque, s.
const BRAKE_RAMP_S: f64 = 0.2;
/// The slowest deceleration a default braking run allows for, m/s² (0.2 g: a
/// locked-wheel stop on μ 0.2).
const SLOWEST_STOP_MPS2: f64 = 0.2 * 9.81;

/// The steering chosen on the command line.
enum Steering {
    Step(StepSteer),
    LaneChange(DoubleLaneChange),
    Slalom(Slalom),
    Table(HandwheelTable<Vec<TableSample>>),
    Course(PurePursuit<IsoLaneChangeCourse>),
}

impl Steering {
    fn driver_steering(&self) -> vehicle::hmmwv::study::Steering<'_> {
        use vehicle::hmmwv::study::Steering::{Pose, Profile};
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
        Manoeuvre::StraightBraking => {
            if amplitude.is_some() {
                return Err(Failure::BadInput(
                    "--handwheel-deg does not apply to `straight-braking`; the handwheel is held straight"
                        .into(),
                ));
            }
            Steering::Step(StepSteer {
                amplitude_deg: 0.0,
                ..StepSteer::default()
            })
        }
        Manoeuvre::BrakeInTurn => Steering::Step(StepSteer {
            amplitude_deg: amplitude.unwrap_or(BRAKE_IN_TURN_HANDWHEEL_DEG),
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
            let last = table.samples().last().map_or(0.0, |s| s.time_s);
            if last < 0.0 {
                return Err(Failure::BadInput(format!(
                    "{}: every time is negative (the last is {last} s); the run starts at 0 s",
                    path.display()
                )));
            }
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
        Manoeuvre::StraightBraking => "straight-braking",
        Manoeuvre::BrakeInTurn => "brake-in-turn",
    }
}

/// Most CSV rows a run may write (`--duration / --sample`).
const MAX_ROWS: f64 = 2e6;

/// Runs `hmmwv run`.
pub fn run(args: &RunArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => run_model::<M>(args))
}

/// The step of `--dt`, refused where it does not apply or would be cut short.
fn rk4_step<M: VehicleModel>(args: &RunArgs, model: &M, speed_mps: f64) -> Result<f64, Failure> {
    let Some(dt) = args.dt else {
        let dt = default_rk4_step(model, speed_mps)
            .map_err(|error| Failure::BadInput(format!("choosing the RK4 step: {error}")))?;
        return Ok(dt.min(args.sample));
    };
    if integrator(args) != IntegratorChoice::Rk4 {
        return Err(Failure::BadInput(format!(
            "--dt applies to --integrator rk4 only; `{}` chooses its own steps from its tolerances",
            integrator_name(integrator(args))
        )));
    }
    if dt > args.sample {
        return Err(Failure::BadInput(format!(
            "--dt {dt} s is longer than --sample {} s: a step ends on every CSV row, so it \
             would be cut to {} s; use --dt <= --sample",
            args.sample, args.sample
        )));
    }
    if args.speed_control == SpeedControlChoice::Hold && dt > SPEED_HOLD_PERIOD_S {
        return Err(Failure::BadInput(format!(
            "--dt {dt} s is longer than the speed hold's {SPEED_HOLD_PERIOD_S} s period: a \
             step ends on every update; use --dt <= {SPEED_HOLD_PERIOD_S}"
        )));
    }
    Ok(dt)
}

/// `--integrator`, or the manoeuvre's default: RK4, except Dormand-Prince for the braking
/// manoeuvres, whose slow end is stiffer than any fixed step chosen at their speed.
fn integrator(args: &RunArgs) -> IntegratorChoice {
    args.integrator.unwrap_or(match args.manoeuvre {
        Manoeuvre::StraightBraking | Manoeuvre::BrakeInTurn => IntegratorChoice::Dp54,
        _ => IntegratorChoice::Rk4,
    })
}

fn integrator_name(choice: IntegratorChoice) -> &'static str {
    match choice {
        IntegratorChoice::Rk4 => "rk4",
        IntegratorChoice::Dp54 => "dp54",
        IntegratorChoice::Implicit => "implicit",
    }
}

/// The duration: `--duration` or the manoeuvre's own, in the stated range, and not so
/// long for `--sample` that the CSV would have more than [`MAX_ROWS`] rows.
fn duration_s(
    args: &RunArgs,
    steering: &Steering,
    braking: Option<&BrakeApplication>,
    speed_mps: f64,
) -> Result<f64, Failure> {
    let duration = match args.duration {
        Some(duration) => duration,
        None => {
            let default = match (args.manoeuvre, braking) {
                (Manoeuvre::StraightBraking, Some(b)) => {
                    b.start_s + speed_mps / SLOWEST_STOP_MPS2 + 1.0
                }
                (Manoeuvre::BrakeInTurn, Some(b)) => b.start_s + 3.0,
                _ => steering.default_duration_s(speed_mps),
            };
            DURATION_S.check(default).map_err(|problem| {
                Failure::BadInput(format!(
                    "the manoeuvre's own duration: {problem}; give --duration"
                ))
            })?
        }
    };
    let rows = duration / args.sample;
    if rows > MAX_ROWS {
        return Err(Failure::BadInput(format!(
            "--duration {duration} s at --sample {} s would write {rows:.3e} CSV rows; at most \
             {MAX_ROWS:e} (raise --sample)",
            args.sample
        )));
    }
    if let Some(b) = braking {
        if b.start_s >= duration {
            return Err(Failure::BadInput(format!(
                "--brake-at {} s is not before the end of the run at {duration} s",
                b.start_s
            )));
        }
    }
    Ok(duration)
}

/// The steps the run took, as the summary says it.
fn steps_text(method: &Method, report: &RunReport<NX>) -> String {
    let (smallest, largest) = (report.steps.smallest_s, report.steps.largest_s);
    // to a nanosecond: the steps' own rounding is not news
    let ms = |seconds: f64| format!("{} ms", value_text((seconds * 1e6).round() / 1e3));
    let taken = if (largest - smallest).abs() <= 1e-9 * largest {
        format!("every step {}", ms(largest))
    } else {
        format!("steps from {} to {}", ms(smallest), ms(largest))
    };
    format!(
        "{method}; {taken} ({} steps, {} rejected)",
        report.stats.accepted_steps, report.stats.rejected_steps
    )
}

/// A manoeuvre of the command line checked and ready to run on a model: what `run`
/// runs once and each run of `sweep` runs on its own parameters.
pub struct Prepared {
    steering: Steering,
    /// The brakes, for the braking manoeuvres.
    pub braking: Option<BrakeApplication>,
    friction: Option<Box<dyn RoadFriction + Send + Sync>>,
    /// Integrator, duration, sampling and divergence limit.
    pub settings: RunSettings,
    /// Initial (and held) speed, km/h.
    pub speed_kmh: f64,
    /// The manoeuvre's command-line name.
    pub name: &'static str,
    /// What the plots' titles add to the model and manoeuvre: tire, integrator and
    /// parameter file.
    conditions: String,
    hold_speed: bool,
}

/// The manoeuvre of `args` on `model`: every option checked against its range and the
/// others, nothing run yet.
pub fn prepare<M: VehicleModel>(args: &RunArgs, model: &M) -> Result<Prepared, Failure> {
    let default_speed_kmh = match args.manoeuvre {
        Manoeuvre::Slalom => 50.0,
        Manoeuvre::StraightBraking => 100.0,
        Manoeuvre::BrakeInTurn => 80.0,
        _ => 120.0,
    };
    let speed_kmh = args.speed.unwrap_or(default_speed_kmh);
    let speed_mps = speed_kmh / 3.6;
    let steering = steering(args, model, speed_mps)?;
    let braking = braking(args)?;
    let friction = match &args.road_mu {
        Some(spec) => Some(road_friction::<M>(spec)?),
        None => None,
    };
    let dt = rk4_step(args, model, speed_mps)?;
    let settings = RunSettings {
        method: method(integrator(args), dt),
        duration_s: duration_s(args, &steering, braking.as_ref(), speed_mps)?,
        sample_s: args.sample,
        max_sideslip_rad: args.max_sideslip_deg.to_radians(),
    };
    Ok(Prepared {
        steering,
        settings,
        speed_kmh,
        name: manoeuvre_name(args.manoeuvre),
        conditions: conditions(args, &settings.method),
        hold_speed: args.speed_control == SpeedControlChoice::Hold,
        braking,
        friction,
    })
}

/// The tire set, integrator and parameter file of a run, as its plot's title says them.
fn conditions(args: &RunArgs, method: &Method) -> String {
    let tire = crate::tire_arg::title_of(args.params.tire.as_ref());
    let integrator = match method {
        Method::Rk4 { dt } => format!("RK4 {} ms", value_text(dt * 1e3)),
        _ => integrator_name(integrator(args)).to_owned(),
    };
    let params = args
        .params
        .file
        .params
        .as_ref()
        .and_then(|path| path.file_name())
        .map_or_else(
            || "default parameters".to_owned(),
            |name| name.to_string_lossy().into_owned(),
        );
    let set = if args.params.file.set.is_empty() {
        ""
    } else {
        " + --set"
    };
    format!("{tire} tire, {integrator}, {params}{set}")
}

/// The brakes of a braking manoeuvre (refusing the brake options elsewhere).
fn braking(args: &RunArgs) -> Result<Option<BrakeApplication>, Failure> {
    let defaults = match args.manoeuvre {
        Manoeuvre::StraightBraking => (1.0, 4000.0, 4000.0),
        Manoeuvre::BrakeInTurn => (4.0, 1000.0, 500.0),
        _ => {
            if args.brake_at.is_some()
                || args.brake_torque_front.is_some()
                || args.brake_torque_rear.is_some()
            {
                return Err(Failure::BadInput(
                    "--brake-at/--brake-torque-front/--brake-torque-rear are only used by \
                     `straight-braking` and `brake-in-turn`"
                        .into(),
                ));
            }
            return Ok(None);
        }
    };
    let start_s = args.brake_at.unwrap_or(defaults.0);
    if args.manoeuvre == Manoeuvre::BrakeInTurn && start_s < 2.0 {
        return Err(Failure::BadInput(format!(
            "--brake-at {start_s} s: `brake-in-turn` steers at 1 s and needs the turn \
             established first; use --brake-at >= 2"
        )));
    }
    Ok(Some(BrakeApplication {
        start_s,
        ramp_s: BRAKE_RAMP_S,
        front_nm: args.brake_torque_front.unwrap_or(defaults.1),
        rear_nm: args.brake_torque_rear.unwrap_or(defaults.2),
    }))
}

/// The road friction of `--road-mu` (see its help), each μ within `mu0`'s range.
fn road_friction<M: VehicleModel>(
    spec: &str,
) -> Result<Box<dyn RoadFriction + Send + Sync>, Failure> {
    let range = M::PARAMS
        .iter()
        .find(|p| p.name == "mu0")
        .map_or((0.0, f64::INFINITY), |p| (p.range.min, p.range.max));
    let bad = |why: String| Failure::BadInput(format!("--road-mu `{spec}`: {why}"));
    let mu = |text: &str| {
        let value: f64 = text.trim().parse().map_err(|_| {
            bad(format!(
                "`{text}` is not a number; give MU, LEFT:RIGHT or a CSV file"
            ))
        })?;
        if (range.0..=range.1).contains(&value) {
            Ok(value)
        } else {
            Err(bad(format!(
                "μ {value} is outside the allowed range [{}, {}]",
                range.0, range.1
            )))
        }
    };
    let looks_numeric = |text: &str| {
        text.trim()
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_digit() || c == '.' || c == '-')
    };
    if let Some((left, right)) = spec.split_once(':').filter(|(l, _)| looks_numeric(l)) {
        return Ok(Box::new(SplitFriction {
            left: mu(left)?,
            right: mu(right)?,
        }));
    }
    if looks_numeric(spec) {
        return Ok(Box::new(UniformFriction(mu(spec)?)));
    }
    let path = Path::new(spec);
    FrictionTable::from_csv_file(path, range)
        .map(|table| Box::new(table) as Box<dyn RoadFriction + Send + Sync>)
        .map_err(|error| Failure::BadInput(format!("--road-mu {}: {error}", path.display())))
}

impl Prepared {
    /// The plots' title for model `M`.
    pub fn title<M: VehicleModel>(&self) -> String {
        format!(
            "{} {}, {} km/h; {}",
            M::NAME,
            self.name,
            self.speed_kmh,
            self.conditions
        )
    }

    /// Runs it on `loaded`'s model, writing the CSV, manifest and PNG of `paths`.
    pub fn execute<M: VehicleModel>(
        &self,
        loaded: &Loaded<M>,
        args: &RunArgs,
        paths: &OutputPaths,
    ) -> Result<Written, Failure> {
        let settings = &self.settings;
        let mut manifest =
            loaded.manifest("hmmwv", &paths.csv, settings.duration_s, settings.sample_s);
        for (key, value) in [
            ("manoeuvre", self.name.to_owned()),
            ("speed_kmh", self.speed_kmh.to_string()),
            (
                "speed_control",
                format!("{:?}", args.speed_control).to_lowercase(),
            ),
            ("max_sideslip_deg", args.max_sideslip_deg.to_string()),
        ] {
            manifest.settings.insert(key.to_owned(), value);
        }
        if let Some(b) = &self.braking {
            for (key, value) in [
                ("brake_at_s", b.start_s),
                ("brake_torque_front_nm", b.front_nm),
                ("brake_torque_rear_nm", b.rear_nm),
            ] {
                manifest.settings.insert(key.to_owned(), value.to_string());
            }
        }
        if let Some(spec) = &args.road_mu {
            manifest.settings.insert("road_mu".to_owned(), spec.clone());
        }
        let setup = Setup {
            steering: self.steering.driver_steering(),
            speed_mps: self.speed_kmh / 3.6,
            hold_speed: self.hold_speed,
            braking: self.braking,
            friction: self
                .friction
                .as_deref()
                .map(|f| f as &(dyn RoadFriction + Sync)),
        };
        run_and_write(
            &loaded.model,
            &setup,
            settings,
            paths,
            &self.title::<M>(),
            &[],
            manifest,
        )
    }
}

fn run_model<M: VehicleModel>(args: &RunArgs) -> Result<(), Failure> {
    let loaded = load_model::<M>(&args.params)?;
    let model = &loaded.model;
    let prepared = prepare(args, model)?;
    let name = prepared.name;
    let csv_path = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{name}.csv")));
    let paths = OutputPaths::for_csv("--out", &csv_path)?;
    let written = prepared.execute(&loaded, args, &paths)?;
    let settings = &prepared.settings;
    let peaks = written.peaks;
    println(format_args!(
        "{name}: {} samples to {} (manifest {}, plot {}); peak a_y {:.3} g, roll {:.2} deg, \
         yaw rate {:.2} deg/s; final vx {:.2} m/s",
        written.finished.report.samples,
        paths.csv.display(),
        paths.manifest.display(),
        paths.plot.display(),
        peaks.lateral_accel_g,
        peaks.roll_deg,
        peaks.yaw_rate_deg_s,
        peaks.final_vx_mps,
    ))?;
    println(format_args!(
        "  integrator: {}",
        steps_text(&settings.method, &written.finished.report)
    ))?;
    if let Steering::Course(driver) = &prepared.steering {
        let title = prepared.title::<M>();
        let plan_path = paths.plot_named("course");
        let excursions = lane_excursions(model, &driver.path, &written.trajectory);
        plot_course_png(
            model,
            &written.trajectory,
            &driver.path,
            &excursions,
            &title,
            &plan_path,
        )
        .map_err(|error| Failure::Io(format!("`{}`: {error}", plan_path.display())))?;
        println(format_args!(
            "  plan view of the course: {}",
            plan_path.display()
        ))?;
        print_lane_excursions(&excursions)?;
    }
    if let Some(braking) = &prepared.braking {
        print_braking(args.manoeuvre, braking, &written.trajectory)?;
    }
    written.finished.failure(&paths.csv).map_or(Ok(()), Err)
}

/// Prints the figures of a braking run.
fn print_braking(
    manoeuvre: Manoeuvre,
    braking: &BrakeApplication,
    trajectory: &Trajectory,
) -> Result<(), Failure> {
    if manoeuvre == Manoeuvre::BrakeInTurn {
        let Some(turn) = brake_in_turn(trajectory, braking.start_s) else {
            return println("  the run ended before the brake-in-turn figures could be read");
        };
        let ((v0, r0, a0), (v1, r1, a1)) = (turn.at_brakes, turn.after);
        return println(format_args!(
            "  brakes at {} s: {v0:.2} m/s, yaw rate {r0:.2} deg/s, a_y {a0:.3} g; \
             {TURN_READING_S} s later: {v1:.2} m/s, yaw rate {r1:.2} deg/s (x{:.3}), a_y \
             {a1:.3} g; mean deceleration {:.3} g; {:.2} m {} the circle",
            braking.start_s,
            r1 / r0,
            turn.mean_deceleration_g,
            turn.path_deviation_m.abs(),
            if turn.path_deviation_m >= 0.0 {
                "outside"
            } else {
                "inside"
            },
        ));
    }
    let Some(stop) = straight_braking(trajectory, braking.start_s) else {
        return println("  the run ended before the brakes");
    };
    let stopped = match (stop.stopping_distance_m, stop.stopping_time_s) {
        (Some(distance), Some(time)) => format!("stopped in {distance:.2} m and {time:.2} s"),
        _ => "not stopped by the end of the run".to_owned(),
    };
    println(format_args!(
        "  brakes at {} s from {:.2} m/s: {stopped}; mean deceleration {:.3} g; peak yaw \
         rate {:.2} deg/s; lateral drift {:.2} m",
        braking.start_s,
        stop.start_speed_mps,
        stop.mean_deceleration_g,
        stop.peak_yaw_rate_deg_s,
        stop.lateral_drift_m,
    ))
}

/// Prints how far the vehicle's footprint left each lane.
fn print_lane_excursions(excursions: &[LaneExcursion; 3]) -> Result<(), Failure> {
    for (name, lane) in LANE_NAMES.iter().zip(excursions) {
        println(format_args!(
            "  {name} lane (X {:.1}-{:.1} m, width {:.2} m): {}",
            lane.lane.start_m,
            lane.lane.end_m,
            lane.lane.width_m,
            lane_verdict(lane)
        ))?;
    }
    Ok(())
}
