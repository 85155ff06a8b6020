//! A `#![no_std]` library that uses what an embedded target needs from `vehicle`: a
//! generated model, the [`Model`] trait and a fixed-step RK4 step, with no allocator.
//! `.ci/run` builds it (`cargo build -p nostd-check`), so anything in that path that
//! starts to need `std` or `alloc` fails CI; the crate declares no allocator and no
//! `extern crate alloc`, so a `Vec` or `Box` in the path would not compile.
//!
//! It is also the smallest example of embedding a model in a fixed-rate loop: one call
//! per control period advances the state by one RK4 step with the inputs held. Any
//! model fits [`FixedRate`]; [`FixedRateHmmwv`] is the published HMMWV's.
#![no_std]

use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::SVector;
use vehicle::Model;

/// The published HMMWV advanced at a fixed rate, as a hardware-in-the-loop rig runs it.
pub type FixedRateHmmwv = FixedRate<
    vehicle::hmmwv::Hmmwv14Published,
    { vehicle::hmmwv::Hmmwv14Published::NX },
    { vehicle::hmmwv::Hmmwv14Published::NU },
    { vehicle::hmmwv::Hmmwv14Published::NY },
>;

/// A model advanced at a fixed rate.
#[derive(Clone, Debug)]
pub struct FixedRate<M, const NX: usize, const NU: usize, const NY: usize> {
    model: M,
    time: f64,
    state: SVector<f64, NX>,
}

impl<M, const NX: usize, const NU: usize, const NY: usize> FixedRate<M, NX, NU, NY>
where
    M: Model<NX, NU, NY>,
{
    /// `model` from `state` at `t = 0`.
    pub fn new(model: M, state: SVector<f64, NX>) -> Self {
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
