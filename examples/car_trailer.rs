//! A car towing a single-axle trailer, declared in the DSL: the planar single-track car
//! with its two axles as an index set, the trailer as a body in a frame that yaws about
//! the hitch by the articulation angle, linear tires on all three axles, ranged
//! parameters, and a lateral-acceleration output that feeds the steer input through.
//!
//! The program is the model's command line (`vehicle::cli`). Its test drives a slow
//! steady turn through the generic run path and compares the articulation angle with
//! the kinematics of a trailer whose axle rolls without side slip: with the car's rear
//! axle also rolling without slip, the trailer axle's lateral speed
//! `−sin θ · R + cos θ · (b − h) − l_t` (per unit yaw rate) vanishes, where `R` is the
//! car's turn radius at its CG, `h` the hitch's distance behind the CG and `l_t` the
//! trailer axle's behind the hitch. The test checks they agree.
//!
//! `cargo run --release --example car_trailer -- run --initial given --state vx=15
//! --input delta=0.02 --duration 20 --out out/trailer.csv --plot theta,r`

use std::process::ExitCode;

vehicle::model! {
    /// Single-track car with a single-axle trailer on a ball hitch, linear tires.
    pub CarTrailer {
        index axle in [front, rear];

        /// Car mass.
        param m: kg = 1500.0 in 500.0..4000.0;
        /// Car yaw inertia about its CG.
        param iz: kg*m^2 = 2500.0 in 200.0..10000.0;
        /// Car CG to front axle.
        param a: m = 1.2 in 0.5..3.0;
        /// Car CG to rear axle.
        param b: m = 1.6 in 0.5..3.0;
        /// Cornering stiffness of each car axle.
        param c[axle]: N/rad = [80000.0, 100000.0] in 1000.0..1000000.0;
        /// Hitch behind the car's CG.
        param h: m = 2.6 in 0.5..5.0;
        /// Trailer mass.
        param mt: kg = 600.0 in 50.0..3500.0;
        /// Trailer yaw inertia about its CG.
        param izt: kg*m^2 = 900.0 in 10.0..10000.0;
        /// Trailer CG behind the hitch.
        param e: m = 2.4 in 0.2..8.0;
        /// Trailer axle behind the hitch.
        param lt: m = 2.6 in 0.5..8.0;
        /// Trailer axle cornering stiffness.
        param ct: N/rad = 60000.0 in 1000.0..1000000.0;

        /// Front wheel steer angle (ISO: left positive).
        input delta: rad;

        /// Articulation angle, trailer relative to the car (left positive).
        coord theta: rad;

        frame vehicle in ground { planar: [xg, yg, psi], speeds: [vx, vy, r] }
        body car in vehicle { mass: m, inertia: [0, 0, iz] }
        let x[axle] = [a, -b];
        let steer[axle] = [delta, 0.0];
        frame wheel[axle] in vehicle { at: [x[axle], 0, 0], rotate: [z(steer[axle])] }
        point contact[axle] in wheel[axle] at [0, 0, 0];
        frame hitch in vehicle { at: [-h, 0, 0], rotate: [z(theta)] }
        body trailer in hitch { mass: mt, at: [-e, 0, 0], inertia: [0, 0, izt] }
        point trailer_contact in hitch at [-lt, 0, 0];

        /// Slip angle of each car axle, from its contact point's velocity.
        let alpha[axle] = -vel_y(contact[axle], wheel[axle]) / vel_x(contact[axle], wheel[axle]);
        /// Slip angle of the trailer axle.
        let alpha_t = -vel_y(trailer_contact, hitch) / vel_x(trailer_contact, hitch);
        force tire[axle] at contact[axle] in wheel[axle] = [0, c[axle] * alpha[axle], 0];
        force trailer_tire at trailer_contact in hitch = [0, ct * alpha_t, 0];

        /// Lateral acceleration of the car's CG (depends on the steer directly).
        output lateral_accel = der(vy) + vx * r;
        /// Articulation angle.
        output articulation = theta;
        /// Side slip angle of the trailer axle.
        output trailer_slip = alpha_t;
    }
}

fn main() -> ExitCode {
    vehicle::cli::main(CarTrailer::default())
}

#[cfg(test)]
mod tests {
    use super::*;
    use vehicle::nalgebra::SVector;
    use vehicle::sim::{run, MemoryRecorder, Method, RunSpec, Stops};
    use vehicle::Model;

