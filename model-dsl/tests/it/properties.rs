//! Property tests of the engine against an independent model: random expression trees
//! of a plain recursive type ([`Tree`]) with their own naive `f64` evaluator, built into
//! a [`Graph`] through the canonicalising constructors.
//!
//! Checked: the constructors preserve values, every symbolic derivative matches a
//! central finite difference, the gradient passes a Taylor-remainder test, and equal or
//! trivially equivalent expressions are one id.
//!
//! Tolerances are scale-aware. The naive evaluator carries, next to each value, a
//! first-order rounding bound `scale`: both it and the graph round the value by about
//! `eps * scale`. Every operation contributes the magnitude of its result, plus the
//! bounds of its operands amplified by the partial derivatives (`|b| S(a) + |a| S(b)` for
//! `a b`, `|f'(a)| S(a)` for `f(a)`). Constant folding, reassociation and distribution
//! change the rounding of a result by a small multiple of that bound, so a difference
//! above `1e-9 * scale` (about 4.5e6 times `eps * scale`) is a wrong rewrite, not
//! rounding. Points where rounding could move an operation across a switch or a domain
//! boundary (a comparison, `sign`, `ln`, a root or a division near zero, `tan` near a
//! pole, `atan2` near its cut, a negative base whose real powers exist only at integer
//! exponents) are marked fragile and skipped, and so are non-finite intermediates.
//!
//! Trees may fold to NaN or infinite constants (`ln 0`); identities that IEEE arithmetic
//! does not keep for those (`inf - inf`) are checked on finite trees only.

use std::collections::HashSet;

use proptest::prelude::*;
use proptest::sample::select;
use proptest::strategy::Union;

use model_dsl::{Cmp, ExprId, Graph, Node, Num, SymId, SymKind};

/// Number of symbols the trees range over.
const SYMBOLS: usize = 3;

/// Relative tolerance of a value with respect to its rounding scale (see the module doc).
const VALUE_TOLERANCE: f64 = 1e-9;

/// Constants of the trees: exact integers and fractions, 0 and 1 for the identity rules,
/// and an inexact double.
const CONSTANTS: [f64; 8] = [0.0, 1.0, -1.0, 2.0, 0.5, -3.0, 1.5, std::f64::consts::PI];

/// Exponents `p/q` of rational powers.
const RATIONAL_EXPONENTS: [(i64, i64); 5] = [(1, 2), (-1, 2), (3, 2), (1, 3), (2, 3)];

