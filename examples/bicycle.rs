//! A planar single-track (bicycle) model declared in the DSL: one body moving in the
//! ground plane with body-fixed speeds `vx, vy, r`, a steered front wheel frame, and
//! linear tires whose slip angles come from the derived contact-point velocities. The
//! program prints the steady yaw-rate gain at a few speeds beside the textbook
//! `r/δ = u / (L + K u²)` with understeer gradient `K = m (b/C_f − a/C_r) / L`; the test
//! checks they agree.
//!
//! `cargo run --release --example bicycle`

use vehicle::integrate::{simulate, Rk4, Span};
use vehicle::nalgebra::SVector;

vehicle::model! {
    /// Planar single-track vehicle with linear tires.
    pub Bicycle {
        /// Mass.
        param m: kg = 1500.0;
        /// Yaw inertia.
        param iz: kg*m^2 = 2500.0;
        /// CG to front axle.
        param a: m = 1.2;
        /// CG to rear axle.
        param b: m = 1.6;
        /// Front axle cornering stiffness.
        param cf: N/rad = 80000.0;
        /// Rear axle cornering stiffness.
        param cr: N/rad = 100000.0;
        /// Front wheel steer angle.
        input delta: rad;

        frame vehicle in ground { planar: [xg, yg, psi], speeds: [vx, vy, r] }
        body chassis in vehicle { mass: m, inertia: [0, 0, iz] }
        frame front_wheel in vehicle { at: [a, 0, 0], rotate: [z(delta)] }
        point front_contact in front_wheel at [0, 0, 0];
        point rear_contact in vehicle at [-b, 0, 0];
        /// Slip angles from the contact points' velocities in the wheel frames.
        let alpha_f = -vel_y(front_contact, front_wheel) / vel_x(front_contact, front_wheel);
        let alpha_r = -vel_y(rear_contact, vehicle) / vx;
        force front_tire at front_contact in front_wheel = [0, cf * alpha_f, 0];
        force rear_tire at rear_contact in vehicle = [0, cr * alpha_r, 0];

        /// Lateral acceleration at the CG.
        output lateral_accel = der(vy) + vx * r;
    }
}

/// The steer step, rad.
const STEER_RAD: f64 = 0.01;

/// Steady yaw rate per steer angle after 6 s of a held steer at `speed` m/s, 1/s.
fn simulated_yaw_gain(model: &Bicycle, speed: f64) -> f64 {
    let mut x0 = SVector::<f64, 6>::zeros();
    x0[Bicycle::IDX_VX] = speed;
    let mut steer =
        |t: f64, _: &SVector<f64, 6>| SVector::<f64, 1>::new(STEER_RAD * (t / 0.1).min(1.0));
    let span = Span {
        t0: 0.0,
        t1: 6.0,
        sample_interval: 6.0,
    };
    let end = simulate(
        &mut Rk4::new(1e-3),
        model,
        &mut steer,
        x0,
        &span,
        |_, _| false,
        |_, _, _| {},
    )
    .expect("the bicycle stays finite");
    end[Bicycle::IDX_R] / STEER_RAD
}

/// The textbook steady yaw-rate gain at `speed` m/s, 1/s.
fn textbook_yaw_gain(model: &Bicycle, speed: f64) -> f64 {
    let p = model.params();
    let wheelbase = p.a + p.b;
    let understeer = p.m * (p.b / p.cf - p.a / p.cr) / wheelbase;
    speed / (wheelbase + understeer * speed * speed)
}

fn main() {
    let model = Bicycle::default();
    for speed_kmh in [30.0, 60.0, 90.0, 120.0] {
        let speed = speed_kmh / 3.6;
        println!(
            "{speed_kmh:>5} km/h: r/delta {:.3} 1/s (textbook {:.3} 1/s)",
            simulated_yaw_gain(&model, speed),
            textbook_yaw_gain(&model, speed)
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steady_yaw_rate_gain_is_the_textbook_understeer_formula() {
        let model = Bicycle::default();
        for speed in [10.0, 20.0, 35.0] {
            let simulated = simulated_yaw_gain(&model, speed);
            let textbook = textbook_yaw_gain(&model, speed);
            assert!(
                (simulated / textbook - 1.0).abs() < 0.01,
                "{speed} m/s: {simulated} vs {textbook}"
            );
        }
    }
}
