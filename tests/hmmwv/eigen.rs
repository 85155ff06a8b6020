//! §6.3: ride natural frequencies of the linearised model.
//!
//! Computed as the reference computes them, undamped and uncoupled: from `jacobian_x`
//! at straight free-rolling running take `K̃ = −∂(ride acceleration)/∂(ride position)`
//! (the dampers do not enter this block); the body modes are the eigenvalues of its
//! body block (heave, pitch, roll on wheels held still), the wheel-hop modes its wheel
//! diagonal (each wheel between a still body and the road). `f = sqrt(λ)/2π`.

use std::f64::consts::TAU;

use vehicle::nalgebra::{Matrix2, SMatrix};
use vehicle::Model;

use crate::support::{free_rolling, state_index, Hmmwv, Input, NU, NX, NY};

/// The block of `K̃` for the ride positions `names`: row `<name>_dot`'s acceleration,
/// negated, per position column.
fn stiffness_over_mass(model: &Hmmwv, names: &[&str]) -> Vec<Vec<f64>> {
    let x = free_rolling(model, 20.0);
    let jac: SMatrix<f64, NX, NX> =
        <Hmmwv as Model<NX, NU, NY>>::jacobian_x(model, 0.0, &x, &Input::zeros());
    names
        .iter()
        .map(|row| {
            let accel = state_index(&format!("{row}_dot"));
            names
                .iter()
                .map(|column| -jac[(accel, state_index(column))])
                .collect()
        })
        .collect()
}

fn hertz(eigenvalue: f64) -> f64 {
    eigenvalue.sqrt() / TAU
}

fn assert_within_one_percent(measured: f64, expected: f64, what: &str) {
    assert!(
        (measured / expected - 1.0).abs() < 0.01,
        "{what}: {measured:.4} Hz, expected {expected} Hz"
    );
}

/// Heave/pitch coupled frequencies (ascending) and the roll frequency.
fn body_frequencies(model: &Hmmwv) -> ([f64; 2], f64) {
    let k = stiffness_over_mass(model, &["zs", "theta", "phi"]);
    assert_eq!(
        [k[0][2], k[1][2], k[2][0], k[2][1]],
        [0.0; 4],
        "roll decouples"
    );
    let heave_pitch = Matrix2::new(k[0][0], k[0][1], k[1][0], k[1][1]);
    let eig = heave_pitch.complex_eigenvalues();
    assert!(eig.iter().all(|l| l.im == 0.0), "real eigenvalues {eig}");
    let mut coupled = [hertz(eig[0].re), hertz(eig[1].re)];
    coupled.sort_by(f64::total_cmp);
    (coupled, hertz(k[2][2]))
}

#[test]
fn heave_and_pitch_coupled_frequencies_are_1_39_and_2_46_hz() {
    let ([heave, pitch], _) = body_frequencies(&Hmmwv::default());
    assert_within_one_percent(heave, 1.39, "heave-dominant");
    assert_within_one_percent(pitch, 2.46, "pitch-dominant");
}

#[test]
fn roll_frequency_is_2_00_hz_with_the_gravity_moment_and_2_04_without() {
    let mut model = Hmmwv::default();
    assert_within_one_percent(body_frequencies(&model).1, 2.00, "roll with m_s g h_φ φ");
    model.update_params(|p| p.roll_gravity = 0.0);
    assert_within_one_percent(body_frequencies(&model).1, 2.04, "roll without m_s g h_φ φ");
}

#[test]
fn wheel_hop_frequencies_are_9_4_hz_front_and_9_7_hz_rear() {
    let k = stiffness_over_mass(&Hmmwv::default(), &["zu_fl", "zu_fr", "zu_rl", "zu_rr"]);
    for (corner, expected) in [9.4, 9.4, 9.7, 9.7].iter().enumerate() {
        for other in 0..4 {
            if other != corner {
                assert_eq!(k[corner][other], 0.0, "wheels couple only through the body");
            }
        }
        assert_within_one_percent(hertz(k[corner][corner]), *expected, "wheel hop");
    }
}