#[derive(Clone, Copy, Debug, PartialEq)]
enum Unary {
    Neg,
    Sqrt,
    Sin,
    Cos,
    Tan,
    Atan,
    Exp,
    Ln,
    Tanh,
    Abs,
    Sign,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Binary {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Atan2,
    Min,
    Max,
}

/// An expression as a plain tree, independent of the engine.
#[derive(Clone, Debug)]
enum Tree {
    Var(usize),
    Const(f64),
    Unary(Unary, Box<Tree>),
    Binary(Binary, Box<Tree>, Box<Tree>),
    Powi(Box<Tree>, i32),
    PowRational(Box<Tree>, (i64, i64)),
    /// `if lhs < rhs { then } else { otherwise }` (and the other comparisons).
    Select(Cmp, Box<[Tree; 4]>),
}

/// Operations a generator may use.
struct Ops {
    unary: &'static [Unary],
    /// Repeated entries weight the choice.
    binary: &'static [Binary],
    /// Integer exponents of `Powi`.
    powers: &'static [i32],
    /// Whether `PowRational` and `Select` nodes appear.
    roots_and_selects: bool,
}

const ALL_OPS: Ops = Ops {
    unary: &[
        Unary::Neg,
        Unary::Sqrt,
        Unary::Sin,
        Unary::Cos,
        Unary::Tan,
        Unary::Atan,
        Unary::Exp,
        Unary::Ln,
        Unary::Tanh,
        Unary::Abs,
        Unary::Sign,
    ],
    binary: &[
        Binary::Add,
        Binary::Add,
        Binary::Sub,
        Binary::Sub,
        Binary::Mul,
        Binary::Mul,
        Binary::Div,
        Binary::Pow,
        Binary::Atan2,
        Binary::Min,
        Binary::Max,
    ],
    powers: &[-2, -1, 0, 1, 2, 3],
    roots_and_selects: true,
};

/// Infinitely differentiable operations, for the Taylor test.
const SMOOTH_OPS: Ops = Ops {
    unary: &[
        Unary::Neg,
        Unary::Sin,
        Unary::Cos,
        Unary::Atan,
        Unary::Exp,
        Unary::Tanh,
    ],
    binary: &[
        Binary::Add,
        Binary::Add,
        Binary::Sub,
        Binary::Mul,
        Binary::Mul,
    ],
    powers: &[0, 1, 2, 3],
    roots_and_selects: false,
};

fn leaf() -> impl Strategy<Value = Tree> {
    prop_oneof![
        (0..SYMBOLS).prop_map(Tree::Var),
        select(&CONSTANTS[..]).prop_map(Tree::Const),
    ]
}

/// Trees of depth up to 6 over [`SYMBOLS`] symbols using `ops`.
fn tree(ops: &'static Ops) -> impl Strategy<Value = Tree> {
    leaf().prop_recursive(6, 64, 3, move |inner| {
        let sub = || inner.clone().prop_map(Box::new);
        let mut arms: Vec<BoxedStrategy<Tree>> = vec![
            (select(ops.unary), sub())
                .prop_map(|(op, a)| Tree::Unary(op, a))
                .boxed(),
            (select(ops.binary), sub(), sub())
                .prop_map(|(op, a, b)| Tree::Binary(op, a, b))
                .boxed(),
            (select(ops.binary), sub(), sub())
                .prop_map(|(op, a, b)| Tree::Binary(op, a, b))
                .boxed(),
            (sub(), select(ops.powers))
                .prop_map(|(a, n)| Tree::Powi(a, n))
                .boxed(),
        ];
        if ops.roots_and_selects {
            arms.push(
                (sub(), select(&RATIONAL_EXPONENTS[..]))
                    .prop_map(|(a, e)| Tree::PowRational(a, e))
                    .boxed(),
            );
            let cmp = select(&[Cmp::Lt, Cmp::Le, Cmp::Gt, Cmp::Ge][..]);
            let operands = [inner.clone(), inner.clone(), inner.clone(), inner.clone()];
            arms.push(
                (cmp, operands)
                    .prop_map(|(cmp, xs)| Tree::Select(cmp, Box::new(xs)))
                    .boxed(),
            );
        }
        Union::new(arms)
    })
}

/// Points with every coordinate in [-2, 2].
fn points(count: usize) -> impl Strategy<Value = Vec<[f64; SYMBOLS]>> {
    prop::collection::vec(prop::array::uniform3(-2.0..2.0f64), count)
}

/// A naive value with its rounding scale (see the module doc).
#[derive(Clone, Copy, Debug)]
struct Naive {
    value: f64,
    scale: f64,
    /// Rounding could move an operation across a switch or a domain boundary.
    fragile: bool,
}

impl Naive {
    fn exact(value: f64) -> Naive {
        Naive {
            value,
            scale: value.abs(),
            fragile: false,
        }
    }

