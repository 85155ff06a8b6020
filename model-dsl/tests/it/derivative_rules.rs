//! One test per derivative rule: the symbolic result is compared by id with the expected
//! canonical expression (ids are structural equality), or numerically where the rule's
//! point is a value (the one-sided derivatives of non-smooth functions).

use model_dsl::{Cmp, ExprId, Graph, Num, SymId, SymKind};

/// A graph with the coordinates `x` and `y`.
struct Fixture {
    g: Graph,
    x: ExprId,
    y: ExprId,
    xs: SymId,
    ys: SymId,
}

fn fixture() -> Fixture {
    let mut g = Graph::new();
    let x = g.symbol("x", SymKind::Coord);
    let y = g.symbol("y", SymKind::Coord);
    let xs = g.find_symbol("x").unwrap();
    let ys = g.find_symbol("y").unwrap();
    Fixture { g, x, y, xs, ys }
}

impl Fixture {
    /// Value of `e` at `x`, `y`.
    fn at(&self, e: ExprId, x: f64, y: f64) -> f64 {
        self.g.eval(e, |s| if s == self.xs { x } else { y })
    }
}

#[test]
fn constants_and_symbols() {
    let mut f = fixture();
    let c = f.g.constant(2.5);
    let d = f.g.derivative(c, f.xs);
    assert!(f.g.is_zero(d));
    let d = f.g.derivative(f.x, f.xs);
    assert!(f.g.is_one(d));
    let d = f.g.derivative(f.y, f.xs);
    assert!(f.g.is_zero(d));
}

#[test]
fn sum_rule() {
    let mut f = fixture();
    let y2 = f.g.powi(f.y, 2);
    let three = f.g.int(3);
    let sum = f.g.add(&[f.x, y2, three]);
    let d = f.g.derivative(sum, f.xs);
    assert!(f.g.is_one(d));
    let two = f.g.int(2);
    let expected = f.g.mul2(two, f.y);
    assert_eq!(f.g.derivative(sum, f.ys), expected);
}

#[test]
fn product_rule() {
    let mut f = fixture();
    let s = f.g.sin(f.x);
    let product = f.g.mul(&[f.x, f.y, s]);
    let ys = f.g.mul2(f.y, s);
    let c = f.g.cos(f.x);
    let xyc = f.g.mul(&[f.x, f.y, c]);
    let expected = f.g.add2(ys, xyc);
    assert_eq!(f.g.derivative(product, f.xs), expected);
}

#[test]
fn power_rule_with_constant_exponents() {
    let mut f = fixture();
    let cube = f.g.powi(f.x, 3);
    let three = f.g.int(3);
    let x2 = f.g.powi(f.x, 2);
    let expected = f.g.mul2(three, x2);
    assert_eq!(f.g.derivative(cube, f.xs), expected);

    let inverse = f.g.powi(f.x, -1);
    let x_2 = f.g.powi(f.x, -2);
    let expected = f.g.neg(x_2);
    assert_eq!(f.g.derivative(inverse, f.xs), expected);

    let two_thirds = f.g.num(Num::rational(2, 3));
    let power = f.g.pow(f.x, two_thirds);
    let minus_third = f.g.num(Num::rational(-1, 3));
    let x_third = f.g.pow(f.x, minus_third);
    let expected = f.g.mul2(two_thirds, x_third);
    assert_eq!(f.g.derivative(power, f.xs), expected);
}

#[test]
fn power_rule_with_a_symbolic_exponent() {
    let mut f = fixture();
    let power = f.g.pow(f.x, f.y);
    // d/dx x^y = y x^(y-1)
    let minus_one = f.g.int(-1);
    let y_minus_one = f.g.add2(f.y, minus_one);
    let lowered = f.g.pow(f.x, y_minus_one);
    let expected = f.g.mul2(f.y, lowered);
    assert_eq!(f.g.derivative(power, f.xs), expected);
    // d/dy x^y = x^y ln|x| (see the next test for why |x|)
    let abs_x = f.g.abs(f.x);
    let ln_x = f.g.ln(abs_x);
    let expected = f.g.mul2(power, ln_x);
    assert_eq!(f.g.derivative(power, f.ys), expected);
    // d/dx x^x = x^x (ln|x| + 1)
    let self_power = f.g.pow(f.x, f.x);
    let one = f.g.int(1);
    let bracket = f.g.add2(ln_x, one);
    let expected = f.g.mul2(self_power, bracket);
    assert_eq!(f.g.derivative(self_power, f.xs), expected);
}

#[test]
fn power_rule_with_a_piecewise_constant_exponent_on_a_negative_base() {
    // f = x^select(x > 0, x, 2) is x² for x < 0, so f' = 2x there, not NaN from ln x.
    let mut f = fixture();
    let zero = f.g.int(0);
    let two = f.g.int(2);
    let exponent = f.g.select(Cmp::Gt, f.x, zero, f.x, two);
    let power = f.g.pow(f.x, exponent);
    let d = f.g.derivative(power, f.xs);
    assert_eq!(f.at(d, -1.5, 0.0), -3.0);
    let x_ln_x = 0.5f64.powf(0.5) * (0.5f64.ln() + 1.0);
    assert!((f.at(d, 0.5, 0.0) - x_ln_x).abs() < 1e-15);
}

