//! Every Jacobian entry of every derived model (by states, inputs and parameters, of the
//! right-hand side and of the outputs) against central finite differences of the derived
//! right-hand side or outputs and against dual-number evaluation of them (no symbolic
//! differentiation on the reference side).

use model_dsl::SymId;
use vehicle_dynamics::derived::{Derived, Method};
use vehicle_dynamics::dual::{eval_dual, Dual};
use vehicle_dynamics::rng::Rng;

use crate::models;

/// `∂ẋ/∂w` by dual numbers, seeding the symbol `wrt`.
fn dual_column(d: &Derived, x: &[f64], u: &[f64], wrt: SymId) -> Vec<f64> {
    dual_column_of(d, &d.state_space.rhs, x, u, wrt)
}

/// `∂e/∂w` of the expressions `exprs` by dual numbers, seeding the symbol `wrt`.
fn dual_column_of(
    d: &Derived,
    exprs: &[model_dsl::ExprId],
    x: &[f64],
    u: &[f64],
    wrt: SymId,
) -> Vec<f64> {
    let values = d.assignment(x, u);
    let seeded = eval_dual(&d.system.graph, exprs, |s| {
        let value = values[&s];
        if s == wrt {
            Dual::variable(value)
        } else {
            Dual::constant(value)
        }
    });
    seeded.iter().map(|v| v.eps).collect()
}

/// `∂ẋ/∂w` by central differences with step `cbrt(eps)·max(1, |w|)`.
fn fd_column(d: &Derived, x: &[f64], u: &[f64], index: usize, of_state: bool) -> Vec<f64> {
    let base = if of_state { x[index] } else { u[index] };
    let h = f64::EPSILON.cbrt() * base.abs().max(1.0);
    let shifted = |delta: f64| {
        let (mut x, mut u) = (x.to_vec(), u.to_vec());
        if of_state {
            x[index] += delta;
        } else {
            u[index] += delta;
        }
        d.rhs(&x, &u)
    };
    let (plus, minus) = (shifted(h), shifted(-h));
    plus.iter()
        .zip(&minus)
        .map(|(p, m)| (p - m) / (2.0 * h))
        .collect()
}

fn check_model(d: &Derived, seed: u64) {
    let mut rng = Rng::new(seed);
    let n = d.state_space.states.len();
    let scale = rhs_scale(d);
    for _ in 0..10 {
        let x = d.random_state(&mut rng, 0.3);
        let u = d.random_inputs(&mut rng, 0.05);
        let jx = d.jacobian_x(&x, &u);
        let ju = d.jacobian_u(&x, &u);
        for (j, &sym) in d.state_space.states.iter().enumerate() {
            let dual = dual_column(d, &x, &u, sym);
            let fd = fd_column(d, &x, &u, j, true);
            for i in 0..n {
                // duals: the same derivative to rounding; differences: O(h²) ≈ 1e-11 relative
                // to the size of ẋ, with a 1e-6 budget that also covers the rounding of
                // (f(x+h) − f(x−h)) / 2h ≈ eps·|f|/h ≈ 4e-11 |f|.
                assert!(
                    (jx[i][j] - dual[i]).abs() <= 1e-9 * (1.0 + dual[i].abs()),
                    "{}: J[{i}][{j}] {} vs dual {}",
                    d.system.name,
                    jx[i][j],
                    dual[i]
                );
                assert!(
                    (jx[i][j] - fd[i]).abs() <= 1e-6 * (scale + fd[i].abs()),
                    "{}: J[{i}][{j}] {} vs fd {}",
                    d.system.name,
                    jx[i][j],
                    fd[i]
                );
            }
        }
        for (k, &sym) in d.state_space.inputs.iter().enumerate() {
            let dual = dual_column(d, &x, &u, sym);
            let fd = fd_column(d, &x, &u, k, false);
            for i in 0..n {
                assert!(
                    (ju[i][k] - dual[i]).abs() <= 1e-9 * (1.0 + dual[i].abs()),
                    "{}: Ju[{i}][{k}]",
                    d.system.name
                );
                assert!(
                    (ju[i][k] - fd[i]).abs() <= 1e-6 * (scale + fd[i].abs()),
                    "{}: Ju[{i}][{k}] {} vs fd {}",
                    d.system.name,
                    ju[i][k],
                    fd[i]
                );
            }
        }
    }
}

