//! A structural variant declared in the DSL: the published HMMWV with four active
//! suspension force inputs (actuators between body and wheel, the form of the active
//! roll and active suspension papers of the same group) and its front anti-roll bar
//! (`karb`) fitted. `vehicle::hmmwv_published_model!` adds the declarations below to
//! the published structure; the macro derives the 14-DOF equations with the new inputs.
//!
//! The program runs a steady turn at about 0.4 g without and with a front anti-roll
//! bar and prints the steady roll beside what the roll stiffnesses predict, then holds a
//! constant actuator force and prints the suspension travel it gives. The tests check
//! both against their predictions.
//!
//! `cargo run --release --example hmmwv_active`

use vehicle::hmmwv::study::straight_running_state;
use vehicle::nalgebra::SVector;
use vehicle::sim::{run as run_model, MemoryRecorder, Method, RunSpec, Stops};

vehicle::hmmwv_published_model! {
    /// HMMWV 14-DOF (published form) with four active suspension actuators.
    HmmwvActive {
        /// Active suspension force at each corner, pushing body and wheel apart.
        input active[corner]: N;
        /// The actuator's force on the body at the suspension's upper mount.
        force actuator_on_body[corner] at top[corner] in ground = [0.0, 0.0, active[corner]];
        /// Its reaction on the wheel.
        force actuator_on_wheel[corner] at axle[corner] in ground = [0.0, 0.0, -active[corner]];
    }
}

const NX: usize = HmmwvActive::NX;
const NU: usize = HmmwvActive::NU;
const NY: usize = HmmwvActive::NY;
/// Speed of the runs, m/s.
const SPEED_MPS: f64 = 50.0 / 3.6;
/// Handwheel angle of the steady turn (about 0.4 g at 50 km/h), rad.
const TURN_HANDWHEEL_RAD: f64 = 1.3;
/// Front anti-roll bar of the example, N·m/rad (about half the front springs' roll
/// stiffness).
const ARB_STIFFNESS: f64 = 30_000.0;
/// Proportional speed hold, N·m of total drive torque per m/s.
const SPEED_GAIN: f64 = 3000.0;

/// The end state and outputs of `duration` s at 50 km/h with the handwheel ramped to
/// `handwheel` over 0.2 s and the actuators at `active` (fl, fr, rl, rr).
fn run(
    model: &HmmwvActive,
    handwheel: f64,
    active: [f64; 4],
    duration: f64,
) -> (SVector<f64, NX>, SVector<f64, NY>) {
    let inputs = |t: f64, x: &SVector<f64, NX>| {
        let mut u = SVector::<f64, NU>::zeros();
        u[HmmwvActive::IN_HANDWHEEL] = handwheel * (t / 0.2).min(1.0);
        let torque = 0.25 * SPEED_GAIN * (SPEED_MPS - x[HmmwvActive::IDX_VX]);
        for index in HmmwvActive::IN_DRIVE {
            u[index] = torque;
        }
        for (index, force) in HmmwvActive::IN_ACTIVE.into_iter().zip(active) {
            u[index] = force;
        }
        u
    };
    let spec = RunSpec {
        method: Method::Rk4 { dt: 1e-3 },
        duration_s: duration,
        sample_s: duration,
    };
    let mut last = MemoryRecorder::with_capacity(1);
    let report = run_model(
        model,
        &mut { inputs },
        straight_running(),
        &spec,
        Stops::default(),
        &mut last,
    )
    .expect("a valid run spec");
    assert!(report.completed(), "the run stays finite: {:?}", report.end);
    let samples = last.samples();
    let end = samples.last().expect("a sample at the end");
    (end.state, end.outputs)
}

/// Straight running at 50 km/h: the published model's start state (the variant has the
/// same states in the same order, and the same default rolling radius).
fn straight_running() -> SVector<f64, NX> {
    straight_running_state(&vehicle::hmmwv::Hmmwv14Published::default(), SPEED_MPS)
}

/// Steady body roll at lateral acceleration `ay` from the roll stiffnesses: each axle's
/// suspension (springs `k_s t²/2`, plus the bar at the front) in series with its tires
/// (`k_t t²/2`), the axle also rolled by the roll-centre load transfer, and the body
/// balancing `m_s h_φ (a_y + g φ)`.
fn predicted_roll(model: &HmmwvActive, ay: f64) -> f64 {
    let p = model.params();
    let wheelbase = p.a + p.b;
    let roll_arm = p.hs - (p.b * p.hrcf + p.a * p.hrcr) / wheelbase;
    let axles = [
        (
            p.ksf * p.tf * p.tf / 2.0 + p.karb,
            p.kt * p.tf * p.tf / 2.0,
            p.ms * p.b / wheelbase,
            p.hrcf,
        ),
        (
            p.ksr * p.tr * p.tr / 2.0,
            p.kt * p.tr * p.tr / 2.0,
            p.ms * p.a / wheelbase,
            p.hrcr,
        ),
    ];
    let mut stiffness = -p.ms * p.g * roll_arm * p.roll_gravity;
    let mut moment = p.ms * roll_arm * ay;
    for (suspension, tire, sprung_mass, roll_centre) in axles {
        stiffness += suspension * tire / (suspension + tire);
        moment += suspension * sprung_mass * ay * roll_centre * p.link_forces / (suspension + tire);
    }
    moment / stiffness
}

