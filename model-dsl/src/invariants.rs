//! Parameter invariants: the parts of the generated functions that depend on nothing but
//! parameters, computed once per parameter set instead of on every call.
//!
//! A model's right-hand side and Jacobians are full of them: `1/(a + b)`, `1/m_s`,
//! `m_s g b / (2 L)`, the `2 a k_sf` of a derived stiffness term, whole Jacobian entries
//! such as `-k_sf/m_uf`. Recomputing them on every call costs divisions, the slowest
//! arithmetic there is. Modelica tools evaluate such bound parameters once at
//! initialisation; here [`hoist`] replaces each maximal parameter-only subexpression of
//! the roots by a fresh symbol of kind [`SymKind::Invariant`], and returns the
//! definitions for the caller to compute whenever parameters change (the generated
//! model keeps them in a cache that `new` and `set_params` fill).
//!
//! A subexpression is hoisted where a varying node (one that reads a state, an input or
//! time) uses it:
//! - an operand of any node that is itself invariant and not a leaf;
//! - the invariant factors of a product, together (`2 a k_sf θ` → `k₀ θ` with
//!   `k₀ = 2 a k_sf`), when there are at least two of them or one that is not a leaf; a
//!   coefficient `±1` stays with the product (a sum subtracts it for free);
//! - the invariant terms of a sum, together, on the same condition;
//! - a root that is invariant as a whole (a constant Jacobian entry).
//!
//! Equal subexpressions get one symbol (the graph is hash-consed). Values change only by
//! re-association: `(2 a k_sf) θ` instead of `2 a k_sf θ` evaluated left to right.

use std::collections::HashMap;

use crate::cse::{identifier_part, name_hint};
use crate::expr::{ExprId, Graph, Node, SymId, SymKind};

/// The hoisted subexpressions of some roots.
#[derive(Clone, Debug, Default)]
pub struct Invariants {
    /// Each symbol standing for a hoisted subexpression, with its definition (an
    /// expression of parameters only), in order of creation.
    pub definitions: Vec<(SymId, ExprId)>,
    /// What each node of the roots became: a varying node rebuilt over the symbols, a
    /// hoisted one its symbol.
    pub image: HashMap<ExprId, ExprId>,
}

/// The roots with their parameter-only subexpressions replaced by [`SymKind::Invariant`]
/// symbols, and those symbols' definitions. `is_parameter` says which symbols are
/// parameters; every other symbol is varying.
pub fn hoist(
    graph: &mut Graph,
    roots: &[ExprId],
    is_parameter: impl Fn(SymId) -> bool,
) -> (Vec<ExprId>, Invariants) {
    hoist_named(graph, roots, is_parameter, &HashMap::new())
}

/// [`hoist`], naming the symbol of a hoisted node `k{n}_{name}` after its DSL name in
/// `names` where it has one (`k3_fz0_fl`), else after what it computes (`k4_inv`).
pub fn hoist_named(
    graph: &mut Graph,
    roots: &[ExprId],
    is_parameter: impl Fn(SymId) -> bool,
    names: &HashMap<ExprId, String>,
) -> (Vec<ExprId>, Invariants) {
    let order = graph.postorder(roots, |_| false);
    let mut invariant: HashMap<ExprId, bool> = HashMap::with_capacity(order.len());
    for &id in &order {
        let value = match graph.node(id) {
            Node::Const(_) => true,
            Node::Sym(s) => is_parameter(*s),
            _ => {
                let mut all = true;
                graph.for_each_child(id, |c| all &= invariant[&c]);
                all
            }
        };
        invariant.insert(id, value);
    }
    let mut hoisting = Hoisting {
        graph,
        invariant,
        symbol_of: HashMap::new(),
        rebuilt: HashMap::new(),
        invariants: Invariants::default(),
        names,
    };
    for &id in &order {
        if !hoisting.invariant[&id] {
            let new = hoisting.rebuild_varying(id);
            hoisting.rebuilt.insert(id, new);
        }
    }
    let roots = roots.iter().map(|&r| hoisting.operand(r)).collect();
    let mut invariants = hoisting.invariants;
    invariants.image = hoisting.rebuilt;
    invariants.image.extend(hoisting.symbol_of);
    (roots, invariants)
}

struct Hoisting<'g> {
    graph: &'g mut Graph,
    invariant: HashMap<ExprId, bool>,
    /// The expression of the symbol standing for each hoisted node.
    symbol_of: HashMap<ExprId, ExprId>,
    /// Varying nodes as rebuilt over the hoisted symbols.
    rebuilt: HashMap<ExprId, ExprId>,
    invariants: Invariants,
    names: &'g HashMap<ExprId, String>,
}

