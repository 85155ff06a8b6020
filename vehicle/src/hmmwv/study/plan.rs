//! The plan of a manoeuvre run: what `hmmwv run`, each run of `hmmwv sweep` and the
//! Python package's `manoeuvre` build from [`ManoeuvreOptions`] on a model. Every
//! option is checked against its stated range and against the others (options only
//! for their manoeuvre, a step no longer than the sample interval or the speed hold's
//! period, the brakes before the end) before anything runs; the defaults (speed,
//! handwheel angle, brakes, integrator, RK4 step from the stiffest mode, duration)
//! are the manoeuvre's own. A message names options as the caller's [`Spelling`] does.

use std::sync::atomic::AtomicBool;

use super::options::{
    choice_name, IntegratorChoice, Manoeuvre, ManoeuvreOptions, OptionName, SpeedControlChoice,
    Spelling, DURATION_S,
};
use super::road_mu::{road_friction, SharedFriction};
use super::setup::RunSetup;
use super::{
    default_rk4_step, BrakeApplication, RunSettings, VehicleModel, NU, NX, NY, SPEED_HOLD_PERIOD_S,
};
use crate::maneuver::{
    DoubleLaneChange, HandwheelTable, IsoLaneChangeCourse, PurePursuit, Slalom, StepSteer,
    TableSample, DEFAULT_PREDICTION_S, DEFAULT_PREVIEW_S,
};
use crate::sim::{value_text, Method, Recorder, RunReport, RunSpecError};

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
/// Most CSV rows a run may write (`duration / sample`).
pub const MAX_ROWS: f64 = 2e6;

/// The steering of a manoeuvre.
enum PlannedSteering {
    Step(StepSteer),
    LaneChange(DoubleLaneChange),
    Slalom(Slalom),
    Table(HandwheelTable<Vec<TableSample>>),
    Course(PurePursuit<IsoLaneChangeCourse>),
}

impl PlannedSteering {
    fn driver_steering(&self) -> super::Steering<'_> {
        use super::Steering::{Pose, Profile};
        match self {
            Self::Step(step) => Profile(step),
            Self::LaneChange(lane_change) => Profile(lane_change),
            Self::Slalom(slalom) => Profile(slalom),
            Self::Table(table) => Profile(table),
            Self::Course(driver) => Pose(driver),
        }
    }

    /// How long the manoeuvre runs at `speed_mps` when no duration is given, s.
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

/// A manoeuvre checked and ready to run on a model: what `run` runs once, each run of
/// `sweep` on its own parameters, and Python's `manoeuvre` (and each run of its batch).
pub struct Plan {
    /// The manoeuvre.
    pub manoeuvre: Manoeuvre,
    steering: PlannedSteering,
    /// The brakes, for the braking manoeuvres.
    pub braking: Option<BrakeApplication>,
    friction: Option<SharedFriction>,
    /// Integrator, duration, sampling and divergence limit.
    pub settings: RunSettings,
    /// The integrator chosen (or the manoeuvre's default).
    pub integrator: IntegratorChoice,
    /// Initial (and held) speed, km/h.
    pub speed_kmh: f64,
    /// Whether the speed is held (else coasting).
    pub hold_speed: bool,
}

/// Refuses option `given` unless the manoeuvre is `only_for`.
fn only_for(
    options: &ManoeuvreOptions,
    given: bool,
    names: &str,
    only_for: Manoeuvre,
) -> Result<(), String> {
    if given && options.manoeuvre != only_for {
        return Err(format!(
            "{names} is only used by the `{}` manoeuvre",
            choice_name(only_for)
        ));
    }
    Ok(())
}

/// The names of `options`, joined by `/`.
fn joined(spelling: Spelling, options: &[OptionName]) -> String {
    let names: Vec<&str> = options.iter().map(|o| spelling.name(*o)).collect();
    names.join("/")
}

