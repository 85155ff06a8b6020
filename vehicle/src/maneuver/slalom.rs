//! Slalom (§5.3): a sinusoidal handwheel angle at the cone-passing frequency
//! `f = V/(2d)` for a whole number of cycles.

use core::f64::consts::TAU;

use super::HandwheelProfile;
use crate::math;

/// `A sin(2πf(t − t0))` for `cycles` full cycles from `t0`, zero before and after.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slalom {
    /// Peak handwheel angle `A`, degrees.
    pub amplitude_deg: f64,
    /// Start `t0`, seconds.
    pub start_s: f64,
    /// Steering frequency `f`, hertz.
    pub frequency_hz: f64,
    /// Number of full cycles.
    pub cycles: u32,
}

/// The reference slalom speed, 50 km/h.
const REFERENCE_SPEED_MPS: f64 = 50.0 / 3.6;
/// The reference cone spacing, 18 m.
const REFERENCE_SPACING_M: f64 = 18.0;

impl Default for Slalom {
    /// §5.3 defaults: cones every 18 m at 50 km/h (f ≈ 0.386 Hz), A = 60°, t0 = 1 s,
    /// 5 cycles.
    fn default() -> Self {
        Self::for_cone_spacing(60.0, REFERENCE_SPEED_MPS, REFERENCE_SPACING_M)
    }
}

impl Slalom {
    /// The slalom through cones `spacing_m` apart at `speed_mps`: one steering cycle
    /// per two cones, `f = V/(2d)`, from t0 = 1 s for 5 cycles.
    pub fn for_cone_spacing(amplitude_deg: f64, speed_mps: f64, spacing_m: f64) -> Self {
        Self {
            amplitude_deg,
            start_s: 1.0,
            frequency_hz: speed_mps / (2.0 * spacing_m),
            cycles: 5,
        }
    }

    /// End of the last cycle, after which the handwheel stays at zero.
    pub fn end_s(&self) -> f64 {
        self.start_s + f64::from(self.cycles) / self.frequency_hz
    }
}

impl HandwheelProfile for Slalom {
    fn handwheel_deg(&self, t: f64) -> f64 {
        let phase = (t - self.start_s) * self.frequency_hz;
        if (0.0..f64::from(self.cycles)).contains(&phase) {
            self.amplitude_deg * math::sin(TAU * phase)
        } else {
            0.0
        }
    }
}