    /// Steer angle of the slow turn, rad.
    const STEER_RAD: f64 = 0.08;
    /// Speed of the slow turn, m/s.
    const SPEED_MPS: f64 = 1.0;

    /// `(θ, R)` after a held steer at walking pace: the articulation angle and the car's
    /// turn radius at its CG, `R = v_x / r`.
    fn slow_turn(model: &CarTrailer) -> (f64, f64) {
        let mut x0 = SVector::<f64, 8>::zeros();
        x0[CarTrailer::IDX_VX] = SPEED_MPS;
        let mut steer = SVector::<f64, 1>::new(STEER_RAD);
        let spec = RunSpec {
            method: Method::Rk4 { dt: 0.01 },
            duration_s: 120.0,
            sample_s: 120.0,
        };
        let mut last = MemoryRecorder::with_capacity(1);
        let report = run(model, &mut steer, x0, &spec, Stops::default(), &mut last)
            .expect("a valid run spec");
        assert!(
            report.completed(),
            "a slow turn stays finite: {:?}",
            report.end
        );
        let samples = last.samples();
        let end = &samples.last().expect("the last sample").state;
        (
            end[CarTrailer::IDX_THETA],
            end[CarTrailer::IDX_VX] / end[CarTrailer::IDX_R],
        )
    }

    /// The articulation angle of a trailer whose axle rolls without side slip, on a turn of
    /// radius `radius` at the car's CG: the root of `−sin θ R + cos θ (b − h) − l_t` near 0.
    fn kinematic_articulation(model: &CarTrailer, radius: f64) -> f64 {
        let p = model.params();
        let (offset, lt) = (p.b - p.h, p.lt);
        // R sin θ − (b − h) cos θ = −l_t  ⇔  ρ sin(θ − φ) = −l_t
        let rho = radius.hypot(offset);
        let phi = offset.atan2(radius);
        phi + (-lt / rho).asin()
    }

    #[test]
    fn the_slow_turn_articulation_follows_the_trailer_kinematics() {
        let model = CarTrailer::default();
        let (theta, radius) = slow_turn(&model);
        let expected = kinematic_articulation(&model, radius);
        assert!(radius > 0.0 && theta < 0.0, "R {radius}, θ {theta}");
        assert!(
            (theta - expected).abs() < 0.01 * expected.abs(),
            "θ {theta} vs kinematic {expected}"
        );
    }

    #[test]
    fn at_90_km_h_the_trailer_sways_in_a_damped_mode_and_pose_and_speed_are_zero_modes() {
        use vehicle::sim::{modes, ModeKind};
        let model = CarTrailer::default();
        let mut x = SVector::<f64, 8>::zeros();
        x[CarTrailer::IDX_VX] = 25.0;
        let a = model.jacobian_x(0.0, &x, &SVector::zeros());
        let modes = modes::<CarTrailer, 8, 1, 3>(&a).expect("the modes");
        let zero = modes.iter().filter(|m| m.kind == ModeKind::Zero).count();
        // the pose (xg, yg, psi) and the speed, which no drive or drag force holds
        assert_eq!(zero, 4, "{modes:?}");
        let sway = modes
            .iter()
            .find(|m| m.kind == ModeKind::Pair && m.dominant_state == Some("theta_dot"))
            .expect("a sway mode");
        assert!(sway.eigenvalue.re < 0.0, "{sway:?}");
    }

    #[test]
    fn the_lateral_acceleration_feeds_the_steer_through() {
        let model = CarTrailer::default();
        let mut x = SVector::<f64, 8>::zeros();
        x[CarTrailer::IDX_VX] = 20.0;
        let u = SVector::<f64, 1>::new(0.01);
        let d = model.output_jacobian_u(0.0, &x, &u);
        // a front tire force c_f δ at first: a_y = c_f δ / m (car) before the trailer reacts
        let row = CarTrailer::OUT_LATERAL_ACCEL;
        assert!(d[(row, CarTrailer::IN_DELTA)] > 0.0);
        assert_eq!(d[(CarTrailer::OUT_ARTICULATION, CarTrailer::IN_DELTA)], 0.0);
        assert!(CarTrailer::PARAMS.iter().all(|p| p.range.max.is_finite()));
    }
}
