//! The options of a study manoeuvre run, as `hmmwv run`, `hmmwv sweep` and the Python
//! package's `manoeuvre` take them: the manoeuvres, integrators and speed controls to
//! choose from, every option with its stated range, and the one table that names each
//! option as a command-line flag and as a Python keyword, so that a message about an
//! option names it the way its user wrote it. [`Plan`](super::Plan) turns the options
//! into a run.

use std::path::PathBuf;

use clap::ValueEnum;

use crate::cli::OptionRange;

/// Speeds of `run` and `linearize`, km/h.
pub const SPEED_KMH: OptionRange = OptionRange::new(1.0, 200.0, "km/h");
/// Handwheel amplitudes, degrees (the HMMWV's steering has 3.5 turns lock to lock).
pub const HANDWHEEL_DEG: OptionRange = OptionRange::new(-720.0, 720.0, "deg");
/// Simulated times, s.
pub const DURATION_S: OptionRange = OptionRange::new(0.01, 3600.0, "s");
/// RK4 steps, s.
pub const DT_S: OptionRange = OptionRange::new(1e-5, 0.01, "s");
/// Times between CSV rows, s.
pub const SAMPLE_S: OptionRange = OptionRange::new(1e-4, 1.0, "s");
/// Preview time of the path-following driver, s.
pub const PREVIEW_S: OptionRange = OptionRange::new(0.01, 2.0, "s");
/// Prediction time of the path-following driver, s.
pub const PREDICTION_S: OptionRange = OptionRange::new(0.0, 2.0, "s");
/// Factor on the ISO course's section lengths.
pub const COURSE_SCALE: OptionRange = OptionRange::new(0.5, 4.0, "");
/// Brake torque per wheel, N·m (reference §4: 4000 N·m per wheel at most).
pub const BRAKE_TORQUE_NM: OptionRange = OptionRange::new(0.0, 4000.0, "N·m");
/// Time of the brake application, s.
pub const BRAKE_AT_S: OptionRange = OptionRange::new(0.0, 3600.0, "s");
/// Sideslip limit of the divergence test, degrees.
pub const MAX_SIDESLIP_DEG: OptionRange = OptionRange::new(0.1, 90.0, "deg");

/// Time between CSV rows when not given, s.
pub const DEFAULT_SAMPLE_S: f64 = 0.01;
/// Sideslip limit of the divergence test when not given, degrees.
pub const DEFAULT_MAX_SIDESLIP_DEG: f64 = 30.0;

/// The manoeuvres `run` knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Manoeuvre {
    /// Ramp to a held handwheel angle from t = 1 s over 0.2 s (§5.1).
    StepSteer,
    /// Open-loop double lane change, T = 2.5 s, 1 s dwell (§5.2).
    DoubleLaneChange,
    /// Sinusoidal slalom through cones 18 m apart, 5 cycles (§5.3).
    Slalom,
    /// Handwheel angle from a CSV file `time_s,handwheel_deg`.
    SteerFile,
    /// The ISO 3888-1 double-lane-change course (cones 50 m ahead), driven by a
    /// pure-pursuit driver; reports how far the vehicle left each lane.
    IsoLaneChange,
    /// Straight-line braking: the handwheel held straight, the brakes applied at
    /// --brake-at; reports stopping distance and time, deceleration, yaw rate and drift
    /// (split-μ with --road-mu LEFT:RIGHT).
    StraightBraking,
    /// Braking in a turn: a step steer at 1 s, the speed held until --brake-at, then the
    /// brakes; reports yaw rate, lateral acceleration and path deviation 1 s later.
    BrakeInTurn,
}

/// The integrators a run can choose (with their study settings: [`super::method`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum IntegratorChoice {
    /// Fixed-step RK4.
    Rk4,
    /// Adaptive Dormand-Prince 5(4), rtol 1e-6.
    Dp54,
    /// Adaptive implicit ROS34PW2, rtol 1e-5.
    Implicit,
}

/// How the drive torques are chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SpeedControlChoice {
    /// PI speed hold on the drive torque.
    Hold,
    /// No drive torque.
    Coast,
}

/// The name a choice has on the command line and in Python (`step-steer`, `dp54`).
pub fn choice_name<T: ValueEnum>(choice: T) -> String {
    choice
        .to_possible_value()
        .map(|value| value.get_name().to_owned())
        .unwrap_or_default()
}

/// The names of every choice of `T`.
pub fn choice_names<T: ValueEnum>() -> Vec<String> {
    T::value_variants()
        .iter()
        .map(|v| choice_name(v.clone()))
        .collect()
}

