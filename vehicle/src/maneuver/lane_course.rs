//! The ISO 3888-1 double-lane-change course (reference §5.2, definition 1): five
//! sections along the global X axis, three of them lanes marked by cones whose widths
//! follow the vehicle width, and the centreline a path-following driver steers along.
//!
//! The reference gives the lateral offset of the middle lane as 3.5 m without saying
//! between which lines; here it is the offset of the lane centrelines (left, ISO sign).
//! The transitions of the centreline are cosine blends, so the path and its slope are
//! continuous. `length_scale` stretches every section, the way CarSim-type studies make
//! the course drivable at speeds above what ISO 3888-1 intends.

use core::f64::consts::PI;

use super::path::Path;
use crate::math;

/// One lane of the course: cones on both sides between two X stations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lane {
    /// Where the lane begins, m (global X).
    pub start_m: f64,
    /// Where the lane ends, m.
    pub end_m: f64,
    /// Lateral position of its centreline, m (global Y, left positive).
    pub centre_m: f64,
    /// Width between the cone lines, m.
    pub width_m: f64,
}

impl Lane {
    /// Whether global X `x_m` lies within the lane's length.
    pub fn spans(&self, x_m: f64) -> bool {
        (self.start_m..=self.end_m).contains(&x_m)
    }

    /// How far lateral position `y_m` lies outside the cone lines, m (0 inside).
    pub fn excursion_m(&self, y_m: f64) -> f64 {
        ((y_m - self.centre_m).abs() - 0.5 * self.width_m).max(0.0)
    }
}

/// The ISO 3888-1 course for a vehicle of a given width, starting at X = `start_m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IsoLaneChangeCourse {
    /// Overall vehicle width `W`, m.
    pub vehicle_width_m: f64,
    /// Global X of the entry lane's first cones, m.
    pub start_m: f64,
    /// Lateral offset of the middle lane's centreline, m (left positive).
    pub offset_m: f64,
    /// Factor on every section length (1 = ISO 3888-1).
    pub length_scale: f64,
}

/// Section lengths of ISO 3888-1, m: entry lane, transition, offset lane, transition,
/// exit lane.
const SECTION_LENGTHS_M: [f64; 5] = [15.0, 30.0, 25.0, 25.0, 15.0];

/// The HMMWV's overall width (reference §5.2), m.
pub const HMMWV_WIDTH_M: f64 = 2.16;

impl Default for IsoLaneChangeCourse {
    /// The HMMWV's course: W = 2.16 m, offset 3.5 m, ISO lengths, starting 50 m ahead.
    fn default() -> Self {
        Self {
            vehicle_width_m: HMMWV_WIDTH_M,
            start_m: 50.0,
            offset_m: 3.5,
            length_scale: 1.0,
        }
    }
}

impl IsoLaneChangeCourse {
    /// Global X of the section boundaries: `[start, end of entry lane, …, end]`.
    fn stations_m(&self) -> [f64; 6] {
        let mut stations = [self.start_m; 6];
        for (index, length) in SECTION_LENGTHS_M.iter().enumerate() {
            stations[index + 1] = stations[index] + length * self.length_scale;
        }
        stations
    }

    /// Global X where the exit lane ends, m.
    pub fn end_m(&self) -> f64 {
        self.stations_m()[5]
    }

    /// The three lanes: entry (1.1 W + 0.25 m), offset (1.2 W + 0.25 m) and exit
    /// (1.3 W + 0.25 m).
    pub fn lanes(&self) -> [Lane; 3] {
        let stations = self.stations_m();
        let lane = |section: usize, centre_m: f64, width_factor: f64| Lane {
            start_m: stations[section],
            end_m: stations[section + 1],
            centre_m,
            width_m: width_factor * self.vehicle_width_m + 0.25,
        };
        [
            lane(0, 0.0, 1.1),
            lane(2, self.offset_m, 1.2),
            lane(4, 0.0, 1.3),
        ]
    }
}

/// `0` before `from`, `1` after `to`, a cosine blend between.
fn cosine_blend(x: f64, from: f64, to: f64) -> f64 {
    let fraction = ((x - from) / (to - from)).clamp(0.0, 1.0);
    0.5 * (1.0 - math::cos(PI * fraction))
}

impl Path for IsoLaneChangeCourse {
    fn lateral_m(&self, x_m: f64) -> f64 {
        let stations = self.stations_m();
        self.offset_m
            * (cosine_blend(x_m, stations[1], stations[2])
                - cosine_blend(x_m, stations[3], stations[4]))
    }
}
