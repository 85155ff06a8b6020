//! A PI speed hold for constant-speed manoeuvres: total drive torque from the speed
//! error, split equally over the four wheels (the HMMWV is full-time 4WD; §1 of the
//! model reference).
//!
//! It is a sampled-data controller: [`SpeedHold::update`] runs once per sample period
//! and the torque it returns is held until the next update. Wrapped in an
//! [`Inputs`](crate::integrate::Inputs) whose `next_update` follows a
//! [`SampleClock`](crate::integrate::SampleClock), the driver calls it at exact
//! sample instants, so the closed loop does not depend on the integrator's steps.
//!
//! Anti-windup by clamping: while the torque is saturated and the error would drive it
//! further into the limit, the integral is frozen.

/// PI control of vehicle speed through the total drive torque.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedHold {
    /// Proportional gain, N·m per m/s.
    pub kp: f64,
    /// Integral gain, N·m per m (of integrated speed error).
    pub ki: f64,
    /// Speed to hold, m/s.
    pub target_mps: f64,
    /// Lowest total torque (braking through the drive line when negative), N·m.
    pub min_torque_nm: f64,
    /// Highest total torque, N·m.
    pub max_torque_nm: f64,
    /// Integrated speed error, m.
    integral_m: f64,
    /// The total torque of the last update, held until the next.
    total_torque_nm: f64,
}

/// The number of driven wheels the total torque is split over.
const DRIVEN_WHEELS: usize = 4;

impl SpeedHold {
    /// A speed hold with gains `kp`, `ki` towards `target_mps`, without torque limits
    /// (add them with [`with_torque_limits_nm`](Self::with_torque_limits_nm)), starting
    /// from zero integral and zero torque.
    pub fn new(kp: f64, ki: f64, target_mps: f64) -> Self {
        Self {
            kp,
            ki,
            target_mps,
            min_torque_nm: f64::NEG_INFINITY,
            max_torque_nm: f64::INFINITY,
            integral_m: 0.0,
            total_torque_nm: 0.0,
        }
    }

    /// The same controller with the total torque clamped to `[min_nm, max_nm]`.
    pub fn with_torque_limits_nm(self, min_nm: f64, max_nm: f64) -> Self {
        Self {
            min_torque_nm: min_nm,
            max_torque_nm: max_nm,
            ..self
        }
    }

    /// One controller update at measured speed `speed_mps`, `dt_s` after the previous
    /// one; returns the new total torque, held until the next update.
    pub fn update(&mut self, speed_mps: f64, dt_s: f64) -> f64 {
        let error = self.target_mps - speed_mps;
        let integral = self.integral_m + error * dt_s;
        let unclamped = self.kp * error + self.ki * integral;
        let winding_up = (unclamped > self.max_torque_nm && error > 0.0)
            || (unclamped < self.min_torque_nm && error < 0.0);
        if !winding_up {
            self.integral_m = integral;
        }
        self.total_torque_nm = self.clamp(self.kp * error + self.ki * self.integral_m);
        self.total_torque_nm
    }

    /// The total torque of the last update, N·m.
    pub fn total_torque_nm(&self) -> f64 {
        self.total_torque_nm
    }

    /// The total torque split equally over the four wheels (fl, fr, rl, rr), N·m.
    pub fn wheel_torques_nm(&self) -> [f64; DRIVEN_WHEELS] {
        [self.total_torque_nm / DRIVEN_WHEELS as f64; DRIVEN_WHEELS]
    }

    fn clamp(&self, torque_nm: f64) -> f64 {
        torque_nm.max(self.min_torque_nm).min(self.max_torque_nm)
    }
}
