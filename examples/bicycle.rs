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

include!("../tests/models/bicycle.rs");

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