/// The choice named `name`, or a message naming `option` and the choices.
pub fn parse_choice<T: ValueEnum>(option: &str, name: &str) -> Result<T, String> {
    T::from_str(name, false).map_err(|_| {
        format!(
            "{option}: no choice `{name}`; the choices are {}",
            choice_names::<T>().join(", ")
        )
    })
}

/// The options of a manoeuvre run; `None` is the manoeuvre's own default.
#[derive(Clone, Debug, PartialEq)]
pub struct ManoeuvreOptions {
    /// The manoeuvre.
    pub manoeuvre: Manoeuvre,
    /// Initial (and held) speed, km/h.
    pub speed_kmh: Option<f64>,
    /// Handwheel amplitude, degrees, ISO sign (left positive).
    pub handwheel_deg: Option<f64>,
    /// Handwheel CSV file for `steer-file`.
    pub steer_file: Option<PathBuf>,
    /// Preview time of the path-following driver, s.
    pub preview_s: Option<f64>,
    /// How far ahead that driver predicts its own pose, s.
    pub prediction_s: Option<f64>,
    /// Factor on every section length of the ISO course.
    pub course_scale: Option<f64>,
    /// Simulated time, s.
    pub duration_s: Option<f64>,
    /// RK4 step, s.
    pub dt_s: Option<f64>,
    /// Time between CSV rows, s.
    pub sample_s: f64,
    /// The integrator.
    pub integrator: Option<IntegratorChoice>,
    /// Speed control.
    pub speed_control: SpeedControlChoice,
    /// When the brakes are applied, s.
    pub brake_at_s: Option<f64>,
    /// Brake torque per front wheel, N·m.
    pub brake_torque_front_nm: Option<f64>,
    /// Brake torque per rear wheel, N·m.
    pub brake_torque_rear_nm: Option<f64>,
    /// The road's friction: `MU`, `LEFT:RIGHT` or a CSV file.
    pub road_mu: Option<String>,
    /// Largest |sideslip| before the run counts as diverged, degrees.
    pub max_sideslip_deg: f64,
}

impl ManoeuvreOptions {
    /// `manoeuvre` with every option at its default.
    pub fn new(manoeuvre: Manoeuvre) -> Self {
        Self {
            manoeuvre,
            speed_kmh: None,
            handwheel_deg: None,
            steer_file: None,
            preview_s: None,
            prediction_s: None,
            course_scale: None,
            duration_s: None,
            dt_s: None,
            sample_s: DEFAULT_SAMPLE_S,
            integrator: None,
            speed_control: SpeedControlChoice::Hold,
            brake_at_s: None,
            brake_torque_front_nm: None,
            brake_torque_rear_nm: None,
            road_mu: None,
            max_sideslip_deg: DEFAULT_MAX_SIDESLIP_DEG,
        }
    }

    /// Every numeric option with its value, if given.
    fn numbers(&self) -> [(OptionName, Option<f64>); 12] {
        use OptionName as O;
        [
            (O::Speed, self.speed_kmh),
            (O::HandwheelDeg, self.handwheel_deg),
            (O::PreviewS, self.preview_s),
            (O::PredictionS, self.prediction_s),
            (O::CourseScale, self.course_scale),
            (O::Duration, self.duration_s),
            (O::Dt, self.dt_s),
            (O::Sample, Some(self.sample_s)),
            (O::BrakeAt, self.brake_at_s),
            (O::BrakeTorqueFront, self.brake_torque_front_nm),
            (O::BrakeTorqueRear, self.brake_torque_rear_nm),
            (O::MaxSideslipDeg, Some(self.max_sideslip_deg)),
        ]
    }

    /// Every numeric option given checked against its range: a message naming the
    /// first outside it (as `spelling` names options) and the range.
    pub fn check_ranges(&self, spelling: Spelling) -> Result<(), String> {
        for (option, value) in self.numbers() {
            let (Some(value), Some(range)) = (value, option.range()) else {
                continue;
            };
            range
                .check(value)
                .map_err(|problem| format!("{}: {problem}", spelling.name(option)))?;
        }
        Ok(())
    }
}

/// An option of a manoeuvre run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OptionName {
    Speed,
    HandwheelDeg,
    SteerFile,
    PreviewS,
    PredictionS,
    CourseScale,
    Duration,
    Dt,
    Sample,
    Integrator,
    SpeedControl,
    BrakeAt,
    BrakeTorqueFront,
    BrakeTorqueRear,
    RoadMu,
    MaxSideslipDeg,
}

