//! Factor sharing ([`share_products`]): the rewritten roots compute the same values up
//! to the rounding of re-associated products, their schedules evaluate bitwise like the
//! graph, the rewrite is deterministic, and the derivatives of long products cost far
//! fewer multiplications with it.

use model_dsl::factor_sharing::{share_products, share_sum_factors};
use model_dsl::{emit, to_pretty_string, ExprId, Graph, Node, Schedule, SymId, SymKind};
use proptest::prelude::*;
use quote::quote;

use crate::schedule_properties::{outputs, same_value, tree, Tree, SYMBOLS};

/// Relative difference the re-association of products may cause: a few ulp per
/// product, amplified by what the expression does with it.
const TOLERANCE: f64 = 1e-12;

/// Factors of the products of [`product_sums`]: symbols and a few functions of them.
const ATOMS: usize = 8;

/// Atom `i` at the symbols of `g` (all positive where the symbols are).
fn atom(g: &mut Graph, i: usize) -> ExprId {
    let [x, y, z, w] = SYMBOLS.map(|n| g.symbol(n, SymKind::Coord));
    match i {
        0..=3 => [x, y, z, w][i],
        4 => g.add2(x, y),
        5 => g.exp(z),
        6 => {
            let sum = g.add2(w, x);
            g.powi(sum, -1)
        }
        _ => {
            let sum = g.add2(y, z);
            g.sqrt(sum)
        }
    }
}

/// Sums of products of atoms, one sum per root: `terms[k] = (coefficient, atoms)`. The
/// products are long and overlap, as in the Jacobians of a vehicle model.
fn product_sums() -> impl Strategy<Value = Vec<Vec<(i64, Vec<usize>)>>> {
    let product = prop::collection::vec(0..ATOMS, 2..=ATOMS);
    let term = (prop_oneof![Just(1i64), Just(-1), Just(2), 1i64..5], product);
    prop::collection::vec(prop::collection::vec(term, 1..5), 1..4)
}

/// The roots of [`product_sums`] and their derivatives with respect to every symbol.
fn product_outputs(g: &mut Graph, sums: &[Vec<(i64, Vec<usize>)>]) -> Vec<ExprId> {
    let mut roots = Vec::new();
    for terms in sums {
        let terms: Vec<ExprId> = terms
            .iter()
            .map(|(c, atoms)| {
                let mut factors: Vec<ExprId> = atoms.iter().map(|&i| atom(g, i)).collect();
                factors.push(g.int(*c));
                g.mul(&factors)
            })
            .collect();
        roots.push(g.add(&terms));
    }
    for root in roots.clone() {
        for name in SYMBOLS {
            let sym = g.symbol_id(name, SymKind::Coord);
            roots.push(g.derivative(root, sym));
        }
    }
    roots
}

/// The symbol values of a test case.
fn valuation<'a>(g: &'a Graph, values: &'a [f64; 4]) -> impl Fn(SymId) -> f64 + 'a {
    |s| {
        let name = &g.symbol_info(s).name;
        values[SYMBOLS
            .iter()
            .position(|n| n == name)
            .expect("a test symbol")]
    }
}

/// `rewritten` agrees with `original` within [`TOLERANCE`] relative to the value, or
/// absolutely where the value is below one; both non-finite counts as agreement (an
/// overflow may move by re-association).
fn close(original: f64, rewritten: f64) -> bool {
    if !original.is_finite() || !rewritten.is_finite() {
        return same_value(original, rewritten)
            || original.abs() > 1e300
            || rewritten.abs() > 1e300;
    }
    (original - rewritten).abs() <= TOLERANCE * original.abs().max(1.0)
}

/// Both rewrites, products then sums as code generation applies them, on `roots` at
/// `values`: each evaluates like the originals within [`TOLERANCE`], and the schedule
/// of each like the graph to rounding.
fn check_rewrites(g: &mut Graph, roots: &[ExprId], values: &[f64; 4]) -> Result<(), TestCaseError> {
    let products = share_products(g, roots);
    let sums = share_sum_factors(g, &products);
    let value_of = valuation(g, values);
    let original = g.eval_many(roots, &value_of);
    for (what, shared) in [("products", &products), ("sums", &sums)] {
        let rewritten = g.eval_many(shared, &value_of);
        for (i, (o, r)) in original.iter().zip(&rewritten).enumerate() {
            prop_assert!(close(*o, *r), "{what}: root {i}: {o:?} rewritten to {r:?}");
        }
        let scheduled = Schedule::from_roots(g, shared).eval(&value_of);
        if let Some(wrong) = g.disagreement(shared, &value_of, &scheduled) {
            prop_assert!(false, "{what}: {wrong}");
        }
    }
    Ok(())
}

