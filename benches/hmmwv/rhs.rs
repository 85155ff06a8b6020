//! One right-hand-side evaluation: the generated model against the hand-written
//! reference (`vehicle_dynamics::reference::hmmwv::rhs`) at the same state and input,
//! each in its own order (converted before timing). The operation count of the
//! generated `rhs` after CSE is printed.

use std::hint::black_box;

use criterion::Criterion;
use vehicle::Model;
use vehicle_dynamics::reference::hmmwv as reference;
use vehicle_dynamics::reference::model_order::{
    reference_params, to_reference_input, to_reference_state, Hmmwv,
};

use crate::setting::evaluation_point;

pub fn bench(c: &mut Criterion) {
    let model = Hmmwv::default();
    let p = reference_params(model.params());
    let (x, u) = evaluation_point();
    let (x_ref, u_ref) = (to_reference_state(&x), to_reference_input(&u));
    eprintln!(
        "generated HMMWV operation counts:\n{}",
        Hmmwv::OPERATION_COUNTS
    );

    let mut group = c.benchmark_group("rhs");
    group.bench_function("generated", |b| {
        b.iter(|| model.rhs(0.0, black_box(&x), black_box(&u)))
    });
    group.bench_function("hand-written", |b| {
        b.iter(|| reference::rhs(black_box(&p), black_box(&x_ref), black_box(&u_ref)))
    });
    group.finish();
}
