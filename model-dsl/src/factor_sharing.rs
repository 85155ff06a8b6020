//! Factor sharing: a rewrite of the roots of a schedule in which factor pairs that many
//! products have in common are multiplied once.
//!
//! The canonical [`Graph::mul`] flattens products into one `Mul` node with sorted
//! factors, so no node is a part of a product: `a b c d` and `a b c e` share nothing,
//! and the derivative of an `n`-factor product (a sum of `n` products of `n - 1` factors
//! each, one set of terms per differentiation variable) recomputes every cofactor in
//! every term. [`share_products`] is a Re-Pair-style pass over the factor sets of the
//! `Mul` nodes reachable from the roots: it repeatedly takes the pair of factors that
//! occurs in the most products (at least two), builds `Mul[a, b]` once, and replaces the
//! pair by that node in every product that contains both; pair counts are kept up to
//! date incrementally (a replacement in a product of `k` factors touches `2 (k - 2)`
//! counts) and the next pair comes from a max-heap with lazy deletion, so the pass costs
//! about the sum of `k²` over the products, not a recount per step. Ties go to the pair
//! with the smaller ids, so the result is deterministic.
//!
//! Numeric coefficients are left out of the pairing and stay factors of the product they
//! were in, so their lowering (`-x`, `a - 2 b`, see [`crate::cse`]) is unchanged.
//!
//! The rewritten nodes are **not canonical**: a `Mul` may have a `Mul` factor (the shared
//! pair), and the factors of a rewritten product are no longer those the constructors
//! would choose. They are interned directly, bypassing the flattening constructors, and
//! only [`crate::cse::Schedule`] and code generation may see them: building on them
//! with the canonical constructors would flatten them again (and other passes assume
//! canonical form). Nodes that contain no rewritten product keep their ids.
//!
//! The rewrite re-associates products, `a b c = (a b) c`, which is exact in real
//! arithmetic but not in floating point: the rewritten roots evaluate to the originals
//! up to rounding (a few ulp per product), not bitwise. A schedule of the rewritten
//! roots still evaluates bitwise like [`Graph::eval_many`] of the rewritten roots.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use crate::expr::{ExprId, Graph, Node};

/// A factor of a product during the pass: an arena index below the arena's length when
/// the pass started, or `len + i` for the `i`-th shared pair.
type Factor = u32;

/// Two factors, the smaller first.
type Pair = (Factor, Factor);

/// Roots equivalent to `roots` (up to rounding, see the module documentation) in which
/// every factor pair that occurs in at least two of the products reachable from `roots`
/// is, greedily by frequency, computed once as its own `Mul` node.
///
/// The result is for scheduling only: its products are not canonical.
pub fn share_products(graph: &mut Graph, roots: &[ExprId]) -> Vec<ExprId> {
    let Some(max) = roots.iter().max() else {
        return Vec::new();
    };
    let base = u32::try_from(graph.len()).expect("expression arena overflow");
    let reachable = graph.reachable(roots);
    let mut products = Products::default();
    for index in 0..=max.index() {
        if !reachable[index] {
            continue;
        }
        let id = graph.id_at(index);
        if let Node::Mul(factors) = graph.node(id) {
            let factors: Vec<Factor> = factors
                .iter()
                .filter(|&&f| graph.as_const(f).is_none())
                .map(|f| f.0)
                .collect();
            if factors.len() >= 2 {
                products.add(id, factors);
            }
        }
    }
    products.share(base);
    products.rebuild(graph, &reachable, max.index(), base, roots)
}

/// The factor sets of the products and the state of the greedy pairing.
#[derive(Default)]
struct Products {
    /// The node of each product.
    nodes: Vec<ExprId>,
    /// The current non-constant factors of each product (unordered).
    factors: Vec<Vec<Factor>>,
    /// The index in `nodes` of each product node.
    product_of: HashMap<ExprId, usize>,
    /// Number of products that contain both factors of a pair.
    counts: HashMap<Pair, u32>,
    /// The products that contained both factors of a pair when it was counted (a later
    /// replacement may have removed one of them: checked where used).
    occurrences: HashMap<Pair, Vec<u32>>,
    /// The components of each shared pair, in creation order.
    pairs: Vec<Pair>,
}

fn pair(a: Factor, b: Factor) -> Pair {
    if a < b {
        (a, b)
    } else {
        (b, a)
    }
}

impl Products {
    fn add(&mut self, node: ExprId, factors: Vec<Factor>) {
        let index = self.nodes.len() as u32;
        for (i, &a) in factors.iter().enumerate() {
            for &b in &factors[i + 1..] {
                self.count(pair(a, b), index);
            }
        }
        self.product_of.insert(node, self.nodes.len());
        self.nodes.push(node);
        self.factors.push(factors);
    }

    /// One more product, `product`, contains the pair `key`.
    fn count(&mut self, key: Pair, product: u32) {
        *self.counts.entry(key).or_insert(0) += 1;
        self.occurrences.entry(key).or_default().push(product);
    }

