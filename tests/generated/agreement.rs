//! Generated code agrees with the run-time derivation of the same source: each model is
//! compiled by `model!`, and its declaration (`Model::SOURCE`) is parsed and derived at
//! run time. The expressions the generated code evaluates (`generate::emitted`: the
//! derivation's, with parameter invariants hoisted) are the derivation's once the
//! invariants are put back, node for node; and `rhs`, both Jacobians and the outputs
//! of the compiled code equal those expressions evaluated at random states and inputs.
//! States and inputs are in the same order.

use std::collections::HashMap;
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::nalgebra::SVector;
use vehicle::Model;

use model_dsl::generate::Emitted;
use model_dsl::{Derivation, ExprId, SymId};
use vehicle_dynamics::derived::{close, Derived, Method};
use vehicle_dynamics::rng::Rng;

use crate::models::{HalfCar, QuarterCar, Ride7};

/// Relative tolerance of the comparison (`close` scales by `max(1, |a|, |b|)`). Not
/// bitwise: generated code computes shared factor pairs and common factors of sums once
/// (`model_dsl::factor_sharing`), so it rounds differently from the run-time graph, and
/// Jacobian entries that cancel amplify that (the HMMWV's `jacobian_x` differs by up to
/// 2.9e-11 over 200 random states at this scale; everything else stays below 4e-13).
const TOLERANCE: f64 = 1e-10;

/// The run-time derivation of a model's declaration.
fn runtime_derivation(source: &str, name: &str) -> Derivation {
    let parsed = model_syntax::parse_model_text(source).unwrap_or_else(|e| panic!("{name}: {e}"));
    model_dsl::derive(&parsed.model, Method::Kane).unwrap_or_else(|d| panic!("{name}: {d:?}"))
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

/// The emitted expressions with the invariants' definitions put back are the
/// derivation's own, node for node (hoisting only names subexpressions).
fn assert_emitted_is_the_derivation(name: &str, derivation: &Derivation, emitted: &Emitted) {
    let mut graph = emitted.graph.clone();
    let definitions: HashMap<SymId, ExprId> = emitted.invariants.iter().copied().collect();
    let mut put_back = |roots: &[ExprId]| graph.substitute(roots, &definitions);
    let ss = &derivation.state_space;
    assert_eq!(put_back(&emitted.rhs), ss.rhs, "{name} rhs");
    assert_eq!(put_back(&emitted.outputs), ss.outputs, "{name} outputs");
    for (matrix, entries, what) in [
        (&ss.jacobian_x, &emitted.jacobian_x, "jacobian_x"),
        (&ss.jacobian_u, &emitted.jacobian_u, "jacobian_u"),
    ] {
        let roots: Vec<ExprId> = entries.iter().map(|&(_, e)| e).collect();
        for (&((i, j), _), back) in entries.iter().zip(put_back(&roots)) {
            assert_eq!(back, matrix[i][j], "{name} {what} ({i}, {j})");
        }
        let non_zero = matrix
            .iter()
            .flatten()
            .filter(|&&e| !emitted.graph.is_zero(e))
            .count();
        assert_eq!(
            entries.len(),
            non_zero,
            "{name} {what}: every non-zero entry emitted"
        );
    }
}

/// Evaluates the emitted expressions: the invariants from the declared parameter
/// values, then the roots.
struct EmittedValues<'a> {
    emitted: &'a Emitted,
    derived: &'a Derived,
}

impl EmittedValues<'_> {
    fn eval(&self, roots: &[ExprId], x: &[f64], inputs: &[f64]) -> Vec<f64> {
        let graph = &self.emitted.graph;
        let mut values = self.derived.assignment(x, inputs);
        let definitions: Vec<ExprId> = self.emitted.invariants.iter().map(|&(_, d)| d).collect();
        let cached = graph.eval_many(&definitions, |s| values[&s]);
        values.extend(self.emitted.invariants.iter().map(|&(s, _)| s).zip(cached));
        graph.eval_many(roots, |s| values[&s])
    }

    /// A dense matrix from the emitted non-zero entries.
    fn matrix(
        &self,
        entries: &[((usize, usize), ExprId)],
        shape: (usize, usize),
        x: &[f64],
        inputs: &[f64],
    ) -> Vec<Vec<f64>> {
        let roots: Vec<ExprId> = entries.iter().map(|&(_, e)| e).collect();
        let mut res = vec![vec![0.0; shape.1]; shape.0];
        for (&((i, j), _), v) in entries.iter().zip(self.eval(&roots, x, inputs)) {
            res[i][j] = v;
        }
        res
    }
}

/// Compares `model` with the run-time derivation of its source: the expressions its
/// code evaluates are the derivation's (symbolically), and the code computes them, at
/// 20 random states and inputs in `[-scale, scale]`.
fn assert_agrees<M, const NX: usize, const NU: usize, const NY: usize>(model: &M, scale: f64)
where
    M: Model<NX, NU, NY>,
{
    let derivation = runtime_derivation(M::SOURCE, M::NAME);
    let emitted = model_dsl::generate::emitted(&derivation);
    assert_emitted_is_the_derivation(M::NAME, &derivation, &emitted);
    let derived = Derived::from_derivation(derivation);
    let values = EmittedValues {
        emitted: &emitted,
        derived: &derived,
    };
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
            &values.eval(&emitted.rhs, &xs, &us),
        );
        assert_all_close(
            &what("outputs"),
            model.outputs(0.0, &x, &u).as_slice(),
            &values.eval(&emitted.outputs, &xs, &us),
        );
        let jx = model.jacobian_x(0.0, &x, &u);
        for (i, row) in values
            .matrix(&emitted.jacobian_x, (NX, NX), &xs, &us)
            .iter()
            .enumerate()
        {
            let generated: Vec<f64> = jx.row(i).iter().copied().collect();
            assert_all_close(&what(&format!("jacobian_x row {i}")), &generated, row);
        }
        let ju = model.jacobian_u(0.0, &x, &u);
        for (i, row) in values
            .matrix(&emitted.jacobian_u, (NX, NU), &xs, &us)
            .iter()
            .enumerate()
        {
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
    let p = model.params();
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
