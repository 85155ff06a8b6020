//! The exact Jacobians of the generated model (dense, and `∂f/∂x` also as its non-zero
//! values only) against the two ways to get them without symbolic differentiation: central finite differences of the generated `rhs` (two
//! evaluations per column) and forward-mode dual numbers through the hand-written
//! reference (one evaluation per column), all at the same state and input.

use std::hint::black_box;

use criterion::Criterion;
use vehicle::nalgebra::SMatrix;
use vehicle::Model;
use vehicle_dynamics::dual::Dual;
use vehicle_dynamics::reference::hmmwv::{self as reference, HmmwvParams};
use vehicle_dynamics::reference::model_order::{
    input_map, reference_params, state_map, to_reference_input, to_reference_state, Hmmwv, Input,
    State, NU, NX,
};

use crate::setting::evaluation_point;

/// The variables a Jacobian differentiates by.
#[derive(Clone, Copy)]
enum By {
    States,
    Inputs,
}

/// `∂f/∂x` or `∂f/∂u` by central differences of the generated `rhs`, with steps
/// relative to each variable.
fn central_difference<const C: usize>(
    model: &Hmmwv,
    x: &State,
    u: &Input,
    by: By,
) -> SMatrix<f64, NX, C> {
    let mut jacobian = SMatrix::<f64, NX, C>::zeros();
    for k in 0..C {
        let (mut x_plus, mut x_minus, mut u_plus, mut u_minus) = (*x, *x, *u, *u);
        let (plus, minus, value) = match by {
            By::States => (&mut x_plus[k], &mut x_minus[k], x[k]),
            By::Inputs => (&mut u_plus[k], &mut u_minus[k], u[k]),
        };
        let h = 1e-6 * value.abs().max(1e-3);
        *plus += h;
        *minus -= h;
        let difference = model.rhs(0.0, &x_plus, &u_plus) - model.rhs(0.0, &x_minus, &u_minus);
        jacobian.set_column(k, &(difference / (2.0 * h)));
    }
    jacobian
}

/// `∂f/∂x` or `∂f/∂u` (model order) by one dual-number pass of the hand-written `rhs`
/// per column; `x`, `u` in the reference's order.
fn dual_jacobian<const C: usize>(
    p: &HmmwvParams,
    x: &[f64; NX],
    u: &[f64; NU],
    by: By,
) -> SMatrix<f64, NX, C> {
    let (states, inputs) = (state_map(), input_map());
    let mut jacobian = SMatrix::<f64, NX, C>::zeros();
    for k in 0..C {
        let seed = |is_variable: bool, value: f64| {
            if is_variable {
                Dual::variable(value)
            } else {
                Dual::constant(value)
            }
        };
        let dual_x = std::array::from_fn(|i| seed(matches!(by, By::States) && i == k, x[i]));
        let dual_u = std::array::from_fn(|i| seed(matches!(by, By::Inputs) && i == k, u[i]));
        let derivative = reference::rhs(p, &dual_x, &dual_u);
        let column = match by {
            By::States => states[k],
            By::Inputs => inputs[k],
        };
        for (i, &row) in states.iter().enumerate() {
            jacobian[(row, column)] = derivative[i].eps;
        }
    }
    jacobian
}

pub fn bench(c: &mut Criterion) {
    let model = Hmmwv::default();
    let p = reference_params(model.params());
    let (x, u) = evaluation_point();
    let (x_ref, u_ref) = (to_reference_state(&x), to_reference_input(&u));

    let mut group = c.benchmark_group("jacobian");
    group.bench_function("jacobian_x generated", |b| {
        b.iter(|| model.jacobian_x(0.0, black_box(&x), black_box(&u)))
    });
    group.bench_function("jacobian_x_values generated", |b| {
        let mut values = [0.0; Hmmwv::JACOBIAN_X_NNZ];
        b.iter(|| {
            model.jacobian_x_values(0.0, black_box(&x), black_box(&u), &mut values);
            black_box(&values);
        })
    });
    group.bench_function("jacobian_x central differences", |b| {
        b.iter(|| central_difference::<NX>(&model, black_box(&x), black_box(&u), By::States))
    });
    group.bench_function("jacobian_x dual numbers", |b| {
        b.iter(|| dual_jacobian::<NX>(&p, black_box(&x_ref), black_box(&u_ref), By::States))
    });
    group.bench_function("jacobian_u generated", |b| {
        b.iter(|| model.jacobian_u(0.0, black_box(&x), black_box(&u)))
    });
    group.bench_function("jacobian_u central differences", |b| {
        b.iter(|| central_difference::<NU>(&model, black_box(&x), black_box(&u), By::Inputs))
    });
    group.bench_function("jacobian_u dual numbers", |b| {
        b.iter(|| dual_jacobian::<NU>(&p, black_box(&x_ref), black_box(&u_ref), By::Inputs))
    });
    group.finish();
}
