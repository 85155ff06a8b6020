//! Driver inputs for the handling manoeuvres of the model reference (§5): handwheel
//! angle profiles as functions of time, the ISO 3888-1 course with a pure-pursuit
//! driver that steers from the vehicle's pose, and a PI speed hold for the drive
//! torques.
//!
//! Angles are handwheel angles in degrees, ISO sign (positive turns left); divide by the
//! steering ratio for the road-wheel angle. The profiles are continuous in time (the step
//! steer for a positive ramp time), so an integrator never has to step over a jump.

mod double_lane_change;
mod lane_course;
mod path;
mod slalom;
mod speed_hold;
mod step_steer;
mod table;
#[cfg(feature = "std")]
mod table_csv;

pub use double_lane_change::DoubleLaneChange;
pub use lane_course::{IsoLaneChangeCourse, Lane, HMMWV_WIDTH_M};
pub use path::{
    Path, Pose, PoseSteering, PurePursuit, SteeringGeometry, DEFAULT_PREDICTION_S,
    DEFAULT_PREVIEW_S,
};
pub use slalom::Slalom;
pub use speed_hold::SpeedHold;
pub use step_steer::StepSteer;
pub use table::{HandwheelTable, SampleProblem, TableError, TableSample};
#[cfg(feature = "std")]
pub use table_csv::{LineProblem, TableFileError};

/// A handwheel angle as a function of time.
pub trait HandwheelProfile {
    /// The handwheel angle at `t` seconds, in degrees.
    fn handwheel_deg(&self, t: f64) -> f64;

    /// The handwheel angle at `t` seconds, in radians.
    fn handwheel_rad(&self, t: f64) -> f64 {
        self.handwheel_deg(t).to_radians()
    }
}