    /// Whether rounding of size `VALUE_TOLERANCE * scale` could reach zero.
    fn near_zero(self) -> bool {
        self.value.abs() <= VALUE_TOLERANCE * self.scale
    }
}

/// `value` computed from operands with rounding scales `inputs` amplified by `|∂|`.
fn combine(value: f64, inputs: &[(f64, Naive)], fragile: bool) -> Naive {
    let scale = value.abs()
        + inputs
            .iter()
            .map(|(partial, n)| partial.abs() * n.scale)
            .sum::<f64>();
    Naive {
        value,
        scale,
        fragile: fragile || inputs.iter().any(|(_, n)| n.fragile),
    }
}

fn naive_sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl Tree {
    /// The naive value at `point`, `None` if any intermediate is not finite.
    fn eval(&self, point: &[f64; SYMBOLS]) -> Option<Naive> {
        let res = match self {
            Tree::Var(i) => Naive::exact(point[*i]),
            Tree::Const(c) => Naive::exact(*c),
            Tree::Unary(op, a) => unary(*op, a.eval(point)?),
            Tree::Binary(op, a, b) => binary(*op, a.eval(point)?, b.eval(point)?),
            Tree::Powi(a, n) => {
                let a = a.eval(point)?;
                let value = a.value.powi(*n);
                let slope = f64::from(*n) * a.value.powi(n - 1);
                combine(value, &[(slope, a)], *n < 0 && a.near_zero())
            }
            Tree::PowRational(a, (p, q)) => {
                let a = a.eval(point)?;
                let e = *p as f64 / *q as f64;
                let value = a.value.powf(e);
                combine(value, &[(e * a.value.powf(e - 1.0), a)], a.near_zero())
            }
            Tree::Select(cmp, xs) => {
                let [l, r, t, e] = xs.as_ref();
                let (l, r) = (l.eval(point)?, r.eval(point)?);
                let gap = l.value - r.value;
                let fragile = gap.abs() <= VALUE_TOLERANCE * (l.scale + r.scale);
                let holds = match cmp {
                    Cmp::Lt => l.value < r.value,
                    Cmp::Le => l.value <= r.value,
                    Cmp::Gt => l.value > r.value,
                    Cmp::Ge => l.value >= r.value,
                };
                let taken = if holds {
                    t.eval(point)?
                } else {
                    e.eval(point)?
                };
                Naive {
                    fragile: taken.fragile || fragile || l.fragile || r.fragile,
                    ..taken
                }
            }
        };
        (res.value.is_finite() && res.scale.is_finite()).then_some(res)
    }

    /// Builds the tree through the canonicalising constructors.
    fn build(&self, g: &mut Graph, syms: &[ExprId; SYMBOLS]) -> ExprId {
        match self {
            Tree::Var(i) => syms[*i],
            Tree::Const(c) => g.constant(*c),
            Tree::Unary(op, a) => {
                let a = a.build(g, syms);
                match op {
                    Unary::Neg => g.neg(a),
                    Unary::Sqrt => g.sqrt(a),
                    Unary::Sin => g.sin(a),
                    Unary::Cos => g.cos(a),
                    Unary::Tan => g.tan(a),
                    Unary::Atan => g.atan(a),
                    Unary::Exp => g.exp(a),
                    Unary::Ln => g.ln(a),
                    Unary::Tanh => g.tanh(a),
                    Unary::Abs => g.abs(a),
                    Unary::Sign => g.sign(a),
                }
            }
            Tree::Binary(op, a, b) => {
                let (a, b) = (a.build(g, syms), b.build(g, syms));
                match op {
                    Binary::Add => g.add2(a, b),
                    Binary::Sub => g.sub(a, b),
                    Binary::Mul => g.mul2(a, b),
                    Binary::Div => g.div(a, b),
                    Binary::Pow => g.pow(a, b),
                    Binary::Atan2 => g.atan2(a, b),
                    Binary::Min => g.min(a, b),
                    Binary::Max => g.max(a, b),
                }
            }
            Tree::Powi(a, n) => {
                let a = a.build(g, syms);
                g.powi(a, i64::from(*n))
            }
            Tree::PowRational(a, (p, q)) => {
                let a = a.build(g, syms);
                let e = g.num(Num::rational(*p, *q));
                g.pow(a, e)
            }
            Tree::Select(cmp, xs) => {
                let [l, r, t, e] = xs.as_ref().clone().map(|x| x.build(g, syms));
                g.select(*cmp, l, r, t, e)
            }
        }
    }
}

fn unary(op: Unary, a: Naive) -> Naive {
    let x = a.value;
    match op {
        Unary::Neg => combine(-x, &[(1.0, a)], false),
        Unary::Sqrt => combine(x.sqrt(), &[(0.5 / x.sqrt(), a)], a.near_zero()),
        Unary::Sin => combine(x.sin(), &[(x.cos(), a)], false),
        Unary::Cos => combine(x.cos(), &[(x.sin(), a)], false),
        Unary::Tan => {
            let pole = x.cos().abs() <= VALUE_TOLERANCE * a.scale;
            combine(x.tan(), &[(1.0 + x.tan().powi(2), a)], pole)
        }
        Unary::Atan => combine(x.atan(), &[(1.0 / (1.0 + x * x), a)], false),
        Unary::Exp => combine(x.exp(), &[(x.exp(), a)], false),
        Unary::Ln => combine(x.ln(), &[(1.0 / x, a)], a.near_zero()),
        Unary::Tanh => combine(x.tanh(), &[(1.0 - x.tanh().powi(2), a)], false),
        Unary::Abs => combine(x.abs(), &[(1.0, a)], false),
        Unary::Sign => combine(naive_sign(x), &[(0.0, a)], a.near_zero()),
    }
}

fn binary(op: Binary, a: Naive, b: Naive) -> Naive {
    let (x, y) = (a.value, b.value);
    match op {
        Binary::Add => combine(x + y, &[(1.0, a), (1.0, b)], false),
        Binary::Sub => combine(x - y, &[(1.0, a), (1.0, b)], false),
        Binary::Mul => combine(x * y, &[(y, a), (x, b)], false),
        Binary::Div => combine(x / y, &[(1.0 / y, a), (x / (y * y), b)], b.near_zero()),
        Binary::Pow => {
            let value = x.powf(y);
            let partials = [(y * x.powf(y - 1.0), a), (value * x.abs().ln(), b)];
            // A negative base has real powers only at integer exponents, which rounding
            // of the exponent leaves (`x^(x/x)`).
            combine(value, &partials, a.near_zero() || x < 0.0)
        }
        Binary::Atan2 => {
            let r2 = x * x + y * y;
            let cut = y < 0.0 && a.near_zero();
            combine(x.atan2(y), &[(y / r2, a), (x / r2, b)], cut || r2 == 0.0)
        }
        Binary::Min | Binary::Max => {
            let value = if op == Binary::Min {
                x.min(y)
            } else {
                x.max(y)
            };
            Naive {
                value,
                scale: a.scale.max(b.scale),
                fragile: a.fragile || b.fragile,
            }
        }
    }
}

/// A graph with the symbols `x0, x1, x2`.
struct Fixture {
    g: Graph,
    syms: [ExprId; SYMBOLS],
    ids: [SymId; SYMBOLS],
}

fn fixture() -> Fixture {
    let mut g = Graph::new();
    let syms = std::array::from_fn(|i| g.symbol(&format!("x{i}"), SymKind::Coord));
    let ids = std::array::from_fn(|i| g.find_symbol(&format!("x{i}")).unwrap());
    Fixture { g, syms, ids }
}

impl Fixture {
    fn build(&mut self, tree: &Tree) -> ExprId {
        tree.build(&mut self.g, &self.syms)
    }

