//! The runs of the study (reference §5): the 90° step steer to the right at 120 km/h
//! (saturated), its two linear-range variants, the open-loop double lane change and
//! the slalom, each with its handwheel profile, speed and duration.

use crate::maneuver::{DoubleLaneChange, HandwheelProfile, Slalom, StepSteer};

/// The handwheel profile of a study run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StudySteering {
    /// A step steer (§5.1).
    Step(StepSteer),
    /// The open-loop double lane change (§5.2).
    LaneChange(DoubleLaneChange),
    /// The slalom (§5.3).
    Slalom(Slalom),
}

impl StudySteering {
    /// The profile.
    pub fn profile(&self) -> &dyn HandwheelProfile {
        match self {
            Self::Step(step) => step,
            Self::LaneChange(lane_change) => lane_change,
            Self::Slalom(slalom) => slalom,
        }
    }
}

/// One run of the study.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StudyRun {
    /// File-name-safe name of the run.
    pub name: &'static str,
    /// What it is, for tables.
    pub title: &'static str,
    /// Speed held, km/h.
    pub speed_kmh: f64,
    /// Handwheel profile.
    pub steering: StudySteering,
    /// Simulated time, s.
    pub duration_s: f64,
}

impl StudyRun {
    /// The speed held, m/s.
    pub fn speed_mps(&self) -> f64 {
        self.speed_kmh / 3.6
    }
}

/// A step of `amplitude_deg` (ISO sign) ramped over 0.2 s from t = 1 s.
const fn step(amplitude_deg: f64) -> StudySteering {
    StudySteering::Step(StepSteer {
        amplitude_deg,
        start_s: 1.0,
        ramp_s: 0.2,
    })
}

/// The study's runs, in the order the validation table lists them.
pub const STUDY_RUNS: [StudyRun; 5] = [
    StudyRun {
        name: "step-90deg-120kmh",
        title: "step 90 deg right, 120 km/h",
        speed_kmh: 120.0,
        steering: step(-90.0),
        // Saturated, the yaw rate rings with a period of about 2 s for some 15 s
        // before it settles; 30 s gives a steady last second.
        duration_s: 30.0,
    },
    StudyRun {
        name: "step-90deg-50kmh",
        title: "step 90 deg right, 50 km/h",
        speed_kmh: 50.0,
        steering: step(-90.0),
        duration_s: 10.0,
    },
    StudyRun {
        name: "step-20deg-120kmh",
        title: "step 20 deg right, 120 km/h",
        speed_kmh: 120.0,
        steering: step(-20.0),
        duration_s: 10.0,
    },
    StudyRun {
        name: "double-lane-change",
        title: "double lane change 30 deg, 120 km/h",
        speed_kmh: 120.0,
        steering: StudySteering::LaneChange(DoubleLaneChange {
            amplitude_deg: 30.0,
            start_s: 1.0,
            period_s: 2.5,
            dwell_s: 1.0,
        }),
        duration_s: 10.0,
    },
    StudyRun {
        name: "slalom",
        title: "slalom 60 deg, 50 km/h, 18 m",
        speed_kmh: 50.0,
        steering: StudySteering::Slalom(Slalom {
            amplitude_deg: 60.0,
            start_s: 1.0,
            frequency_hz: 50.0 / 3.6 / 36.0,
            cycles: 5,
        }),
        duration_s: 15.0,
    },
];
