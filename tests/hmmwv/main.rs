//! Validation of the generated HMMWV 14-DOF model (published form, `vehicle::hmmwv`):
//! agreement with an independent hand-written implementation of the reference
//! equations, its derivatives, and the sanity checks of the model reference §6.

mod agreement;
mod calspan;
mod derivatives;
mod eigen;
mod handling;
mod manoeuvres;
mod statics;
mod support;
