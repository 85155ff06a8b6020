//! Whether a run stayed inside the cones of a lane course: the vehicle's footprint
//! (the rectangle of its axles and overall width) is placed at every recorded sample,
//! and each lane keeps the farthest any footprint corner lay outside its cone lines.

use super::{Sample, Trajectory, VehicleModel};
use crate::maneuver::{IsoLaneChangeCourse, Lane};
use crate::math;

/// How far the footprint left one lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaneExcursion {
    /// The lane.
    pub lane: Lane,
    /// The largest distance of a footprint corner outside the cone lines while it was
    /// alongside the lane, m (0: clean).
    pub max_excursion_m: f64,
    /// Whether any footprint corner was alongside the lane at a sample (false when the
    /// run ended before the lane).
    pub reached: bool,
}

/// Where the footprint's corners (fl, fr, rl, rr: each axle's distance ahead of the CG,
/// at the left and right edges of a vehicle `width_m` wide) of `model` are at `sample`.
pub fn footprint_corners<M: VehicleModel>(
    model: &M,
    width_m: f64,
    sample: &Sample,
) -> [(f64, f64); 4] {
    let half_width = 0.5 * width_m;
    let along = model.corner_offsets_m();
    let across = [half_width, -half_width, half_width, -half_width];
    let (sin_psi, cos_psi) = (math::sin(sample.heading_rad), math::cos(sample.heading_rad));
    core::array::from_fn(|corner| {
        let (along, across) = (along[corner], across[corner]);
        (
            sample.x_m + along * cos_psi - across * sin_psi,
            sample.y_m + along * sin_psi + across * cos_psi,
        )
    })
}

/// The lanes of `course` with how far `trajectory` of `model` left each.
pub fn lane_excursions<M: VehicleModel>(
    model: &M,
    course: &IsoLaneChangeCourse,
    trajectory: &Trajectory,
) -> [LaneExcursion; 3] {
    let mut excursions = course.lanes().map(|lane| LaneExcursion {
        lane,
        max_excursion_m: 0.0,
        reached: false,
    });
    for sample in trajectory.samples() {
        for (x, y) in footprint_corners(model, course.vehicle_width_m, sample) {
            for excursion in excursions.iter_mut().filter(|e| e.lane.spans(x)) {
                excursion.reached = true;
                excursion.max_excursion_m =
                    excursion.max_excursion_m.max(excursion.lane.excursion_m(y));
            }
        }
    }
    excursions
}
