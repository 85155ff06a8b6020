//! Road profiles: the height of the left and right wheel tracks as functions of the
//! distance along the road. Single events (bump, pothole, step) are `no_std`; a
//! profile read from a file and the ISO 8608 random roads need `std`. A road's friction
//! ([`RoadFriction`]: uniform, split-μ, or along the road from a file) is a property of
//! the road too.
//!
//! Distances are measured along the road in metres; heights are upward, in metres.
//! How a vehicle's corners see a profile (each axle at its own distance) is
//! [`crate::sim::RoadFeed`]'s job.

mod event;
mod friction;
#[cfg(feature = "std")]
mod iso8608;
#[cfg(feature = "std")]
mod table;

pub use event::{EventShape, RoadEvent, Tracks};
pub use friction::{RoadFriction, SplitFriction, UniformFriction};
#[cfg(feature = "std")]
pub use iso8608::{Iso8608Class, RandomRoad, ISO8608_N0, ISO8608_N_MAX, ISO8608_N_MIN};
#[cfg(feature = "std")]
pub use table::{FrictionTable, ProfileError, ProfileTable, PROFILE_HEIGHT_LIMIT_M};

/// One wheel track of a road.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Track {
    /// The left track (ISO 8855: `y > 0`).
    Left,
    /// The right track.
    Right,
}

/// A road: the height of each track at a distance along it.
pub trait RoadProfile {
    /// Height of `track` at `distance_m`, m.
    fn height_m(&self, track: Track, distance_m: f64) -> f64;
}
