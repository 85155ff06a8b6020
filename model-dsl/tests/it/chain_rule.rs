//! Derivatives chained through named subexpressions' local gradients
//! (`model_dsl::chain_rule`) equal the node-by-node derivatives, through products,
//! powers, functions, selects and min/max, at a spread of points.

use model_dsl::chain_rule::ChainRule;
use model_dsl::{Cmp, Graph, SymKind};

#[test]
fn chained_derivatives_equal_the_node_by_node_ones() {
    let mut g = Graph::new();
    let [a, b, c] = ["a", "b", "c"].map(|n| g.symbol(n, SymKind::Param));
    let syms = ["a", "b", "c"].map(|n| g.find_symbol(n).unwrap());
    // named: s = sin(a b) + c², r = sqrt(s² + 1) / (1 + tanh(b)), f = min(r, c) · r^1.5
    let ab = g.mul2(a, b);
    let sin_ab = g.sin(ab);
    let c2 = g.powi(c, 2);
    let s = g.add2(sin_ab, c2);
    let s2 = g.powi(s, 2);
    let one = g.int(1);
    let radicand = g.add2(s2, one);
    let root = g.sqrt(radicand);
    let tanh_b = g.tanh(b);
    let denominator = g.add2(one, tanh_b);
    let r = g.div(root, denominator);
    let smaller = g.min(r, c);
    let three_halves = g.constant(1.5);
    let power = g.pow(r, three_halves);
    let product = g.mul2(smaller, power);
    let f = g.select(Cmp::Lt, a, b, product, s);
    let named = [s, r, f];

    let mut plain = g.clone();
    let expected: Vec<_> = syms.iter().map(|&w| plain.derivative(f, w)).collect();
    let mut chained = g.clone();
    let chain = ChainRule::new(&mut chained, &named);
    let got: Vec<_> = syms
        .iter()
        .map(|&w| chain.derivative(&mut chained, f, w))
        .collect();
    for (i, (&e, &d)) in expected.iter().zip(&got).enumerate() {
        for point in [
            [0.3, 0.7, -0.4],
            [1.2, -0.5, 0.9],
            [-0.8, 0.1, 2.0],
            [0.5, 2.5, 0.2],
        ] {
            let value_of = |s: model_dsl::SymId| point[syms.iter().position(|&w| w == s).unwrap()];
            let (e, d) = (plain.eval(e, value_of), chained.eval(d, value_of));
            assert!(
                (e - d).abs() <= 1e-13 * (1.0 + e.abs()),
                "d f / d{} at {point:?}: chained {d} against {e}",
                ["a", "b", "c"][i]
            );
        }
    }
}
