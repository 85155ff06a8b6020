//! Properties of [`invariants::hoist`] on random expressions over two varying symbols
//! (`x`, `y`) and two parameters (`p`, `q`), and their derivatives:
//! - putting the definitions back in place of the invariant symbols gives the original
//!   roots, node for node (the rewrite only names subexpressions);
//! - with exactly representable arithmetic (small integers, `+ - *`), the hoisted roots
//!   evaluate to the originals bit for bit;
//! - no parameter-only operation is left under a varying node, and every definition
//!   reads parameters only;
//! - the rewrite is deterministic.

use std::collections::HashMap;

use model_dsl::invariants::{self, Invariants};
use model_dsl::{ExprId, Func1, Graph, Node, SymId, SymKind};
use proptest::prelude::*;

const VARYING: [&str; 2] = ["x", "y"];
const PARAMETERS: [&str; 2] = ["p", "q"];

/// A random expression; `exact` trees use only operations that are exact on small
/// integers.
#[derive(Clone, Debug)]
enum Tree {
    Varying(usize),
    Parameter(usize),
    Int(i64),
    Add(Box<Tree>, Box<Tree>),
    Sub(Box<Tree>, Box<Tree>),
    Mul(Box<Tree>, Box<Tree>),
    Div(Box<Tree>, Box<Tree>),
    Sqrt(Box<Tree>),
    Sin(Box<Tree>),
}

impl Tree {
    fn build(&self, g: &mut Graph) -> ExprId {
        let two = |g: &mut Graph, a: &Tree, b: &Tree| (a.build(g), b.build(g));
        match self {
            Tree::Varying(i) => g.symbol(VARYING[*i], SymKind::Coord),
            Tree::Parameter(i) => g.symbol(PARAMETERS[*i], SymKind::Param),
            Tree::Int(n) => g.int(*n),
            Tree::Add(a, b) => {
                let (a, b) = two(g, a, b);
                g.add2(a, b)
            }
            Tree::Sub(a, b) => {
                let (a, b) = two(g, a, b);
                g.sub(a, b)
            }
            Tree::Mul(a, b) => {
                let (a, b) = two(g, a, b);
                g.mul2(a, b)
            }
            Tree::Div(a, b) => {
                let (a, b) = two(g, a, b);
                g.div(a, b)
            }
            Tree::Sqrt(a) => {
                let a = a.build(g);
                g.sqrt(a)
            }
            Tree::Sin(a) => {
                let a = a.build(g);
                g.fn1(Func1::Sin, a)
            }
        }
    }
}

fn leaf() -> impl Strategy<Value = Tree> {
    prop_oneof![
        2 => (0..VARYING.len()).prop_map(Tree::Varying),
        2 => (0..PARAMETERS.len()).prop_map(Tree::Parameter),
        1 => (-2i64..=2).prop_map(Tree::Int),
    ]
}

fn tree(exact: bool) -> impl Strategy<Value = Tree> {
    leaf().prop_recursive(5, 64, 2, move |inner| {
        let boxed = || inner.clone().prop_map(Box::new);
        let exact_ops = prop_oneof![
            (boxed(), boxed()).prop_map(|(a, b)| Tree::Add(a, b)),
            (boxed(), boxed()).prop_map(|(a, b)| Tree::Sub(a, b)),
            (boxed(), boxed()).prop_map(|(a, b)| Tree::Mul(a, b)),
        ];
        if exact {
            exact_ops.boxed()
        } else {
            prop_oneof![
                3 => exact_ops,
                1 => (boxed(), boxed()).prop_map(|(a, b)| Tree::Div(a, b)),
                1 => boxed().prop_map(Tree::Sqrt),
                1 => boxed().prop_map(Tree::Sin),
            ]
            .boxed()
        }
    })
}

/// The trees and the derivatives of the first with respect to the varying symbols.
fn roots(g: &mut Graph, trees: &[Tree]) -> Vec<ExprId> {
    let mut roots: Vec<ExprId> = trees.iter().map(|t| t.build(g)).collect();
    for name in VARYING {
        let sym = g.symbol_id(name, SymKind::Coord);
        roots.push(g.derivative(roots[0], sym));
    }
    roots
}

fn hoisted(g: &mut Graph, roots: &[ExprId]) -> (Vec<ExprId>, Invariants) {
    let parameters = parameter_syms(g);
    invariants::hoist(g, roots, |s| parameters.contains(&s))
}

fn parameter_syms(g: &mut Graph) -> Vec<SymId> {
    PARAMETERS
        .iter()
        .map(|n| g.symbol_id(n, SymKind::Param))
        .collect()
}

