//! How the four corners of a vehicle see a road: each corner's tire stands on its track
//! (fl, rl on the left, fr, rr on the right) at the distance the CG has travelled plus
//! the corner's offset ahead of the CG, so the rear axle meets every feature
//! `wheelbase / speed` after the front one. The travelled distance is the global `X` of
//! the CG: the road runs along `X` (a ride run drives straight ahead). A road's friction
//! reaches the corners the same way ([`FrictionFeed`]).

use crate::road::{RoadFriction, RoadProfile, Track};

/// The track under each corner, fl, fr, rl, rr.
const CORNER_TRACKS: [Track; 4] = [Track::Left, Track::Right, Track::Left, Track::Right];

/// A road as seen by the corners of one vehicle.
#[derive(Clone, Copy)]
pub struct RoadFeed<'a> {
    road: &'a dyn RoadProfile,
    corner_offsets_m: [f64; 4],
}

impl<'a> RoadFeed<'a> {
    /// `road` under corners `corner_offsets_m` ahead of the CG (fl, fr, rl, rr).
    pub fn new(road: &'a dyn RoadProfile, corner_offsets_m: [f64; 4]) -> Self {
        Self {
            road,
            corner_offsets_m,
        }
    }

    /// The road heights under the corners when the CG is at `distance_m`, m.
    pub fn heights_m(&self, distance_m: f64) -> [f64; 4] {
        core::array::from_fn(|corner| {
            self.road.height_m(
                CORNER_TRACKS[corner],
                distance_m + self.corner_offsets_m[corner],
            )
        })
    }
}

/// A road's friction as seen by the corners of one vehicle, as the change from the
/// tire law's nominal μ0 that the model takes per corner.
#[derive(Clone, Copy)]
pub struct FrictionFeed<'a> {
    friction: &'a dyn RoadFriction,
    corner_offsets_m: [f64; 4],
    nominal_mu: f64,
}

impl<'a> FrictionFeed<'a> {
    /// `friction` under corners `corner_offsets_m` ahead of the CG (fl, fr, rl, rr), for
    /// a model whose tire law's nominal friction is `nominal_mu`.
    pub fn new(
        friction: &'a dyn RoadFriction,
        corner_offsets_m: [f64; 4],
        nominal_mu: f64,
    ) -> Self {
        Self {
            friction,
            corner_offsets_m,
            nominal_mu,
        }
    }

    /// μ − μ0 under the corners when the CG is at `distance_m`.
    pub fn changes(&self, distance_m: f64) -> [f64; 4] {
        core::array::from_fn(|corner| {
            self.friction.mu(
                CORNER_TRACKS[corner],
                distance_m + self.corner_offsets_m[corner],
            ) - self.nominal_mu
        })
    }
}
