//! The model's functions for C: `ẋ = f(t, x, u)`, the exact `∂f/∂x` (dense, row-major)
//! and its sparsity pattern, the exact `∂f/∂u`, `∂g/∂x`, `∂g/∂u` and the parameter
//! sensitivities `∂f/∂p`, `∂g/∂p`, the outputs, and
//! one RK4 step with the inputs held.
//!
//! Each refuses a non-finite `t`, `x` or `u` (`NOT_FINITE`) and a result that is not
//! finite (`NON_FINITE_RESULT`), writing nothing then.

use vehicle::integrate::rk4_step_dyn;
use vehicle::DynModel;

use crate::handle::Handle;
use crate::status::{finite, guarded, output_slice, reference, Status};

/// The `n` values at `ptr`, which must be exactly `needed`.
///
/// # Safety
/// A non-null `ptr` must point to `n` readable `f64`s.
unsafe fn input_slice<'a>(ptr: *const f64, n: usize, needed: usize) -> Result<&'a [f64], Status> {
    if ptr.is_null() {
        return Err(Status::NullPointer);
    }
    if n != needed {
        return Err(Status::WrongLength);
    }
    Ok(std::slice::from_raw_parts(ptr, n))
}

/// Checks the model, time, state and inputs of a call and the output array (`n_out`
/// values declared, `needed(model)` required), then lets `evaluate` compute into a
/// buffer, which is copied to the output only if every value is finite.
///
/// # Safety
/// As for the exported functions: null or valid pointers with the given lengths.
// the pointer-length pairs of the C signatures, passed through unchanged
#[allow(clippy::too_many_arguments)]
unsafe fn evaluate_into(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    out: *mut f64,
    n_out: usize,
    needed: impl FnOnce(&dyn DynModel) -> usize,
    evaluate: impl FnOnce(&dyn DynModel, &[f64], &[f64], &mut [f64]) -> Result<(), Status>,
) -> Status {
    guarded(|| {
        let handle = reference(model)?;
        let model = handle.model.as_ref();
        // copied first, so `out` may alias `x`
        let state = input_slice(x, nx, model.nx())?.to_vec();
        let inputs = input_slice(u, nu, model.nu())?.to_vec();
        finite(&[t])?;
        finite(&state)?;
        finite(&inputs)?;
        let out = output_slice(out, n_out, needed(model))?;
        let mut result = vec![0.0; out.len()];
        evaluate(model, &state, &inputs, &mut result)?;
        finite(&result).map_err(|_| Status::NonFiniteResult)?;
        out.copy_from_slice(&result);
        Ok(())
    })
}

/// A size error of a `DynModel` call: the lengths were checked before, so it never
/// happens.
fn internal(_: vehicle::SizeError) -> Status {
    Status::Panic
}

/// `<prefix>_rhs`: writes `ẋ = f(t, x, u)` to `xdot` (`NX` values).
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn rhs(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    xdot: *mut f64,
    nxdot: usize,
) -> Status {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        xdot,
        nxdot,
        |m| m.nx(),
        |m, x, u, out| m.rhs_into(t, x, u, out).map_err(internal),
    )
}

/// `<prefix>_jacobian_x`: writes `∂f/∂x` to `jac` (`NX * NX` values), row-major.
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn jacobian_x(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    jac: *mut f64,
    njac: usize,
) -> Status {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        jac,
        njac,
        |m| m.nx() * m.nx(),
        |m, x, u, out| m.jacobian_x_into(t, x, u, out).map_err(internal),
    )
}

/// `<prefix>_jacobian_u`: writes `∂f/∂u` to `jac` (`NX * NU` values), row-major.
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn jacobian_u(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    jac: *mut f64,
    njac: usize,
) -> Status {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        jac,
        njac,
        |m| m.nx() * m.nu(),
        |m, x, u, out| m.jacobian_u_into(t, x, u, out).map_err(internal),
    )
}

/// `<prefix>_output_jacobian_x`: writes `∂g/∂x` to `jac` (`NY * NX` values),
/// row-major.
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn output_jacobian_x(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    jac: *mut f64,
    njac: usize,
) -> Status {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        jac,
        njac,
        |m| m.ny() * m.nx(),
        |m, x, u, out| m.output_jacobian_x_into(t, x, u, out).map_err(internal),
    )
}

