//! Speed of the generated 14-DOF HMMWV (published form) against its baselines, each
//! measured in the same run so that the figure that matters is a ratio:
//!
//! - [`rhs`]: one right-hand side, generated against the hand-written reference;
//! - [`jacobian`]: `jacobian_x` and `jacobian_u` against central finite differences of
//!   the generated `rhs` and against dual numbers through the hand-written `rhs`;
//! - [`maneuver`]: the 10 s double lane change at 120 km/h with RK4 at 1 ms, adaptive
//!   Dormand–Prince and implicit ROS34PW2 (real-time factor, work per step, accuracy);
//! - [`batch`]: 1,000 step-steer parameter variants through `vehicle::batch` on 1 and 2
//!   threads;
//! - [`derive`]: what the macro's derivation of the model costs, and its operation counts;
//! - [`c_source`]: the generated C's `rhs` and `jacobian_x` beside the generated Rust's.
//!
//! One bench binary for all of them: each bench binary costs a thin-LTO link in CI's
//! `cargo bench --no-run`.

mod batch;
mod c_source;
mod derive;
mod jacobian;
mod maneuver;
mod rhs;
mod setting;

use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};

/// Short measurements: the benches are re-run by hand on a quiet machine.
fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
}

criterion_group! {
    name = evaluation;
    config = config();
    targets = rhs::bench, jacobian::bench, c_source::bench
}
criterion_group! {
    name = simulation;
    config = config().sample_size(10);
    targets = maneuver::bench, batch::bench, derive::bench
}
criterion_main!(evaluation, simulation);
