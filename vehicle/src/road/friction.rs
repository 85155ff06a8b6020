//! Road friction as a property of the road: the friction coefficient μ of each wheel
//! track along the road, which the tire laws use in place of their nominal μ0 (the HMMWV
//! takes it as its `mu_change` inputs, μ − μ0 per tire). A constant road and a split-μ
//! road (each track its own μ) are `no_std`; friction along the road from a file is
//! [`super::FrictionTable`].

use super::Track;

/// A road's friction coefficient along each track.
pub trait RoadFriction {
    /// μ of `track` at `distance_m`.
    fn mu(&self, track: Track, distance_m: f64) -> f64;
}

/// The same μ everywhere on both tracks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UniformFriction(pub f64);

impl RoadFriction for UniformFriction {
    fn mu(&self, _track: Track, _distance_m: f64) -> f64 {
        self.0
    }
}

/// A split-μ road: each track its own μ over the whole road.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SplitFriction {
    /// μ of the left track.
    pub left: f64,
    /// μ of the right track.
    pub right: f64,
}

impl RoadFriction for SplitFriction {
    fn mu(&self, track: Track, _distance_m: f64) -> f64 {
        match track {
            Track::Left => self.left,
            Track::Right => self.right,
        }
    }
}

#[cfg(feature = "std")]
impl RoadFriction for super::FrictionTable {
    fn mu(&self, track: Track, distance_m: f64) -> f64 {
        super::FrictionTable::mu(self, track, distance_m)
    }
}
