//! Single road events on a flat road: a half-sine or cosine bump, a rectangular
//! pothole and a step, on one track or both.

use core::f64::consts::{PI, TAU};

use super::{RoadProfile, Track};

/// The shape of an event, over its length `L` from its start `ξ = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EventShape {
    /// `H sin(π ξ / L)`: rises with a slope at its ends.
    HalfSine,
    /// `H (1 − cos(2π ξ / L)) / 2`: a smooth (haversine) bump.
    Cosine,
    /// A rectangular dip of depth `H` over the length (vertical edges).
    Pothole,
    /// The road rises by `H` at the start and stays there (the length is unused).
    Step,
}

/// Which tracks an event lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tracks {
    /// Both tracks.
    Both,
    /// Only `Track`.
    Only(Track),
}

/// One event on an otherwise flat road.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadEvent {
    /// The shape.
    pub shape: EventShape,
    /// Height of a bump or step, depth of a pothole, m.
    pub height_m: f64,
    /// Length along the road, m.
    pub length_m: f64,
    /// Distance of its start, m.
    pub start_m: f64,
    /// The tracks it lies on.
    pub tracks: Tracks,
}

impl RoadEvent {
    /// The event's height at `distance_m` on a track it lies on.
    fn profile_m(&self, distance_m: f64) -> f64 {
        let xi = distance_m - self.start_m;
        let inside = (0.0..=self.length_m).contains(&xi);
        let fraction = xi / self.length_m;
        match self.shape {
            EventShape::Step if xi >= 0.0 => self.height_m,
            EventShape::Step => 0.0,
            _ if !inside => 0.0,
            EventShape::HalfSine => self.height_m * libm::sin(PI * fraction),
            EventShape::Cosine => 0.5 * self.height_m * (1.0 - libm::cos(TAU * fraction)),
            EventShape::Pothole => -self.height_m,
        }
    }
}

impl RoadProfile for RoadEvent {
    fn height_m(&self, track: Track, distance_m: f64) -> f64 {
        match self.tracks {
            Tracks::Only(only) if only != track => 0.0,
            _ => self.profile_m(distance_m),
        }
    }
}