    /// One product fewer contains the pair `key` (its occurrence list is cleaned lazily).
    fn uncount(&mut self, key: Pair) {
        if let Some(count) = self.counts.get_mut(&key) {
            *count -= 1;
        }
    }

    /// The greedy pairing: the most frequent pair first (ties: smaller ids), while one
    /// occurs in two products or more.
    fn share(&mut self, base: u32) {
        let mut heap: BinaryHeap<(u32, Reverse<Pair>)> = self
            .counts
            .iter()
            .filter(|&(_, &count)| count >= 2)
            .map(|(&key, &count)| (count, Reverse(key)))
            .collect();
        while let Some((count, Reverse(key))) = heap.pop() {
            let current = self.counts.get(&key).copied().unwrap_or(0);
            if current != count {
                // stale: the pair lost occurrences since it was pushed
                if current >= 2 {
                    heap.push((current, Reverse(key)));
                }
                continue;
            }
            let shared = base + self.pairs.len() as u32;
            self.pairs.push(key);
            let (a, b) = key;
            let mut touched: Vec<Factor> = Vec::new();
            for product in self.occurrences.remove(&key).unwrap_or_default() {
                let factors = &mut self.factors[product as usize];
                if !(factors.contains(&a) && factors.contains(&b)) {
                    continue;
                }
                factors.retain(|&f| f != a && f != b);
                let others = factors.clone();
                factors.push(shared);
                for other in others {
                    self.uncount(pair(a, other));
                    self.uncount(pair(b, other));
                    self.count((other, shared), product);
                    touched.push(other);
                }
            }
            self.counts.remove(&key);
            touched.sort_unstable();
            touched.dedup();
            for other in touched {
                let new = (other, shared);
                let count = self.counts[&new];
                if count >= 2 {
                    heap.push((count, Reverse(new)));
                }
            }
        }
    }

    /// The graph nodes of the rewritten roots: every reachable node rebuilt bottom-up
    /// with its children mapped, products with their final factors.
    fn rebuild(
        &self,
        graph: &mut Graph,
        reachable: &[bool],
        max: usize,
        base: u32,
        roots: &[ExprId],
    ) -> Vec<ExprId> {
        let mut mapped: Vec<ExprId> = (0..=max).map(|i| ExprId(i as u32)).collect();
        let mut shared: Vec<Option<ExprId>> = vec![None; self.pairs.len()];
        for index in 0..=max {
            if !reachable[index] {
                continue;
            }
            let id = ExprId(index as u32);
            let node = graph.node(id).clone();
            let new = match (&node, self.product_of.get(&id)) {
                (Node::Const(_) | Node::Sym(_), _) => id,
                (Node::Mul(original), Some(&product)) => {
                    let mut factors: Vec<ExprId> = original
                        .iter()
                        .copied()
                        .filter(|&f| graph.as_const(f).is_some())
                        .collect();
                    for &factor in &self.factors[product] {
                        factors.push(self.factor(graph, factor, base, &mapped, &mut shared));
                    }
                    factors.sort_unstable();
                    match factors.len() {
                        1 => factors[0],
                        _ => graph.intern(Node::Mul(factors.into_boxed_slice())),
                    }
                }
                _ => {
                    let mut changed = false;
                    let new_node = map_children(&node, |c| {
                        let m = mapped[c.index()];
                        changed |= m != c;
                        m
                    });
                    if changed {
                        graph.intern(new_node)
                    } else {
                        id
                    }
                }
            };
            mapped[index] = new;
        }
        roots.iter().map(|r| mapped[r.index()]).collect()
    }

    /// The node of a factor: a mapped original node, or a shared pair (built on first
    /// use, its components first).
    fn factor(
        &self,
        graph: &mut Graph,
        factor: Factor,
        base: u32,
        mapped: &[ExprId],
        shared: &mut [Option<ExprId>],
    ) -> ExprId {
        if factor < base {
            return mapped[factor as usize];
        }
        let index = (factor - base) as usize;
        if let Some(id) = shared[index] {
            return id;
        }
        let (a, b) = self.pairs[index];
        let a = self.factor(graph, a, base, mapped, shared);
        let b = self.factor(graph, b, base, mapped, shared);
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        let id = graph.intern(Node::Mul(Box::new([lo, hi])));
        shared[index] = Some(id);
        id
    }
}

/// `node` with every child replaced by `child(c)`, operand order kept.
fn map_children(node: &Node, mut child: impl FnMut(ExprId) -> ExprId) -> Node {
    match node {
        Node::Const(_) | Node::Sym(_) => node.clone(),
        Node::Add(xs) => Node::Add(xs.iter().map(|&x| child(x)).collect()),
        Node::Mul(xs) => Node::Mul(xs.iter().map(|&x| child(x)).collect()),
        Node::Pow(b, e) => Node::Pow(child(*b), child(*e)),
        Node::Fn1(f, x) => Node::Fn1(*f, child(*x)),
        Node::Fn2(f, a, b) => Node::Fn2(*f, child(*a), child(*b)),
        Node::Select(cmp, xs) => Node::Select(*cmp, xs.map(child)),
    }
}
