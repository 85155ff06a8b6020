//! Property: a [`Schedule`] computes its outputs like direct evaluation of the graph, to
//! rounding ([`Graph::disagreement`]), for random expression trees and their derivatives, and for
//! selects of one condition that the schedule groups into `if` blocks (either side
//! taken, depending on the random values).
//!
//! Evaluating a schedule runs the lowered operations the generated code performs
//! (the body's statements, only the side of a block its condition selects, then the
//! outputs; reading a temporary outside its block panics), so this checks the choice of
//! temporaries, their placement in blocks, the inlining and every rewrite of the
//! lowering (`x^2` as `x * x`, subtraction of negative terms, reordered first operands).

use model_dsl::{Cmp, ExprId, Func1, Func2, Graph, Num, Schedule, SymId, SymKind};
use proptest::prelude::*;

/// Symbols the random expressions use.
pub(crate) const SYMBOLS: [&str; 4] = ["x", "y", "z", "w"];

/// A random expression, built through the canonical constructors.
#[derive(Clone, Debug)]
pub(crate) enum Tree {
    Sym(usize),
    Rational(i64, i64),
    Float(f64),
    Add(Box<Tree>, Box<Tree>),
    Sub(Box<Tree>, Box<Tree>),
    Mul(Box<Tree>, Box<Tree>),
    Div(Box<Tree>, Box<Tree>),
    Neg(Box<Tree>),
    Powi(Box<Tree>, i64),
    Sqrt(Box<Tree>),
    Pow(Box<Tree>, Box<Tree>),
    Fn1(Func1, Box<Tree>),
    Fn2(Func2, Box<Tree>, Box<Tree>),
    Select(Cmp, Box<[Tree; 4]>),
}

impl Tree {
    pub(crate) fn build(&self, g: &mut Graph) -> ExprId {
        match self {
            Tree::Sym(i) => g.symbol(SYMBOLS[*i], SymKind::Coord),
            Tree::Rational(n, d) => g.num(Num::rational(*n, *d)),
            Tree::Float(x) => g.constant(*x),
            Tree::Add(a, b) => binary(g, a, b, Graph::add2),
            Tree::Sub(a, b) => binary(g, a, b, Graph::sub),
            Tree::Mul(a, b) => binary(g, a, b, Graph::mul2),
            Tree::Div(a, b) => binary(g, a, b, Graph::div),
            Tree::Neg(a) => {
                let a = a.build(g);
                g.neg(a)
            }
            Tree::Powi(a, n) => {
                let a = a.build(g);
                g.powi(a, *n)
            }
            Tree::Sqrt(a) => {
                let a = a.build(g);
                g.sqrt(a)
            }
            Tree::Pow(a, b) => binary(g, a, b, Graph::pow),
            Tree::Fn1(f, a) => {
                let a = a.build(g);
                g.fn1(*f, a)
            }
            Tree::Fn2(f, a, b) => {
                let (a, b) = (a.build(g), b.build(g));
                g.fn2(*f, a, b)
            }
            Tree::Select(cmp, operands) => {
                let [l, r, t, e] = operands.each_ref().map(|o| o.build(g));
                g.select(*cmp, l, r, t, e)
            }
        }
    }
}

fn binary(
    g: &mut Graph,
    a: &Tree,
    b: &Tree,
    op: fn(&mut Graph, ExprId, ExprId) -> ExprId,
) -> ExprId {
    let (a, b) = (a.build(g), b.build(g));
    op(g, a, b)
}

fn leaf() -> impl Strategy<Value = Tree> {
    prop_oneof![
        3 => (0..SYMBOLS.len()).prop_map(Tree::Sym),
        1 => (-4i64..=4, 1i64..=4).prop_map(|(n, d)| Tree::Rational(n, d)),
        1 => (-3.0f64..3.0).prop_map(Tree::Float),
    ]
}

