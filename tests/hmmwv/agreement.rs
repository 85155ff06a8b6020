//! The derived model agrees with the hand-written reference of the published equations:
//! same parameters, and the same right-hand side at random states.

use vehicle_dynamics::reference::hmmwv::{self as reference, HmmwvParams};
use vehicle_dynamics::rng::Rng;

use crate::support::{
    random_state_and_input, reference_params, state_names, to_model_state, Hmmwv,
};

/// States compared per test.
const SAMPLES: usize = 200;

/// `|a − b| ≤ tol · max(|a|, |b|, 1)`.
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn declared_parameters_are_those_of_the_reference_document() {
    let declared = reference_params(Hmmwv::default().params());
    assert_eq!(declared, HmmwvParams::default());
}

#[test]
fn rhs_equals_the_hand_written_reference_at_random_states() {
    assert_rhs_agrees(&Hmmwv::default(), 14);
}

/// The terms that are off by default (anti-roll bar, rolling resistance, drag) and the
/// switches of the variants (no gravity roll moment, no link forces) agree too.
#[test]
fn rhs_equals_the_reference_with_the_optional_terms_switched() {
    let mut model = Hmmwv::default();
    model.update_params(|p| {
        p.karb = 15_000.0;
        p.frr = 0.015;
        p.drag = 1.8;
    });
    assert_rhs_agrees(&model, 15);
    model.update_params(|p| {
        p.roll_gravity = 0.0;
        p.link_forces = 0.0;
    });
    assert_rhs_agrees(&model, 16);
}

fn assert_rhs_agrees(model: &Hmmwv, seed: u64) {
    let p = reference_params(model.params());
    let mut rng = Rng::new(seed);
    for sample in 0..SAMPLES {
        let (x, u) = random_state_and_input(&mut rng, p.re);
        let derived = vehicle::Model::rhs(model, 0.0, &x, &u);
        let by_hand = to_model_state(&reference::rhs(
            &p,
            &crate::support::to_reference_state(&x),
            &crate::support::to_reference_input(&u),
        ));
        for k in 0..x.len() {
            assert!(
                close(derived[k], by_hand[k], 1e-10),
                "sample {sample}, d{}/dt: derived {} vs reference {}",
                state_names()[k],
                derived[k],
                by_hand[k]
            );
        }
    }
}
