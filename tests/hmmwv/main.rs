//! Validation of the generated HMMWV 14-DOF model (published form, `vehicle::hmmwv`):
//! agreement with an independent hand-written implementation of the reference
//! equations, its derivatives, and the sanity checks of the model reference §6.

mod agreement;
mod derivatives;
mod eigen;
mod handling;
mod statics;
mod support;