/// Values of the original symbols: integers in `[-2, 2]`, so that `+ - *` on trees of
/// depth 5 (at most 2^32 in magnitude) stay exact.
fn value_of(g: &Graph, values: &[i64; 4], s: SymId) -> f64 {
    let name = &g.symbol_info(s).name;
    let all = [VARYING[0], VARYING[1], PARAMETERS[0], PARAMETERS[1]];
    values[all.iter().position(|n| n == name).expect("a known symbol")] as f64
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn definitions_put_back_give_the_original_roots(
        trees in prop::collection::vec(tree(false), 1..4),
    ) {
        let mut g = Graph::new();
        let original = roots(&mut g, &trees);
        let (hoisted, invariants) = hoisted(&mut g, &original);
        let back: HashMap<SymId, ExprId> = invariants.definitions.iter().copied().collect();
        prop_assert_eq!(g.substitute(&hoisted, &back), original);
    }

    #[test]
    fn exact_arithmetic_evaluates_bit_for_bit_alike(
        trees in prop::collection::vec(tree(true), 1..4),
        values in prop::array::uniform4(-2i64..=2),
    ) {
        let mut g = Graph::new();
        let original = roots(&mut g, &trees);
        let (hoisted, invariants) = hoisted(&mut g, &original);
        let base = |s: SymId| value_of(&g, &values, s);
        let definitions: Vec<ExprId> = invariants.definitions.iter().map(|&(_, d)| d).collect();
        let cached: HashMap<SymId, f64> = invariants
            .definitions
            .iter()
            .map(|&(s, _)| s)
            .zip(g.eval_many(&definitions, base))
            .collect();
        let with_cache = |s: SymId| cached.get(&s).copied().unwrap_or_else(|| base(s));
        let expected = g.eval_many(&original, base);
        let got = g.eval_many(&hoisted, with_cache);
        prop_assert_eq!(got, expected);
    }

    #[test]
    fn only_varying_operations_remain_and_definitions_read_parameters(
        trees in prop::collection::vec(tree(false), 1..4),
    ) {
        let mut g = Graph::new();
        let original = roots(&mut g, &trees);
        let (hoisted, invariants) = hoisted(&mut g, &original);
        let parameters = parameter_syms(&mut g);
        let varying = |g: &Graph, id: ExprId| {
            g.free_symbols(&[id]).iter().any(|&s| g.symbol_info(s).kind == SymKind::Coord)
        };
        let reachable = g.reachable(&hoisted);
        for (i, _) in reachable.iter().enumerate().filter(|(_, &r)| r) {
            let id = g.id_at(i);
            if matches!(g.node(id), Node::Const(_) | Node::Sym(_)) {
                continue;
            }
            prop_assert!(varying(&g, id), "parameter-only operation {:?} left", g.node(id));
        }
        for &(_, definition) in &invariants.definitions {
            for s in g.free_symbols(&[definition]) {
                prop_assert!(parameters.contains(&s), "definition reads {}", g.symbol_info(s).name);
            }
        }
    }

    #[test]
    fn hoisting_is_deterministic(trees in prop::collection::vec(tree(false), 1..4)) {
        let mut first = Graph::new();
        let roots_first = roots(&mut first, &trees);
        let mut second = first.clone();
        let a = hoisted(&mut first, &roots_first);
        let b = hoisted(&mut second, &roots_first);
        prop_assert_eq!(a.0, b.0);
        prop_assert_eq!(a.1.definitions, b.1.definitions);
    }
}

/// The example of the module documentation: `2 a k θ + 1/(a + b)` keeps one
/// multiplication and one addition per call.
#[test]
fn a_derived_stiffness_and_a_reciprocal_become_cache_reads() {
    let mut g = Graph::new();
    let (p, q) = (g.symbol("p", SymKind::Param), g.symbol("q", SymKind::Param));
    let x = g.symbol("x", SymKind::Coord);
    let two = g.int(2);
    let stiffness = g.mul(&[two, p, q, x]);
    let sum = g.add2(p, q);
    let reciprocal = g.powi(sum, -1);
    let root = g.add2(stiffness, reciprocal);
    let (hoisted, invariants) = hoisted(&mut g, &[root]);
    assert_eq!(invariants.definitions.len(), 2);
    let names: Vec<String> = invariants
        .definitions
        .iter()
        .map(|&(s, _)| g.symbol_info(s).name.clone())
        .collect();
    let schedule = model_dsl::Schedule::from_roots(&g, &hoisted);
    let ops = schedule.op_count();
    assert_eq!(
        (ops.adds, ops.muls, ops.divs),
        (1, 1, 0),
        "{ops}; {names:?}"
    );
}
