//! The HMMWV (M998) 14-DOF ride and handling models of the source study, declared with
//! `model!` from the parameters, tire and equations of
//! `shared/reference/model-reference.md`.
//!
//! The two variants share their parameters (§4, each with its unit and source), inputs,
//! coordinates, the Calspan tire (§3.1) with its smooth guards, the wheel torques and the
//! outputs, declared once in `hmmwv_model!`; each variant declares only its structure:
//! the frames and bodies, the suspension elements and the coupling loads.

/// Declares an HMMWV variant: the shared declarations of this module around the variant's
/// own structure, which must declare the planar `frame vehicle` (speeds `vx, vy, r`),
/// the steered `frame wheel[corner]` with its `point contact[corner]`, the spinning
/// `frame hub[corner]` and the suspension's upper mounts `point top[corner]` on the
/// sprung body. Exported so that variants can be declared outside this crate (most
/// easily through [`hmmwv_published_model!`](crate::hmmwv_published_model)).
///
/// The tire law is the Calspan/Dugoff choice unless a leading
/// `@tire { params { .. } laws { .. } }` gives another: its parameters (in place of the
/// Calspan coefficients, `mu0`, `slip_max` and `tire_law`) and its laws, which must
/// define `fx[corner]` and `fy[corner]` in the wheel frames from the shared slips and
/// loads (`tan_alpha`, `slip`, `slip_theory`, `fz`, `mu_road`, ...).
#[macro_export]
macro_rules! hmmwv_model {
    (
        @tire { params { $($tire_params:tt)* } laws { $($tire_laws:tt)* } }
        $(#[$attr:meta])* $name:ident { $($structure:tt)* }
    ) => {
        $crate::model! {
            $(#[$attr])*
            pub $name {
                index corner in [fl, fr, rl, rr];

                /// Sprung mass [P] Chrono `HMMWV_Chassis.cpp`.
                param ms: kg = 2086.5 in 500.0..10000.0;
                /// Unsprung mass per front corner [P] SBEL LF `dof24.h`.
                param muf: kg = 127.9 in 10.0..500.0;
                /// Unsprung mass per rear corner [P] SBEL LF `dof24.h`.
                param mur: kg = 130.0 in 10.0..500.0;
                /// Sprung roll inertia about the CG [P] Chrono.
                param ixx: kg*m^2 = 1078.5 in 100.0..10000.0;
                /// Sprung pitch inertia about the CG [P] Chrono.
                param iyy: kg*m^2 = 2955.7 in 200.0..20000.0;
                /// Whole-vehicle yaw inertia [P] SBEL LF.
                param izz: kg*m^2 = 4519.0 in 500.0..30000.0;
                /// CG to front axle [D] Chrono COM 0.056 m ahead of mid-wheelbase.
                param a: m = 1.633 in 0.3..3.0;
                /// CG to rear axle [D] wheelbase 3.378 m − a.
                param b: m = 1.745 in 0.3..3.0;
                /// Front track [P] SBEL LF.
                param tf: m = 1.82 in 1.0..3.0;
                /// Rear track [P] SBEL LF.
                param tr: m = 1.82 in 1.0..3.0;
                /// Sprung CG height above ground [P] SBEL LF.
                param hs: m = 0.713 in 0.2..2.0;
                /// Front roll-centre height above ground [D] SBEL LF roll-centre distance 0.379 m below the CG.
                param hrcf: m = 0.334 in 0.0..1.5;
                /// Rear roll-centre height above ground [D] SBEL LF roll-centre distance 0.327 m below the CG.
                param hrcr: m = 0.386 in 0.0..1.5;
                /// Front wheel-rate spring [D] Chrono 167 062 N/m × motion ratio² 0.20.
                param ksf: N/m = 33400.0 in 1000.0..1000000.0;
                /// Rear wheel-rate spring [D] Chrono 369 149 N/m × motion ratio² 0.20.
                param ksr: N/m = 73800.0 in 1000.0..1000000.0;
                /// Front wheel-rate damper [D] mean of Chrono compression/rebound × motion ratio².
                param csf: N*s/m = 3500.0 in 0.0..100000.0;
                /// Rear wheel-rate damper [D] mean of Chrono compression/rebound × motion ratio².
                param csr: N*s/m = 4960.0 in 0.0..100000.0;
                /// Front anti-roll bar stiffness [E] none on the Chrono/LF HMMWV (0 = no bar).
                param karb: N*m/rad = 0.0 in 0.0..1000000.0;
                /// Tire vertical stiffness [P] SBEL LF / Chrono TMeasy.
                param kt: N/m = 411121.0 in 10000.0..5000000.0;
                /// Effective rolling radius [D] R0 − Fz0/kt.
                param re: m = 0.454 in 0.1..1.5;
                /// Wheel and tire spin inertia [P] Chrono tire inertia about the spin axis.
                param iw: kg*m^2 = 6.69 in 0.1..100.0;
                /// Overall steering ratio, handwheel to road wheel [E] recirculating-ball box, 3.5 turns lock to lock.
                param steering_ratio: 1 = 18.0 in 1.0..50.0;
                /// Gravitational acceleration.
                param g: m/s^2 = 9.81 in 1.0..20.0;
                /// 1 keeps the roll-centre link forces J, 0 gives the purely sprung variant (§2.1).
                param link_forces: 1 = 1.0 in 0.0..1.0;
                /// Rolling-resistance coefficient [P] LF/Chrono 0.015; 0 (off) by default.
                param frr: 1 = 0.0 in 0.0..0.1;
                /// Aerodynamic drag ½ ρ C_d A [E]; 0 (off) by default.
                param drag: kg/m = 0.0 in 0.0..10.0;
                $($tire_params)*
                /// Speed scale of the smooth guards at standstill [E].
                param speed_guard: m/s = 0.1 in 0.001..1.0;
                /// Force scale of the smooth guards at zero slip and lift-off [E].
                param force_guard: N = 1.0 in 0.001..100.0;
                /// Wheel speed scale of the smooth sign of the brake torque [E].
                param spin_guard: rad/s = 0.5 in 0.001..10.0;

                /// Handwheel angle, ISO sign (left turn positive).
                input handwheel: rad;
                /// Drive torque at each wheel.
                input drive[corner]: N*m;
                /// Brake torque at each wheel (acts against the wheel's rotation).
                input brake[corner]: N*m;
                /// Road height under each tire.
                input road[corner]: m;
                /// Road friction under each tire minus μ0: 0 on the nominal road; split-μ
                /// roads and friction along the road give it per tire.
                input mu_change[corner]: 1;

                coord zs: m;
                coord theta: rad;
                coord phi: rad;
                coord zu[corner]: m;
                speed omega[corner]: rad/s;
                coord spin[corner]: rad, rate: omega[corner];
                assume small(theta, phi);

                let wheelbase = a + b;
                let hphi = hs - (b * hrcf + a * hrcr) / wheelbase;
                let x[corner] = [a, a, -b, -b];
                let y[corner] = [tf / 2.0, -tf / 2.0, tr / 2.0, -tr / 2.0];
                let mu[corner] = [muf, muf, mur, mur];
                let ks[corner] = [ksf, ksf, ksr, ksr];
                let cs[corner] = [csf, csf, csr, csr];
                let fz0[corner] = [
                    ms * g * b / (2.0 * wheelbase) + muf * g,
                    ms * g * b / (2.0 * wheelbase) + muf * g,
                    ms * g * a / (2.0 * wheelbase) + mur * g,
                    ms * g * a / (2.0 * wheelbase) + mur * g,
                ];
                let delta = handwheel / steering_ratio;
                let steer[corner] = [delta, delta, 0.0, 0.0];

                $($structure)*

                // ----- tires: slip from the derived wheel velocities, Calspan forces -----
                let vwx[corner] = vel_x(contact[corner], wheel[corner]);
                let vwy[corner] = vel_y(contact[corner], wheel[corner]);
                let speed_abs[corner] = (vwx[corner].powi(2) + speed_guard.powi(2)).sqrt();
                let rolling[corner] = omega[corner] * re;
                let rolling_pos[corner] = 0.5 * (rolling[corner] + (rolling[corner].powi(2) + speed_guard.powi(2)).sqrt());
                /// tan α = tan(δ − atan(w/u)) = −v_wy / v_wx (§2.3), guarded at standstill.
                let tan_alpha[corner] = -vwy[corner] / speed_abs[corner];
                /// Braking slip ratio S (§2.3), clipped at locking.
                let slip[corner] = ((vwx[corner] - rolling[corner]) / speed_abs[corner]).min(slip_max);
                /// Theoretical slip S/(1 − S) in its traction-safe form (§2.3).
                let slip_theory[corner] = (vwx[corner] - rolling[corner]) / rolling_pos[corner];
                /// Road friction coefficient under each tire, kept above 0.01.
                let mu_road[corner] = (mu0 + mu_change[corner]).max(0.01);
                let fz_raw[corner] = fz0[corner] + kt * (road[corner] - zu[corner]);
                /// Tire normal load, smoothly clipped at lift-off.
                let fz[corner] = 0.5 * (fz_raw[corner] + (fz_raw[corner].powi(2) + force_guard.powi(2)).sqrt());
                $($tire_laws)*

                /// Tire forces at the contact patches, in the (steered) wheel frames.
                force tire[corner] at contact[corner] in wheel[corner] = [fx[corner], fy[corner], 0.0];
                /// Drive and brake torques on the wheel, and the moment of the tire's
                /// longitudinal force about the axle (the contact patch is `re` below it).
                torque wheel_torque[corner] on hub[corner] in hub[corner] = [
                    0.0,
                    drive[corner] - brake[corner] * (omega[corner] / spin_guard).tanh()
                        - re * fx[corner] - frr * re * fz[corner] * (omega[corner] / spin_guard).tanh(),
                    0.0,
                ];
                point cg in vehicle at [0.0, 0.0, 0.0];
                /// Aerodynamic drag (off by default).
                force air_drag at cg in vehicle = [-drag * vx * (vx.powi(2) + speed_guard.powi(2)).sqrt(), 0.0, 0.0];

                /// Handwheel angle.
                output handwheel_angle = handwheel;
                /// Road-wheel steer angle δ.
                output road_wheel_angle = delta;
                /// Lateral acceleration at the CG, a_y = v̇_y + v_x r.
                output lateral_accel = der(vy) + vx * r;
                /// Longitudinal acceleration at the CG, a_x = v̇_x − v_y r.
                output longitudinal_accel = der(vx) - vy * r;
                output yaw_rate = r;
                output roll = phi;
                output pitch = theta;
                /// Vehicle sideslip angle at the CG.
                output sideslip = vy.atan2(vx);
                /// Tire normal loads.
                output tire_load[corner] = fz[corner];
                output body_vertical_accel = der(zs_dot);
                /// Pitch acceleration of the sprung body.
                output pitch_accel = der(theta_dot);
                /// Roll acceleration of the sprung body.
                output roll_accel = der(phi_dot);
                /// Suspension stretch at each corner (extension positive).
                output suspension_travel[corner] = pos_z(top[corner]) - zu[corner];
                /// Tire slip angle α (positive where it gives a leftward lateral force).
                output slip_angle[corner] = tan_alpha[corner].atan();
                /// Tire braking slip ratio S (positive braking, clipped at locking).
                output slip_ratio[corner] = slip[corner];
                /// Longitudinal tire force in the wheel frame, traction positive.
                output tire_fx[corner] = fx[corner];
                /// Lateral tire force in the wheel frame, leftward positive.
                output tire_fy[corner] = fy[corner];
            }
        }
    };
    ($(#[$attr:meta])* $name:ident { $($structure:tt)* }) => {
        $crate::hmmwv_model! {
            @tire {
                params {
                    /// Calspan cornering-stiffness constant A0 [D] HMMWV set.
                    param calspan_a0: N/rad = 0.0 in 0.0..100000.0;
                    /// Calspan cornering-stiffness slope A1 [D] HMMWV set.
                    param calspan_a1: 1/rad = 6.39 in 0.0..100.0;
                    /// Calspan cornering-stiffness curvature A2 [D] HMMWV set.
                    param calspan_a2: N = 123800.0 in 1000.0..1000000.0;
                    /// Calspan longitudinal stiffness per load CS/FZ [D] HMMWV set.
                    param calspan_cs_fz: 1 = 18.6 in 0.1..100.0;
                    /// Nominal road friction μ0 [P] Ahmad.
                    param mu0: 1 = 0.85 in 0.05..1.5;
                    /// Calspan saturation shape C1 [P].
                    param calspan_c1: 1 = 1.0 in 0.0..10.0;
                    /// Calspan saturation shape C2 [P].
                    param calspan_c2: 1 = 0.34 in 0.0..10.0;
                    /// Calspan saturation shape C3 [P].
                    param calspan_c3: 1 = 0.57 in 0.0..10.0;
                    /// Calspan saturation shape C4 [P].
                    param calspan_c4: 1 = 0.32 in 0.0..10.0;
                    /// Friction reduction with slip K_μ [P].
                    param calspan_kmu: 1 = 0.124 in 0.0..1.0;
                    /// Largest braking slip ratio (locked-wheel clip) [P] 0.99.
                    param slip_max: 1 = 0.99 in 0.5..0.999;
                    /// Tire law: Calspan (§3.1, default) or Dugoff (§3.2, same C_α(F_z), C_s(F_z)).
                    param tire_law: choice { calspan, dugoff } = calspan;
                }
                laws {
                    /// Longitudinal tire force, traction positive (the laws give braking force).
                    let fx[corner] = if tire_law < 0.5 {
                        -calspan_fx(tan_alpha[corner], slip[corner], slip_theory[corner], fz[corner], mu_road[corner])
                    } else {
                        -dugoff_fx(tan_alpha[corner], slip[corner], slip_theory[corner], fz[corner], mu_road[corner])
                    };
                    /// Lateral tire force.
                    let fy[corner] = if tire_law < 0.5 {
                        calspan_fy(tan_alpha[corner], slip[corner], slip_theory[corner], fz[corner], mu_road[corner])
                    } else {
                        dugoff_fy(tan_alpha[corner], slip[corner], slip_theory[corner], fz[corner], mu_road[corner])
                    };

                    /// Dugoff's saturation f(λ) with λ = μ F_z (1 − S) / (2 sqrt(C_s² S² + C_α² tan²α))
                    /// (§3.2), `1 − S` as `1 / (1 + S/(1 − S))` so that traction is safe.
                    fn dugoff_saturation(tan_alpha: 1, slip: 1, slip_theory: 1, fz: N, friction: 1) -> 1 {
                        let lambda = friction * fz
                            / (2.0 * (1.0 + slip_theory)
                                * ((calspan_cs_fz * fz * slip).powi(2)
                                    + (cornering_stiffness(fz) * tan_alpha).powi(2)
                                    + force_guard.powi(2))
                                    .sqrt());
                        if lambda < 1.0 { lambda * (2.0 - lambda) } else { 1.0 }
                    }
                    /// Dugoff longitudinal force F_x = C_s S/(1 − S) f(λ), braking positive (§3.2).
                    fn dugoff_fx(tan_alpha: 1, slip: 1, slip_theory: 1, fz: N, friction: 1) -> N {
                        calspan_cs_fz * fz * slip_theory * dugoff_saturation(tan_alpha, slip, slip_theory, fz, friction)
                    }
                    /// Dugoff lateral force F_y = C_α tan α /(1 − S) f(λ) (§3.2).
                    fn dugoff_fy(tan_alpha: 1, slip: 1, slip_theory: 1, fz: N, friction: 1) -> N {
                        cornering_stiffness(fz) * tan_alpha * (1.0 + slip_theory)
                            * dugoff_saturation(tan_alpha, slip, slip_theory, fz, friction)
                    }
                    /// Cornering stiffness C_α(F_z) of the Calspan polynomial (§3.1 eq. 13).
                    fn cornering_stiffness(fz: N) -> N/rad {
                        calspan_a0 + calspan_a1 * fz - calspan_a1 / calspan_a2 * fz.powi(2)
                    }
                    /// Calspan saturation function f(σ) (§3.1 eq. 10).
                    fn saturation(sigma: 1) -> 1 {
                        (calspan_c1 * sigma.powi(3) + calspan_c2 * sigma.powi(2) + 4.0 / 3.141592653589793 * sigma)
                            / (calspan_c1 * sigma.powi(3) + calspan_c3 * sigma.powi(2) + calspan_c4 * sigma + 1.0)
                    }
                    /// Composite slip measure sqrt(sin²α + S² cos²α) (§3.1 eqs. 18–19).
                    fn total_slip(tan_alpha: 1, slip: 1) -> 1 {
                        ((tan_alpha.powi(2) + slip.powi(2)) / (1.0 + tan_alpha.powi(2)) + 0.000001).sqrt()
                    }
                    /// μ F_z f(σ) / sqrt(C_α² tan²α + C_s'² S²): the force per unit of direction.
                    fn calspan_scale(tan_alpha: 1, slip: 1, slip_theory: 1, fz: N, friction: 1) -> 1 {
                        let c_alpha = cornering_stiffness(fz);
                        let c_slip = calspan_cs_fz * fz;
                        let sigma = 3.141592653589793 / 4.0
                            * ((c_alpha * tan_alpha).powi(2) + (c_slip * slip_theory).powi(2) + force_guard.powi(2)).sqrt()
                            / (friction * fz);
                        let c_slip_mod = c_slip + (c_alpha - c_slip) * total_slip(tan_alpha, slip);
                        let mu_slip = friction * (1.0 - calspan_kmu * total_slip(tan_alpha, slip));
                        mu_slip * fz * saturation(sigma)
                            / ((c_alpha * tan_alpha).powi(2) + (c_slip_mod * slip).powi(2) + force_guard.powi(2)).sqrt()
                    }
                    /// Calspan lateral force F_y (§3.1 eq. 16, camber 0).
                    fn calspan_fy(tan_alpha: 1, slip: 1, slip_theory: 1, fz: N, friction: 1) -> N {
                        calspan_scale(tan_alpha, slip, slip_theory, fz, friction) * cornering_stiffness(fz) * tan_alpha
                    }
                    /// Calspan longitudinal force F_x, braking positive (§3.1 eq. 17).
                    fn calspan_fx(tan_alpha: 1, slip: 1, slip_theory: 1, fz: N, friction: 1) -> N {
                        let c_slip = calspan_cs_fz * fz;
                        let c_alpha = cornering_stiffness(fz);
                        calspan_scale(tan_alpha, slip, slip_theory, fz, friction) * (c_slip + (c_alpha - c_slip) * total_slip(tan_alpha, slip)) * slip
                    }
                }
            }
            $(#[$attr])* $name { $($structure)* }
        }
    };
}

mod coupled;
mod damper_table;
mod mf;
mod published;
#[cfg(feature = "std")]
mod roles;
pub mod study;

pub use coupled::{Hmmwv14, Hmmwv14Params};
pub use damper_table::{Hmmwv14DamperTable, Hmmwv14DamperTableParams};
pub use mf::{Hmmwv14Mf, Hmmwv14MfParams};
pub use published::{Hmmwv14Published, Hmmwv14PublishedParams};