/// The model with front anti-roll bar stiffness `karb`.
fn with_bar(karb: f64) -> HmmwvActive {
    HmmwvActive::new(HmmwvActiveParams {
        karb,
        ..HmmwvActiveParams::default()
    })
}

/// Measured and predicted steady roll (rad) and the lateral acceleration (m/s²) of the
/// steady turn with bar stiffness `karb`.
fn steady_turn(karb: f64) -> (f64, f64, f64) {
    let model = with_bar(karb);
    let (x, y) = run(&model, TURN_HANDWHEEL_RAD, [0.0; 4], 8.0);
    let ay = y[HmmwvActive::OUT_LATERAL_ACCEL];
    (x[HmmwvActive::IDX_PHI], predicted_roll(&model, ay), ay)
}

/// Suspension travel per corner after holding every actuator at `force` N, m.
fn actuator_lift(force: f64) -> [f64; 4] {
    let (_, y) = run(&with_bar(0.0), 0.0, [force; 4], 6.0);
    HmmwvActive::OUT_SUSPENSION_TRAVEL.map(|index| y[index])
}

fn main() {
    for karb in [0.0, ARB_STIFFNESS] {
        let (roll, predicted, ay) = steady_turn(karb);
        println!(
            "front bar {karb:>7.0} N*m/rad: a_y {:.3} g, roll {:.3} deg (roll stiffnesses predict {:.3} deg)",
            ay / 9.81,
            roll.to_degrees(),
            predicted.to_degrees()
        );
    }
    let travel = actuator_lift(2000.0);
    println!("2000 N at every actuator: suspension travel fl {:.1} mm, rl {:.1} mm (k_s predicts {:.1}, {:.1})",
        1e3 * travel[0], 1e3 * travel[2], 2e6 / HmmwvActiveParams::default().ksf, 2e6 / HmmwvActiveParams::default().ksr);
}

#[cfg(test)]
mod tests {
    use super::*;
    use vehicle::Model;

    #[test]
    fn the_anti_roll_bar_reduces_steady_roll_at_0_4_g_by_what_its_stiffness_predicts() {
        let (roll_without, predicted_without, ay_without) = steady_turn(0.0);
        let (roll_with, predicted_with, ay_with) = steady_turn(ARB_STIFFNESS);
        for ay in [ay_without, ay_with] {
            assert!(
                (0.35..0.45).contains(&(ay.abs() / 9.81)),
                "a_y {} g",
                ay / 9.81
            );
        }
        // Roll at exactly 0.4 g from each run's gradient, measured and predicted.
        let at_04_g = |roll: f64, ay: f64| roll / ay * 0.4 * 9.81;
        let reduction = at_04_g(roll_without, ay_without) - at_04_g(roll_with, ay_with);
        let predicted = at_04_g(predicted_without, ay_without) - at_04_g(predicted_with, ay_with);
        assert!(reduction > 0.0, "the bar reduces roll: {reduction} rad");
        assert!(
            (reduction / predicted - 1.0).abs() < 0.03,
            "reduction {} deg vs predicted {} deg",
            reduction.to_degrees(),
            predicted.to_degrees()
        );
    }

    #[test]
    fn a_held_actuator_force_extends_each_suspension_by_force_over_its_spring_rate() {
        let p = HmmwvActiveParams::default();
        let travel = actuator_lift(2000.0);
        for (corner, rate) in [p.ksf, p.ksf, p.ksr, p.ksr].into_iter().enumerate() {
            let expected = 2000.0 / rate;
            assert!(
                (travel[corner] / expected - 1.0).abs() < 0.005,
                "corner {corner}: {} vs {expected} m",
                travel[corner]
            );
        }
    }

    #[test]
    fn without_actuator_forces_the_variant_is_the_published_model() {
        let active = HmmwvActive::default();
        let published = vehicle::hmmwv::Hmmwv14Published::default();
        let mut x = straight_running();
        x[HmmwvActive::IDX_ZS] = 0.01;
        x[HmmwvActive::IDX_PHI] = 0.02;
        x[HmmwvActive::IDX_VY] = 0.3;
        let mut u = SVector::<f64, NU>::zeros();
        u[HmmwvActive::IN_HANDWHEEL] = 0.4;
        let shared = SVector::<f64, { vehicle::hmmwv::Hmmwv14Published::NU }>::from_fn(|k, _| u[k]);
        let (a, b) = (active.rhs(0.0, &x, &u), published.rhs(0.0, &x, &shared));
        assert!((a - b).norm() < 1e-12 * b.norm(), "{a} vs {b}");
    }
}