impl Plan {
    /// The plan of `options` on `model`: every option checked against its range and the
    /// others, nothing run yet; a message naming the options as `spelling` does.
    pub fn new<M: VehicleModel>(
        options: &ManoeuvreOptions,
        model: &M,
        spelling: Spelling,
    ) -> Result<Self, String> {
        options.check_ranges(spelling)?;
        let default_speed_kmh = match options.manoeuvre {
            Manoeuvre::Slalom => 50.0,
            Manoeuvre::StraightBraking => 100.0,
            Manoeuvre::BrakeInTurn => 80.0,
            _ => 120.0,
        };
        let speed_kmh = options.speed_kmh.unwrap_or(default_speed_kmh);
        let speed_mps = speed_kmh / 3.6;
        let steering = steering(options, model, speed_mps, spelling)?;
        let braking = braking(options, spelling)?;
        let friction = match &options.road_mu {
            Some(spec) => Some(road_friction::<M>(spec, spelling)?),
            None => None,
        };
        let integrator = integrator(options);
        let dt = rk4_step(options, integrator, model, speed_mps, spelling)?;
        let settings = RunSettings {
            method: method(integrator, dt),
            duration_s: duration_s(options, &steering, braking.as_ref(), speed_mps, spelling)?,
            sample_s: options.sample_s,
            max_sideslip_rad: options.max_sideslip_deg.to_radians(),
        };
        settings.spec().check().map_err(|error| error.to_string())?;
        Ok(Self {
            manoeuvre: options.manoeuvre,
            steering,
            braking,
            friction,
            settings,
            integrator,
            speed_kmh,
            hold_speed: options.speed_control == SpeedControlChoice::Hold,
        })
    }

    /// The manoeuvre's name (`step-steer`).
    pub fn name(&self) -> String {
        choice_name(self.manoeuvre)
    }

    /// The integrator as a plot's title says it: `RK4 10 ms`, `dp54`.
    pub fn integrator_text(&self) -> String {
        match self.settings.method {
            Method::Rk4 { dt } => format!("RK4 {} ms", value_text(dt * 1e3)),
            _ => choice_name(self.integrator),
        }
    }

    /// The path-following driver, for the ISO course.
    pub fn course_driver(&self) -> Option<&PurePursuit<IsoLaneChangeCourse>> {
        match &self.steering {
            PlannedSteering::Course(driver) => Some(driver),
            _ => None,
        }
    }

    /// Samples a completed run records: the start and every `sample_s` to the end.
    pub fn samples(&self) -> usize {
        let samples = self.settings.duration_s / self.settings.sample_s;
        (samples - 1e-9).ceil() as usize + 1
    }

    /// What the run drives with.
    pub fn setup(&self) -> RunSetup<'_> {
        RunSetup {
            steering: self.steering.driver_steering(),
            speed_mps: self.speed_kmh / 3.6,
            hold_speed: self.hold_speed,
            braking: self.braking,
            friction: self
                .friction
                .as_deref()
                .map(|f| f as &(dyn crate::road::RoadFriction + Sync)),
        }
    }

    /// Runs it on `model`, every sample to `recorder` ([`RunSetup::run_recorded`]).
    pub fn run_recorded<M: VehicleModel, R: Recorder<NX, NU, NY>>(
        &self,
        model: &M,
        cancel: Option<&AtomicBool>,
        recorder: &mut R,
    ) -> Result<RunReport<NX>, RunSpecError> {
        self.setup()
            .run_recorded(model, &self.settings, cancel, recorder)
    }
}

/// The integration method of a choice (`dt` for RK4).
pub fn method(choice: IntegratorChoice, dt: f64) -> Method {
    match choice {
        IntegratorChoice::Rk4 => Method::Rk4 { dt },
        IntegratorChoice::Dp54 => Method::DP54_DEFAULT,
        IntegratorChoice::Implicit => Method::IMPLICIT_DEFAULT,
    }
}

/// The integrator given, or the manoeuvre's default: RK4, except Dormand-Prince for
/// the braking manoeuvres, whose slow end is stiffer than any fixed step chosen at
/// their speed.
fn integrator(options: &ManoeuvreOptions) -> IntegratorChoice {
    options.integrator.unwrap_or(match options.manoeuvre {
        Manoeuvre::StraightBraking | Manoeuvre::BrakeInTurn => IntegratorChoice::Dp54,
        _ => IntegratorChoice::Rk4,
    })
}

