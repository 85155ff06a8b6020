//! The initial state for straight running at constant speed: the ride states are zero
//! (springs are measured from static equilibrium), `v_x = V`, every wheel rolls freely
//! at `ω = V/R_e`, and everything else is zero.

use nalgebra::SVector;

use super::{VehicleModel, NX};

/// Straight running at `speed_mps` for `model`.
pub fn straight_running_state<M: VehicleModel>(model: &M, speed_mps: f64) -> SVector<f64, NX> {
    let mut x = SVector::zeros();
    x[M::IDX_VX] = speed_mps;
    let spin = speed_mps / model.rolling_radius();
    for index in M::IDX_OMEGA {
        x[index] = spin;
    }
    x
}
