//! Generated code agrees with the run-time derivation of the same source: each model is
//! compiled by `model!`, and its declaration (`Model::SOURCE`) is parsed and derived at
//! run time. Four steps are checked:
//! - the derivation's expressions with the parameter invariants hoisted
//!   (`generate::emitted`'s `hoisted`) are the derivation's once the invariants are put
//!   back, node for node;
//! - sharing factors (`shared`, what the code evaluates) changes their values by
//!   rounding only, at random states and inputs;
//! - the schedules of the shared expressions (`emitted::Schedules`, evaluated as the
//!   generated code computes them) agree with plain evaluation of their roots to
//!   rounding (`Graph::disagreement`: within 1e-12 of each root's rounding scale);
//! - the compiled `rhs`, Jacobians, outputs, output Jacobians and parameter sensitivities
//!   equal the schedules' values bit for bit.
//!
//! States and inputs are in the same order.

use std::collections::HashMap;
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::nalgebra::SVector;
use vehicle::Model;

use model_dsl::emitted::Schedules;
use model_dsl::generate::{Emitted, FunctionRoots};
use model_dsl::{Derivation, ExprId, Schedule, SymId};
use vehicle_dynamics::derived::{close, Derived, Method};
use vehicle_dynamics::rng::Rng;

use crate::models::{HalfCar, QuarterCar, Ride7};

/// Relative tolerance between the expressions with shared factors and without. Not
/// bitwise: computing a shared factor pair or a common factor of a sum once regroups
/// products and sums (`model_dsl::factor_sharing`), which rounds differently, and
/// Jacobian entries that cancel amplify that (the HMMWV's `jacobian_x` differs by up to
/// 2.9e-11 over 200 random states at this scale; everything else stays below 4e-13).
const REGROUPING_TOLERANCE: f64 = 1e-10;

/// The run-time derivation of a model's declaration.
fn runtime_derivation(source: &str, name: &str) -> Derivation {
    let parsed = model_syntax::parse_model_text(source).unwrap_or_else(|e| panic!("{name}: {e}"));
    model_dsl::derive(&parsed.model, Method::Kane).unwrap_or_else(|d| panic!("{name}: {d:?}"))
}

