//! The trigonometry of an arctangent is rewritten without transcendental calls
//! (`tan(atan x) = x` by the constructor, `cos(atan x) = 1/sqrt(1 + x²)` and
//! `sin(atan x) = x/sqrt(1 + x²)` by `Graph::rewrite_trig_of_atan` after
//! differentiation), exactly: at `x = 0`, at `|x| ≫ 1` and beyond `1e154`, where `x²` overflows and the
//! rewrite switches to `1/|x|` and `sign x`, each value is within four units in the last
//! place of `1/hypot(1, x)` and `x/hypot(1, x)`, and so are the derivatives.

use model_dsl::{ExprId, Func1, Graph, Node, Schedule, SymKind};

/// The points: zero, moderate, large, just below and beyond the overflow of `x²`, both
/// signs.
const POINTS: [f64; 11] = [
    0.0, 0.3, -2.5, 3.0e3, -4.0e7, 1.0e99, 2.0e100, -1.0e154, 2.0e154, 1.0e200, -1.0e300,
];

/// `a` and `b` agree to four units in the last place, or both underflowed (are below
/// the normal range, where no formula keeps its relative precision).
fn close(a: f64, b: f64) -> bool {
    a == b
        || (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs())
        || a.abs().max(b.abs()) < f64::MIN_POSITIVE
}

/// Whether `root` computes a transcendental function anywhere.
fn has_trig(g: &Graph, root: ExprId) -> bool {
    g.postorder(&[root], |_| false).into_iter().any(|id| {
        matches!(
            g.node(id),
            Node::Fn1(Func1::Sin | Func1::Cos | Func1::Tan | Func1::Atan, _)
        )
    })
}

#[test]
fn tan_of_atan_is_its_argument() {
    let mut g = Graph::new();
    let x = g.symbol("x", SymKind::Coord);
    let a = g.atan(x);
    assert_eq!(g.tan(a), x);
    let minus_a = g.neg(a);
    let t = g.tan(minus_a);
    assert_eq!(t, g.neg(x), "through the parity of tan");
}

#[test]
fn cos_and_sin_of_atan_agree_with_hypot_everywhere() {
    let mut g = Graph::new();
    let x = g.symbol("x", SymKind::Coord);
    let xs = g.find_symbol("x").unwrap();
    let a = g.atan(x);
    let cos = g.cos(a);
    let sin = g.sin(a);
    let minus_a = g.neg(a);
    let sin_of_minus = g.sin(minus_a);
    let dcos = g.derivative(cos, xs);
    let dsin = g.derivative(sin, xs);
    let (rewritten, changed) = g.rewrite_trig_of_atan(&[cos, sin, sin_of_minus, dcos, dsin]);
    assert!(
        changed.iter().any(|&(old, _)| old == cos),
        "cos(atan x) is rewritten"
    );
    let [cos, sin, sin_of_minus, dcos, dsin] = rewritten[..] else {
        unreachable!("five roots in, five out")
    };
    for root in [cos, sin, dcos, dsin] {
        assert!(!has_trig(&g, root), "no trigonometry left in {root:?}");
    }
    for x0 in POINTS {
        let value = |root| g.eval(root, |_| x0);
        let h = 1.0f64.hypot(x0);
        let (cos_exact, sin_exact) = (1.0 / h, x0 / h);
        // d/dx cos(atan x) = -x / h³, d/dx sin(atan x) = 1 / h³ (h³ as h·h·h, which
        // underflows gracefully rather than overflowing)
        let (dcos_exact, dsin_exact) = (-(x0 / h) / h / h, 1.0 / h / h / h);
        for (what, got, exact) in [
            ("cos(atan x)", value(cos), cos_exact),
            ("sin(atan x)", value(sin), sin_exact),
            ("sin(-atan x)", value(sin_of_minus), -sin_exact),
            ("d cos(atan x)/dx", value(dcos), dcos_exact),
            ("d sin(atan x)/dx", value(dsin), dsin_exact),
        ] {
            assert!(
                close(got, exact),
                "{what} at x = {x0:e}: {got:e}, exact {exact:e}"
            );
        }
        let scheduled = Schedule::from_roots(&g, &[cos, sin, dcos, dsin]).eval(|_| x0);
        for (k, root) in [cos, sin, dcos, dsin].into_iter().enumerate() {
            assert!(
                close(scheduled[k], value(root)),
                "the lowered schedule computes root {k} as evaluation does at {x0:e}"
            );
        }
        if x0.abs() < 1e3 {
            assert!(
                close(value(cos), x0.atan().cos()),
                "cos against libm at {x0:e}"
            );
            assert!(
                close(value(sin), x0.atan().sin()),
                "sin against libm at {x0:e}"
            );
        }
    }
    assert!(
        value_is_nan(&g, cos) && value_is_nan(&g, sin),
        "NaN stays NaN"
    );
}

fn value_is_nan(g: &Graph, root: ExprId) -> bool {
    g.eval(root, |_| f64::NAN).is_nan()
}

#[test]
fn roots_without_an_arctangent_keep_their_ids() {
    let mut g = Graph::new();
    let x = g.symbol("x", SymKind::Coord);
    let y = g.symbol("y", SymKind::Coord);
    let s = g.sin(x);
    let c = g.cos(y);
    let sc = g.mul2(s, c);
    let root = g.add2(sc, x);
    let (rewritten, changed) = g.rewrite_trig_of_atan(&[root, s]);
    assert_eq!(rewritten, vec![root, s]);
    assert!(changed.is_empty());
}
