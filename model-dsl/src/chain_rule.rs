//! Jacobians through the structure of a model: derivatives chained through its named
//! subexpressions (the DSL's `let` values and `fn` results) instead of taken along every
//! symbol through each one's whole expression.
//!
//! Each named node `F` gets its local gradient `∂F/∂n` for each node `n` of its
//! *frontier* (the named nodes and symbols its expression reads, the expression cut
//! there) by one reverse sweep over that expression (preaccumulation, as in automatic
//! differentiation); `dF/dw = Σ_n ∂F/∂n · dn/dw` for every symbol `w` then costs one
//! product per frontier node, and the gradient is shared by all of them. A tire force
//! is so differentiated along the few quantities it sees (slip, load) and chained,
//! instead of along every variable it depends on through its whole expression. Other
//! nodes are differentiated as [`Graph::derivative`] does, into the same memo.
//!
//! It pays where the variables are many: the state space uses it for the parameter
//! sensitivities (the HMMWV's `∂f/∂p` in 5,770 operations instead of 6,977, `∂y/∂p` in
//! 4,419 instead of 5,894), not for `∂f/∂x` (2,822 against 2,738) or `∂f/∂u` (1,726
//! against 1,366), where the forward rule over the shared nodes is already shorter.

use std::collections::{HashMap, HashSet};

use crate::expr::{Cmp, ExprId, Func1, Func2, Graph, Node, SymId};

/// The local gradients of the preaccumulated named nodes of one graph.
pub struct ChainRule {
    /// `F → [(n, ∂F/∂n)]` for each preaccumulated node, frontier in id order.
    gradients: HashMap<ExprId, Vec<(ExprId, ExprId)>>,
}

impl ChainRule {
    /// Preaccumulates every node of `named` (each a named subexpression of `graph`)
    /// that is not a symbol or a constant.
    pub fn new(graph: &mut Graph, named: &[ExprId]) -> ChainRule {
        let points: HashSet<ExprId> = named
            .iter()
            .copied()
            .filter(|&e| !matches!(graph.node(e), Node::Const(_) | Node::Sym(_)))
            .collect();
        let mut order: Vec<ExprId> = points.iter().copied().collect();
        order.sort();
        let mut gradients = HashMap::new();
        for f in order {
            let (interior, frontier) = local_expression(graph, f, &points);
            gradients.insert(f, local_gradient(graph, f, &interior, &frontier));
        }
        ChainRule { gradients }
    }

    /// `∂ expr / ∂ wrt`, chained through the preaccumulated nodes.
    pub fn derivative(&self, graph: &mut Graph, expr: ExprId, wrt: SymId) -> ExprId {
        for id in self.pending(graph, expr, wrt) {
            let d = match self.gradients.get(&id) {
                Some(gradient) => {
                    let terms: Vec<ExprId> = gradient
                        .iter()
                        .filter_map(|&(n, partial)| {
                            let dn = graph.derivative_memo[&(n, wrt)];
                            (!graph.is_zero(dn)).then(|| graph.mul2(partial, dn))
                        })
                        .collect();
                    graph.add(&terms)
                }
                None => graph.derivative_node(id, wrt),
            };
            graph.derivative_memo.insert((id, wrt), d);
        }
        graph.derivative_memo[&(expr, wrt)]
    }

    /// `[∂ outputs[i] / ∂ wrt[j]]`, row-major.
    pub fn jacobian(
        &self,
        graph: &mut Graph,
        outputs: &[ExprId],
        wrt: &[SymId],
    ) -> Vec<Vec<ExprId>> {
        outputs
            .iter()
            .map(|&f| wrt.iter().map(|&s| self.derivative(graph, f, s)).collect())
            .collect()
    }

    /// The nodes to differentiate by `wrt` for `expr`, children first: a preaccumulated
    /// node's children are its frontier, every other node's its operands; nodes already
    /// differentiated are skipped.
    fn pending(&self, graph: &Graph, expr: ExprId, wrt: SymId) -> Vec<ExprId> {
        let done = |id: ExprId| graph.derivative_memo.contains_key(&(id, wrt));
        let mut order = Vec::new();
        let mut seen: HashSet<ExprId> = HashSet::new();
        let mut stack: Vec<(ExprId, bool)> = vec![(expr, false)];
        while let Some((id, expanded)) = stack.pop() {
            if expanded {
                order.push(id);
                continue;
            }
            if done(id) || !seen.insert(id) {
                continue;
            }
            stack.push((id, true));
            match self.gradients.get(&id) {
                Some(gradient) => stack.extend(gradient.iter().map(|&(n, _)| (n, false))),
                None => graph.for_each_child(id, |c| stack.push((c, false))),
            }
        }
        order
    }
}

/// The interior of `f`'s local expression (`f` included, descending ids: parents before
/// children) and its frontier (the named nodes and symbols it reads, ascending ids).
fn local_expression(
    graph: &Graph,
    f: ExprId,
    points: &HashSet<ExprId>,
) -> (Vec<ExprId>, Vec<ExprId>) {
    let mut interior: HashSet<ExprId> = HashSet::new();
    let mut frontier: HashSet<ExprId> = HashSet::new();
    let mut stack = vec![f];
    while let Some(id) = stack.pop() {
        let is_frontier =
            id != f && (points.contains(&id) || matches!(graph.node(id), Node::Sym(_)));
        if is_frontier {
            frontier.insert(id);
        } else if !matches!(graph.node(id), Node::Const(_)) && interior.insert(id) {
            graph.for_each_child(id, |c| stack.push(c));
        }
    }
    let mut interior: Vec<ExprId> = interior.into_iter().collect();
    interior.sort_by(|a, b| b.cmp(a));
    let mut frontier: Vec<ExprId> = frontier.into_iter().collect();
    frontier.sort();
    (interior, frontier)
}

