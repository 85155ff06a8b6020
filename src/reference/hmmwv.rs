//! The HMMWV 14-DOF model in its published form, written by hand from
//! `shared/reference/model-reference.md` §2–§3 (no symbolic engine involved), in the
//! evaluation order of §2.4: ride forces → tire kinematics and Calspan forces →
//! handling equations (8)–(14) → `a_x`, `a_y` → link forces `J` → ride equations
//! (1)–(7).
//!
//! The smooth guards of the model definition are part of it and are written here from
//! their description: `tan α = −v_wy / sqrt(v_wx² + ε_v²)`, the braking slip
//! `S = (v_wx − ωR)/sqrt(v_wx² + ε_v²)` clipped at `slip_max`, the theoretical slip
//! `(v_wx − ωR)/softplus(ωR)`, a softplus lift-off clip of `F_z`, regularised norms
//! (`+ ε_F²` under the square roots of the Calspan force direction and composite slip),
//! `+1e-6` under the square root of the total slip, `tanh(ω/ω_g)` as the sign of the
//! wheel speed and `v_x sqrt(v_x² + ε_v²)` in the drag.
//!
//! Generic over [`Scalar`], so the same code gives values (`f64`) and exact derivatives
//! ([`Dual`](crate::dual::Dual)).

use std::f64::consts::PI;

use super::scalar::Scalar;

/// Number of states.
pub const NX: usize = 28;
/// Number of inputs.
pub const NU: usize = 17;

/// The states in the order of §1 (ride positions, ride velocities, planar, wheels),
/// named as the `model!` declaration names them.
pub const STATE_NAMES: [&str; NX] = [
    "zs",
    "theta",
    "phi",
    "zu_fl",
    "zu_fr",
    "zu_rl",
    "zu_rr",
    "zs_dot",
    "theta_dot",
    "phi_dot",
    "zu_fl_dot",
    "zu_fr_dot",
    "zu_rl_dot",
    "zu_rr_dot",
    "xg",
    "yg",
    "psi",
    "vx",
    "vy",
    "r",
    "spin_fl",
    "spin_fr",
    "spin_rl",
    "spin_rr",
    "omega_fl",
    "omega_fr",
    "omega_rl",
    "omega_rr",
];

/// The inputs in the order of §1: handwheel angle, drive and brake torques, road heights.
pub const INPUT_NAMES: [&str; NU] = [
    "handwheel",
    "drive_fl",
    "drive_fr",
    "drive_rl",
    "drive_rr",
    "brake_fl",
    "brake_fr",
    "brake_rl",
    "brake_rr",
    "road_fl",
    "road_fr",
    "road_rl",
    "road_rr",
    "mu_change_fl",
    "mu_change_fr",
    "mu_change_rl",
    "mu_change_rr",
];

/// Offsets of the state groups in [`STATE_NAMES`] order.
const RIDE_POSITIONS: usize = 0;
const RIDE_VELOCITIES: usize = 7;
const PLANAR: usize = 14;
const SPIN_ANGLES: usize = 20;
const SPIN_RATES: usize = 24;

/// Offsets of the input groups in [`INPUT_NAMES`] order.
const DRIVE: usize = 1;
const BRAKE: usize = 5;
const ROAD: usize = 9;
const MU_CHANGE: usize = 13;
/// Smallest road friction the tires see (part of the model).
const FRICTION_FLOOR: f64 = 0.01;

/// Small-value floor under the square root of the total slip (part of the model).
const TOTAL_SLIP_FLOOR: f64 = 1e-6;

/// The parameters of the published model, named as in the `model!` declaration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HmmwvParams {
    pub ms: f64,
    pub muf: f64,
    pub mur: f64,
    pub ixx: f64,
    pub iyy: f64,
    pub izz: f64,
    pub a: f64,
    pub b: f64,
    pub tf: f64,
    pub tr: f64,
    pub hs: f64,
    pub hrcf: f64,
    pub hrcr: f64,
    pub ksf: f64,
    pub ksr: f64,
    pub csf: f64,
    pub csr: f64,
    pub karb: f64,
    pub kt: f64,
    pub re: f64,
    pub iw: f64,
    pub steering_ratio: f64,
    pub g: f64,
    pub roll_gravity: f64,
    pub link_forces: f64,
    pub frr: f64,
    pub drag: f64,
    pub calspan_a0: f64,
    pub calspan_a1: f64,
    pub calspan_a2: f64,
    pub calspan_cs_fz: f64,
    pub mu0: f64,
    pub calspan_c1: f64,
    pub calspan_c2: f64,
    pub calspan_c3: f64,
    pub calspan_c4: f64,
    pub calspan_kmu: f64,
    pub slip_max: f64,
    pub speed_guard: f64,
    pub force_guard: f64,
    pub spin_guard: f64,
}

