//! Ride transmissibility of an HMMWV model at straight running: the gains from the road
//! height under each corner to the body vertical acceleration and to that corner's tire
//! load, from the linearised model's frequency response ([`StateSpace`]).

use nalgebra::SVector;

use super::{straight_running_state, StateSpace, VehicleModel};

/// Gains of the linearised model at a list of frequencies.
#[derive(Clone, Debug, PartialEq)]
pub struct Transmissibility {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// `|a_z / z_r|` per corner (fl, fr, rl, rr) at each frequency, (m/s²)/m.
    pub body_accel: [Vec<f64>; 4],
    /// `|ΔF_z / z_r|` of the corner's own tire per corner at each frequency, N/m.
    pub tire_load: [Vec<f64>; 4],
}

/// The transmissibility of `model` at straight running at `speed_mps`.
pub fn transmissibility<M: VehicleModel>(
    model: &M,
    speed_mps: f64,
    frequency_hz: &[f64],
) -> Transmissibility {
    let x = straight_running_state(model, speed_mps);
    let linear = StateSpace::of(model, &x, &SVector::zeros());
    let gains = |output: &dyn Fn(usize) -> usize| {
        core::array::from_fn(|corner| {
            frequency_hz
                .iter()
                .map(|&f| {
                    linear
                        .response(output(corner), M::IN_ROAD[corner], f)
                        .map_or(f64::NAN, |h| h.norm())
                })
                .collect()
        })
    };
    Transmissibility {
        frequency_hz: frequency_hz.to_vec(),
        body_accel: gains(&|_| M::OUT_BODY_ACCEL[0]),
        tire_load: gains(&|corner| M::OUT_TIRE_LOAD[corner]),
    }
}