    fn eval(&self, id: ExprId, point: &[f64; SYMBOLS]) -> f64 {
        self.g.eval(id, |s| point[s.index()])
    }
}

/// A point with coordinate `i` moved by `step`.
fn moved(point: &[f64; SYMBOLS], i: usize, step: f64) -> [f64; SYMBOLS] {
    let mut p = *point;
    p[i] += step;
    p
}

/// Central difference of the naive tree in coordinate `i`, with the largest rounding
/// scale of the two evaluations; `None` where the tree is not finite or fragile.
fn central_difference(tree: &Tree, point: &[f64; SYMBOLS], i: usize, h: f64) -> Option<(f64, f64)> {
    let plus = tree.eval(&moved(point, i, h))?;
    let minus = tree.eval(&moved(point, i, -h))?;
    if plus.fragile || minus.fragile {
        return None;
    }
    Some((
        (plus.value - minus.value) / (2.0 * h),
        plus.scale.max(minus.scale),
    ))
}

/// Whether `x` and `y` are one expression except for inexact constants that differ by
/// rounding (a relative 1e-12, a few thousand ulps).
fn same_up_to_rounding(g: &Graph, x: ExprId, y: ExprId) -> bool {
    if x == y {
        return true;
    }
    let (nx, ny) = (g.node(x), g.node(y));
    if let (Node::Const(a), Node::Const(b)) = (nx, ny) {
        let inexact = !a.is_exact() || !b.is_exact();
        let (a, b) = (a.to_f64(), b.to_f64());
        return inexact && (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
    }
    if std::mem::discriminant(nx) != std::mem::discriminant(ny) || !same_operator(nx, ny) {
        return false;
    }
    let pairwise = |u: &[ExprId], v: &[ExprId]| {
        u.len() == v.len() && u.iter().zip(v).all(|(&p, &q)| same_up_to_rounding(g, p, q))
    };
    if !matches!(nx, Node::Add(_) | Node::Mul(_)) {
        return pairwise(&g.children(x), &g.children(y));
    }
    // Operands of sums and products are sorted by id, and a constant's id depends on its
    // rounding: compare the constants and the other operands separately.
    let split = |id: ExprId| -> (Vec<ExprId>, Vec<ExprId>) {
        g.children(id)
            .into_iter()
            .partition(|&c| g.as_const(c).is_some())
    };
    let ((cx, ox), (cy, oy)) = (split(x), split(y));
    pairwise(&cx, &cy) && pairwise(&ox, &oy)
}

/// Whether two nodes of one kind apply the same function or comparison.
fn same_operator(a: &Node, b: &Node) -> bool {
    match (a, b) {
        (Node::Sym(p), Node::Sym(q)) => p == q,
        (Node::Fn1(p, _), Node::Fn1(q, _)) => p == q,
        (Node::Fn2(p, ..), Node::Fn2(q, ..)) => p == q,
        (Node::Select(p, _), Node::Select(q, _)) => p == q,
        _ => true,
    }
}

/// Whether a constant of `id` is NaN or infinite.
fn has_non_finite_constant(g: &Graph, id: ExprId) -> bool {
    let mut stack = vec![id];
    let mut seen = HashSet::new();
    while let Some(e) = stack.pop() {
        if !seen.insert(e) {
            continue;
        }
        if g.as_const(e).is_some_and(|c| !c.to_f64().is_finite()) {
            return true;
        }
        stack.extend(g.children(e));
    }
    false
}

/// Ratios `r(2h)/r(h)` of the Taylor remainders `r(h) = |f(p + h v) - f(p) - h slope|`
/// for the three smallest steps `h` (halving from `1e-2 max(1, |p|)`) whose remainder
/// stands clear of rounding (1e3 times its ~eps * scale, so that rounding moves a ratio
/// by well under 1%). The smallest steps are the most asymptotic ones: a fixed step can
/// be far too long for a fast-varying function such as `cos((exp y + y)^3)`.
fn remainder_ratios(
    tree: &Tree,
    point: &[f64; SYMBOLS],
    direction: &[f64; SYMBOLS],
    slope: f64,
) -> Option<[f64; 3]> {
    let centre = tree.eval(point)?;
    let start = 1e-2 * point.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    let mut remainders = Vec::new();
    for k in 0..60 {
        let h = start * 0.5f64.powi(k);
        let moved = tree.eval(&std::array::from_fn(|i| point[i] + h * direction[i]))?;
        let r = (moved.value - centre.value - h * slope).abs();
        if r <= 1e3 * f64::EPSILON * moved.scale.max(centre.scale) {
            break;
        }
        remainders.push(r);
    }
    let [.., a, b, c, d] = remainders[..] else {
        return None;
    };
    Some([a / b, b / c, c / d])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn simplification_preserves_values(tree in tree(&ALL_OPS), points in points(6)) {
        let mut f = fixture();
        let id = f.build(&tree);
        for point in &points {
            let Some(naive) = tree.eval(point).filter(|n| !n.fragile) else {
                continue;
            };
            let value = f.eval(id, point);
            let error = (value - naive.value).abs();
            prop_assert!(
                error <= VALUE_TOLERANCE * naive.scale,
                "graph {value} vs naive {naive:?} at {point:?}"
            );
        }
    }

    #[test]
    fn derivatives_match_central_differences(tree in tree(&ALL_OPS), points in points(4)) {
        let mut f = fixture();
        let id = f.build(&tree);
        let derivatives: Vec<ExprId> = f.ids.map(|s| f.g.derivative(id, s)).to_vec();
        for point in &points {
            // Ill-conditioned points, where rounding-sized relative changes of the inputs
            // move the value by a million times its size (`sin(x^-54)`), vary too fast
            // for any step a difference can take.
            let usable = |n: &Naive| !n.fragile && n.scale <= 1e6 * n.value.abs().max(1.0);
            if !tree.eval(point).is_some_and(|n| usable(&n)) {
                continue;
            }
            for (i, &d) in derivatives.iter().enumerate() {
                // h = cbrt(eps) balances the O(h²) truncation against the O(eps/h)
                // rounding of a central difference.
                let h = f64::EPSILON.cbrt() * point[i].abs().max(1.0);
                let Some((coarse, scale_h)) = central_difference(&tree, point, i, h) else {
                    continue;
                };
                let Some((fine, scale_h2)) = central_difference(&tree, point, i, h / 2.0) else {
                    continue;
                };
                // Rounding of the two evaluations is at most ~eps * scale each (1e3 is a
                // generous multiple for trees of this size), divided by the step;
                // truncation is h² f'''/6 ≈ 6e-12 f''', far below 1e-5 f' where smooth.
                let rounding = 1e3 * f64::EPSILON * scale_h.max(scale_h2) / (h / 2.0);
                let tolerance = 1e-5 * fine.abs() + rounding;
                // Smooth here: halving the step changes the difference by well under the
                // tolerance. A switch, kink or pole within h changes it by O(1).
                if (coarse - fine).abs() > tolerance / 4.0 {
                    continue;
                }
                let symbolic = f.eval(d, point);
                prop_assert!(
                    (symbolic - fine).abs() <= tolerance,
                    "d/dx{i}: symbolic {symbolic} vs difference {fine} (coarse {coarse}) at {point:?}"
                );
            }
        }
    }

    #[test]
    fn taylor_remainder_is_second_order(
        tree in tree(&SMOOTH_OPS),
        points in points(3),
        direction in prop::array::uniform3(-1.0..1.0f64),
    ) {
        let mut f = fixture();
        let id = f.build(&tree);
        let gradient: Vec<ExprId> = f.ids.map(|s| f.g.derivative(id, s)).to_vec();
        for point in &points {
            if tree.eval(point).is_none() {
                continue;
            }
            let slope: f64 = gradient
                .iter()
                .zip(direction)
                .map(|(&d, v)| f.eval(d, point) * v)
                .sum();
            let Some(ratios) = remainder_ratios(&tree, point, &direction, slope) else {
                continue;
            };
            // A remainder led by h^k shrinks 2^k times per halving: 4 where the curvature
            // along the direction is not zero, more where it is, and 2 for a wrong
            // gradient. Where the three ratios agree within 5%, the leading order rules
            // (near an inflection the ratios still climb from 2 towards 4), and it must
            // be a whole number of at least 2.
            let (low, high) = ratios
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(l, h), &r| (l.min(r), h.max(r)));
            if high <= 1.05 * low {
                let order = ratios[2].log2();
                prop_assert!(
                    order >= 1.8 && (order - order.round()).abs() <= 0.2,
                    "remainder ratios {ratios:?} at {point:?} along {direction:?}"
                );
            }
        }
    }

    #[test]
    fn equal_trees_are_one_id(tree in tree(&ALL_OPS)) {
        let mut f = fixture();
        let first = f.build(&tree);
        let len = f.g.len();
        prop_assert_eq!(f.build(&tree), first);
        prop_assert_eq!(f.g.len(), len, "the second build creates no node");
    }

    #[test]
    fn equivalent_forms_are_one_id(a in tree(&ALL_OPS), b in tree(&ALL_OPS)) {
        let mut f = fixture();
        let (a, b) = (f.build(&a), f.build(&b));
        prop_assert_eq!(f.g.add2(a, b), f.g.add2(b, a), "a + b = b + a");
        prop_assert_eq!(f.g.mul2(a, b), f.g.mul2(b, a), "a b = b a");
        // Squaring may associate inexact constants differently: for a = (pi x)^(-1/2) c
        // with c = pi^(-1/2), `a a` folds c, c and 1/pi one after the other while `a^2`
        // folds c^2 = fl(c c) first. The two agree up to that rounding.
        let (product, square) = (f.g.mul2(a, a), f.g.powi(a, 2));
        prop_assert!(
            same_up_to_rounding(&f.g, product, square),
            "a a = a^2: {:?} vs {:?}", f.g.node(product), f.g.node(square)
        );
        let two = f.g.int(2);
        prop_assert_eq!(f.g.mul2(two, a), f.g.add2(a, a), "2 a = a + a");
        // Constants folded to NaN or infinity (`ln 0`) stay: IEEE `inf - inf` is NaN.
        if !has_non_finite_constant(&f.g, a) {
            let difference = f.g.sub(a, a);
            prop_assert!(f.g.is_zero(difference), "a - a = 0");
        }
    }
}
