//! The generated HMMWV's exact output Jacobians `∂y/∂x`, `∂y/∂u` against dual numbers
//! through the run-time derivation (their differences are `metadata`'s), and its exact
//! parameter sensitivities `∂f/∂p` and `∂y/∂p` against
//! forward-mode dual numbers through the run-time derivation of its declaration (each
//! parameter seeded in turn: no symbolic differentiation on the reference side) and
//! against central differences of that derivation's `rhs` and outputs with the parameter
//! moved; zero outside their sparsity patterns; the same through `DynModel`, whose wrong
//! lengths are refused.

use vehicle::hmmwv::study::{NU, NX, NY};
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::{DynModel, Model, SizeError};
use vehicle_dynamics::derived::Derived;
use vehicle_dynamics::dual::{eval_dual, Dual};

use crate::into_forms::point;
use crate::structure::derivation;

type Hmmwv = Hmmwv14Published;

/// Checks a generated sensitivity matrix `exact` (row-major, one column per parameter) of
/// the expressions `exprs` of the derivation at `x`, `u`.
fn check(what: &str, exact: &[f64], exprs: &[model_dsl::ExprId], x: &[f64], u: &[f64]) {
    let d = Derived::from_derivation(derivation().clone());
    let params = &d.system.params;
    let n = params.len();
    let values = d.assignment(x, u);
    let base = d.eval(exprs, x, u);
    let mut compared = 0;
    for (k, param) in params.iter().enumerate() {
        let sym = param.scalar.sym;
        let dual: Vec<f64> = eval_dual(&d.system.graph, exprs, |s| {
            if s == sym {
                Dual::variable(values[&s])
            } else {
                Dual::constant(values[&s])
            }
        })
        .iter()
        .map(|v| v.eps)
        .collect();
        let h = 1e-6 * param.default.abs().max(1e-3);
        let plus = d.eval_with_param(exprs, x, u, k, param.default + h);
        let minus = d.eval_with_param(exprs, x, u, k, param.default - h);
        for i in 0..exprs.len() {
            let e = exact[i * n + k];
            let fd = (plus[i] - minus[i]) / (2.0 * h);
            // duals: the same derivative to rounding of the row's size per unit of p
            let row_scale = base[i].abs() / param.default.abs().max(1e-3);
            assert!(
                (e - dual[i]).abs() <= 1e-9 * (dual[i].abs() + row_scale) + 1e-12,
                "{what}[{i}] by {}: {e} against dual {}",
                param.scalar.name,
                dual[i]
            );
            // differences: truncation O(h²) and rounding eps·|f|/h
            assert!(
                (e - fd).abs() <= 1e-5 * (fd.abs() + row_scale) + 1e-9,
                "{what}[{i}] by {}: {e} against differences {fd}",
                param.scalar.name
            );
            compared += usize::from(e != 0.0);
        }
    }
    assert!(
        compared > n,
        "{what}: non-zero sensitivities compared ({compared})"
    );
}

#[test]
fn parameter_sensitivities_agree_with_dual_numbers_and_differences() {
    let model = Hmmwv::default();
    let (x, u) = point(&model);
    let n = <Hmmwv as Model<NX, NU, NY>>::PARAMS.len();
    let ss = &derivation().state_space;

    let mut jp = vec![f64::NAN; NX * n];
    Model::<NX, NU, NY>::jacobian_p(&model, 0.0, &x, &u, &mut jp).unwrap();
    check("∂f/∂p", &jp, &ss.rhs, x.as_slice(), u.as_slice());
    let mut yp = vec![f64::NAN; NY * n];
    Model::<NX, NU, NY>::output_jacobian_p(&model, 0.0, &x, &u, &mut yp).unwrap();
    check("∂y/∂p", &yp, &ss.outputs, x.as_slice(), u.as_slice());

    for (matrix, pattern) in [
        (&jp, <Hmmwv as Model<NX, NU, NY>>::JACOBIAN_P_SPARSITY),
        (
            &yp,
            <Hmmwv as Model<NX, NU, NY>>::OUTPUT_JACOBIAN_P_SPARSITY,
        ),
    ] {
        assert!(!pattern.is_empty());
        for (index, value) in matrix.iter().enumerate() {
            if !pattern.contains(&(index / n, index % n)) {
                assert_eq!(*value, 0.0, "entry {index} outside the pattern");
            }
        }
    }

    let dynamic: &dyn DynModel = &model;
    let mut through_dyn = vec![f64::NAN; NX * n];
    dynamic
        .jacobian_p_into(0.0, x.as_slice(), u.as_slice(), &mut through_dyn)
        .unwrap();
    assert_eq!(through_dyn, jp);
    let mut short = vec![1.0; NY * n - 1];
    assert_eq!(
        dynamic.output_jacobian_p_into(0.0, x.as_slice(), u.as_slice(), &mut short),
        Err(SizeError {
            argument: "out",
            expected: NY * n,
            found: NY * n - 1
        })
    );
    assert!(
        short.iter().all(|v| *v == 1.0),
        "nothing written on refusal"
    );
}

#[test]
fn output_jacobians_agree_with_dual_numbers() {
    let model = Hmmwv::default();
    let (x, u) = point(&model);
    let yx = model.output_jacobian_x(0.0, &x, &u);
    let yu = model.output_jacobian_u(0.0, &x, &u);
    let d = Derived::from_derivation(derivation().clone());
    let ss = &d.state_space;
    let values = d.assignment(x.as_slice(), u.as_slice());
    let columns = ss
        .states
        .iter()
        .enumerate()
        .map(|(j, &s)| (s, yx.column(j).iter().copied().collect::<Vec<f64>>()))
        .chain(
            ss.inputs
                .iter()
                .enumerate()
                .map(|(k, &s)| (s, yu.column(k).iter().copied().collect())),
        );
    let mut non_zero = 0;
    for (sym, exact) in columns {
        let dual = eval_dual(&d.system.graph, &ss.outputs, |s| {
            if s == sym {
                Dual::variable(values[&s])
            } else {
                Dual::constant(values[&s])
            }
        });
        for (i, (e, dual)) in exact.iter().zip(&dual).enumerate() {
            assert!(
                (e - dual.eps).abs() <= 1e-9 * (1.0 + dual.eps.abs()),
                "dy[{i}]/d{}: {e} against dual {}",
                d.system.graph.symbol_info(sym).name,
                dual.eps
            );
            non_zero += usize::from(*e != 0.0);
        }
    }
    assert!(non_zero > NY, "non-zero entries compared: {non_zero}");
}