impl Hoisting<'_> {
    fn is_leaf(&self, id: ExprId) -> bool {
        matches!(self.graph.node(id), Node::Const(_) | Node::Sym(_))
    }

    /// What a varying parent reads for its operand `id`.
    fn operand(&mut self, id: ExprId) -> ExprId {
        if self.invariant[&id] {
            self.hoisted(id)
        } else {
            self.rebuilt[&id]
        }
    }

    /// What a varying parent reads for the invariant `id`: a leaf as it is, anything
    /// else through its symbol.
    fn hoisted(&mut self, id: ExprId) -> ExprId {
        if self.is_leaf(id) {
            id
        } else {
            self.symbol(id)
        }
    }

    /// The symbol standing for the invariant node `id`.
    fn symbol(&mut self, id: ExprId) -> ExprId {
        if let Some(&s) = self.symbol_of.get(&id) {
            return s;
        }
        let hint = match self.names.get(&id) {
            Some(name) => Some(identifier_part(name)),
            None => name_hint(self.graph, id),
        }
        .map_or(String::new(), |h| format!("_{h}"));
        let mut n = self.invariants.definitions.len();
        let name = loop {
            let name = format!("k{n}{hint}");
            if self.graph.find_symbol(&name).is_none() {
                break name;
            }
            n += 1;
        };
        let sym = self.graph.symbol_id(&name, SymKind::Invariant);
        self.graph.define_invariant(sym, id);
        let expr = self.graph.sym(sym);
        self.invariants.definitions.push((sym, id));
        self.symbol_of.insert(id, expr);
        expr
    }

    /// The varying node `id` over hoisted operands.
    fn rebuild_varying(&mut self, id: ExprId) -> ExprId {
        let node = self.graph.node(id).clone();
        match &node {
            Node::Mul(factors) => self.rebuild_product(factors),
            Node::Add(terms) => self.rebuild_sum(terms),
            _ => {
                let children = self.graph.children(id);
                let mapped: HashMap<ExprId, ExprId> =
                    children.iter().map(|&c| (c, self.operand(c))).collect();
                self.graph.rebuild(&node, |c| mapped[&c])
            }
        }
    }

    /// `Π factors` with the invariant factors (and a coefficient other than `±1`)
    /// hoisted together.
    fn rebuild_product(&mut self, factors: &[ExprId]) -> ExprId {
        let (invariant, varying): (Vec<ExprId>, Vec<ExprId>) =
            factors.iter().partition(|&&f| self.invariant[&f]);
        // A coefficient joins the group unless it is a sign or the group holds a sum:
        // `c (a + b)` would distribute, and the rewrite would no longer put back into
        // the original node.
        let has_sum = invariant
            .iter()
            .any(|&f| matches!(self.graph.node(f), Node::Add(_)));
        let kept_out = |g: &Graph, f: ExprId| {
            g.as_const(f)
                .is_some_and(|c| has_sum || c.is_one() || (-c).is_one())
        };
        let (kept, grouped): (Vec<ExprId>, Vec<ExprId>) = invariant
            .into_iter()
            .partition(|&f| kept_out(self.graph, f));
        let non_constants = grouped.iter().any(|&f| !self.is_const(f));
        let mut operands = kept;
        operands.extend(self.grouped(grouped, non_constants, Graph::mul));
        operands.extend(varying.iter().map(|f| self.rebuilt[f]));
        self.graph.mul(&operands)
    }

    /// `Σ terms` with the invariant terms hoisted together.
    fn rebuild_sum(&mut self, terms: &[ExprId]) -> ExprId {
        let (invariant, varying): (Vec<ExprId>, Vec<ExprId>) =
            terms.iter().partition(|&&t| self.invariant[&t]);
        let mut operands = self.grouped(invariant, true, Graph::add);
        operands.extend(varying.iter().map(|t| self.rebuilt[t]));
        self.graph.add(&operands)
    }

    /// The invariant operands of a product or sum as the parent reads them: combined
    /// by `combine` into one hoisted symbol where that saves work (two or more of them,
    /// or one that is not a leaf) and `allowed`, else as they are.
    fn grouped(
        &mut self,
        operands: Vec<ExprId>,
        allowed: bool,
        combine: fn(&mut Graph, &[ExprId]) -> ExprId,
    ) -> Vec<ExprId> {
        let worth_hoisting = operands.len() >= 2 || operands.iter().any(|&o| !self.is_leaf(o));
        if !(allowed && worth_hoisting) {
            return operands;
        }
        let combined = combine(self.graph, &operands);
        vec![self.hoisted(combined)]
    }

    fn is_const(&self, id: ExprId) -> bool {
        self.graph.as_const(id).is_some()
    }
}