fn steering<M: VehicleModel>(
    options: &ManoeuvreOptions,
    model: &M,
    speed_mps: f64,
    spelling: Spelling,
) -> Result<PlannedSteering, String> {
    use OptionName as O;
    let amplitude = options.handwheel_deg;
    let handwheel = spelling.name(O::HandwheelDeg);
    only_for(
        options,
        options.steer_file.is_some(),
        spelling.name(O::SteerFile),
        Manoeuvre::SteerFile,
    )?;
    let course_option = options.preview_s.is_some()
        || options.prediction_s.is_some()
        || options.course_scale.is_some();
    only_for(
        options,
        course_option,
        &joined(spelling, &[O::PreviewS, O::PredictionS, O::CourseScale]),
        Manoeuvre::IsoLaneChange,
    )?;
    Ok(match options.manoeuvre {
        Manoeuvre::StepSteer => PlannedSteering::Step(StepSteer {
            amplitude_deg: amplitude.unwrap_or(-90.0),
            ..StepSteer::default()
        }),
        Manoeuvre::StraightBraking => {
            if amplitude.is_some() {
                return Err(format!(
                    "{handwheel} does not apply to `straight-braking`; the handwheel is held straight"
                ));
            }
            PlannedSteering::Step(StepSteer {
                amplitude_deg: 0.0,
                ..StepSteer::default()
            })
        }
        Manoeuvre::BrakeInTurn => PlannedSteering::Step(StepSteer {
            amplitude_deg: amplitude.unwrap_or(BRAKE_IN_TURN_HANDWHEEL_DEG),
            ..StepSteer::default()
        }),
        Manoeuvre::DoubleLaneChange => PlannedSteering::LaneChange(DoubleLaneChange {
            amplitude_deg: amplitude.unwrap_or(30.0),
            ..DoubleLaneChange::default()
        }),
        Manoeuvre::Slalom => PlannedSteering::Slalom(Slalom::for_cone_spacing(
            amplitude.unwrap_or(60.0),
            speed_mps,
            CONE_SPACING_M,
        )),
        Manoeuvre::SteerFile => {
            if amplitude.is_some() {
                return Err(format!(
                    "{handwheel} does not apply to `steer-file`; the file gives the angle"
                ));
            }
            let path = options.steer_file.as_ref().ok_or_else(|| {
                format!(
                    "`steer-file` needs {}",
                    spelling.with_value(O::SteerFile, "FILE")
                )
            })?;
            let table = HandwheelTable::from_csv_file(path)
                .map_err(|error| format!("{}: {error}", path.display()))?;
            let last = table.samples().last().map_or(0.0, |s| s.time_s);
            if last < 0.0 {
                return Err(format!(
                    "{}: every time is negative (the last is {last} s); the run starts at 0 s",
                    path.display()
                ));
            }
            PlannedSteering::Table(table)
        }
        Manoeuvre::IsoLaneChange => {
            if amplitude.is_some() {
                return Err(format!(
                    "{handwheel} does not apply to `iso-lane-change`; the driver steers"
                ));
            }
            let course = IsoLaneChangeCourse {
                length_scale: options.course_scale.unwrap_or(1.0),
                ..IsoLaneChangeCourse::default()
            };
            PlannedSteering::Course(PurePursuit::new(
                course,
                model.steering_geometry(),
                options.preview_s.unwrap_or(DEFAULT_PREVIEW_S),
                options.prediction_s.unwrap_or(DEFAULT_PREDICTION_S),
            ))
        }
    })
}

/// The RK4 step given, refused where it does not apply or would be cut short; or the
/// default from the stiffest mode at the starting speed, at most the sample interval.
fn rk4_step<M: VehicleModel>(
    options: &ManoeuvreOptions,
    integrator: IntegratorChoice,
    model: &M,
    speed_mps: f64,
    spelling: Spelling,
) -> Result<f64, String> {
    use OptionName as O;
    let sample = options.sample_s;
    let Some(dt) = options.dt_s else {
        let dt = default_rk4_step(model, speed_mps)
            .map_err(|error| format!("choosing the RK4 step: {error}"))?;
        return Ok(dt.min(sample));
    };
    let dt_name = spelling.name(O::Dt);
    if integrator != IntegratorChoice::Rk4 {
        return Err(format!(
            "{dt_name} applies to {} only; `{}` chooses its own steps from its tolerances",
            spelling.with_value(O::Integrator, "rk4"),
            choice_name(integrator)
        ));
    }
    if dt > sample {
        return Err(format!(
            "{} s is longer than {} s: a step ends on every CSV row, so it would be cut to \
             {sample} s; use {dt_name} <= {}",
            spelling.with_value(O::Dt, &dt.to_string()),
            spelling.with_value(O::Sample, &sample.to_string()),
            spelling.name(O::Sample),
        ));
    }
    if options.speed_control == SpeedControlChoice::Hold && dt > SPEED_HOLD_PERIOD_S {
        return Err(format!(
            "{} s is longer than the speed hold's {SPEED_HOLD_PERIOD_S} s period: a step \
             ends on every update; use {dt_name} <= {SPEED_HOLD_PERIOD_S}",
            spelling.with_value(O::Dt, &dt.to_string()),
        ));
    }
    Ok(dt)
}