#[test]
fn power_of_zero_is_piecewise_constant() {
    let mut f = fixture();
    let zero = f.g.int(0);
    let power = f.g.pow(zero, f.x);
    let d = f.g.derivative(power, f.xs);
    assert!(f.g.is_zero(d));
}

#[test]
fn power_of_a_constant_base() {
    let mut f = fixture();
    let two = f.g.int(2);
    let power = f.g.pow(two, f.x);
    let ln2 = f.g.ln(two);
    let d = f.g.derivative(power, f.xs);
    let expected = f.g.mul2(power, ln2);
    assert_eq!(d, expected);
    let value = f.at(d, 1.5, 0.0);
    assert!((value - 2f64.powf(1.5) * 2f64.ln()).abs() < 1e-14);
}

#[test]
fn sqrt_rule() {
    let mut f = fixture();
    let root = f.g.sqrt(f.x);
    let half = f.g.num(Num::rational(1, 2));
    let minus_half = f.g.num(Num::rational(-1, 2));
    let inverse_root = f.g.pow(f.x, minus_half);
    let expected = f.g.mul2(half, inverse_root);
    assert_eq!(f.g.derivative(root, f.xs), expected);
    // d sqrt(x^2 + 1) = x / sqrt(x^2 + 1)
    let x2 = f.g.powi(f.x, 2);
    let one = f.g.int(1);
    let radicand = f.g.add2(x2, one);
    let hypot = f.g.sqrt(radicand);
    let over = f.g.pow(radicand, minus_half);
    let expected = f.g.mul2(f.x, over);
    assert_eq!(f.g.derivative(hypot, f.xs), expected);
}

#[test]
fn sin_rule_with_chain() {
    let mut f = fixture();
    let s = f.g.sin(f.x);
    let c = f.g.cos(f.x);
    assert_eq!(f.g.derivative(s, f.xs), c);
    let two = f.g.int(2);
    let two_x = f.g.mul2(two, f.x);
    let s2 = f.g.sin(two_x);
    let c2 = f.g.cos(two_x);
    let expected = f.g.mul2(two, c2);
    assert_eq!(f.g.derivative(s2, f.xs), expected);
}

#[test]
fn cos_rule() {
    let mut f = fixture();
    let c = f.g.cos(f.x);
    let s = f.g.sin(f.x);
    let expected = f.g.neg(s);
    assert_eq!(f.g.derivative(c, f.xs), expected);
}

#[test]
fn tan_rule_reuses_tan() {
    let mut f = fixture();
    let t = f.g.tan(f.x);
    let t2 = f.g.powi(t, 2);
    let one = f.g.int(1);
    let expected = f.g.add2(one, t2);
    assert_eq!(f.g.derivative(t, f.xs), expected);
}

#[test]
fn atan_rule() {
    let mut f = fixture();
    let a = f.g.atan(f.x);
    let x2 = f.g.powi(f.x, 2);
    let one = f.g.int(1);
    let denominator = f.g.add2(one, x2);
    let expected = f.g.powi(denominator, -1);
    assert_eq!(f.g.derivative(a, f.xs), expected);
}

#[test]
fn atan2_rule() {
    let mut f = fixture();
    let angle = f.g.atan2(f.y, f.x);
    let x2 = f.g.powi(f.x, 2);
    let y2 = f.g.powi(f.y, 2);
    let r2 = f.g.add2(x2, y2);
    let inverse = f.g.powi(r2, -1);
    // d/dy atan2(y, x) = x / r², d/dx = -y / r²
    let expected = f.g.mul2(f.x, inverse);
    assert_eq!(f.g.derivative(angle, f.ys), expected);
    let minus_y = f.g.neg(f.y);
    let expected = f.g.mul2(minus_y, inverse);
    assert_eq!(f.g.derivative(angle, f.xs), expected);
    // In the left half plane, across the branch cut, the derivative stays smooth.
    let dy = f.g.derivative(angle, f.ys);
    assert!((f.at(dy, -2.0, 1e-3) - (-2.0 / (4.0 + 1e-6))).abs() < 1e-12);
}

#[test]
fn exp_rule_reuses_exp() {
    let mut f = fixture();
    let e = f.g.exp(f.x);
    assert_eq!(f.g.derivative(e, f.xs), e);
    let xy = f.g.mul2(f.x, f.y);
    let exy = f.g.exp(xy);
    let expected = f.g.mul2(f.y, exy);
    assert_eq!(f.g.derivative(exy, f.xs), expected);
}

#[test]
fn ln_rule() {
    let mut f = fixture();
    let l = f.g.ln(f.x);
    let expected = f.g.powi(f.x, -1);
    assert_eq!(f.g.derivative(l, f.xs), expected);
    // d ln(x y) / dx = 1/x: the y cancels.
    let xy = f.g.mul2(f.x, f.y);
    let lxy = f.g.ln(xy);
    assert_eq!(f.g.derivative(lxy, f.xs), expected);
}