/// Every option, in the order of [`OptionName`]: the command-line flag, the Python
/// keyword, the range of a number.
pub const OPTIONS: [(OptionName, &str, &str, Option<OptionRange>); 16] = {
    use OptionName as O;
    [
        (O::Speed, "--speed", "speed_kmh", Some(SPEED_KMH)),
        (
            O::HandwheelDeg,
            "--handwheel-deg",
            "handwheel_deg",
            Some(HANDWHEEL_DEG),
        ),
        (O::SteerFile, "--steer-file", "steer_file", None),
        (O::PreviewS, "--preview-s", "preview_s", Some(PREVIEW_S)),
        (
            O::PredictionS,
            "--prediction-s",
            "prediction_s",
            Some(PREDICTION_S),
        ),
        (
            O::CourseScale,
            "--course-scale",
            "course_scale",
            Some(COURSE_SCALE),
        ),
        (O::Duration, "--duration", "duration", Some(DURATION_S)),
        (O::Dt, "--dt", "dt", Some(DT_S)),
        (O::Sample, "--sample", "sample", Some(SAMPLE_S)),
        (O::Integrator, "--integrator", "integrator", None),
        (O::SpeedControl, "--speed-control", "speed_control", None),
        (O::BrakeAt, "--brake-at", "brake_at", Some(BRAKE_AT_S)),
        (
            O::BrakeTorqueFront,
            "--brake-torque-front",
            "brake_torque_front",
            Some(BRAKE_TORQUE_NM),
        ),
        (
            O::BrakeTorqueRear,
            "--brake-torque-rear",
            "brake_torque_rear",
            Some(BRAKE_TORQUE_NM),
        ),
        (O::RoadMu, "--road-mu", "road_mu", None),
        (
            O::MaxSideslipDeg,
            "--max-sideslip-deg",
            "max_sideslip_deg",
            Some(MAX_SIDESLIP_DEG),
        ),
    ]
};

impl OptionName {
    /// Its row of [`OPTIONS`] (which lists the options in their order here).
    fn row(self) -> &'static (OptionName, &'static str, &'static str, Option<OptionRange>) {
        &OPTIONS[self as usize]
    }

    /// The range of a numeric option.
    pub fn range(self) -> Option<OptionRange> {
        self.row().3
    }

    /// Whether its value is text (a name or a file), not a number.
    fn is_text(self) -> bool {
        matches!(
            self,
            Self::SteerFile | Self::Integrator | Self::SpeedControl | Self::RoadMu
        )
    }
}

/// How the user names options: as command-line flags (`--dt 0.002`) or as Python
/// keywords (`dt=0.002`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spelling {
    Flags,
    Keywords,
}

impl Spelling {
    /// The option's name: `--brake-at`, `brake_at`.
    pub fn name(self, option: OptionName) -> &'static str {
        let row = option.row();
        match self {
            Self::Flags => row.1,
            Self::Keywords => row.2,
        }
    }

    /// The option given `value`: `--integrator rk4`, `integrator="rk4"`.
    pub fn with_value(self, option: OptionName, value: &str) -> String {
        let name = self.name(option);
        match self {
            Self::Flags => format!("{name} {value}"),
            Self::Keywords if option.is_text() => format!("{name}=\"{value}\""),
            Self::Keywords => format!("{name}={value}"),
        }
    }

    /// The option whose Python keyword is `keyword`.
    pub fn option_of_keyword(keyword: &str) -> Option<OptionName> {
        OPTIONS.iter().find(|row| row.2 == keyword).map(|row| row.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_lists_each_option_at_its_own_place() {
        for (index, row) in OPTIONS.iter().enumerate() {
            assert_eq!(row.0 as usize, index, "{}", row.1);
            // the keywords are the flags, but for the speed's unit
            let keyword = row.1.trim_start_matches("--").replace('-', "_");
            let expected = if row.0 == OptionName::Speed {
                "speed"
            } else {
                row.2
            };
            assert_eq!(keyword, expected);
        }
    }

    #[test]
    fn a_number_outside_its_range_is_named_as_its_user_wrote_it() {
        let options = ManoeuvreOptions {
            dt_s: Some(0.5),
            ..ManoeuvreOptions::new(Manoeuvre::Slalom)
        };
        let range = DT_S.to_string();
        assert_eq!(
            options.check_ranges(Spelling::Flags),
            Err(format!("--dt: 0.5 is outside the allowed range {range}"))
        );
        assert_eq!(
            options.check_ranges(Spelling::Keywords),
            Err(format!("dt: 0.5 is outside the allowed range {range}"))
        );
        assert_eq!(
            Spelling::Keywords.with_value(OptionName::Integrator, "rk4"),
            "integrator=\"rk4\""
        );
        assert_eq!(
            Spelling::Flags.with_value(OptionName::Dt, "0.5"),
            "--dt 0.5"
        );
        assert_eq!(
            ManoeuvreOptions::new(Manoeuvre::StepSteer).check_ranges(Spelling::Flags),
            Ok(())
        );
    }
}