impl Default for HmmwvParams {
    /// The values of the reference: §4 (vehicle), §3.1 HMMWV Calspan set, guards as
    /// the model definition chooses them, rolling resistance and drag off.
    fn default() -> HmmwvParams {
        HmmwvParams {
            ms: 2086.5,
            muf: 127.9,
            mur: 130.0,
            ixx: 1078.5,
            iyy: 2955.7,
            izz: 4519.0,
            a: 1.633,
            b: 1.745,
            tf: 1.82,
            tr: 1.82,
            hs: 0.713,
            hrcf: 0.334,
            hrcr: 0.386,
            ksf: 33_400.0,
            ksr: 73_800.0,
            csf: 3_500.0,
            csr: 4_960.0,
            karb: 0.0,
            kt: 411_121.0,
            re: 0.454,
            iw: 6.69,
            steering_ratio: 18.0,
            g: 9.81,
            roll_gravity: 1.0,
            link_forces: 1.0,
            frr: 0.0,
            drag: 0.0,
            calspan_a0: 0.0,
            calspan_a1: 6.39,
            calspan_a2: 1.238e5,
            calspan_cs_fz: 18.6,
            mu0: 0.85,
            calspan_c1: 1.0,
            calspan_c2: 0.34,
            calspan_c3: 0.57,
            calspan_c4: 0.32,
            calspan_kmu: 0.124,
            slip_max: 0.99,
            speed_guard: 0.1,
            force_guard: 1.0,
            spin_guard: 0.5,
        }
    }
}

/// Where the corners are and what they carry (fl, fr, rl, rr).
struct Geometry {
    /// Longitudinal position from the sprung CG, `x_i`.
    x: [f64; 4],
    /// Lateral position from the sprung CG, `y_j`.
    y: [f64; 4],
    ks: [f64; 4],
    cs: [f64; 4],
    unsprung_mass: [f64; 4],
    /// Static tire load `F_z0`.
    static_load: [f64; 4],
}

impl HmmwvParams {
    /// Wheelbase `L = a + b`.
    pub fn wheelbase(&self) -> f64 {
        self.a + self.b
    }

    /// Handling mass `m_t = m_s + 2 m_uf + 2 m_ur`.
    pub fn total_mass(&self) -> f64 {
        self.ms + 2.0 * self.muf + 2.0 * self.mur
    }

    /// Sprung CG height above the roll axis, `h_φ = h_s − (b h_rc,f + a h_rc,r)/L`.
    pub fn roll_arm(&self) -> f64 {
        self.hs - (self.b * self.hrcf + self.a * self.hrcr) / self.wheelbase()
    }

    /// Static corner loads `F_z0` (§2): `m_s g b/(2L) + m_uf g` front,
    /// `m_s g a/(2L) + m_ur g` rear.
    pub fn static_loads(&self) -> [f64; 4] {
        let front = self.ms * self.g * self.b / (2.0 * self.wheelbase()) + self.muf * self.g;
        let rear = self.ms * self.g * self.a / (2.0 * self.wheelbase()) + self.mur * self.g;
        [front, front, rear, rear]
    }

    fn geometry(&self) -> Geometry {
        Geometry {
            x: [self.a, self.a, -self.b, -self.b],
            y: [self.tf / 2.0, -self.tf / 2.0, self.tr / 2.0, -self.tr / 2.0],
            ks: [self.ksf, self.ksf, self.ksr, self.ksr],
            cs: [self.csf, self.csf, self.csr, self.csr],
            unsprung_mass: [self.muf, self.muf, self.mur, self.mur],
            static_load: self.static_loads(),
        }
    }

    /// Calspan cornering stiffness `C_α(F_z) = A0 + A1 F_z − (A1/A2) F_z²` (§3.1 eq. 13).
    pub fn cornering_stiffness<T: Scalar>(&self, fz: T) -> T {
        fz * self.calspan_a1 - fz * fz * (self.calspan_a1 / self.calspan_a2) + self.calspan_a0
    }

    /// Calspan longitudinal slip stiffness `C_s = (CS/FZ) F_z` (§3.1 eq. 14).
    pub fn slip_stiffness<T: Scalar>(&self, fz: T) -> T {
        fz * self.calspan_cs_fz
    }

