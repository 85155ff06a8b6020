//! The generic layer after the derivation: what runs, records and linearises any
//! `M: Model<NX, NU, NY>`. [`run`] integrates a model driven by [`Inputs`](crate::integrate::Inputs)
//! (a closure, constants or an [`InputTable`] of named columns) from a given state or
//! its [`equilibrium`], with a chosen [`Method`], streaming samples to a [`Recorder`]
//! ([`CsvRecorder`] with the model's names and SI units, a bounded [`MemoryRecorder`]);
//! a [`Manifest`] records what produced a CSV; [`RunColumns`] reads signals of any run's
//! CSV back by name and [`difference`] compares two of them. [`StateSpace`] and [`modes`] linearise
//! and classify every eigenvalue. Nothing here names a particular model; what the HMMWV
//! study adds on top lives in [`crate::hmmwv::study`].

mod frequency_response;
mod method;
mod road_feed;

#[cfg(feature = "std")]
mod columns;
#[cfg(feature = "std")]
mod compare;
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
pub use road_feed::{FrictionFeed, RoadFeed};

#[cfg(feature = "std")]
pub use columns::{Column, ColumnsError, RunColumns};
#[cfg(feature = "std")]
pub use compare::{difference, CompareError, Difference, Series};
#[cfg(feature = "std")]
pub(crate) use equilibrium::least_norm_solve;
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
pub use params_file::{params_from_toml, params_to_toml, ParamProblem, ParamsError};
#[cfg(feature = "std")]
pub use plot::{plot_overlay, plot_panels, plot_signals, Line, Marker, Panel, PlotError};
#[cfg(feature = "std")]
pub use record::{csv_header, CsvRecorder, MemoryRecorder, Recorded, Recorder, SampleRef, Thinned};
#[cfg(feature = "std")]
pub use run::{
    describe_stop, error_time, run, DivergenceTest, NamedState, RunEnd, RunReport, RunSpec,
    RunSpecError, StepsTaken, Stops,
};
