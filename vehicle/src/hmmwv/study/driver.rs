//! The driver of a manoeuvre: a steering (a handwheel profile in time, or a
//! path-following driver that steers from the pose) and a speed control, as the model's
//! [`Inputs`]. The speed hold is a sampled PI controller (every
//! [`SPEED_HOLD_PERIOD_S`]) whose total drive torque is split equally over the four
//! wheels; coasting leaves the drive torques at zero. An optional
//! [`BrakeApplication`] releases the drive at its start and ramps the brake torques up
//! (brakes are zero without one); road heights come from an optional [`RoadFeed`] and
//! the road's friction from an optional [`FrictionFeed`] (the nominal road without).

use core::marker::PhantomData;

use nalgebra::SVector;

use super::{RoadFeed, VehicleModel, NU, NX};
use crate::integrate::{Inputs, SampleClock};
use crate::maneuver::{HandwheelProfile, Pose, PoseSteering, SpeedHold};
use crate::sim::FrictionFeed;

/// Sample period of the speed hold, s.
pub const SPEED_HOLD_PERIOD_S: f64 = 0.01;

/// Proportional gain of the speed hold, N·m per m/s (time constant ≈ 0.4 s for the
/// HMMWV's 2.6 t on 0.454 m wheels).
const HOLD_KP: f64 = 3000.0;
/// Integral gain of the speed hold, N·m per m.
const HOLD_KI: f64 = 1500.0;
/// Torque limit of the speed hold, N·m in total (4 × 4000 N·m, the brake limit of
/// reference §4, also used for driving).
const HOLD_MAX_TORQUE_NM: f64 = 16_000.0;

/// How the drive torques are chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpeedControl {
    /// A PI speed hold, sampled on a clock.
    Hold { hold: SpeedHold, clock: SampleClock },
    /// No drive torque.
    Coast,
}

impl SpeedControl {
    /// The study's speed hold towards `speed_mps`, first sampled at `t0`.
    pub fn hold(speed_mps: f64, t0: f64) -> Self {
        let hold = SpeedHold::new(HOLD_KP, HOLD_KI, speed_mps)
            .with_torque_limits_nm(-HOLD_MAX_TORQUE_NM, HOLD_MAX_TORQUE_NM);
        Self::Hold {
            hold,
            clock: SampleClock::new(t0, SPEED_HOLD_PERIOD_S),
        }
    }
}

/// Braking: from `start_s` the drive is released and the brake torques rise linearly
/// over `ramp_s` to `front_nm` on each front wheel and `rear_nm` on each rear wheel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrakeApplication {
    /// When the driver brakes, s.
    pub start_s: f64,
    /// Time to full torque, s.
    pub ramp_s: f64,
    /// Brake torque per front wheel, N·m.
    pub front_nm: f64,
    /// Brake torque per rear wheel, N·m.
    pub rear_nm: f64,
}

impl BrakeApplication {
    /// The brake torques fl, fr, rl, rr at `t`, N·m.
    pub fn torques_nm(&self, t: f64) -> [f64; 4] {
        let share = if t < self.start_s {
            0.0
        } else if self.ramp_s > 0.0 {
            ((t - self.start_s) / self.ramp_s).min(1.0)
        } else {
            1.0
        };
        let (front, rear) = (share * self.front_nm, share * self.rear_nm);
        [front, front, rear, rear]
    }
}

/// How the handwheel angle is chosen.
#[derive(Clone, Copy)]
pub enum Steering<'a> {
    /// Open loop: a handwheel angle as a function of time.
    Profile(&'a dyn HandwheelProfile),
    /// Closed loop: a handwheel angle from the vehicle's pose, continuously.
    Pose(&'a dyn PoseSteering),
}

/// A steering with a speed control: the inputs of model `M`.
pub struct DriverInputs<'a, M> {
    steering: Steering<'a>,
    speed: SpeedControl,
    road: Option<RoadFeed<'a>>,
    friction: Option<FrictionFeed<'a>>,
    braking: Option<BrakeApplication>,
    /// Whether the braking has begun (the drive is released from then on).
    braking_begun: bool,
    model: PhantomData<fn() -> M>,
}

