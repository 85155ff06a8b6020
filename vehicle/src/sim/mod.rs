//! What runs any generated model: the integration methods, the parameter set as tools
//! see it, parameter files, the road under a four-corner vehicle, and the frequency
//! response of a linearised model. Nothing here names a particular model; what the
//! HMMWV study adds on top lives in [`crate::hmmwv::study`].

mod frequency_response;
mod method;
mod param_ranges;
mod param_set;
mod road_feed;

#[cfg(feature = "std")]
mod params_file;

pub use frequency_response::StateSpace;
pub use method::Method;
pub use param_ranges::{range_of, ParamRange, PARAM_RANGES};
pub use param_set::ParamSet;
pub use road_feed::RoadFeed;

#[cfg(feature = "std")]
pub use params_file::{params_from_toml, params_to_toml, ParamsError};
