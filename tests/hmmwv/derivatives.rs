//! The generated exact Jacobians `∂f/∂x`, `∂f/∂u` against central finite differences of
//! the generated `rhs`, and against forward-mode dual numbers through the hand-written
//! reference (an independent route: no symbolic differentiation involved).

use vehicle::Model;
use vehicle_dynamics::dual::Dual;
use vehicle_dynamics::reference::hmmwv as reference;
use vehicle_dynamics::rng::Rng;

use crate::agreement::close;
use crate::support::{
    input_map, random_state_and_input, reference_params, state_map, state_names, Hmmwv, Input,
    State, NU, NX, NY,
};

/// Random states per test.
const SAMPLES: usize = 20;

/// The variable a Jacobian column is the derivative by.
#[derive(Clone, Copy)]
enum By {
    /// State `k` in model order.
    State(usize),
    /// Input `k` in model order.
    Input(usize),
}

/// The column of `∂f/∂x` or `∂f/∂u` for `by`, in model order, by dual numbers through
/// the reference.
fn dual_column(model: &Hmmwv, x: &State, u: &Input, by: By) -> State {
    let p = reference_params(model.params());
    let (states, inputs) = (state_map(), input_map());
    let seeded = |value: f64, seed: bool| {
        if seed {
            Dual::variable(value)
        } else {
            Dual::constant(value)
        }
    };
    let dual_x: [Dual; reference::NX] =
        std::array::from_fn(|k| seeded(x[states[k]], matches!(by, By::State(m) if m == states[k])));
    let dual_u: [Dual; reference::NU] =
        std::array::from_fn(|k| seeded(u[inputs[k]], matches!(by, By::Input(m) if m == inputs[k])));
    let dx = reference::rhs(&p, &dual_x, &dual_u);
    let mut result = State::zeros();
    for (k, &m) in states.iter().enumerate() {
        result[m] = dx[k].eps;
    }
    result
}

/// Central difference of `rhs` by `by`, with a step relative to the variable's size.
fn finite_difference(model: &Hmmwv, x: &State, u: &Input, by: By) -> State {
    let (mut xp, mut xm, mut up, mut um) = (*x, *x, *u, *u);
    let (plus, minus, value) = match by {
        By::State(k) => (&mut xp[k], &mut xm[k], x[k]),
        By::Input(k) => (&mut up[k], &mut um[k], u[k]),
    };
    let h = 1e-6 * value.abs().max(1e-3);
    *plus += h;
    *minus -= h;
    (model.rhs(0.0, &xp, &up) - model.rhs(0.0, &xm, &um)) / (2.0 * h)
}

/// Checks one Jacobian column against an expected one; `scale` is the column's largest
/// entry, so that the tolerance is relative to the column.
fn assert_column(exact: &State, expected: &State, tol: f64, what: &str) {
    let scale = exact.amax().max(expected.amax()).max(1e-6);
    for row in 0..NX {
        assert!(
            (exact[row] - expected[row]).abs() <= tol * scale,
            "{what}, row d{}/dt: exact {} vs {}",
            state_names()[row],
            exact[row],
            expected[row]
        );
    }
}

fn for_random_points(seed: u64, mut check: impl FnMut(&Hmmwv, &State, &Input)) {
    let model = Hmmwv::default();
    let mut rng = Rng::new(seed);
    for _ in 0..SAMPLES {
        let (x, u) = random_state_and_input(&mut rng, model.params().re);
        check(&model, &x, &u);
    }
}

#[test]
fn jacobian_x_matches_dual_numbers_through_the_reference() {
    for_random_points(31, |model, x, u| {
        let jac = <Hmmwv as Model<NX, NU, NY>>::jacobian_x(model, 0.0, x, u);
        for column in 0..NX {
            let dual = dual_column(model, x, u, By::State(column));
            assert!(
                (0..NX).all(|row| close(jac[(row, column)], dual[row], 1e-9)),
                "∂f/∂{}: exact {} vs dual {}",
                state_names()[column],
                jac.column(column).transpose(),
                dual.transpose()
            );
        }
    });
}

#[test]
fn jacobian_u_matches_dual_numbers_through_the_reference() {
    for_random_points(32, |model, x, u| {
        let jac = <Hmmwv as Model<NX, NU, NY>>::jacobian_u(model, 0.0, x, u);
        for column in 0..NU {
            let dual = dual_column(model, x, u, By::Input(column));
            assert!(
                (0..NX).all(|row| close(jac[(row, column)], dual[row], 1e-9)),
                "∂f/∂u{column}: exact {} vs dual {}",
                jac.column(column).transpose(),
                dual.transpose()
            );
        }
    });
}

#[test]
fn jacobians_match_central_differences_of_rhs() {
    for_random_points(33, |model, x, u| {
        let jac_x = <Hmmwv as Model<NX, NU, NY>>::jacobian_x(model, 0.0, x, u);
        let jac_u = <Hmmwv as Model<NX, NU, NY>>::jacobian_u(model, 0.0, x, u);
        for column in 0..NX {
            let exact: State = jac_x.column(column).into();
            let fd = finite_difference(model, x, u, By::State(column));
            assert_column(&exact, &fd, 1e-5, &format!("∂f/∂{}", state_names()[column]));
        }
        for column in 0..NU {
            let exact: State = jac_u.column(column).into();
            let fd = finite_difference(model, x, u, By::Input(column));
            assert_column(&exact, &fd, 1e-5, &format!("∂f/∂u{column}"));
        }
    });
}
