//! What FMI needs of the exported model beyond [`DynModel`]: how an instance makes a
//! fresh one, the GUID that ties a library to its description, and the internal step of
//! Co-Simulation, chosen from the model's stiffest linearised mode.

use vehicle::nalgebra::DMatrix;
use vehicle::DynModel;

/// Makes the exported model with its default parameters (what `export!` passes in).
pub type NewModel = fn() -> Box<dyn DynModel>;

/// The internal RK4 step is this fraction of the time constant `1/|λ|` of the stiffest
/// mode (the eigenvalue `λ` of `∂f/∂x` of largest magnitude at the start): `|λ| dt = 0.1`
/// is far inside RK4's stability region (`|λ| dt < 2.78` on the real axis, `2.83` on
/// the imaginary one), resolves an oscillation of that frequency with 63 steps a
/// period, and keeps RK4's relative error per step in that mode, `(|λ| dt)⁵ / 120`,
/// near 1e-7.
pub const STEP_PER_TIME_CONSTANT: f64 = 0.1;

/// Shortest internal step, s: a stiffer model is stepped at this (and may then diverge,
/// which `fmi2DoStep` reports) rather than taking unbounded time.
pub const MIN_INTERNAL_STEP: f64 = 1e-6;

/// Longest internal step, s, also for a model without dynamics of its own (all
/// eigenvalues zero), so that the inputs' effect is integrated finely enough.
pub const MAX_INTERNAL_STEP: f64 = 1e-2;

/// Most internal RK4 steps one `fmi2DoStep` takes: a longer communication step is
/// refused rather than left to block the importer.
pub const MAX_SUBSTEPS: u64 = 1_000_000;

/// The GUID in `modelDescription.xml`, checked by `fmi2Instantiate`: a hash of the
/// model's declaration, so a binary and a description of different models do not load
/// together.
pub fn guid(model: &dyn DynModel) -> String {
    let high = model.source_hash();
    let low = vehicle::meta::fnv1a(model.source().as_bytes(), high);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        high >> 32,
        (high >> 16) & 0xffff,
        high & 0xffff,
        low >> 48,
        low & 0xffff_ffff_ffff
    )
}

/// The largest eigenvalue magnitude of `∂f/∂x` at `(t, x, u)`, 1/s.
///
/// # Errors
/// When the Jacobian is not finite there.
pub fn stiffest_mode(model: &dyn DynModel, t: f64, x: &[f64], u: &[f64]) -> Result<f64, String> {
    let nx = model.nx();
    if nx == 0 {
        return Ok(0.0);
    }
    let mut jacobian = vec![0.0; nx * nx];
    model
        .jacobian_x_into(t, x, u, &mut jacobian)
        .map_err(|error| error.to_string())?;
    if let Some(bad) = jacobian.iter().position(|v| !v.is_finite()) {
        return Err(format!(
            "∂f/∂x is not finite at the start (entry ∂der({})/∂{})",
            model.state_names()[bad / nx],
            model.state_names()[bad % nx]
        ));
    }
    let eigenvalues = DMatrix::from_row_slice(nx, nx, &jacobian).complex_eigenvalues();
    Ok(eigenvalues
        .iter()
        .map(|l| l.norm_sqr().sqrt())
        .fold(0.0, f64::max))
}

/// The internal RK4 step for the stiffest mode `lambda` (1/s):
/// [`STEP_PER_TIME_CONSTANT`]` / |λ|`, within [`MIN_INTERNAL_STEP`] and
/// [`MAX_INTERNAL_STEP`].
pub fn internal_step(lambda: f64) -> f64 {
    if lambda > 0.0 {
        (STEP_PER_TIME_CONSTANT / lambda).clamp(MIN_INTERNAL_STEP, MAX_INTERNAL_STEP)
    } else {
        MAX_INTERNAL_STEP
    }
}

/// The number of equal internal steps no longer than `internal` that make up a
/// communication step `step` (at least one; a rounding error of `step / internal` does
/// not add a step).
pub fn substeps(step: f64, internal: f64) -> f64 {
    (step / internal - 1e-9).ceil().max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_step_follows_the_mode_within_its_bounds() {
        assert_eq!(internal_step(0.0), MAX_INTERNAL_STEP);
        assert_eq!(internal_step(1000.0), 1e-4);
        assert_eq!(internal_step(1e12), MIN_INTERNAL_STEP);
        assert_eq!(internal_step(1.0), MAX_INTERNAL_STEP);
    }

    #[test]
    fn a_communication_step_takes_the_fewest_internal_steps() {
        assert_eq!(substeps(0.01, 1e-3), 10.0);
        assert_eq!(substeps(0.01, 3e-3), 4.0);
        assert_eq!(substeps(1e-4, 1e-3), 1.0);
    }
}
