//! Steering from the vehicle's pose: a path `Y(X)` to follow and a pure-pursuit driver
//! that follows it.
//!
//! Pure pursuit (Coulter 1992, as in most driver models of vehicle-dynamics tools): aim
//! the rear axle at the point of the path a preview distance ahead and steer the
//! kinematic bicycle onto the circle through it, `δ = atan(2 l sin α / L_d)`, with `α` the
//! angle from the heading to that point and `L_d = max(L_min, T_p v_x)` the preview
//! distance. Pure pursuit knows only geometry, and the vehicle's lateral response lags
//! its steering, so the driver aims from its own pose predicted a prediction time ahead
//! (constant velocity and yaw rate), as delay-compensated driver models do.

use crate::math;

/// A path as lateral position over distance along the global X axis.
pub trait Path {
    /// Global Y of the path at global X `x_m`, m.
    fn lateral_m(&self, x_m: f64) -> f64;
}

/// Where the vehicle is and how it moves: the CG's global position, heading, body-frame
/// velocity and yaw rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Global X of the CG, m.
    pub x_m: f64,
    /// Global Y of the CG, m.
    pub y_m: f64,
    /// Heading (yaw angle), rad, left positive.
    pub heading_rad: f64,
    /// Forward speed `v_x`, m/s.
    pub speed_mps: f64,
    /// Lateral speed `v_y`, m/s, left positive.
    pub lateral_speed_mps: f64,
    /// Yaw rate, rad/s, left positive.
    pub yaw_rate_rps: f64,
}

impl Pose {
    /// The pose `dt` seconds on at constant body velocity and yaw rate (a circular arc,
    /// to second order in `dt`).
    pub fn predicted(&self, dt: f64) -> Self {
        let heading = self.heading_rad + self.yaw_rate_rps * dt;
        let mid_heading = self.heading_rad + 0.5 * self.yaw_rate_rps * dt;
        let (sin_mid, cos_mid) = (math::sin(mid_heading), math::cos(mid_heading));
        Self {
            x_m: self.x_m + dt * (self.speed_mps * cos_mid - self.lateral_speed_mps * sin_mid),
            y_m: self.y_m + dt * (self.speed_mps * sin_mid + self.lateral_speed_mps * cos_mid),
            heading_rad: heading,
            ..*self
        }
    }
}

/// A driver that steers from the pose (a closed-loop handwheel angle).
pub trait PoseSteering {
    /// The handwheel angle in `pose`, rad (ISO sign).
    fn handwheel_rad(&self, pose: &Pose) -> f64;
}

/// The vehicle geometry a steering driver needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteeringGeometry {
    /// Wheelbase `l`, m.
    pub wheelbase_m: f64,
    /// CG to rear axle `b`, m.
    pub cg_to_rear_axle_m: f64,
    /// Handwheel to road-wheel ratio.
    pub steering_ratio: f64,
}

/// A pure-pursuit driver following path `P`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PurePursuit<P> {
    /// The path.
    pub path: P,
    /// The vehicle it drives.
    pub geometry: SteeringGeometry,
    /// Preview time `T_p`, s.
    pub preview_s: f64,
    /// How far ahead the driver predicts its own pose before aiming, s: compensates the
    /// lag of the vehicle's lateral response.
    pub prediction_s: f64,
    /// Shortest preview distance `L_min`, m (at low speed).
    pub min_preview_m: f64,
    /// Largest handwheel angle either way, degrees (the steering lock).
    pub max_handwheel_deg: f64,
}

/// Default preview time, s. With [`DEFAULT_PREDICTION_S`] it drives the HMMWV through
/// the ISO 3888-1 course without touching a cone up to 60 km/h (tuned by sweeping both
/// at 40–80 km/h; the `sim` tests check 50 km/h).
pub const DEFAULT_PREVIEW_S: f64 = 0.2;
/// Default prediction time, s: the HMMWV's lateral acceleration lags the handwheel by
/// some 0.5 s at speed, which plain pure pursuit (prediction 0) overshoots.
pub const DEFAULT_PREDICTION_S: f64 = 0.7;
/// Default shortest preview distance, m.
const DEFAULT_MIN_PREVIEW_M: f64 = 5.0;
/// The HMMWV's steering lock, handwheel degrees: 3.5 turns lock to lock (reference §4).
const DEFAULT_MAX_HANDWHEEL_DEG: f64 = 630.0;

impl<P: Path> PurePursuit<P> {
    /// The driver of `geometry` along `path` with preview time `preview_s` and
    /// prediction time `prediction_s`.
    pub fn new(path: P, geometry: SteeringGeometry, preview_s: f64, prediction_s: f64) -> Self {
        Self {
            path,
            geometry,
            preview_s,
            prediction_s,
            min_preview_m: DEFAULT_MIN_PREVIEW_M,
            max_handwheel_deg: DEFAULT_MAX_HANDWHEEL_DEG,
        }
    }

    /// The road-wheel angle that puts the rear axle on the circle through the preview
    /// point, rad.
    pub fn road_wheel_rad(&self, pose: &Pose) -> f64 {
        let pose = pose.predicted(self.prediction_s);
        let (sin_psi, cos_psi) = (math::sin(pose.heading_rad), math::cos(pose.heading_rad));
        let rear_x = pose.x_m - self.geometry.cg_to_rear_axle_m * cos_psi;
        let rear_y = pose.y_m - self.geometry.cg_to_rear_axle_m * sin_psi;
        let preview_m = (self.preview_s * pose.speed_mps).max(self.min_preview_m);
        let (dx, dy) = (preview_m, self.path.lateral_m(rear_x + preview_m) - rear_y);
        let alpha = math::atan2(dy, dx) - pose.heading_rad;
        let distance = math::sqrt(dx * dx + dy * dy);
        math::atan(2.0 * self.geometry.wheelbase_m * math::sin(alpha) / distance)
    }
}

impl<P: Path> PoseSteering for PurePursuit<P> {
    fn handwheel_rad(&self, pose: &Pose) -> f64 {
        let lock = self.max_handwheel_deg.to_radians();
        (self.geometry.steering_ratio * self.road_wheel_rad(pose)).clamp(-lock, lock)
    }
}