    /// `0.5 (x + sqrt(x² + ε²))`: a smooth `max(0, x)`.
    fn softplus<T: Scalar>(x: T, guard: f64) -> T {
        (x + (x * x + guard * guard).sqrt()) * 0.5
    }
}

/// The slip quantities one tire sees (§2.3) with the model's guards.
#[derive(Clone, Copy, Debug)]
pub struct TireSlip<T> {
    /// `tan α`.
    pub tan_alpha: T,
    /// Braking slip ratio `S`, clipped at `slip_max`.
    pub slip: T,
    /// Theoretical slip `S/(1 − S)` in its traction-safe form.
    pub slip_theory: T,
}

/// Tire forces in the wheel frame: `F_x` forward (traction), `F_y` to the left.
#[derive(Clone, Copy, Debug)]
pub struct TireForce<T> {
    pub fx: T,
    pub fy: T,
}

/// The slip of a wheel whose centre moves at `(u, w)` in body axes, steered by `steer`
/// and spinning at `omega` (§2.3).
pub fn tire_slip<T: Scalar>(p: &HmmwvParams, u: T, w: T, steer: T, omega: T) -> TireSlip<T> {
    let (sin, cos) = (steer.sin(), steer.cos());
    let heading_speed = u * cos + w * sin;
    let side_speed = w * cos - u * sin;
    let guarded_speed = (heading_speed * heading_speed + p.speed_guard * p.speed_guard).sqrt();
    let rolling = omega * p.re;
    let rolling_positive = HmmwvParams::softplus(rolling, p.speed_guard);
    TireSlip {
        tan_alpha: -side_speed / guarded_speed,
        slip: ((heading_speed - rolling) / guarded_speed).min_const(p.slip_max),
        slip_theory: (heading_speed - rolling) / rolling_positive,
    }
}

/// Calspan saturation function `f(σ)` (§3.1 eq. 10).
fn saturation<T: Scalar>(p: &HmmwvParams, sigma: T) -> T {
    let (s2, s3) = (sigma * sigma, sigma * sigma * sigma);
    (s3 * p.calspan_c1 + s2 * p.calspan_c2 + sigma * (4.0 / PI))
        / (s3 * p.calspan_c1 + s2 * p.calspan_c3 + sigma * p.calspan_c4 + 1.0)
}

/// `sqrt(sin²α + S² cos²α)`, written as `sqrt((tan²α + S²)/(1 + tan²α))`, with its floor.
fn total_slip<T: Scalar>(tan_alpha: T, slip: T) -> T {
    let tan2 = tan_alpha * tan_alpha;
    ((tan2 + slip * slip) / (tan2 + 1.0) + TOTAL_SLIP_FLOOR).sqrt()
}

/// The Calspan tire forces (§3.1 eqs. 15–19, `K_a = 0`, camber 0) at normal load `fz`
/// on a road of friction `mu`; `fx` is the traction force, the negative of Calspan's
/// braking force.
pub fn calspan<T: Scalar>(p: &HmmwvParams, slip: &TireSlip<T>, fz: T, mu: T) -> TireForce<T> {
    let guard2 = p.force_guard * p.force_guard;
    let c_alpha = p.cornering_stiffness(fz);
    let c_slip = p.slip_stiffness(fz);
    let lateral = c_alpha * slip.tan_alpha;
    let composite = c_slip * slip.slip_theory;
    let sigma =
        (lateral * lateral + composite * composite + guard2).sqrt() * (PI / 4.0) / (fz * mu);
    let total = total_slip(slip.tan_alpha, slip.slip);
    let c_slip_modified = c_slip + (c_alpha - c_slip) * total;
    let friction = (T::constant(1.0) - total * p.calspan_kmu) * mu;
    let longitudinal = c_slip_modified * slip.slip;
    let direction_norm = (lateral * lateral + longitudinal * longitudinal + guard2).sqrt();
    let per_direction = friction * fz * saturation(p, sigma) / direction_norm;
    TireForce {
        fx: -(per_direction * longitudinal),
        fy: per_direction * lateral,
    }
}

/// The per-corner pieces of a state vector (fl, fr, rl, rr).
struct Corners<T> {
    zu: [T; 4],
    zu_dot: [T; 4],
    omega: [T; 4],
}

