//! Canonical construction: equal expressions get equal ids.

use model_dsl::{Graph, SymKind};

#[test]
fn commutative_and_collected_forms_share_one_id() {
    let mut g = Graph::new();
    let x = g.symbol("x", SymKind::Coord);
    let y = g.symbol("y", SymKind::Coord);
    assert_eq!(g.add2(x, y), g.add2(y, x));
    assert_eq!(g.mul2(x, x), g.powi(x, 2));
    let two = g.int(2);
    assert_eq!(g.mul2(two, x), g.add2(x, x));
    let s = g.sin(x);
    let c = g.cos(x);
    let s2 = g.powi(s, 2);
    let c2 = g.powi(c, 2);
    let ys2 = g.mul2(y, s2);
    let yc2 = g.mul2(y, c2);
    assert_eq!(g.add2(ys2, yc2), y);
    let diff = g.sub(x, x);
    assert!(g.is_zero(diff));
    let half = g.constant(0.5);
    let hx = g.mul2(half, x);
    assert_eq!(g.add2(hx, hx), x);
}

#[test]
fn derivative_of_product_and_chain() {
    let mut g = Graph::new();
    let x = g.symbol("x", SymKind::Coord);
    let xs = g.find_symbol("x").unwrap();
    let s = g.sin(x);
    let f = g.mul2(x, s);
    let df = g.derivative(f, xs);
    let c = g.cos(x);
    let xc = g.mul2(x, c);
    assert_eq!(df, g.add2(s, xc));
}

#[test]
fn expanded_powers_keep_every_factor() {
    // sqrt(k m)^2 k = k^2 m: the collected sqrt(k m)^2 expands into k m, whose k must
    // still meet the other k (it used to be dropped as a duplicate operand).
    let mut g = Graph::new();
    let k = g.symbol("k", SymKind::Param);
    let m = g.symbol("m", SymKind::Param);
    let km = g.mul2(k, m);
    let root = g.sqrt(km);
    let product = g.mul(&[root, root, k]);
    let k2 = g.powi(k, 2);
    assert_eq!(product, g.mul2(k2, m));
    // ((m^2)^(1/2) m)^2 = m^4: both factors collect to m^2.
    let m2 = g.powi(m, 2);
    let abs_m = g.sqrt(m2);
    let a = g.mul2(abs_m, m);
    let m4 = g.powi(m, 4);
    assert_eq!(g.mul2(a, a), m4);
    assert_eq!(g.powi(a, 2), m4);
}

#[test]
fn overflowing_constant_powers_fold_like_products() {
    // 4^-27 = 2^-54 is exact; its square overflows i64 and becomes a double both ways.
    let mut g = Graph::new();
    let four = g.int(4);
    let tiny = g.powi(four, -27);
    assert!(g.as_const(tiny).is_some_and(|c| c.is_exact()));
    let squared = g.powi(tiny, 2);
    assert_eq!(
        g.as_const(squared).map(|c| c.to_f64()),
        Some(2f64.powi(-108))
    );
    assert_eq!(g.mul2(tiny, tiny), squared);
    // Division by an exact zero is not folded to infinity.
    let zero = g.int(0);
    let inverse = g.powi(zero, -1);
    assert!(g.as_const(inverse).is_none());
}

#[test]
fn folded_float_powers_round_like_evaluation() {
    // Folding c^2 for an inexact c must give c*c, as `powi` in evaluation does.
    let mut g = Graph::new();
    let value = 0.5f64.powf(1.5f64.tanh()).tanh();
    let c = g.constant(value);
    assert_eq!(g.mul2(c, c), g.powi(c, 2));
    let root = g.sqrt(c);
    assert_eq!(g.as_const(root).map(|r| r.to_f64()), Some(value.sqrt()));
}

#[test]
fn a_product_whose_collected_power_is_zero_is_zero() {
    // (0^(-1/2))^(-1/2) stays a power, but its square collects to 0^(1/2) = 0.
    let mut g = Graph::new();
    let x = g.symbol("x", SymKind::Coord);
    let zero = g.int(0);
    let minus_half = g.constant(-0.5);
    let inner = g.pow(zero, minus_half);
    let outer = g.pow(inner, minus_half);
    let a = g.mul2(outer, x);
    let square = g.mul2(a, a);
    assert!(g.is_zero(square));
}

#[test]
fn sums_of_nan_constants_commute() {
    // ln(-1) and |ln(-1)| are NaNs of opposite sign; a sum keeps one operand's NaN.
    let mut g = Graph::new();
    let minus_one = g.int(-1);
    let a = g.ln(minus_one);
    let b = g.abs(a);
    assert_eq!(g.add2(a, b), g.add2(b, a));
}
