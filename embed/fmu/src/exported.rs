//! The model this FMU exports, what FMI needs of it beyond the [`Model`] trait (its
//! parameter table), the internal step of Co-Simulation, and the GUID that ties the
//! binary to its description.

use vehicle::hmmwv::{Hmmwv14Published, Hmmwv14PublishedParams};
use vehicle::Model;

/// The exported model.
pub type Exported = Hmmwv14Published;
/// States of the exported model.
pub const NX: usize = Hmmwv14Published::NX;
/// Inputs of the exported model.
pub const NU: usize = Hmmwv14Published::NU;
/// Outputs of the exported model.
pub const NY: usize = Hmmwv14Published::NY;
/// Parameters of the exported model.
pub const NP: usize = Hmmwv14PublishedParams::NAMES.len();

/// The FMU's model identifier: the name of its shared library.
pub const MODEL_IDENTIFIER: &str = <Exported as Model<NX, NU, NY>>::NAME;

/// Largest internal RK4 step of Co-Simulation, s; a communication step is split into
/// the fewest equal steps no longer than this.
pub const CO_SIMULATION_MAX_STEP: f64 = 1e-3;

/// Most internal RK4 steps one `fmi2DoStep` takes (a communication step of up to
/// 1000 s; about a second of computation in a release build): a longer step is
/// refused rather than left to block the importer.
pub const CO_SIMULATION_MAX_SUBSTEPS: u64 = 1_000_000;

/// Parameter names, in value-reference order.
pub const PARAM_NAMES: [&str; NP] = Hmmwv14PublishedParams::NAMES;
/// Parameter units.
pub const PARAM_UNITS: [&str; NP] = Hmmwv14PublishedParams::UNITS;
/// Parameter descriptions.
pub const PARAM_DOCS: [&str; NP] = Hmmwv14PublishedParams::DOCS;

/// The parameter values of `model`, in value-reference order.
pub fn param_values(model: &Exported) -> [f64; NP] {
    model.params().values()
}

/// Sets parameter `index` of `model` to a value `Instance::check_settable` has checked
/// against the parameter table, so the table accepts it.
pub fn set_param(model: &mut Exported, index: usize, value: f64) {
    // the name and the value come from the model's own table; a refusal leaves the
    // parameter unchanged, as the table's check has already reported it
    let _ = model.set_param(PARAM_NAMES[index], value);
}

const SOURCE: &str = <Exported as Model<NX, NU, NY>>::SOURCE;
const GUID_HIGH: u64 = <Exported as Model<NX, NU, NY>>::SOURCE_HASH;
const GUID_LOW: u64 = vehicle::meta::fnv1a(SOURCE.as_bytes(), GUID_HIGH);

/// The GUID in `modelDescription.xml`, checked by `fmi2Instantiate`: a hash of the
/// model's declaration, so a binary and a description of different models do not load
/// together.
pub fn guid() -> String {
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        GUID_HIGH >> 32,
        (GUID_HIGH >> 16) & 0xffff,
        GUID_HIGH & 0xffff,
        GUID_LOW >> 48,
        GUID_LOW & 0xffff_ffff_ffff
    )
}