/// Trees of depth at most 6.
pub(crate) fn tree() -> impl Strategy<Value = Tree> {
    leaf().prop_recursive(6, 128, 3, |inner| {
        let boxed = || inner.clone().prop_map(Box::new);
        let func1 = prop::sample::select(Func1::ALL.to_vec());
        let func2 = prop::sample::select(vec![Func2::Atan2, Func2::Min, Func2::Max]);
        let cmp = prop::sample::select(vec![Cmp::Lt, Cmp::Le, Cmp::Gt, Cmp::Ge]);
        prop_oneof![
            (boxed(), boxed()).prop_map(|(a, b)| Tree::Add(a, b)),
            (boxed(), boxed()).prop_map(|(a, b)| Tree::Sub(a, b)),
            (boxed(), boxed()).prop_map(|(a, b)| Tree::Mul(a, b)),
            (boxed(), boxed()).prop_map(|(a, b)| Tree::Div(a, b)),
            boxed().prop_map(Tree::Neg),
            (boxed(), -5i64..=5).prop_map(|(a, n)| Tree::Powi(a, n)),
            boxed().prop_map(Tree::Sqrt),
            (boxed(), boxed()).prop_map(|(a, b)| Tree::Pow(a, b)),
            (func1, boxed()).prop_map(|(f, a)| Tree::Fn1(f, a)),
            (func2, boxed(), boxed()).prop_map(|(f, a, b)| Tree::Fn2(f, a, b)),
            (
                cmp,
                [inner.clone(), inner.clone(), inner.clone(), inner.clone()]
            )
                .prop_map(|(c, operands)| Tree::Select(c, Box::new(operands))),
        ]
    })
}

