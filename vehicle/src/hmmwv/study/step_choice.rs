//! The default RK4 step of a run: the speed hold's sample period, halved until the
//! stiffest mode of the model linearised at straight running at the starting speed lies
//! well inside RK4's stability region.
//!
//! The stiffest modes of the HMMWV are the wheel spins, `λ ≈ −C_s R_e² / (I_w v_x)`: about
//! −116 1/s at 120 km/h, −274 1/s at 50 km/h, so the step is 10 ms on the motorway and
//! shorter in town. Steps that divide the speed hold's period land on its ticks.

use super::{linearize, VehicleModel, SPEED_HOLD_PERIOD_S};
use crate::sim::ModesError;

/// Largest `|λ|·dt` allowed for the stiffest mode: half of RK4's limit on the negative
/// real axis (2.785), because cornering loads the outer wheels and the wheel-spin
/// eigenvalue grows with the normal load.
pub const RK4_STABILITY_MARGIN: f64 = 1.4;

/// Shortest step the halving goes to, s.
const MIN_STEP_S: f64 = 1e-4;

/// The RK4 step for a run of `model` starting straight at `speed_mps`, s.
pub fn default_rk4_step<M: VehicleModel>(model: &M, speed_mps: f64) -> Result<f64, ModesError> {
    let stiffest = linearize(model, speed_mps)?
        .iter()
        .map(|mode| mode.eigenvalue.norm())
        .fold(0.0, f64::max);
    let mut dt = SPEED_HOLD_PERIOD_S;
    while dt * stiffest > RK4_STABILITY_MARGIN && dt > MIN_STEP_S {
        dt *= 0.5;
    }
    Ok(dt)
}
