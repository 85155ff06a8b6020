//! Which nodes of a schedule become named temporaries, and their names.

use std::collections::HashMap;

use crate::expr::{ExprId, Graph, Node};

use super::lowering::{for_each_emitted_operand, PowerForm};
use super::MAX_INLINE_DEPTH;

/// Longest symbol name copied into a temporary's name hint.
const MAX_HINT_NAME_LEN: usize = 24;

fn is_leaf(node: &Node) -> bool {
    matches!(node, Node::Const(_) | Node::Sym(_))
}

/// Whether `node` is `-x` (`x * -1`), which a sum subtracts for free.
fn is_negation(graph: &Graph, id: ExprId) -> bool {
    let minus_one = |f: &ExprId| graph.as_const(*f).is_some_and(|c| (-c).is_one());
    matches!(graph.node(id), Node::Mul(factors) if factors.len() == 2 && factors.iter().any(minus_one))
}

/// The nodes to name, in id order: those the emitted code uses more than once and those
/// that would nest too deep when inlined. A negation `-x` is not named for being
/// shared (each use is a subtraction or a sign flip): its uses count as uses of `x`.
/// Also named are the nodes `named` says (the selects of the conditions grouped into
/// `if` blocks); the flag says whether that named any node not named otherwise.
pub(super) fn temporary_nodes(
    graph: &Graph,
    roots: &[ExprId],
    named: &impl Fn(ExprId) -> bool,
) -> (Vec<ExprId>, bool) {
    let Some(max) = roots.iter().max() else {
        return (Vec::new(), false);
    };
    let reachable = graph.reachable(roots);
    let live: Vec<ExprId> = (0..=max.index())
        .filter(|&i| reachable[i])
        .map(|i| ExprId(i as u32))
        .collect();
    let mut uses = vec![0u32; max.index() + 1];
    for root in roots {
        uses[root.index()] += 1;
    }
    // Parents before children, so that a negation's own count is final when passed on.
    for &id in live.iter().rev() {
        let weight = if is_negation(graph, id) {
            uses[id.index()]
        } else {
            1
        };
        for_each_emitted_operand(graph, &reachable, id, |child| uses[child.index()] += weight);
    }
    let mut inline_depth = vec![0u32; max.index() + 1];
    let mut temporaries = Vec::new();
    let mut named_any = false;
    for &id in live.iter().filter(|&&id| !is_leaf(graph.node(id))) {
        let mut depth = 1;
        graph.for_each_child(id, |child| {
            depth = depth.max(inline_depth[child.index()] + 1)
        });
        let shared = uses[id.index()] > 1 && !is_negation(graph, id);
        if shared || depth > MAX_INLINE_DEPTH {
            temporaries.push(id);
        } else if named(id) {
            temporaries.push(id);
            named_any = true;
        } else {
            inline_depth[id.index()] = depth;
        }
    }
    (temporaries, named_any)
}

/// `t{index}`, with the node's DSL name in `names` (`t67_fz_fl`), or else a hint of what
/// it computes where one is cheap to give (`t3_sqrt_vx`).
pub(super) fn temporary_name(
    graph: &Graph,
    names: &HashMap<ExprId, String>,
    index: usize,
    node: ExprId,
) -> String {
    let named = names
        .get(&node)
        .map(|n| identifier_part(n))
        .filter(|n| !n.is_empty());
    match named.or_else(|| name_hint(graph, node)) {
        Some(hint) => format!("t{index}_{hint}"),
        None => format!("t{index}"),
    }
}

/// What `node` computes, as a short identifier part (`sqrt_vx`, `inv_tf`), where one is
/// cheap to give.
pub(crate) fn name_hint(graph: &Graph, node: ExprId) -> Option<String> {
    let (what, argument) = match graph.node(node) {
        Node::Fn1(f, x) => (f.name(), Some(*x)),
        Node::Fn2(f, _, _) => (f.name(), None),
        Node::Select(..) => ("select", None),
        Node::Pow(base, _) => {
            let what = PowerForm::of_node(graph, node).map_or("pow", |(_, form)| form.hint());
            (what, Some(*base))
        }
        Node::Const(_) | Node::Sym(_) | Node::Add(_) | Node::Mul(_) => return None,
    };
    let symbol = argument
        .and_then(|x| graph.as_symbol(x))
        .map(|s| identifier_part(&graph.symbol_info(s).name))
        .filter(|name| !name.is_empty());
    Some(match symbol {
        Some(name) => format!("{what}_{name}"),
        None => what.to_owned(),
    })
}

/// `name` reduced to lower-case ASCII letters, digits and underscores, and shortened.
pub(crate) fn identifier_part(name: &str) -> String {
    name.chars()
        .filter(|c| c.is_ascii_alphanumeric() || *c == '_')
        .map(|c| c.to_ascii_lowercase())
        .take(MAX_HINT_NAME_LEN)
        .collect()
}