/// `<prefix>_output_jacobian_u`: writes `∂g/∂u` to `jac` (`NY * NU` values),
/// row-major.
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn output_jacobian_u(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    jac: *mut f64,
    njac: usize,
) -> Status {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        jac,
        njac,
        |m| m.ny() * m.nu(),
        |m, x, u, out| m.output_jacobian_u_into(t, x, u, out).map_err(internal),
    )
}

/// `<prefix>_jacobian_p`: writes `∂f/∂p` to `jac` (`NX * NP` values, one column per
/// parameter of the table), row-major.
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn jacobian_p(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    jac: *mut f64,
    njac: usize,
) -> Status {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        jac,
        njac,
        |m| m.nx() * m.param_table().len(),
        |m, x, u, out| m.jacobian_p_into(t, x, u, out).map_err(internal),
    )
}

/// `<prefix>_output_jacobian_p`: writes `∂g/∂p` to `jac` (`NY * NP` values),
/// row-major.
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn output_jacobian_p(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    jac: *mut f64,
    njac: usize,
) -> Status {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        jac,
        njac,
        |m| m.ny() * m.param_table().len(),
        |m, x, u, out| m.output_jacobian_p_into(t, x, u, out).map_err(internal),
    )
}

/// `<prefix>_jacobian_x_nonzeros`: the number of structurally non-zero entries of
/// `∂f/∂x`.
pub fn jacobian_x_nonzeros(model: &'static dyn DynModel) -> usize {
    model.jacobian_x_sparsity().len()
}

/// `<prefix>_jacobian_x_sparsity`: writes the row and column of every structurally
/// non-zero entry of `∂f/∂x`, in row-major order, to `rows` and `cols`.
///
/// # Safety
/// `rows` and `cols` must be null or point to `n` writable `size_t`s each.
pub unsafe fn jacobian_x_sparsity(
    model: &'static dyn DynModel,
    rows: *mut usize,
    cols: *mut usize,
    n: usize,
) -> Status {
    guarded(|| {
        let pattern = model.jacobian_x_sparsity();
        let rows = output_slice(rows, n, pattern.len())?;
        let cols = output_slice(cols, n, pattern.len())?;
        for (k, &(row, col)) in pattern.iter().enumerate() {
            rows[k] = row;
            cols[k] = col;
        }
        Ok(())
    })
}

/// `<prefix>_outputs`: writes the outputs `y = g(t, x, u)` to `y` (`NY` values).
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn outputs(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    y: *mut f64,
    ny: usize,
) -> Status {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        y,
        ny,
        |m| m.ny(),
        |m, x, u, out| m.outputs_into(t, x, u, out).map_err(internal),
    )
}

/// `<prefix>_rk4_step`: one classic RK4 step of size `dt` from `(t, x)` with the
/// inputs `u` held; writes the new state to `x_next` (which may be `x` itself).
///
/// `dt` must be finite (`NOT_FINITE`) and positive (`OUT_OF_RANGE`); a step whose
/// result is not finite (a `dt` far beyond the model's fastest modes, say) returns
/// `NON_FINITE_RESULT`. Nothing is written unless the status is OK.
///
/// # Safety
/// Each pointer must be null or point to the number of `double`s its length says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn rk4_step(
    model: *const Handle,
    t: f64,
    x: *const f64,
    nx: usize,
    u: *const f64,
    nu: usize,
    dt: f64,
    x_next: *mut f64,
    nx_next: usize,
) -> Status {
    evaluate_into(
        model,
        t,
        x,
        nx,
        u,
        nu,
        x_next,
        nx_next,
        |m| m.nx(),
        |m, x, u, out| {
            finite(&[dt])?;
            if dt <= 0.0 {
                return Err(Status::OutOfRange);
            }
            let mut work = vec![0.0; 5 * m.nx()];
            rk4_step_dyn(m, t, x, u, dt, out, &mut work).map_err(internal)
        },
    )
}
