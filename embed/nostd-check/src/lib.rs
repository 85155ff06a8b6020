//! A `#![no_std]` library that uses what an embedded target needs from `vehicle`: the
//! HMMWV model (published form), the [`Model`] trait and a fixed-step RK4 step, with no
//! allocator. `.ci/run` builds it (`cargo build -p nostd-check`), so anything in that
//! path that starts to need `std` or `alloc` fails CI; the crate declares no allocator
//! and no `extern crate alloc`, so a `Vec` or `Box` in the path would not compile.
//!
//! It is also the smallest example of embedding a model in a fixed-rate loop: one call
//! per control period advances the state by one RK4 step with the inputs held.
#![no_std]

use vehicle::hmmwv::Hmmwv14Published;
use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::SVector;
use vehicle::Model;

/// States of the published HMMWV model.
pub const NX: usize = Hmmwv14Published::NX;
/// Inputs of the published HMMWV model.
pub const NU: usize = Hmmwv14Published::NU;
/// Outputs of the published HMMWV model.
pub const NY: usize = Hmmwv14Published::NY;

/// The HMMWV advanced at a fixed rate, as a hardware-in-the-loop rig would run it.
#[derive(Clone, Debug)]
pub struct FixedRateHmmwv {
    model: Hmmwv14Published,
    time: f64,
    state: SVector<f64, NX>,
}

impl FixedRateHmmwv {
    /// The model with default parameters, driving straight at `speed_mps` with every
    /// wheel rolling freely.
    pub fn straight_running(speed_mps: f64) -> Self {
        let model = Hmmwv14Published::default();
        let mut state = SVector::zeros();
        state[Hmmwv14Published::IDX_VX] = speed_mps;
        let spin = speed_mps / model.params().re;
        for index in [
            Hmmwv14Published::IDX_OMEGA_FL,
            Hmmwv14Published::IDX_OMEGA_FR,
            Hmmwv14Published::IDX_OMEGA_RL,
            Hmmwv14Published::IDX_OMEGA_RR,
        ] {
            state[index] = spin;
        }
        Self {
            model,
            time: 0.0,
            state,
        }
    }

    /// Advances by one RK4 step of `dt` with `inputs` held over the step and returns
    /// the outputs at the new state.
    pub fn step(&mut self, inputs: &SVector<f64, NU>, dt: f64) -> SVector<f64, NY> {
        self.state = rk4_step(
            &Driven::new(&self.model, inputs),
            self.time,
            &self.state,
            dt,
        );
        self.time += dt;
        self.model.outputs(self.time, &self.state, inputs)
    }

    /// The current state.
    pub fn state(&self) -> &SVector<f64, NX> {
        &self.state
    }
}
