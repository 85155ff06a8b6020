//! Linearisation of an HMMWV model at straight running: the generic modes
//! ([`crate::sim::modes`]: every eigenvalue once, zero, real or a complex pair) of
//! `∂f/∂x` at [`straight_running_state`], and names for them from the state that
//! dominates each eigenvector (heave, pitch, roll, wheel hop, ...).

use nalgebra::SVector;

use super::{straight_running_state, VehicleModel, NU, NX, NY};
use crate::sim::{modes, Mode, ModesError};

/// A readable name for `mode` of an HMMWV model, from its dominant state.
pub fn mode_label(mode: &Mode) -> &'static str {
    let Some(state) = mode.dominant_state else {
        return "integrator";
    };
    let state = state.trim_end_matches("_dot");
    match state {
        "zs" => "heave",
        "theta" => "pitch",
        "phi" => "roll",
        "vy" | "r" | "psi" | "yg" => "lateral/yaw",
        "vx" | "xg" => "longitudinal",
        _ if state.starts_with("zu") => "wheel hop",
        _ if state.starts_with("omega") || state.starts_with("spin") => "wheel spin",
        _ => "other",
    }
}

/// The modes of `model` at straight running at `speed_mps`.
pub fn linearize<M: VehicleModel>(model: &M, speed_mps: f64) -> Result<Vec<Mode>, ModesError> {
    let x = straight_running_state(model, speed_mps);
    let jacobian = model.jacobian_x(0.0, &x, &SVector::<f64, NU>::zeros());
    modes::<M, NX, NU, NY>(&jacobian)
}
