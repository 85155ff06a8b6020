//! The classic fixed-step Runge–Kutta method of order 4: four evaluations of `f` per
//! step, no error estimate. It is what the source study's Simulink model used, and the
//! reference other methods are compared with at small steps.

use nalgebra::SVector;

use super::step_control::fit_to_stop;
use super::{IntegrationError, Integrator, Ode, Stats};

/// One RK4 step of size `dt` from `(t, x)`.
///
/// For a model with inputs, pass [`Driven::new(&model, &inputs)`](super::Driven::new);
/// the inputs are evaluated at each stage, so a closure of `t` gives them as functions
/// of time and a constant vector holds them over the step.
pub fn rk4_step<S: Ode<NX>, const NX: usize>(
    ode: &S,
    t: f64,
    x: &SVector<f64, NX>,
    dt: f64,
) -> SVector<f64, NX> {
    let half = 0.5 * dt;
    let k1 = ode.rhs(t, x);
    let k2 = ode.rhs(t + half, &(x + k1 * half));
    let k3 = ode.rhs(t + half, &(x + k2 * half));
    let k4 = ode.rhs(t + dt, &(x + k3 * dt));
    x + (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0)
}

/// [`rk4_step`] for a [`DynModel`](crate::DynModel) on slices, with the inputs `u` held
/// over the step: the same stages in the same order of operations, so both give the
/// same state. `work` holds the stages (`5 · nx` values); the new state goes to `out`
/// (`nx` values).
///
/// # Errors
/// A [`SizeError`] for a slice of the wrong length; nothing is written to `out` then.
pub fn rk4_step_dyn(
    model: &dyn crate::DynModel,
    t: f64,
    x: &[f64],
    u: &[f64],
    dt: f64,
    out: &mut [f64],
    work: &mut [f64],
) -> Result<(), crate::SizeError> {
    rk4_stages_dyn(model.nx(), t, x, dt, out, work, |t, x, k| {
        model.rhs_into(t, x, u, k)
    })
}

/// Inputs of a model of run-time size: `inputs(t, x, u)` writes the inputs at `(t, x)`
/// into `u`.
pub type DynInputs<'a> = &'a dyn Fn(f64, &[f64], &mut [f64]);

/// [`rk4_step_dyn`] with the inputs evaluated at each stage, as [`rk4_step`] does with
/// [`Driven`](super::Driven): `inputs(t, x, u)` writes the inputs at `(t, x)` into `u`
/// (`nu` values, the caller's buffer) before each evaluation of `f`.
///
/// # Errors
/// A [`SizeError`] for a slice of the wrong length; nothing is written to `out` then.
#[allow(clippy::too_many_arguments)]
pub fn rk4_step_dyn_driven(
    model: &dyn crate::DynModel,
    t: f64,
    x: &[f64],
    inputs: DynInputs<'_>,
    u: &mut [f64],
    dt: f64,
    out: &mut [f64],
    work: &mut [f64],
) -> Result<(), crate::SizeError> {
    crate::dyn_model::check_len("u", u, model.nu())?;
    rk4_stages_dyn(model.nx(), t, x, dt, out, work, |t, x, k| {
        inputs(t, x, u);
        model.rhs_into(t, x, u, k)
    })
}

/// The stages of one RK4 step on slices, `rhs(t, x, k)` writing `f` into `k`: the one
/// body of [`rk4_step_dyn`] and [`rk4_step_dyn_driven`].
fn rk4_stages_dyn(
    nx: usize,
    t: f64,
    x: &[f64],
    dt: f64,
    out: &mut [f64],
    work: &mut [f64],
    mut rhs: impl FnMut(f64, &[f64], &mut [f64]) -> Result<(), crate::SizeError>,
) -> Result<(), crate::SizeError> {
    crate::dyn_model::check_len("x", x, nx)?;
    crate::dyn_model::check_len("out", out, nx)?;
    crate::dyn_model::check_len("work", work, 5 * nx)?;
    let half = 0.5 * dt;
    let (k1, rest) = work.split_at_mut(nx);
    let (k2, rest) = rest.split_at_mut(nx);
    let (k3, rest) = rest.split_at_mut(nx);
    let (k4, stage) = rest.split_at_mut(nx);
    rhs(t, x, k1)?;
    for i in 0..nx {
        stage[i] = x[i] + k1[i] * half;
    }
    rhs(t + half, stage, k2)?;
    for i in 0..nx {
        stage[i] = x[i] + k2[i] * half;
    }
    rhs(t + half, stage, k3)?;
    for i in 0..nx {
        stage[i] = x[i] + k3[i] * dt;
    }
    rhs(t + dt, stage, k4)?;
    for i in 0..nx {
        out[i] = x[i] + (k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]) * (dt / 6.0);
    }
    Ok(())
}

/// RK4 with a fixed step, as an [`Integrator`]. Steps are shortened only to end on
/// output times and input updates.
#[derive(Clone, Copy, Debug)]
pub struct Rk4 {
    dt: f64,
    stats: Stats,
}

impl Rk4 {
    /// RK4 with step `dt`.
    ///
    /// # Panics
    /// If `dt` is not positive and finite.
    pub fn new(dt: f64) -> Self {
        assert!(
            dt > 0.0 && dt.is_finite(),
            "RK4 step must be positive, got {dt}"
        );
        Self {
            dt,
            stats: Stats::default(),
        }
    }
}

impl<const NX: usize> Integrator<NX> for Rk4 {
    const DENSE_OUTPUT: bool = false;

    fn step<S: Ode<NX>>(
        &mut self,
        ode: &S,
        t: f64,
        x: &SVector<f64, NX>,
        t_stop: f64,
    ) -> Result<(f64, SVector<f64, NX>), IntegrationError<NX>> {
        let (step, t_end) = fit_to_stop(self.dt, t, t_stop);
        let x_end = rk4_step(ode, t, x, step);
        self.stats.rhs_evaluations += 4;
        self.stats.accepted_steps += 1;
        Ok((t_end, x_end))
    }

    fn interpolate(&self, _t: f64) -> Option<SVector<f64, NX>> {
        None
    }

    fn restart(&mut self) {}

    fn stats(&self) -> Stats {
        self.stats
    }
}
