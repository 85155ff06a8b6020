//! The model's functions for C: `ẋ = f(t, x, u)`, the exact `∂f/∂x` (dense, row-major)
//! and its sparsity pattern, the outputs, and one RK4 step with the inputs held.
//!
//! Each refuses a non-finite `t`, `x` or `u` (`HMMWV_STATUS_NOT_FINITE`) and a result
//! that is not finite (`HMMWV_STATUS_NON_FINITE_RESULT`), writing nothing then.

use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::SVector;
use vehicle::Model;

use vehicle::hmmwv::Hmmwv14Published;

use crate::status::{finite, guarded, input_array, output_slice, reference, HmmwvStatus};
use crate::{HmmwvModel, HMMWV_NU, HMMWV_NX, HMMWV_NY};

type State = SVector<f64, HMMWV_NX>;
type Input = SVector<f64, HMMWV_NU>;

/// Checks the model, time, state and inputs of a call and the output array (`n_out`
/// values declared, `needed` required), then lets `evaluate` fill the output (through
/// [`write_finite`]).
///
/// # Safety
/// As for the exported functions: null or valid pointers with the given lengths.
// the pointer-length pairs of the C signatures, passed through unchanged
#[allow(clippy::too_many_arguments)]
unsafe fn evaluate_into(
    model: *const HmmwvModel,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    out: *mut f64,
    n_out: usize,
    needed: usize,
    evaluate: impl FnOnce(&Hmmwv14Published, &State, &Input, &mut [f64]) -> Result<(), HmmwvStatus>,
) -> HmmwvStatus {
    guarded(|| {
        let handle = reference(model)?;
        let state = State::from(input_array::<HMMWV_NX>(x, nx)?);
        let inputs = Input::from(input_array::<HMMWV_NU>(u, nu)?);
        finite(&[t])?;
        finite(state.as_slice())?;
        finite(inputs.as_slice())?;
        // the inputs are copied first, so `out` may alias `x`
        let out = output_slice(out, n_out, needed)?;
        evaluate(&handle.model, &state, &inputs, out)
    })
}

/// Copies `values` to `out` if every one is finite; otherwise writes nothing.
fn write_finite(out: &mut [f64], values: &[f64]) -> Result<(), HmmwvStatus> {
    finite(values).map_err(|_| HmmwvStatus::NonFiniteResult)?;
    out.copy_from_slice(values);
    Ok(())
}

/// Writes `ẋ = f(t, x, u)` to `xdot` (`HMMWV_NX` values).
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_rhs(
    model: *const HmmwvModel,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    xdot: *mut f64,
    nxdot: usize,
) -> HmmwvStatus {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        xdot,
        nxdot,
        HMMWV_NX,
        |m, x, u, out| write_finite(out, m.rhs(t, x, u).as_slice()),
    )
}

/// Writes `∂f/∂x` to `jac` (`HMMWV_NX * HMMWV_NX` values), row-major: entry `(i, j)`,
/// `∂ẋ_i/∂x_j`, at `jac[i * HMMWV_NX + j]`.
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_jacobian_x(
    model: *const HmmwvModel,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    jac: *mut f64,
    njac: usize,
) -> HmmwvStatus {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        jac,
        njac,
        HMMWV_NX * HMMWV_NX,
        |m, x, u, out| {
            // nalgebra stores column-major; the transpose's storage is the row-major order
            write_finite(out, m.jacobian_x(t, x, u).transpose().as_slice())
        },
    )
}

/// The number of structurally non-zero entries of `∂f/∂x`.
#[no_mangle]
pub extern "C" fn hmmwv_jacobian_x_nonzeros() -> usize {
    <Hmmwv14Published as Model<HMMWV_NX, HMMWV_NU, HMMWV_NY>>::JACOBIAN_X_SPARSITY.len()
}

/// Writes the row and column of every structurally non-zero entry of `∂f/∂x`, in
/// row-major order, to `rows` and `cols` (`hmmwv_jacobian_x_nonzeros()` values each).
///
/// # Safety
/// `rows` and `cols` must be null or point to `n` writable `size_t`s each.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_jacobian_x_sparsity(
    rows: *mut usize,
    cols: *mut usize,
    n: usize,
) -> HmmwvStatus {
    guarded(|| {
        let pattern =
            <Hmmwv14Published as Model<HMMWV_NX, HMMWV_NU, HMMWV_NY>>::JACOBIAN_X_SPARSITY;
        let rows = output_slice(rows, n, pattern.len())?;
        let cols = output_slice(cols, n, pattern.len())?;
        for (k, &(row, col)) in pattern.iter().enumerate() {
            rows[k] = row;
            cols[k] = col;
        }
        Ok(())
    })
}

/// Writes the outputs `y = g(t, x, u)` to `y` (`HMMWV_NY` values).
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_outputs(
    model: *const HmmwvModel,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    y: *mut f64,
    ny: usize,
) -> HmmwvStatus {
    evaluate_into(model, t, x, nx, u, nu, y, ny, HMMWV_NY, |m, x, u, out| {
        write_finite(out, m.outputs(t, x, u).as_slice())
    })
}

/// One classic RK4 step of size `dt` from `(t, x)` with the inputs `u` held over the
/// step; writes the new state to `x_next` (`HMMWV_NX` values; it may be `x` itself, which
/// is read completely before anything is written).
///
/// `dt` must be finite (`HMMWV_STATUS_NOT_FINITE`) and positive
/// (`HMMWV_STATUS_OUT_OF_RANGE`); a step whose result is not finite (a `dt` far beyond
/// the model's fastest modes, say) returns `HMMWV_STATUS_NON_FINITE_RESULT`. Nothing is
/// written unless the status is OK.
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[no_mangle]
pub unsafe extern "C" fn hmmwv_rk4_step(
    model: *const HmmwvModel,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    dt: f64,
    x_next: *mut f64,
    nx_next: usize,
) -> HmmwvStatus {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        x_next,
        nx_next,
        HMMWV_NX,
        |m, x, u, out| {
            finite(&[dt])?;
            if dt <= 0.0 {
                return Err(HmmwvStatus::OutOfRange);
            }
            write_finite(out, rk4_step(&Driven::new(m, u), t, x, dt).as_slice())
        },
    )
}