/// The per-corner states of `x`: wheel heights, their rates and wheel speeds.
fn corners<T: Scalar>(x: &[T; NX]) -> Corners<T> {
    let four = |offset: usize| [x[offset], x[offset + 1], x[offset + 2], x[offset + 3]];
    Corners {
        zu: four(RIDE_POSITIONS + 3),
        zu_dot: four(RIDE_VELOCITIES + 3),
        omega: four(SPIN_RATES),
    }
}

/// Ride forces (§2.4 step 1): suspension `F_s` (compression positive), tire deflection
/// force `F_t` (deviation from static), smoothly clipped normal load `F_z`, and the
/// anti-roll bar's stretch `φ − (z_u,fl − z_u,fr)/t_f`.
struct RideForces<T> {
    suspension: [T; 4],
    tire: [T; 4],
    normal_load: [T; 4],
    bar_stretch: T,
}

fn ride_forces<T: Scalar>(
    p: &HmmwvParams,
    geo: &Geometry,
    x: &[T; NX],
    u: &[T; NU],
) -> RideForces<T> {
    let (zs, theta, phi) = (x[0], x[1], x[2]);
    let (zs_dot, theta_dot, phi_dot) = (x[7], x[8], x[9]);
    let c = corners(x);
    let mut forces = RideForces {
        suspension: [T::constant(0.0); 4],
        tire: [T::constant(0.0); 4],
        normal_load: [T::constant(0.0); 4],
        bar_stretch: phi - (c.zu[0] - c.zu[1]) / p.tf,
    };
    for i in 0..4 {
        let body_z = zs - theta * geo.x[i] + phi * geo.y[i];
        let body_z_dot = zs_dot - theta_dot * geo.x[i] + phi_dot * geo.y[i];
        forces.suspension[i] =
            (c.zu[i] - body_z) * geo.ks[i] + (c.zu_dot[i] - body_z_dot) * geo.cs[i];
        forces.tire[i] = (u[ROAD + i] - c.zu[i]) * p.kt;
        forces.normal_load[i] =
            HmmwvParams::softplus(forces.tire[i] + geo.static_load[i], p.force_guard);
    }
    forces
}

/// Tire forces of all four wheels in their wheel frames (§2.4 step 2).
fn tire_forces<T: Scalar>(
    p: &HmmwvParams,
    geo: &Geometry,
    x: &[T; NX],
    inputs: &[T; NU],
    steer: [T; 4],
    normal_load: &[T; 4],
) -> [TireForce<T>; 4] {
    let (vx, vy, r) = (x[PLANAR + 3], x[PLANAR + 4], x[PLANAR + 5]);
    let omega = corners(x).omega;
    std::array::from_fn(|i| {
        let u = vx - r * geo.y[i];
        let w = vy + r * geo.x[i];
        let mu = (inputs[MU_CHANGE + i] + p.mu0).max_const(FRICTION_FLOOR);
        calspan(
            p,
            &tire_slip(p, u, w, steer[i], omega[i]),
            normal_load[i],
            mu,
        )
    })
}

/// Body-frame force components `(F_X, F_Y)` of a wheel-frame tire force steered by `steer`.
fn body_frame<T: Scalar>(force: &TireForce<T>, steer: T) -> (T, T) {
    let (sin, cos) = (steer.sin(), steer.cos());
    (
        force.fx * cos - force.fy * sin,
        force.fx * sin + force.fy * cos,
    )
}

/// The planar accelerations of eqs. (8)–(10): `a_x = v̇_x − v_y r`, `a_y = v̇_y + v_x r`
/// and `ṙ`.
struct Handling<T> {
    ax: T,
    ay: T,
    yaw_accel: T,
}

fn handling<T: Scalar>(
    p: &HmmwvParams,
    geo: &Geometry,
    vx: T,
    forces: &[TireForce<T>; 4],
    steer: [T; 4],
) -> Handling<T> {
    let mut sum_x = -(vx * (vx * vx + p.speed_guard * p.speed_guard).sqrt() * p.drag);
    let mut sum_y = T::constant(0.0);
    let mut yaw_moment = T::constant(0.0);
    for i in 0..4 {
        let (fx, fy) = body_frame(&forces[i], steer[i]);
        sum_x = sum_x + fx;
        sum_y = sum_y + fy;
        yaw_moment = yaw_moment + fy * geo.x[i] - fx * geo.y[i];
    }
    Handling {
        ax: sum_x / p.total_mass(),
        ay: sum_y / p.total_mass(),
        yaw_accel: yaw_moment / p.izz,
    }
}

