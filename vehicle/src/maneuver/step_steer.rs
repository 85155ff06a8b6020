//! Step steer (§5.1): straight running, then a linear ramp to a held handwheel angle.

use super::HandwheelProfile;

/// Zero until `start_s`, a linear ramp over `ramp_s` to `amplitude_deg`, then held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSteer {
    /// Final handwheel angle, degrees.
    pub amplitude_deg: f64,
    /// Start of the ramp, seconds.
    pub start_s: f64,
    /// Duration of the ramp, seconds (zero for an ideal step).
    pub ramp_s: f64,
}

impl Default for StepSteer {
    /// The reference step: 90° clockwise (−90° ISO) ramped over 0.2 s from t = 1 s.
    fn default() -> Self {
        Self {
            amplitude_deg: -90.0,
            start_s: 1.0,
            ramp_s: 0.2,
        }
    }
}

impl HandwheelProfile for StepSteer {
    fn handwheel_deg(&self, t: f64) -> f64 {
        if t <= self.start_s {
            0.0
        } else if t >= self.start_s + self.ramp_s {
            self.amplitude_deg
        } else {
            self.amplitude_deg * (t - self.start_s) / self.ramp_s
        }
    }
}