/// The hoisted expressions with the invariants' definitions put back are the
/// derivation's own, node for node (hoisting only names subexpressions).
fn assert_hoisted_is_the_derivation(name: &str, derivation: &Derivation, emitted: &Emitted) {
    let mut graph = emitted.graph.clone();
    let definitions: HashMap<SymId, ExprId> = emitted.invariants.iter().copied().collect();
    let mut put_back = |roots: &[ExprId]| graph.substitute(roots, &definitions);
    let ss = &derivation.state_space;
    let hoisted = &emitted.hoisted;
    assert_eq!(put_back(&hoisted.rhs), ss.rhs, "{name} rhs");
    assert_eq!(put_back(&hoisted.outputs), ss.outputs, "{name} outputs");
    for (matrix, entries, what) in [
        (&ss.jacobian_x, &hoisted.jacobian_x, "jacobian_x"),
        (&ss.jacobian_u, &hoisted.jacobian_u, "jacobian_u"),
        (
            &ss.output_jacobian_x,
            &hoisted.output_jacobian_x,
            "output_jacobian_x",
        ),
        (
            &ss.output_jacobian_u,
            &hoisted.output_jacobian_u,
            "output_jacobian_u",
        ),
        (&ss.jacobian_p, &hoisted.jacobian_p, "jacobian_p"),
        (
            &ss.output_jacobian_p,
            &hoisted.output_jacobian_p,
            "output_jacobian_p",
        ),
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

/// The eight functions' values at one state, Jacobians dense and row-major.
struct Values {
    rhs: Vec<f64>,
    outputs: Vec<f64>,
    jacobian_x: Vec<Vec<f64>>,
    jacobian_u: Vec<Vec<f64>>,
    output_jacobian_x: Vec<Vec<f64>>,
    output_jacobian_u: Vec<Vec<f64>>,
    jacobian_p: Vec<Vec<f64>>,
    output_jacobian_p: Vec<Vec<f64>>,
}

impl Values {
    /// What the compiled `model` computes.
    fn compiled<M, const NX: usize, const NU: usize, const NY: usize>(
        model: &M,
        xs: &[f64],
        us: &[f64],
    ) -> Values
    where
        M: Model<NX, NU, NY>,
    {
        let x = SVector::<f64, NX>::from_column_slice(xs);
        let u = SVector::<f64, NU>::from_column_slice(us);
        let rows = |m: &dyn Fn(usize) -> Vec<f64>, n: usize| (0..n).map(m).collect();
        let jx = model.jacobian_x(0.0, &x, &u);
        let ju = model.jacobian_u(0.0, &x, &u);
        let yx = model.output_jacobian_x(0.0, &x, &u);
        let yu = model.output_jacobian_u(0.0, &x, &u);
        let np = M::PARAMS.len();
        let mut jp = vec![0.0; NX * np];
        model
            .jacobian_p(0.0, &x, &u, &mut jp)
            .expect("NX × NP values");
        let mut yp = vec![0.0; NY * np];
        model
            .output_jacobian_p(0.0, &x, &u, &mut yp)
            .expect("NY × NP values");
        let slice_rows = |m: &[f64]| m.chunks(np.max(1)).map(<[f64]>::to_vec).collect();
        Values {
            rhs: model.rhs(0.0, &x, &u).as_slice().to_vec(),
            outputs: model.outputs(0.0, &x, &u).as_slice().to_vec(),
            jacobian_x: rows(&|i| jx.row(i).iter().copied().collect(), NX),
            jacobian_u: rows(&|i| ju.row(i).iter().copied().collect(), NX),
            output_jacobian_x: rows(&|i| yx.row(i).iter().copied().collect(), NY),
            output_jacobian_u: rows(&|i| yu.row(i).iter().copied().collect(), NY),
            jacobian_p: if np == 0 {
                vec![vec![]; NX]
            } else {
                slice_rows(&jp)
            },
            output_jacobian_p: if np == 0 {
                vec![vec![]; NY]
            } else {
                slice_rows(&yp)
            },
        }
    }

    /// `functions` of `emitted` evaluated with the declared parameter values: the
    /// invariants first, then the roots.
    fn evaluated(
        emitted: &Emitted,
        functions: &FunctionRoots,
        derived: &Derived,
        xs: &[f64],
        us: &[f64],
    ) -> Values {
        let graph = &emitted.graph;
        let mut values = derived.assignment(xs, us);
        let definitions: Vec<ExprId> = emitted.invariants.iter().map(|&(_, d)| d).collect();
        let cached = graph.eval_many(&definitions, |s| values[&s]);
        values.extend(emitted.invariants.iter().map(|&(s, _)| s).zip(cached));
        let eval = |roots: &[ExprId]| graph.eval_many(roots, |s| values[&s]);
        let dense = |entries: &[((usize, usize), ExprId)], rows: usize, columns: usize| {
            let roots: Vec<ExprId> = entries.iter().map(|&(_, e)| e).collect();
            let mut res = vec![vec![0.0; columns]; rows];
            for (&((i, j), _), v) in entries.iter().zip(eval(&roots)) {
                res[i][j] = v;
            }
            res
        };
        let (nx, nu, ny) = (xs.len(), us.len(), functions.outputs.len());
        let np = derived.system.params.len();
        Values {
            rhs: eval(&functions.rhs),
            outputs: eval(&functions.outputs),
            jacobian_x: dense(&functions.jacobian_x, nx, nx),
            jacobian_u: dense(&functions.jacobian_u, nx, nu),
            output_jacobian_x: dense(&functions.output_jacobian_x, ny, nx),
            output_jacobian_u: dense(&functions.output_jacobian_u, ny, nu),
            jacobian_p: dense(&functions.jacobian_p, nx, np),
            output_jacobian_p: dense(&functions.output_jacobian_p, ny, np),
        }
    }

    /// What the `schedules` compute: the invariants' schedule first, then the functions'
    /// (each checked against plain evaluation of its roots, to rounding).
    fn scheduled(schedules: &Schedules, derived: &Derived, xs: &[f64], us: &[f64]) -> Values {
        let graph = &schedules.graph;
        let mut values = derived.assignment(xs, us);
        let cache = run(graph, &schedules.invariants, &values, "invariants");
        for (output, value) in schedules.invariants.outputs().iter().zip(cache) {
            let sym = graph
                .find_symbol(&output.name)
                .expect("named as its symbol");
            values.insert(sym, value);
        }
        let dense =
            |schedule: &Schedule, entries: &[(usize, usize)], size: (usize, usize), what| {
                let mut res = vec![vec![0.0; size.1]; size.0];
                for (&(i, j), v) in entries.iter().zip(run(graph, schedule, &values, what)) {
                    res[i][j] = v;
                }
                res
            };
        let (nx, nu, ny) = (xs.len(), us.len(), schedules.outputs.outputs().len());
        let np = derived.system.params.len();
        Values {
            rhs: run(graph, &schedules.rhs, &values, "rhs"),
            outputs: run(graph, &schedules.outputs, &values, "outputs"),
            jacobian_x: dense(
                &schedules.jacobian_x,
                &schedules.jacobian_x_entries,
                (nx, nx),
                "jacobian_x",
            ),
            jacobian_u: dense(
                &schedules.jacobian_u,
                &schedules.jacobian_u_entries,
                (nx, nu),
                "jacobian_u",
            ),
            output_jacobian_x: dense(
                &schedules.output_jacobian_x,
                &schedules.output_jacobian_x_entries,
                (ny, nx),
                "output_jacobian_x",
            ),
            output_jacobian_u: dense(
                &schedules.output_jacobian_u,
                &schedules.output_jacobian_u_entries,
                (ny, nu),
                "output_jacobian_u",
            ),
            jacobian_p: dense(
                &schedules.jacobian_p,
                &schedules.jacobian_p_entries,
                (nx, np),
                "jacobian_p",
            ),
            output_jacobian_p: dense(
                &schedules.output_jacobian_p,
                &schedules.output_jacobian_p_entries,
                (ny, np),
                "output_jacobian_p",
            ),
        }
    }

    /// Every value of `self` is bitwise `other`'s (or both NaN).
    #[track_caller]
    fn assert_bitwise(&self, other: &Values, what: &str) {
        for (function, a, b) in self.pairs(other) {
            for (k, (&a, &b)) in a.iter().zip(b).enumerate() {
                let same = a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
                assert!(same, "{what} {function}[{k}]: {a:?} vs {b:?}");
            }
        }
    }

    /// The rows of both, function by function, checked for equal lengths.
    fn pairs<'a>(&'a self, other: &'a Values) -> Vec<(&'static str, &'a [f64], &'a [f64])> {
        let matrices = [
            ("jacobian_x", &self.jacobian_x, &other.jacobian_x),
            ("jacobian_u", &self.jacobian_u, &other.jacobian_u),
            (
                "output_jacobian_x",
                &self.output_jacobian_x,
                &other.output_jacobian_x,
            ),
            (
                "output_jacobian_u",
                &self.output_jacobian_u,
                &other.output_jacobian_u,
            ),
            ("jacobian_p", &self.jacobian_p, &other.jacobian_p),
            (
                "output_jacobian_p",
                &self.output_jacobian_p,
                &other.output_jacobian_p,
            ),
        ];
        let pairs: Vec<(&str, &[f64], &[f64])> = [
            ("rhs", &self.rhs[..], &other.rhs[..]),
            ("outputs", &self.outputs[..], &other.outputs[..]),
        ]
        .into_iter()
        .chain(matrices.into_iter().flat_map(|(what, a, b)| {
            assert_eq!(a.len(), b.len(), "{what}: rows");
            a.iter().zip(b).map(move |(a, b)| (what, &a[..], &b[..]))
        }))
        .collect();
        for (function, a, b) in &pairs {
            assert_eq!(a.len(), b.len(), "{function}: lengths");
        }
        pairs
    }

    /// Every value of `self` is within `tolerance` of `other`'s.
    #[track_caller]
    fn assert_close_to(&self, other: &Values, tolerance: f64, what: &str) {
        for (function, a, b) in self.pairs(other) {
            for (k, (&a, &b)) in a.iter().zip(b).enumerate() {
                assert!(close(a, b, tolerance), "{what} {function}[{k}]: {a} vs {b}");
            }
        }
    }
}

/// `schedule` evaluated at `values`, after checking that plain evaluation of its roots
/// agrees to rounding.
#[track_caller]
fn run(
    graph: &model_dsl::Graph,
    schedule: &Schedule,
    values: &HashMap<SymId, f64>,
    what: &str,
) -> Vec<f64> {
    let value_of = |s: SymId| values[&s];
    let scheduled = schedule.eval(value_of);
    let roots: Vec<ExprId> = schedule.outputs().iter().map(|o| o.root).collect();
    if let Some(wrong) = graph.disagreement(&roots, value_of, &scheduled) {
        panic!("{what}: schedule vs graph: {wrong}");
    }
    scheduled
}

/// Compares `model` with the run-time derivation of its source (the three steps of
/// the module documentation), at 20 random states and inputs in `[-scale, scale]`.
fn assert_agrees<M, const NX: usize, const NU: usize, const NY: usize>(model: &M, scale: f64)
where
    M: Model<NX, NU, NY>,
{
    let derivation = runtime_derivation(M::SOURCE, M::NAME);
    let emitted = model_dsl::generate::emitted(&derivation);
    assert_hoisted_is_the_derivation(M::NAME, &derivation, &emitted);
    let schedules = Schedules::new(&derivation);
    let derived = Derived::from_derivation(derivation);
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
        let what = format!("{} sample {sample}", M::NAME);
        let shared = Values::evaluated(&emitted, &emitted.shared, &derived, &xs, &us);
        let hoisted = Values::evaluated(&emitted, &emitted.hoisted, &derived, &xs, &us);
        shared.assert_close_to(
            &hoisted,
            REGROUPING_TOLERANCE,
            &format!("{what} shared vs hoisted"),
        );
        let scheduled = Values::scheduled(&schedules, &derived, &xs, &us);
        Values::compiled(model, &xs, &us)
            .assert_bitwise(&scheduled, &format!("{what} compiled vs scheduled"));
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