/// The duration given or the manoeuvre's own, in the stated range, and not so long for
/// the sample interval that the CSV would have more than [`MAX_ROWS`] rows.
fn duration_s(
    options: &ManoeuvreOptions,
    steering: &PlannedSteering,
    braking: Option<&BrakeApplication>,
    speed_mps: f64,
    spelling: Spelling,
) -> Result<f64, String> {
    use OptionName as O;
    let duration = match options.duration_s {
        Some(duration) => duration,
        None => {
            let default = match (options.manoeuvre, braking) {
                (Manoeuvre::StraightBraking, Some(b)) => {
                    b.start_s + speed_mps / SLOWEST_STOP_MPS2 + 1.0
                }
                (Manoeuvre::BrakeInTurn, Some(b)) => b.start_s + 3.0,
                _ => steering.default_duration_s(speed_mps),
            };
            DURATION_S.check(default).map_err(|problem| {
                format!(
                    "the manoeuvre's own duration: {problem}; give {}",
                    spelling.name(O::Duration)
                )
            })?
        }
    };
    let sample = options.sample_s;
    let rows = duration / sample;
    if rows > MAX_ROWS {
        return Err(format!(
            "{} s at {} s would write {rows:.3e} CSV rows; at most {MAX_ROWS:e} (raise {})",
            spelling.with_value(O::Duration, &duration.to_string()),
            spelling.with_value(O::Sample, &sample.to_string()),
            spelling.name(O::Sample),
        ));
    }
    if let Some(b) = braking {
        if b.start_s >= duration {
            return Err(format!(
                "{} s is not before the end of the run at {duration} s",
                spelling.with_value(O::BrakeAt, &b.start_s.to_string()),
            ));
        }
    }
    Ok(duration)
}

/// The brakes of a braking manoeuvre (refusing the brake options elsewhere).
fn braking(
    options: &ManoeuvreOptions,
    spelling: Spelling,
) -> Result<Option<BrakeApplication>, String> {
    use OptionName as O;
    let defaults = match options.manoeuvre {
        Manoeuvre::StraightBraking => (1.0, 4000.0, 4000.0),
        Manoeuvre::BrakeInTurn => (4.0, 1000.0, 500.0),
        _ => {
            if options.brake_at_s.is_some()
                || options.brake_torque_front_nm.is_some()
                || options.brake_torque_rear_nm.is_some()
            {
                return Err(format!(
                    "{} are only used by `straight-braking` and `brake-in-turn`",
                    joined(
                        spelling,
                        &[O::BrakeAt, O::BrakeTorqueFront, O::BrakeTorqueRear]
                    )
                ));
            }
            return Ok(None);
        }
    };
    let start_s = options.brake_at_s.unwrap_or(defaults.0);
    if options.manoeuvre == Manoeuvre::BrakeInTurn && start_s < 2.0 {
        return Err(format!(
            "{} s: `brake-in-turn` steers at 1 s and needs the turn established first; use \
             {} >= 2",
            spelling.with_value(O::BrakeAt, &start_s.to_string()),
            spelling.name(O::BrakeAt),
        ));
    }
    Ok(Some(BrakeApplication {
        start_s,
        ramp_s: BRAKE_RAMP_S,
        front_nm: options.brake_torque_front_nm.unwrap_or(defaults.1),
        rear_nm: options.brake_torque_rear_nm.unwrap_or(defaults.2),
    }))
}