#[test]
fn abs_rule_is_sign_and_zero_at_the_kink() {
    let mut f = fixture();
    let a = f.g.abs(f.x);
    let d = f.g.derivative(a, f.xs);
    assert_eq!(d, f.g.sign(f.x));
    assert_eq!(f.at(d, -3.0, 0.0), -1.0);
    assert_eq!(f.at(d, 2.0, 0.0), 1.0);
    assert_eq!(f.at(d, 0.0, 0.0), 0.0, "mean of the one-sided slopes");
    assert_eq!(f.at(d, -0.0, 0.0), 0.0);
}

#[test]
fn tanh_rule_reuses_tanh() {
    let mut f = fixture();
    let t = f.g.tanh(f.x);
    let t2 = f.g.powi(t, 2);
    let one = f.g.int(1);
    let expected = f.g.sub(one, t2);
    assert_eq!(f.g.derivative(t, f.xs), expected);
}

#[test]
fn sign_rule_is_zero() {
    let mut f = fixture();
    let s = f.g.sign(f.x);
    let d = f.g.derivative(s, f.xs);
    assert!(f.g.is_zero(d));
}

#[test]
fn min_rule_takes_the_smaller_side() {
    let mut f = fixture();
    let m = f.g.min(f.x, f.y);
    let one = f.g.int(1);
    let zero = f.g.int(0);
    let d = f.g.derivative(m, f.xs);
    assert_eq!(d, f.g.select(Cmp::Le, f.x, f.y, one, zero));
    assert_eq!(f.at(d, 1.0, 2.0), 1.0);
    assert_eq!(f.at(d, 3.0, 2.0), 0.0);
    assert_eq!(f.at(d, 2.0, 2.0), 1.0, "ties take the first operand");
    let dy = f.g.derivative(m, f.ys);
    assert_eq!(f.at(dy, 2.0, 2.0), 0.0, "so the slopes still sum to 1");
}

#[test]
fn max_rule_takes_the_larger_side() {
    let mut f = fixture();
    let m = f.g.max(f.x, f.y);
    let one = f.g.int(1);
    let zero = f.g.int(0);
    let d = f.g.derivative(m, f.xs);
    assert_eq!(d, f.g.select(Cmp::Ge, f.x, f.y, one, zero));
    assert_eq!(f.at(d, 1.0, 2.0), 0.0);
    assert_eq!(f.at(d, 3.0, 2.0), 1.0);
    let dy = f.g.derivative(m, f.ys);
    assert_eq!(f.at(d, 2.0, 2.0) + f.at(dy, 2.0, 2.0), 1.0);
}

#[test]
fn select_rule_differentiates_the_branches() {
    let mut f = fixture();
    let x2 = f.g.powi(f.x, 2);
    let s = f.g.sin(f.x);
    let piecewise = f.g.select(Cmp::Lt, f.x, f.y, x2, s);
    let two = f.g.int(2);
    let two_x = f.g.mul2(two, f.x);
    let c = f.g.cos(f.x);
    let expected = f.g.select(Cmp::Lt, f.x, f.y, two_x, c);
    assert_eq!(f.g.derivative(piecewise, f.xs), expected);
    // The comparison is not differentiated: d/dy is 0 on both sides.
    let d = f.g.derivative(piecewise, f.ys);
    assert!(f.g.is_zero(d));
}

#[test]
fn jacobian_and_total_derivative() {
    let mut f = fixture();
    let xy = f.g.mul2(f.x, f.y);
    let s = f.g.sin(f.x);
    let jac = f.g.jacobian(&[xy, s], &[f.xs, f.ys]);
    let c = f.g.cos(f.x);
    let zero = f.g.int(0);
    assert_eq!(jac, vec![vec![f.y, f.x], vec![c, zero]]);
    // d/dt (x y) with x' = y, y' = 1
    let one = f.g.int(1);
    let rate = f.g.total_derivative(xy, &[(f.xs, f.y), (f.ys, one)]);
    let y2 = f.g.powi(f.y, 2);
    assert_eq!(rate, f.g.add2(y2, f.x));
}

#[test]
fn derivatives_are_memoised_and_share_nodes() {
    let mut f = fixture();
    let s = f.g.sin(f.x);
    let e = f.g.exp(s);
    let d = f.g.derivative(e, f.xs);
    let len = f.g.len();
    assert_eq!(f.g.derivative(e, f.xs), d);
    assert_eq!(f.g.len(), len, "a repeated derivative builds nothing");
}

#[test]
fn deep_chains_differentiate_without_recursion() {
    let mut f = fixture();
    let mut e = f.x;
    for _ in 0..10_000 {
        let s = f.g.sin(e);
        e = f.g.add2(s, f.x);
    }
    let d = f.g.derivative(e, f.xs);
    assert!(f.at(d, 0.3, 0.0).is_finite());
}