/// Operation counts of `roots` scheduled as they are and after [`share_products`].
fn muls_before_and_after(g: &mut Graph, roots: &[ExprId]) -> (u64, u64) {
    let before = Schedule::from_roots(g, roots).op_count().muls;
    let shared = share_products(g, roots);
    let after = Schedule::from_roots(g, &shared).op_count().muls;
    (before, after)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn rewritten_products_evaluate_like_the_originals(
        sums in product_sums(),
        values in prop::array::uniform4(0.25f64..2.5),
    ) {
        let mut g = Graph::new();
        let roots = product_outputs(&mut g, &sums);
        check_rewrites(&mut g, &roots, &values)?;
    }

    #[test]
    fn rewritten_trees_evaluate_like_the_originals(
        trees in prop::collection::vec(tree(), 1..4),
        values in prop::array::uniform4(-2.5f64..2.5),
    ) {
        let mut g = Graph::new();
        let roots = outputs(&mut g, &trees);
        check_rewrites(&mut g, &roots, &values)?;
    }

    #[test]
    fn the_rewrite_is_deterministic_and_never_costs_more(sums in product_sums()) {
        let run = || {
            let mut g = Graph::new();
            let roots = product_outputs(&mut g, &sums);
            let before = Schedule::from_roots(&g, &roots).op_count();
            let shared = share_products(&mut g, &roots);
            let products = Schedule::from_roots(&g, &shared);
            let summed = share_sum_factors(&mut g, &shared);
            let sums = Schedule::from_roots(&g, &summed);
            (before, (shared, products), (summed, sums))
        };
        let (before, products, sums) = run();
        let (_, products_again, sums_again) = run();
        prop_assert_eq!(&products, &products_again);
        prop_assert_eq!(&sums, &sums_again);
        let after = products.1.op_count();
        prop_assert!(after.muls <= before.muls, "{after} after, {before} before");
        // negations may move (`-(x z)` shared as a temporary becomes `-t` where used,
        // `t = x z` shared with other products); everything else stays
        let others = |c: &model_dsl::OpCount| c.total() - c.muls - c.negs;
        prop_assert_eq!(others(&after), others(&before));
        let summed = sums.1.op_count();
        prop_assert!(summed.total() <= after.total(), "{summed} after sums, {after} before");
        prop_assert!(summed.muls <= after.muls, "{summed} after sums, {after} before");
    }
}

#[test]
fn roots_without_shared_pairs_keep_their_ids() {
    let mut g = Graph::new();
    let x = Tree::Sym(0).build(&mut g);
    let [y, z] = ["y", "z"].map(|n| g.symbol(n, SymKind::Coord));
    let xyz = g.mul(&[x, y, z]);
    let sin = g.sin(xyz);
    let len = g.len();
    assert_eq!(share_products(&mut g, &[sin, x]), [sin, x]);
    assert_eq!(g.len(), len, "nothing added");
    assert_eq!(share_products(&mut g, &[]), []);
}

/// `Π x_i` over eight symbols and its gradient: the derivative of an `n`-factor
/// product is `n` products of `n - 1` factors, `n (n - 2)` multiplications as flat
/// products; with shared pairs the cofactors are built from common sub-products.
#[test]
fn the_gradient_of_a_long_product_needs_far_fewer_multiplications() {
    let mut g = Graph::new();
    let names = ["a", "b", "c", "d", "e", "f", "h", "k"];
    let symbols: Vec<ExprId> = names.map(|n| g.symbol(n, SymKind::Coord)).into();
    let sines: Vec<ExprId> = symbols.iter().map(|&s| g.sin(s)).collect();
    let product = g.mul(&sines);
    let mut roots = vec![product];
    for name in names {
        let sym = g.symbol_id(name, SymKind::Coord);
        roots.push(g.derivative(product, sym));
    }
    let (before, after) = muls_before_and_after(&mut g, &roots);
    // 7 for the product, 8 derivatives of 7 each; measured after
    assert_eq!(before, 7 + 8 * 7);
    assert_eq!(after, 27);
    assert!(2 * after < before);
}

