//! The generic layer after the derivation: what runs, records and linearises any
//! `M: Model<NX, NU, NY>`. [`run`] integrates a model driven by [`Inputs`](crate::integrate::Inputs)
//! (a closure, constants or an [`InputTable`] of named columns) from a given state or
//! its [`equilibrium`], with a chosen [`Method`], streaming samples to a [`Recorder`]
//! ([`CsvRecorder`] with the model's names and SI units, a bounded [`MemoryRecorder`]);
//! a [`Manifest`] records what produced a CSV. [`StateSpace`] and [`modes`] linearise
//! and classify every eigenvalue. Nothing here names a particular model; what the HMMWV
//! study adds on top lives in [`crate::hmmwv::study`].

mod frequency_response;
mod method;
mod param_ranges;
mod param_set;
mod road_feed;

#[cfg(feature = "std")]
mod equilibrium;
#[cfg(feature = "std")]
mod input_table;
#[cfg(feature = "std")]
mod manifest;
#[cfg(feature = "std")]
mod modes;
#[cfg(feature = "std")]
mod number_text;
#[cfg(feature = "std")]
mod params_file;
#[cfg(feature = "std")]
pub(crate) mod plot;
#[cfg(feature = "std")]
mod record;
#[cfg(feature = "std")]
mod run;

pub use frequency_response::StateSpace;
pub use method::Method;
pub use param_ranges::{range_of, ParamRange, PARAM_RANGES};
pub use param_set::ParamSet;
pub use road_feed::RoadFeed;

#[cfg(feature = "std")]
pub use equilibrium::{equilibrium, EquilibriumError, EquilibriumTolerance, MAX_NEWTON_ITERATIONS};
#[cfg(feature = "std")]
pub use input_table::{InputTable, InputTableError};
#[cfg(feature = "std")]
pub use manifest::{manifest_path, Manifest, RunStatus, StepRecord};
#[cfg(feature = "std")]
pub use modes::{modal_table, modes, Mode, ModeKind, ModesError, MAX_SCHUR_ITERATIONS};
#[cfg(feature = "std")]
pub use number_text::{value_text, write_value, SampleTimes};
#[cfg(feature = "std")]
pub use params_file::{params_from_toml, params_to_toml, ParamProblem, ParamsError, ParamsRead};
#[cfg(feature = "std")]
pub use plot::{plot_signals, PlotError};
#[cfg(feature = "std")]
pub use record::{csv_header, CsvRecorder, MemoryRecorder, Recorded, Recorder, SampleRef, Thinned};
#[cfg(feature = "std")]
pub use run::{
    describe_stop, error_time, run, DivergenceTest, NamedState, RunEnd, RunReport, RunSpec,
    RunSpecError, StepsTaken, Stops,
};

/// The units of model `M`'s outputs (empty until the model declares them).
#[cfg(feature = "std")]
#[allow(clippy::extra_unused_type_parameters)]
fn output_units<M, const NX: usize, const NU: usize, const NY: usize>() -> [&'static str; NY]
where
    M: crate::Model<NX, NU, NY>,
{
    [""; NY]
}

/// The hash of model `M`'s declaration (64-bit FNV-1a of its source text), hexadecimal.
#[cfg(feature = "std")]
pub fn source_hash<M, const NX: usize, const NU: usize, const NY: usize>() -> String
where
    M: crate::Model<NX, NU, NY>,
{
    let hash = M::SOURCE
        .bytes()
        .fold(0xcbf2_9ce4_8422_2325_u64, |hash, byte| {
            (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3)
        });
    format!("{hash:016x}")
}