impl<'a, M: VehicleModel> DriverInputs<'a, M> {
    /// The driver that steers by the handwheel profile `steering` and controls speed by
    /// `speed`.
    pub fn new(steering: &'a dyn HandwheelProfile, speed: SpeedControl) -> Self {
        Self::with_steering(Steering::Profile(steering), speed)
    }

    /// The driver that steers by `steering` and controls speed by `speed`.
    pub fn with_steering(steering: Steering<'a>, speed: SpeedControl) -> Self {
        Self {
            steering,
            speed,
            road: None,
            friction: None,
            braking: None,
            braking_begun: false,
            model: PhantomData,
        }
    }

    /// The same driver on `road`.
    pub fn with_road(self, road: RoadFeed<'a>) -> Self {
        Self {
            road: Some(road),
            ..self
        }
    }

    /// The same driver on a road of `friction`.
    pub fn with_friction(self, friction: FrictionFeed<'a>) -> Self {
        Self {
            friction: Some(friction),
            ..self
        }
    }

    /// The same driver braking by `braking`.
    pub fn with_braking(self, braking: BrakeApplication) -> Self {
        Self {
            braking: Some(braking),
            ..self
        }
    }

    /// The total drive torque now applied, N·m.
    pub fn total_drive_torque_nm(&self) -> f64 {
        match &self.speed {
            SpeedControl::Hold { hold, .. } => hold.total_torque_nm(),
            SpeedControl::Coast => 0.0,
        }
    }
}

impl<M: VehicleModel> Inputs<NX, NU> for DriverInputs<'_, M> {
    fn at(&self, t: f64, x: &SVector<f64, NX>) -> SVector<f64, NU> {
        let mut u = SVector::zeros();
        u[M::IN_HANDWHEEL] = match self.steering {
            Steering::Profile(profile) => profile.handwheel_rad(t),
            Steering::Pose(driver) => driver.handwheel_rad(&Pose {
                x_m: x[M::IDX_XG],
                y_m: x[M::IDX_YG],
                heading_rad: x[M::IDX_PSI],
                speed_mps: x[M::IDX_VX],
                lateral_speed_mps: x[M::IDX_VY],
                yaw_rate_rps: x[M::IDX_R],
            }),
        };
        if let Some(road) = &self.road {
            for (index, height) in M::IN_ROAD.into_iter().zip(road.heights_m(x[M::IDX_XG])) {
                u[index] = height;
            }
        }
        if let Some(friction) = &self.friction {
            for (index, change) in M::IN_MU_CHANGE
                .into_iter()
                .zip(friction.changes(x[M::IDX_XG]))
            {
                u[index] = change;
            }
        }
        if let (SpeedControl::Hold { hold, .. }, false) = (&self.speed, self.braking_begun) {
            for (index, torque) in M::IN_DRIVE.into_iter().zip(hold.wheel_torques_nm()) {
                u[index] = torque;
            }
        }
        if let Some(braking) = &self.braking {
            for (index, torque) in M::IN_BRAKE.into_iter().zip(braking.torques_nm(t)) {
                u[index] = torque;
            }
        }
        u
    }

    /// The speed hold's next tick (none once braking has begun), and the start of the
    /// braking, so that the drive is released on a step boundary.
    fn next_update(&self) -> f64 {
        let hold = match (&self.speed, self.braking_begun) {
            (SpeedControl::Hold { clock, .. }, false) => clock.next_tick(),
            _ => f64::INFINITY,
        };
        match &self.braking {
            Some(braking) if !self.braking_begun => hold.min(braking.start_s),
            _ => hold,
        }
    }

    fn update(&mut self, t: f64, x: &SVector<f64, NX>) {
        if let Some(braking) = &self.braking {
            if t >= braking.start_s {
                self.braking_begun = true;
            }
        }
        if let SpeedControl::Hold { hold, clock } = &mut self.speed {
            if t >= clock.next_tick() {
                hold.update(x[M::IDX_VX], clock.period());
                clock.advance();
            }
        }
    }
}
