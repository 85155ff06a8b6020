//! The `_into` forms of the generated functions and the values-only `jacobian_x`: each
//! `_into` overwrites every entry of the caller's vector or matrix (a result filled with
//! NaN comes back equal, bit for bit, to the by-value function's), and
//! `jacobian_x_values` returns the dense Jacobian's entries at `JACOBIAN_X_SPARSITY`, in
//! its order, directly and through `DynModel`.

use vehicle::hmmwv::study::{straight_running_state, NU, NX, NY};
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::nalgebra::{SMatrix, SVector};
use vehicle::{DynModel, Model, SizeError};

type Hmmwv = Hmmwv14Published;

/// Straight running at 20 m/s with the handwheel turned, every wheel driven and braked a
/// little and the road raised under one wheel, so that no input is zero.
pub(crate) fn point(model: &Hmmwv) -> (SVector<f64, NX>, SVector<f64, NU>) {
    let mut x = straight_running_state(model, 20.0);
    x[Hmmwv::IDX_VY] = 0.8;
    x[Hmmwv::IDX_R] = 0.2;
    let u = SVector::from_fn(|i, _| 0.05 + 0.01 * i as f64);
    (x, u)
}

/// `a` and `b` are the same bits, entry for entry.
fn assert_bitwise<const R: usize, const C: usize>(
    what: &str,
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
) {
    for (k, (a, b)) in a.iter().zip(b.iter()).enumerate() {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "{what}: entry {k}: {a} against {b}"
        );
    }
}

#[test]
fn into_forms_overwrite_every_entry_with_the_by_value_result() {
    let model = Hmmwv::default();
    let (x, u) = point(&model);
    let mut rhs = SVector::<f64, NX>::repeat(f64::NAN);
    Model::<NX, NU, NY>::rhs_into(&model, 0.0, &x, &u, &mut rhs);
    assert_bitwise("rhs", &rhs, &model.rhs(0.0, &x, &u));
    let mut a = SMatrix::<f64, NX, NX>::repeat(f64::NAN);
    Model::<NX, NU, NY>::jacobian_x_into(&model, 0.0, &x, &u, &mut a);
    assert_bitwise("jacobian_x", &a, &model.jacobian_x(0.0, &x, &u));
    let mut b = SMatrix::<f64, NX, NU>::repeat(f64::NAN);
    Model::<NX, NU, NY>::jacobian_u_into(&model, 0.0, &x, &u, &mut b);
    assert_bitwise("jacobian_u", &b, &model.jacobian_u(0.0, &x, &u));
    let mut y = SVector::<f64, NY>::repeat(f64::NAN);
    Model::<NX, NU, NY>::outputs_into(&model, 0.0, &x, &u, &mut y);
    assert_bitwise("outputs", &y, &model.outputs(0.0, &x, &u));
    let mut c = SMatrix::<f64, NY, NX>::repeat(f64::NAN);
    Model::<NX, NU, NY>::output_jacobian_x_into(&model, 0.0, &x, &u, &mut c);
    assert_bitwise(
        "output_jacobian_x",
        &c,
        &model.output_jacobian_x(0.0, &x, &u),
    );
    let mut d = SMatrix::<f64, NY, NU>::repeat(f64::NAN);
    Model::<NX, NU, NY>::output_jacobian_u_into(&model, 0.0, &x, &u, &mut d);
    assert_bitwise(
        "output_jacobian_u",
        &d,
        &model.output_jacobian_u(0.0, &x, &u),
    );
}

#[test]
fn jacobian_x_values_are_the_dense_entries_of_the_pattern() {
    let model = Hmmwv::default();
    let (x, u) = point(&model);
    let pattern = <Hmmwv as Model<NX, NU, NY>>::JACOBIAN_X_SPARSITY;
    assert_eq!(Hmmwv::JACOBIAN_X_NNZ, pattern.len());
    let mut values = [f64::NAN; Hmmwv::JACOBIAN_X_NNZ];
    model.jacobian_x_values(0.0, &x, &u, &mut values);
    let dense = model.jacobian_x(0.0, &x, &u);
    for (&(i, j), value) in pattern.iter().zip(values) {
        assert_eq!(value.to_bits(), dense[(i, j)].to_bits(), "entry ({i}, {j})");
    }
    let nonzero = values.iter().filter(|v| **v != 0.0).count();
    assert!(
        nonzero > pattern.len() * 9 / 10,
        "the pattern's entries are non-zero at a general point: {nonzero} of {}",
        pattern.len()
    );

    let dynamic: &dyn DynModel = &model;
    let mut through_dyn = vec![f64::NAN; pattern.len()];
    dynamic
        .jacobian_x_values_into(0.0, x.as_slice(), u.as_slice(), &mut through_dyn)
        .unwrap();
    assert_eq!(through_dyn, values);
    let mut short = vec![0.0; pattern.len() - 1];
    assert_eq!(
        dynamic.jacobian_x_values_into(0.0, x.as_slice(), u.as_slice(), &mut short),
        Err(SizeError {
            argument: "out",
            expected: pattern.len(),
            found: pattern.len() - 1
        })
    );
    assert!(
        short.iter().all(|v| *v == 0.0),
        "nothing written on refusal"
    );
}