/// Wheel spin accelerations, eqs. (11)–(14) with the smooth sign `tanh(ω/ω_g)` on the
/// brake torque and the rolling resistance.
fn wheel_spin_accels<T: Scalar>(
    p: &HmmwvParams,
    x: &[T; NX],
    u: &[T; NU],
    forces: &[TireForce<T>; 4],
    normal_load: &[T; 4],
) -> [T; 4] {
    let omega = corners(x).omega;
    std::array::from_fn(|i| {
        let sign = (omega[i] / p.spin_guard).tanh();
        (u[DRIVE + i]
            - u[BRAKE + i] * sign
            - forces[i].fx * p.re
            - normal_load[i] * sign * (p.frr * p.re))
            / p.iw
    })
}

/// Roll-centre link forces `J_ij` on the wheels (§2.1), scaled by `link_forces`.
fn link_forces<T: Scalar>(p: &HmmwvParams, ay: T) -> [T; 4] {
    let front = ay * (p.ms * p.b / p.wheelbase() * p.hrcf / p.tf * p.link_forces);
    let rear = ay * (p.ms * p.a / p.wheelbase() * p.hrcr / p.tr * p.link_forces);
    [front, -front, rear, -rear]
}

/// Ride accelerations, eqs. (1)–(7), with the anti-roll bar as a spring on its stretch.
fn ride_accels<T: Scalar>(
    p: &HmmwvParams,
    geo: &Geometry,
    phi: T,
    ride: &RideForces<T>,
    planar: &Handling<T>,
) -> [T; 7] {
    let [fl, fr, rl, rr] = ride.suspension;
    let bar_moment = ride.bar_stretch * p.karb;
    let heave = (fl + fr + rl + rr) / p.ms;
    let pitch = ((rl + rr) * p.b - (fl + fr) * p.a - planar.ax * (p.ms * p.hs)) / p.iyy;
    let roll = ((fl - fr) * (p.tf / 2.0)
        + (rl - rr) * (p.tr / 2.0)
        + (planar.ay + phi * (p.g * p.roll_gravity)) * (p.ms * p.roll_arm())
        - bar_moment)
        / p.ixx;
    let link = link_forces(p, planar.ay);
    let bar_on_wheel = [
        bar_moment / p.tf,
        -(bar_moment / p.tf),
        T::constant(0.0),
        T::constant(0.0),
    ];
    let wheel = |i: usize| {
        (ride.tire[i] - ride.suspension[i] + link[i] + bar_on_wheel[i]) / geo.unsprung_mass[i]
    };
    [heave, pitch, roll, wheel(0), wheel(1), wheel(2), wheel(3)]
}

/// `ẋ` of the published 14-DOF model, states and inputs in [`STATE_NAMES`] and
/// [`INPUT_NAMES`] order.
pub fn rhs<T: Scalar>(p: &HmmwvParams, x: &[T; NX], u: &[T; NU]) -> [T; NX] {
    let geo = p.geometry();
    let delta = u[0] / p.steering_ratio;
    let steer = [delta, delta, T::constant(0.0), T::constant(0.0)];
    let ride = ride_forces(p, &geo, x, u);
    let forces = tire_forces(p, &geo, x, u, steer, &ride.normal_load);
    let (psi, vx, vy, r) = (x[PLANAR + 2], x[PLANAR + 3], x[PLANAR + 4], x[PLANAR + 5]);
    let planar = handling(p, &geo, vx, &forces, steer);
    let spin_accels = wheel_spin_accels(p, x, u, &forces, &ride.normal_load);
    let ride_accels = ride_accels(p, &geo, x[2], &ride, &planar);

    let mut dx = [T::constant(0.0); NX];
    dx[RIDE_POSITIONS..RIDE_VELOCITIES].copy_from_slice(&x[RIDE_VELOCITIES..PLANAR]);
    dx[RIDE_VELOCITIES..PLANAR].copy_from_slice(&ride_accels);
    dx[PLANAR] = vx * psi.cos() - vy * psi.sin();
    dx[PLANAR + 1] = vx * psi.sin() + vy * psi.cos();
    dx[PLANAR + 2] = r;
    dx[PLANAR + 3] = planar.ax + vy * r;
    dx[PLANAR + 4] = planar.ay - vx * r;
    dx[PLANAR + 5] = planar.yaw_accel;
    dx[SPIN_ANGLES..SPIN_RATES].copy_from_slice(&x[SPIN_RATES..NX]);
    dx[SPIN_RATES..NX].copy_from_slice(&spin_accels);
    dx
}