/// The Jacobian of products of a shared prefix with one of several tails, by several
/// symbols, as in a tire force differentiated by each state: the cofactors are shared
/// across the differentiation variables.
#[test]
fn cofactors_are_shared_across_differentiation_variables() {
    let mut g = Graph::new();
    let [u, v, w] = ["u", "v", "w"].map(|n| g.symbol(n, SymKind::Coord));
    let [p, q, r, s] = ["p", "q", "r", "s"].map(|n| g.symbol(n, SymKind::Param));
    // each factor depends on all of u, v, w
    let uv = g.add2(u, v);
    let uw = g.mul2(u, w);
    let vw = g.sub(v, w);
    let factors = [g.sin(uv), g.cos(uw), g.exp(vw), g.tanh(uv)];
    let mut prefix = vec![p, q];
    prefix.extend(factors);
    let tails = [r, s];
    let mut roots = Vec::new();
    for tail in tails {
        let mut all = prefix.clone();
        all.push(tail);
        let force = g.mul(&all);
        for sym in [u, v, w] {
            let sym = g.as_symbol(sym).expect("a symbol");
            roots.push(g.derivative(force, sym));
        }
    }
    let (before, after) = muls_before_and_after(&mut g, &roots);
    // measured; flat, every term of the six derivatives multiplies its six cofactors
    assert_eq!((before, after), (78, 24));
}

/// Coefficients stay out of the pairs: `-(a b c)` and `0.5 a b d` keep their
/// subtraction and their leading constant, around the shared `a b`.
#[test]
fn coefficients_keep_their_lowering() {
    let mut g = Graph::new();
    let [a, b, c, d, e] = ["a", "b", "c", "d", "e"].map(|n| g.symbol(n, SymKind::Coord));
    let abc = g.mul(&[a, b, c]);
    let minus_abc = g.neg(abc);
    let half = g.constant(0.5);
    let half_abd = g.mul(&[half, a, b, d]);
    let sum = g.add(&[e, minus_abc, half_abd]);
    let shared = share_products(&mut g, &[sum]);
    let Node::Add(terms) = g.node(shared[0]) else {
        panic!("still a sum");
    };
    assert_eq!(terms.len(), 3);
    let schedule = Schedule::from_roots(&g, &shared);
    assert_eq!(
        code(&g, &schedule),
        "let t0: f64 = a * b; out = e - (c * t0) + (0.5 * d * t0);"
    );
    assert_eq!(schedule.op_count().muls, 4);
}

/// The code of `roots` after both rewrites, without the wrapper.
fn shared_code(g: &mut Graph, roots: &[ExprId]) -> String {
    let products = share_products(g, roots);
    let sums = share_sum_factors(g, &products);
    code(g, &Schedule::from_roots(g, &sums))
}

/// The emitted statements of `schedule` on one line, without the wrapper.
fn code(g: &Graph, schedule: &Schedule) -> String {
    let symbol = |s| {
        let name = proc_macro2::Ident::new(&g.symbol_info(s).name, proc_macro2::Span::call_site());
        quote!(#name)
    };
    let code = emit(schedule, &quote!(m), symbol, |_, _, v| quote!(out = #v;));
    let pretty = to_pretty_string(&code).expect("valid Rust");
    let body: Vec<&str> = pretty.lines().map(str::trim).collect();
    body[1..body.len() - 1].join(" ")
}

/// `f x + f y + z` sums before it multiplies; so does `-(f x) - (f y)`, negated as a
/// whole; a product the code needs elsewhere is not taken apart.
#[test]
fn sums_multiply_their_common_factor_once() {
    let mut g = Graph::new();
    let [f, x, y, z] = ["f", "x", "y", "z"].map(|n| g.symbol(n, SymKind::Coord));
    let fx = g.mul2(f, x);
    let fy = g.mul2(f, y);
    let sum = g.add(&[fx, fy, z]);
    assert_eq!(shared_code(&mut g, &[sum]), "out = z + (f * (x + y));");
    let minus_fx = g.neg(fx);
    let minus_fy = g.neg(fy);
    let negative = g.add(&[minus_fx, minus_fy]);
    assert_eq!(shared_code(&mut g, &[negative]), "out = -(f * (x + y));");
    let two = g.int(2);
    let twice_fy = g.mul(&[two, f, y]);
    let mixed = g.add(&[minus_fx, twice_fy, z]);
    assert_eq!(
        shared_code(&mut g, &[mixed]),
        "out = z + (f * ((2.0 * y) - x));"
    );
    let sin = g.sin(fx);
    assert_eq!(
        shared_code(&mut g, &[sum, sin]),
        "let t0: f64 = f * x; out = z + t0 + (f * y); out = m::sin(t0);"
    );
}
