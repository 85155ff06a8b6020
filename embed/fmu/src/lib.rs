//! `hmmwv-fmu`: the published HMMWV model (`vehicle::hmmwv::Hmmwv14Published`) as an FMI
//! 2.0 FMU for Model Exchange and Co-Simulation, and what packages it.
//!
//! The same library is the FMU's binary (the `cdylib`, with the `fmi2*` functions of
//! [`fmi2`]) and the packager's code (the `rlib`, used by the `hmmwv-fmu` program):
//! both take the variables' value references from [`layout`] and the GUID from
//! [`exported`], so the description and the binary cannot disagree.
//!
//! Modules: [`exported`] (which model, its parameter table, the GUID), [`layout`]
//! (value references of parameters, states, derivatives, inputs, outputs),
//! [`description`] (`modelDescription.xml`), [`library`] (the check that a shared library
//! is an FMU library), [`package`] (the zip), [`instance`] (one
//! FMU instance: FMI state machine, values, evaluation, logging), [`fmi2`] (the C
//! functions).

pub mod description;
pub mod exported;
pub mod fmi2;
pub mod instance;
pub mod layout;
pub mod library;
pub mod package;
