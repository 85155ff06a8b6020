//! Generated code agrees with the run-time derivation of the same source: each model is
//! compiled by `model!`, and its declaration (`Model::SOURCE`) is parsed, derived at run
//! time and evaluated numerically; `rhs`, both Jacobians and the outputs agree at
//! random states and inputs, and the states and inputs are in the same order.

use vehicle::hmmwv::Hmmwv14Published;
use vehicle::nalgebra::SVector;
use vehicle::Model;
use vehicle_dynamics::derived::{close, Derived, Method};
use vehicle_dynamics::rng::Rng;

use crate::models::{HalfCar, QuarterCar, Ride7};

/// Relative tolerance of the comparison (`close` scales by `max(1, |a|, |b|)`). Not
/// bitwise: generated code computes shared factor pairs and common factors of sums once
/// (`model_dsl::factor_sharing`), so it rounds differently from the run-time graph, and
/// Jacobian entries that cancel amplify that (the HMMWV's `jacobian_x` differs by up to
/// 4.4e-11 over 200 random states at this scale; everything else stays below 4e-12).
const TOLERANCE: f64 = 1e-10;

/// The run-time derivation of a model's declaration.
fn runtime_derivation(source: &str, name: &str) -> Derived {
    let parsed = model_syntax::parse_model_text(source).unwrap_or_else(|e| panic!("{name}: {e}"));
    let derivation =
        model_dsl::derive(&parsed.model, Method::Kane).unwrap_or_else(|d| panic!("{name}: {d:?}"));
    Derived::from_derivation(derivation)
}

#[track_caller]
fn assert_all_close(what: &str, generated: &[f64], runtime: &[f64]) {
    assert_eq!(generated.len(), runtime.len(), "{what}: lengths");
    for (k, (&a, &b)) in generated.iter().zip(runtime).enumerate() {
        assert!(
            close(a, b, TOLERANCE),
            "{what}[{k}]: generated {a}, run time {b}"
        );
    }
}

/// Compares `model` with the run-time derivation of its source at `samples` random
/// states and inputs in `[-scale, scale]`.
fn assert_agrees<M, const NX: usize, const NU: usize, const NY: usize>(model: &M, scale: f64)
where
    M: Model<NX, NU, NY>,
{
    let derived = runtime_derivation(M::SOURCE, M::NAME);
    assert_eq!(derived.state_names(), M::STATE_NAMES, "{} states", M::NAME);
    assert_eq!(derived.input_names(), M::INPUT_NAMES, "{} inputs", M::NAME);
    let output_names: Vec<&str> = derived
        .system
        .outputs
        .iter()
        .map(|o| o.name.as_str())
        .collect();
    assert_eq!(output_names, M::OUTPUT_NAMES, "{} outputs", M::NAME);
    let mut rng = Rng::new(0x5eed ^ NX as u64);
    for sample in 0..20 {
        let xs = derived.random_state(&mut rng, scale);
        let us = derived.random_inputs(&mut rng, scale);
        let x = SVector::<f64, NX>::from_column_slice(&xs);
        let u = SVector::<f64, NU>::from_column_slice(&us);
        let what = |f: &str| format!("{} sample {sample} {f}", M::NAME);
        assert_all_close(
            &what("rhs"),
            model.rhs(0.0, &x, &u).as_slice(),
            &derived.rhs(&xs, &us),
        );
        assert_all_close(
            &what("outputs"),
            model.outputs(0.0, &x, &u).as_slice(),
            &derived.outputs(&xs, &us),
        );
        let jx = model.jacobian_x(0.0, &x, &u);
        for (i, row) in derived.jacobian_x(&xs, &us).iter().enumerate() {
            let generated: Vec<f64> = jx.row(i).iter().copied().collect();
            assert_all_close(&what(&format!("jacobian_x row {i}")), &generated, row);
        }
        let ju = model.jacobian_u(0.0, &x, &u);
        for (i, row) in derived.jacobian_u(&xs, &us).iter().enumerate() {
            let generated: Vec<f64> = ju.row(i).iter().copied().collect();
            assert_all_close(&what(&format!("jacobian_u row {i}")), &generated, row);
        }
    }
}

#[test]
fn quarter_car_rhs_is_the_textbook_one() {
    let model = QuarterCar::default();
    let x = SVector::<f64, 4>::new(0.01, -0.02, 0.3, -0.1);
    let u = SVector::<f64, 1>::new(0.005);
    let p = &model.params;
    let f = model.rhs(0.0, &x, &u);
    let (zs, zu, vs, vu, zr) = (x[0], x[1], x[2], x[3], u[0]);
    let expected_s = (-p.ks * (zs - zu) - p.cs * (vs - vu)) / p.ms;
    let expected_u = (p.ks * (zs - zu) + p.cs * (vs - vu) - p.kt * (zu - zr)) / p.mu;
    assert!((f[2] - expected_s).abs() < 1e-12 * expected_s.abs());
    assert!((f[3] - expected_u).abs() < 1e-12 * expected_u.abs());
    assert_eq!(QuarterCar::STATE_NAMES, ["zs", "zu", "zs_dot", "zu_dot"]);
}

#[test]
fn quarter_car_agrees_with_its_runtime_derivation() {
    assert_agrees(&QuarterCar::default(), 0.1);
}

#[test]
fn half_car_agrees_with_its_runtime_derivation() {
    assert_agrees(&HalfCar::default(), 0.1);
}

#[test]
fn ride7_agrees_with_its_runtime_derivation() {
    assert_agrees(&Ride7::default(), 0.1);
}

#[test]
fn hmmwv_published_agrees_with_its_runtime_derivation() {
    assert_agrees(&Hmmwv14Published::default(), 1.0);
}