/// `∂f/∂n` for each frontier node `n` by reverse accumulation over the interior.
fn local_gradient(
    graph: &mut Graph,
    f: ExprId,
    interior: &[ExprId],
    frontier: &[ExprId],
) -> Vec<(ExprId, ExprId)> {
    let mut adjoint_terms: HashMap<ExprId, Vec<ExprId>> = HashMap::new();
    adjoint_terms.insert(f, vec![graph.int(1)]);
    for &v in interior {
        let Some(terms) = adjoint_terms.remove(&v) else {
            continue;
        };
        let adjoint = graph.add(&terms);
        if graph.is_zero(adjoint) {
            continue;
        }
        for (child, contribution) in local_partials(graph, v, adjoint) {
            if !matches!(graph.node(child), Node::Const(_)) && !graph.is_zero(contribution) {
                adjoint_terms.entry(child).or_default().push(contribution);
            }
        }
    }
    frontier
        .iter()
        .filter_map(|&n| {
            let terms = adjoint_terms.remove(&n)?;
            let partial = graph.add(&terms);
            (!graph.is_zero(partial)).then_some((n, partial))
        })
        .collect()
}

/// `adjoint · ∂v/∂c` for each operand `c` of `v` (the rules of [`Graph::derivative`],
/// one operand at a time).
fn local_partials(graph: &mut Graph, v: ExprId, adjoint: ExprId) -> Vec<(ExprId, ExprId)> {
    let node = graph.node(v).clone();
    let one = graph.int(1);
    let zero = graph.int(0);
    match node {
        Node::Const(_) | Node::Sym(_) => vec![],
        Node::Add(xs) => xs.iter().map(|&x| (x, adjoint)).collect(),
        Node::Mul(xs) => (0..xs.len())
            .map(|i| {
                let mut factors: Vec<ExprId> = xs
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i)
                    .map(|(_, &y)| y)
                    .collect();
                factors.push(adjoint);
                (xs[i], graph.mul(&factors))
            })
            .collect(),
        Node::Pow(base, _) if graph.is_zero(base) => vec![],
        Node::Pow(base, exponent) => {
            let minus_one = graph.int(-1);
            let e_minus_one = graph.add2(exponent, minus_one);
            let power = graph.pow(base, e_minus_one);
            let by_base = graph.mul(&[exponent, power, adjoint]);
            let mut res = vec![(base, by_base)];
            if graph.as_const(exponent).is_none() {
                // d b^e / de = b^e ln|b| (see `Graph::derivative`)
                let abs_base = graph.abs(base);
                let ln_base = graph.ln(abs_base);
                res.push((exponent, graph.mul(&[v, ln_base, adjoint])));
            }
            res
        }
        Node::Fn1(func, x) => {
            let outer = match func {
                Func1::Sin => graph.cos(x),
                Func1::Cos => {
                    let s = graph.sin(x);
                    graph.neg(s)
                }
                Func1::Tan => {
                    let squared = graph.powi(v, 2);
                    graph.add2(one, squared)
                }
                Func1::Atan => {
                    let squared = graph.powi(x, 2);
                    let denominator = graph.add2(one, squared);
                    graph.powi(denominator, -1)
                }
                Func1::Exp => v,
                Func1::Ln => graph.powi(x, -1),
                Func1::Abs => graph.sign(x),
                Func1::Tanh => {
                    let squared = graph.powi(v, 2);
                    graph.sub(one, squared)
                }
                Func1::Sign => zero,
            };
            vec![(x, graph.mul2(outer, adjoint))]
        }
        Node::Fn2(Func2::Atan2, y, x) => {
            // ∂/∂y = x / (x² + y²), ∂/∂x = -y / (x² + y²)
            let x2 = graph.powi(x, 2);
            let y2 = graph.powi(y, 2);
            let sum = graph.add2(x2, y2);
            let inverse = graph.powi(sum, -1);
            let by_y = graph.mul(&[x, inverse, adjoint]);
            let minus_y = graph.neg(y);
            let by_x = graph.mul(&[minus_y, inverse, adjoint]);
            vec![(y, by_y), (x, by_x)]
        }
        Node::Fn2(func @ (Func2::Min | Func2::Max), a, b) => {
            let cmp = if func == Func2::Min { Cmp::Le } else { Cmp::Ge };
            let by_a = graph.select(cmp, a, b, adjoint, zero);
            let by_b = graph.select(cmp, a, b, zero, adjoint);
            vec![(a, by_a), (b, by_b)]
        }
        Node::Select(cmp, [l, r, t, e]) => {
            let by_t = graph.select(cmp, l, r, adjoint, zero);
            let by_e = graph.select(cmp, l, r, zero, adjoint);
            vec![(t, by_t), (e, by_e)]
        }
    }
}