/// Equal as bits, or both NaN.
pub(crate) fn same_value(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// The outputs of a test case: the trees, and the derivatives of the first one with
/// respect to every symbol (derivatives share much with their expression).
pub(crate) fn outputs(g: &mut Graph, trees: &[Tree]) -> Vec<ExprId> {
    let roots: Vec<ExprId> = trees.iter().map(|t| t.build(g)).collect();
    with_derivatives(g, roots)
}

/// `roots` followed by the derivatives of the first one with respect to every symbol.
fn with_derivatives(g: &mut Graph, mut roots: Vec<ExprId>) -> Vec<ExprId> {
    for name in SYMBOLS {
        let sym: SymId = g.symbol_id(name, SymKind::Coord);
        roots.push(g.derivative(roots[0], sym));
    }
    roots
}

/// The schedule of `roots`, after checking that it evaluates like the graph to rounding
/// at `values` (of [`SYMBOLS`], in order).
fn schedule_agreeing_with_the_graph(
    g: &Graph,
    roots: &[ExprId],
    values: &[f64; 4],
) -> Result<Schedule, TestCaseError> {
    let value_of = |s: SymId| {
        let name = &g.symbol_info(s).name;
        values[SYMBOLS.iter().position(|n| n == name).unwrap()]
    };
    let schedule = Schedule::from_roots(g, roots);
    let scheduled = schedule.eval(value_of);
    if let Some(wrong) = g.disagreement(roots, value_of, &scheduled) {
        prop_assert!(false, "{wrong}");
    }
    Ok(schedule)
}

/// Selects of one random condition `lhs <cmp> rhs`, one per `(then, otherwise)` pair:
/// the first sides add `s^2` and the second multiply by `u^3` (`s`, `u` random trees, so
/// temporaries that only one side needs are common), the first pair's first side holds a
/// select of a second condition with a square of its own, and a product and a sum of
/// the selects are outputs too (their consumers outside the block).
fn grouped_selects(g: &mut Graph, case: &GroupedCase) -> Vec<ExprId> {
    let (cmp, lhs, rhs) = &case.condition;
    let (lhs, rhs) = (lhs.build(g), rhs.build(g));
    let (s, u) = (case.shared.0.build(g), case.shared.1.build(g));
    let s2 = g.powi(s, 2);
    let u3 = g.powi(u, 3);
    let (inner_cmp, inner_lhs, inner_rhs, inner_then) = &case.inner;
    let inner = {
        let (l, r, t) = (inner_lhs.build(g), inner_rhs.build(g), inner_then.build(g));
        let square = g.powi(t, 2);
        g.select(*inner_cmp, l, r, square, t)
    };
    let mut selects = Vec::new();
    for (i, (then, otherwise)) in case.sides.iter().enumerate() {
        let mut then = then.build(g);
        if i == 0 {
            then = g.mul2(then, inner);
        }
        let then = g.add2(then, s2);
        let otherwise = otherwise.build(g);
        let otherwise = g.mul2(otherwise, u3);
        selects.push(g.select(*cmp, lhs, rhs, then, otherwise));
    }
    let product = g.mul(&selects);
    let sum = g.add(&selects);
    let mut roots = selects;
    roots.extend([product, sum]);
    roots
}

#[derive(Clone, Debug)]
struct GroupedCase {
    condition: (Cmp, Tree, Tree),
    sides: Vec<(Tree, Tree)>,
    shared: (Tree, Tree),
    inner: (Cmp, Tree, Tree, Tree),
}

fn cmp() -> impl Strategy<Value = Cmp> {
    prop::sample::select(vec![Cmp::Lt, Cmp::Le, Cmp::Gt, Cmp::Ge])
}

fn grouped_case() -> impl Strategy<Value = GroupedCase> {
    (
        (cmp(), tree(), tree()),
        prop::collection::vec((tree(), tree()), 1..4),
        (tree(), tree()),
        (cmp(), tree(), tree(), tree()),
    )
        .prop_map(|(condition, sides, shared, inner)| GroupedCase {
            condition,
            sides,
            shared,
            inner,
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn grouped_selects_evaluate_like_the_graph(
        case in grouped_case(),
        values in prop::array::uniform4(-2.5f64..2.5),
    ) {
        let mut g = Graph::new();
        let selects = grouped_selects(&mut g, &case);
        // derivatives: selects of the same condition again, with sides of their own
        let roots = with_derivatives(&mut g, selects);
        let schedule = schedule_agreeing_with_the_graph(&g, &roots, &values)?;
        prop_assert_eq!(&schedule, &Schedule::from_roots(&g.clone(), &roots));
        let costs = schedule.costs();
        prop_assert!(
            costs.unconditional.total() <= costs.longest_path.total()
                && costs.longest_path.total() <= costs.total.total(),
            "{}", costs
        );
    }

    #[test]
    fn schedule_evaluates_like_the_graph(
        trees in prop::collection::vec(tree(), 1..4),
        values in prop::array::uniform4(-2.5f64..2.5),
    ) {
        let mut g = Graph::new();
        let roots = outputs(&mut g, &trees);
        schedule_agreeing_with_the_graph(&g, &roots, &values)?;
    }

    #[test]
    fn schedules_are_deterministic_and_never_cost_more_than_the_trees(
        trees in prop::collection::vec(tree(), 1..4),
    ) {
        let mut g = Graph::new();
        let roots = outputs(&mut g, &trees);
        let schedule = Schedule::from_roots(&g, &roots);
        prop_assert_eq!(&schedule, &Schedule::from_roots(&g.clone(), &roots));
        let nodes: Vec<ExprId> = schedule.temporaries().iter().map(|t| t.node).collect();
        prop_assert!(nodes.windows(2).all(|w| w[0] < w[1]), "temporaries in id order");
        for node in nodes {
            prop_assert!(g.as_const(node).is_none() && g.as_symbol(node).is_none());
        }
        let ops = schedule.op_count();
        let tree_nodes: u64 = roots.iter().map(|&r| g.tree_size(r)).sum();
        prop_assert!(ops.total() <= tree_nodes, "{ops} for {tree_nodes} tree nodes");
        let (unconditional, longest) = (
            schedule.unconditional_op_count().total(),
            schedule.longest_path_op_count().total(),
        );
        prop_assert!(
            unconditional <= longest && longest <= ops.total(),
            "{unconditional} unconditional, {longest} on the longest path, {ops}"
        );
    }
}

/// `x / z` computed beside `x / sqrt(z)` and its derivatives stays `x / z` where `z` is
/// negative: the square of the reciprocal root would be NaN there (the shrunk case of a
/// saved failure).
#[test]
fn a_reciprocal_beside_the_root_of_a_negative_base_is_finite() {
    use Tree::{Div, Sqrt, Sym};
    let trees = [
        Div(Box::new(Sym(0)), Box::new(Sqrt(Box::new(Sym(2))))),
        Div(Box::new(Sym(0)), Box::new(Sym(2))),
    ];
    let mut g = Graph::new();
    let roots = outputs(&mut g, &trees);
    let values = [2.0, 0.0, -0.5, 0.0];
    let schedule = schedule_agreeing_with_the_graph(&g, &roots, &values).unwrap();
    let value_of = |s: SymId| {
        let name = &g.symbol_info(s).name;
        values[SYMBOLS.iter().position(|n| n == name).unwrap()]
    };
    let scheduled = schedule.eval(value_of);
    assert!(scheduled[0].is_nan());
    assert_eq!(scheduled[1], -4.0);
}
