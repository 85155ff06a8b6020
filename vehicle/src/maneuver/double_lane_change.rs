//! The open-loop double lane change (§5.2, definition 2): a full-period sine pulse of
//! handwheel angle out of the lane, a dwell, and the opposite pulse back.
//!
//! A full sine of lateral acceleration with peak `a_p` and period `T` has zero net
//! change of lateral speed and shifts the vehicle by `a_p T²/(2π)`; the second pulse
//! undoes the shift.

use core::f64::consts::TAU;

use super::HandwheelProfile;
use crate::math;

/// `+A sin(2π(t − t0)/T)` over `[t0, t0 + T)`, zero for the dwell `t_d`, then
/// `−A sin(2π(t − t1)/T)` over `[t1, t1 + T)` with `t1 = t0 + T + t_d`; zero elsewhere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DoubleLaneChange {
    /// Peak handwheel angle `A`, degrees.
    pub amplitude_deg: f64,
    /// Start of the first pulse `t0`, seconds.
    pub start_s: f64,
    /// Period `T` of each sine pulse, seconds.
    pub period_s: f64,
    /// Dwell `t_d` between the pulses, seconds.
    pub dwell_s: f64,
}

impl Default for DoubleLaneChange {
    /// §5.2 defaults: A = 30°, t0 = 1 s, T = 2.5 s, t_d = 1 s.
    fn default() -> Self {
        Self {
            amplitude_deg: 30.0,
            start_s: 1.0,
            period_s: 2.5,
            dwell_s: 1.0,
        }
    }
}

impl DoubleLaneChange {
    /// Start of the second pulse, `t1 = t0 + T + t_d`.
    pub fn return_start_s(&self) -> f64 {
        self.start_s + self.period_s + self.dwell_s
    }

    /// End of the second pulse, after which the handwheel stays at zero.
    pub fn end_s(&self) -> f64 {
        self.return_start_s() + self.period_s
    }

    /// One full sine period of amplitude `A` starting at `pulse_start`, zero outside it.
    fn pulse_deg(&self, t: f64, pulse_start: f64) -> f64 {
        let phase = (t - pulse_start) / self.period_s;
        if (0.0..1.0).contains(&phase) {
            self.amplitude_deg * math::sin(TAU * phase)
        } else {
            0.0
        }
    }
}

impl HandwheelProfile for DoubleLaneChange {
    fn handwheel_deg(&self, t: f64) -> f64 {
        self.pulse_deg(t, self.start_s) - self.pulse_deg(t, self.return_start_s())
    }
}
