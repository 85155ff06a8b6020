//! Running the HMMWV models through the study's manoeuvres: the straight-running start,
//! the driver (a handwheel profile plus speed control), the recorded trajectory, the
//! study's runs and their expected bands, the tire choices, and (behind `std`) the
//! HMMWV CSV in degrees and g, PNG plots, the course check, the linearisation at
//! straight running and ride runs with their comfort metrics, and the plan of a
//! manoeuvre run from its options (`hmmwv run`, `hmmwv sweep`, Python's `manoeuvre`).
//!
//! Everything is generic over [`VehicleModel`], the few index constants a 28-state,
//! 17-input HMMWV model must name, so a second HMMWV variant needs one `impl`.

mod bands;
mod driver;
mod runs;
mod straight;
mod tire;
mod vehicle_model;

#[cfg(feature = "std")]
mod braking;
#[cfg(feature = "std")]
mod comfort;
#[cfg(feature = "std")]
mod course_check;
#[cfg(feature = "std")]
mod course_plot;
#[cfg(feature = "std")]
mod csv_out;
#[cfg(feature = "std")]
mod linearize;
#[cfg(feature = "std")]
mod options;
#[cfg(feature = "std")]
mod plan;
#[cfg(feature = "std")]
mod plot;
#[cfg(feature = "std")]
mod ride;
#[cfg(feature = "std")]
mod ride_csv;
#[cfg(feature = "std")]
mod ride_plot;
#[cfg(feature = "std")]
mod road_mu;
#[cfg(feature = "std")]
mod run;
#[cfg(feature = "std")]
mod setup;
#[cfg(feature = "std")]
mod step_choice;
#[cfg(feature = "std")]
mod trajectory;
#[cfg(feature = "std")]
mod transmissibility;

pub use bands::{Band, Measure, Quantity, STUDY_BANDS};
#[cfg(feature = "std")]
pub use braking::{
    brake_in_turn, straight_braking, BrakeInTurn, StraightBraking, STOPPED_MPS, TURN_READING_S,
};
pub use driver::{BrakeApplication, DriverInputs, SpeedControl, Steering, SPEED_HOLD_PERIOD_S};
pub use runs::{StudyRun, StudySteering, STUDY_RUNS};
pub use straight::straight_running_state;
pub use tire::TireChoice;
pub use vehicle_model::{ParamSet, VehicleModel, NU, NX, NY};

#[cfg(feature = "std")]
pub use bands::{evaluate, BandResult};
#[cfg(feature = "std")]
pub use comfort::{
    RideChannels, RideMeter, RideMetrics, CORNERS, LIFT_FRACTION_LIMIT, SUSTAINED_LIFT_S,
    TRAVEL_LIMIT_M, WHEEL_LIFT_LOAD_N,
};
#[cfg(feature = "std")]
pub use course_check::{footprint_corners, lane_excursions, LaneExcursion};
#[cfg(feature = "std")]
pub use course_plot::{lane_verdict, plot_course_png, LANE_NAMES};
#[cfg(feature = "std")]
pub use csv_out::{HmmwvCsvRecorder, CSV_HEADER};
#[cfg(feature = "std")]
pub use linearize::{linearize, mode_label};
#[cfg(feature = "std")]
pub use options::{
    choice_name, choice_names, parse_choice, IntegratorChoice, Manoeuvre, ManoeuvreOptions,
    OptionName, SpeedControlChoice, Spelling, BRAKE_AT_S, BRAKE_TORQUE_NM, COURSE_SCALE,
    DEFAULT_MAX_SIDESLIP_DEG, DEFAULT_SAMPLE_S, DT_S, DURATION_S, HANDWHEEL_DEG, MAX_SIDESLIP_DEG,
    OPTIONS, PREDICTION_S, PREVIEW_S, SAMPLE_S, SPEED_KMH,
};
#[cfg(feature = "std")]
pub use plan::{method, Plan, MAX_ROWS};
#[cfg(feature = "std")]
pub use plot::plot_png;
#[cfg(feature = "std")]
pub use ride::{ride, ride_recorded, RideSettings};
#[cfg(feature = "std")]
pub use ride_csv::{RideCsvRecorder, RIDE_CSV_HEADER};
#[cfg(feature = "std")]
pub use ride_plot::{plot_psd_png, plot_ride_png, plot_transmissibility_png};
#[cfg(feature = "std")]
pub use road_mu::{road_friction, SharedFriction};
#[cfg(feature = "std")]
pub use run::{run, run_recorded, sideslip_exceeded, RunOutcome, RunSettings};
#[cfg(feature = "std")]
pub use setup::RunSetup;
#[cfg(feature = "std")]
pub use step_choice::{default_rk4_step, RK4_STABILITY_MARGIN};
#[cfg(feature = "std")]
pub use trajectory::{Sample, Trajectory, TrajectoryRecorder};
#[cfg(feature = "std")]
pub use transmissibility::{transmissibility, Transmissibility};

use crate::sim::RoadFeed;
#[cfg(feature = "std")]
use crate::sim::{Method, PlotError, StateSpace};