/// `∂f/∂p` and `∂y/∂p` against dual numbers and central differences at the defaults,
/// each column with a step relative to the parameter.
fn check_parameters(d: &Derived, seed: u64) {
    let mut rng = Rng::new(seed);
    let ss = &d.state_space;
    for _ in 0..5 {
        let x = d.random_state(&mut rng, 0.3);
        let u = d.random_inputs(&mut rng, 0.05);
        let jp = d.jacobian_p(&x, &u);
        let yp = d.output_jacobian_p(&x, &u);
        for (k, param) in d.system.params.iter().enumerate() {
            let sym = param.scalar.sym;
            let h = f64::EPSILON.cbrt() * param.default.abs().max(1.0);
            for (what, exprs, exact) in [("f", &ss.rhs, &jp), ("y", &ss.outputs, &yp)] {
                let dual = dual_column_of(d, exprs, &x, &u, sym);
                let plus = d.eval_with_param(exprs, &x, &u, k, param.default + h);
                let minus = d.eval_with_param(exprs, &x, &u, k, param.default - h);
                let base = d.eval(exprs, &x, &u);
                let scale = base.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                for i in 0..exprs.len() {
                    let fd = (plus[i] - minus[i]) / (2.0 * h);
                    let e = exact[i][k];
                    assert!(
                        (e - dual[i]).abs() <= 1e-9 * (1.0 + dual[i].abs()),
                        "{}: d{what}[{i}]/d{} {e} vs dual {}",
                        d.system.name,
                        param.scalar.name,
                        dual[i]
                    );
                    // the step is relative to the parameter, so the difference's error is
                    // relative to the size of f times the parameter's scale
                    let fd_scale = scale / param.default.abs().max(1.0);
                    assert!(
                        (e - fd).abs() <= 1e-5 * (fd_scale + fd.abs()),
                        "{}: d{what}[{i}]/d{} {e} vs fd {fd}",
                        d.system.name,
                        param.scalar.name
                    );
                }
            }
        }
    }
}

/// `∂y/∂x` and `∂y/∂u` against dual numbers and central differences of the outputs.
fn check_outputs(d: &Derived, seed: u64) {
    let mut rng = Rng::new(seed);
    let ss = &d.state_space;
    let variables: Vec<(SymId, bool, usize)> = (0..ss.states.len())
        .map(|j| (ss.states[j], true, j))
        .chain((0..ss.inputs.len()).map(|k| (ss.inputs[k], false, k)))
        .collect();
    for _ in 0..5 {
        let x = d.random_state(&mut rng, 0.3);
        let u = d.random_inputs(&mut rng, 0.05);
        let yx = d.eval_matrix(&ss.output_jacobian_x, &x, &u);
        let yu = d.eval_matrix(&ss.output_jacobian_u, &x, &u);
        let scale = d.outputs(&x, &u).iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for &(sym, of_state, index) in &variables {
            let dual = dual_column_of(d, &ss.outputs, &x, &u, sym);
            let base = if of_state { x[index] } else { u[index] };
            let h = f64::EPSILON.cbrt() * base.abs().max(1.0);
            let shifted = |delta: f64| {
                let (mut x, mut u) = (x.clone(), u.clone());
                if of_state {
                    x[index] += delta;
                } else {
                    u[index] += delta;
                }
                d.outputs(&x, &u)
            };
            let (plus, minus) = (shifted(h), shifted(-h));
            for i in 0..ss.outputs.len() {
                let exact = if of_state { yx[i][index] } else { yu[i][index] };
                let fd = (plus[i] - minus[i]) / (2.0 * h);
                assert!(
                    (exact - dual[i]).abs() <= 1e-9 * (1.0 + dual[i].abs()),
                    "{}: dy[{i}]/d{} {exact} vs dual {}",
                    d.system.name,
                    d.system.graph.symbol_info(sym).name,
                    dual[i]
                );
                assert!(
                    (exact - fd).abs() <= 1e-6 * (scale + fd.abs()),
                    "{}: dy[{i}]/d{} {exact} vs fd {fd}",
                    d.system.name,
                    d.system.graph.symbol_info(sym).name
                );
            }
        }
    }
}

/// Typical size of the Jacobian's entries, for the absolute part of the tolerance.
fn rhs_scale(d: &Derived) -> f64 {
    let n = d.state_space.states.len();
    let x = vec![0.1; n];
    let u = vec![0.01; d.state_space.inputs.len()];
    d.jacobian_x(&x, &u)
        .iter()
        .flatten()
        .fold(1.0f64, |m, v| m.max(v.abs()))
}

#[test]
fn jacobians_match_finite_differences_and_dual_numbers() {
    let all = [
        models::quarter_car(),
        models::half_car(),
        models::ride7(),
        models::planar_body(),
        models::pendulum(),
        models::double_pendulum(),
    ];
    for (seed, model) in all.iter().enumerate() {
        let derived = Derived::new(model, Method::Kane);
        check_model(&derived, seed as u64 + 1);
        check_parameters(&derived, seed as u64 + 11);
        check_outputs(&derived, seed as u64 + 21);
    }
}
