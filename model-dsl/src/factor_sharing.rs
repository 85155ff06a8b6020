//! Factor sharing: rewrites of the roots of a schedule in which factor pairs that many
//! products have in common are multiplied once, and factors that terms of a sum have in
//! common multiply their sum.
//!
//! The canonical [`Graph::mul`] flattens products into one `Mul` node with sorted
//! factors, so no node is a part of a product: `a b c d` and `a b c e` share nothing,
//! and the derivative of an `n`-factor product (a sum of `n` products of `n - 1` factors
//! each, one set of terms per differentiation variable) recomputes every cofactor in
//! every term. [`share_products`] is a Re-Pair-style pass over the factor sets of the
//! `Mul` nodes reachable from the roots: it repeatedly takes the pair of factors that
//! occurs in the most products (at least two), builds `Mul[a, b]` once, and replaces the
//! pair by that node in every product that contains both; pair counts are kept up to
//! date incrementally (a replacement in a product of `k` factors touches `3 (k - 2)`
//! counts) and the next pair comes from a max-heap with lazy deletion, so the pass costs
//! about the sum of `k²` over the products, not a recount per step. Ties go to the pair
//! with the smaller ids, so the result is deterministic.
//!
//! Numeric coefficients are left out of the pairing and stay factors of the product they
//! were in, so their lowering (`-x`, `a - 2 b`, see [`crate::cse`]) is unchanged.
//!
//! [`share_sum_factors`], run after it, is the same idea for sums: terms with a factor in
//! common are added before they are multiplied by it, `f x + f y = f (x + y)` (greedily
//! by the factor most terms of the sum have, then again inside), where the products are
//! computed for that sum alone. Code generation applies both, products first: pairs
//! shared across many products save more than a factor taken out of one sum, and taking
//! factors out first would split the products whose cofactors the pairs share (on the
//! HMMWV's `jacobian_x`, products then sums is the shortest of the three orders).
//!
//! The rewritten nodes are **not canonical**: a `Mul` may have a `Mul` factor (a shared
//! pair, `f (x + y)` with a negative sign), the factors of a rewritten product are no
//! longer those the constructors would choose, and the terms of a rewritten sum keep
//! their places rather than their id order. They are interned directly, bypassing the
//! constructors, and only [`crate::cse::Schedule`] and code generation may see them:
//! building on them with the canonical constructors would flatten them again, and other
//! passes assume canonical form. Nodes that contain nothing rewritten keep their ids.
//!
//! The rewrites re-associate products, `a b c = (a b) c`, and distribute, `f x + f y =
//! f (x + y)`, which is exact in real arithmetic but not in floating point: the
//! rewritten roots evaluate to the originals up to rounding (a few ulp per operation,
//! more where a sum cancels), not bitwise.

use std::cmp::Reverse;
use std::collections::hash_map::Entry;
use std::collections::{BinaryHeap, HashMap};
use std::hash::{BuildHasherDefault, Hasher};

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
    share_products_traced(graph, roots).roots
}

/// Roots rewritten by a pass, with what each node below them became.
#[derive(Clone, Debug, Default)]
pub struct Rewritten {
    pub roots: Vec<ExprId>,
    /// `image[i]` is the rewrite of node `i` (for every node up to the largest root
    /// that the roots reach; the others map to themselves).
    pub image: Vec<ExprId>,
}

/// [`share_products`] with the image of every node.
pub fn share_products_traced(graph: &mut Graph, roots: &[ExprId]) -> Rewritten {
    let Some(max) = roots.iter().max() else {
        return Rewritten::default();
    };
    let base = u32::try_from(graph.len()).expect("expression arena overflow");
    let reachable = graph.reachable(roots);
    let mut found = Vec::new();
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
                found.push((id, factors));
            }
        }
    }
    let mut products = Products::default();
    let pairs: usize = found.iter().map(|(_, f)| f.len() * (f.len() - 1) / 2).sum();
    products.pairs_in.reserve(pairs);
    products.product_of.reserve(found.len());
    for (id, factors) in found {
        products.add(id, factors);
    }
    products.share(base);
    products.rebuild(graph, &reachable, max.index(), base, roots)
}

/// A hash map keyed by small integers, with FxHash's multiply-rotate instead of SipHash:
/// the pass hashes every factor pair of every product (thousands in the HMMWV's
/// `jacobian_x`, several times each), and the keys are ids, not adversarial input.
type IdMap<K, V> = HashMap<K, V, BuildHasherDefault<IdHasher>>;

#[derive(Default)]
struct IdHasher(u64);

impl Hasher for IdHasher {
    fn write(&mut self, bytes: &[u8]) {
        bytes.iter().for_each(|&b| self.add(u64::from(b)));
    }

    fn write_u32(&mut self, n: u32) {
        self.add(u64::from(n));
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

impl IdHasher {
    fn add(&mut self, n: u64) {
        self.0 = (self.0.rotate_left(5) ^ n).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

/// The products that contain a pair.
struct Occurrences {
    /// How many products contain both factors now.
    count: u32,
    /// The products that contained both when they were counted (a later replacement
    /// may have removed one of them: checked where used). Most pairs occur once, so the
    /// first is kept apart from the allocated rest.
    first: u32,
    more: Vec<u32>,
}

/// The factor sets of the products and the state of the greedy pairing.
#[derive(Default)]
struct Products {
    /// The node of each product.
    nodes: Vec<ExprId>,
    /// The current non-constant factors of each product (unordered).
    factors: Vec<Vec<Factor>>,
    /// The index in `nodes` of each product node.
    product_of: IdMap<ExprId, usize>,
    /// The products of each pair.
    pairs_in: IdMap<Pair, Occurrences>,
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
        match self.pairs_in.entry(key) {
            Entry::Occupied(mut entry) => {
                let occurrences = entry.get_mut();
                occurrences.count += 1;
                occurrences.more.push(product);
            }
            Entry::Vacant(entry) => {
                entry.insert(Occurrences {
                    count: 1,
                    first: product,
                    more: Vec::new(),
                });
            }
        }
    }

    /// One product fewer contains the pair `key` (its occurrences are cleaned lazily).
    fn uncount(&mut self, key: Pair) {
        if let Some(occurrences) = self.pairs_in.get_mut(&key) {
            occurrences.count -= 1;
        }
    }

    fn count_of(&self, key: Pair) -> u32 {
        self.pairs_in.get(&key).map_or(0, |o| o.count)
    }

    /// The greedy pairing: the most frequent pair first (ties: smaller ids), while one
    /// occurs in two products or more.
    fn share(&mut self, base: u32) {
        let mut heap: BinaryHeap<(u32, Reverse<Pair>)> = self
            .pairs_in
            .iter()
            .filter(|(_, o)| o.count >= 2)
            .map(|(&key, o)| (o.count, Reverse(key)))
            .collect();
        while let Some((count, Reverse(key))) = heap.pop() {
            let current = self.count_of(key);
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
            let Some(occurrences) = self.pairs_in.remove(&key) else {
                continue;
            };
            let mut touched: Vec<Factor> = Vec::new();
            for product in std::iter::once(occurrences.first).chain(occurrences.more) {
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
            touched.sort_unstable();
            touched.dedup();
            for other in touched {
                let new = (other, shared);
                let count = self.count_of(new);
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
    ) -> Rewritten {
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
        Rewritten {
            roots: roots.iter().map(|r| mapped[r.index()]).collect(),
            image: mapped,
        }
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

/// Roots equivalent to `roots` (up to rounding) in which the terms of a sum that have a
/// factor in common are summed before they are multiplied by it: `f x + f y + z` is
/// `f (x + y) + z`, greedily by the factor most terms have, then again inside.
///
/// Only products computed for this sum alone are taken apart (a term the emitted code
/// needs elsewhere is computed anyway); numeric coefficients stay with their terms. Like
/// [`share_products`], the result is for scheduling only.
pub fn share_sum_factors(graph: &mut Graph, roots: &[ExprId]) -> Vec<ExprId> {
    share_sum_factors_traced(graph, roots).roots
}

/// [`share_sum_factors`] with the image of every node.
pub fn share_sum_factors_traced(graph: &mut Graph, roots: &[ExprId]) -> Rewritten {
    let Some(max) = roots.iter().max() else {
        return Rewritten::default();
    };
    let reachable = graph.reachable(roots);
    let mut uses = vec![0u32; max.index() + 1];
    for root in roots {
        uses[root.index()] += 1;
    }
    for index in 0..=max.index() {
        if reachable[index] {
            graph.for_each_child(ExprId(index as u32), |c| uses[c.index()] += 1);
        }
    }
    let mut mapped: Vec<ExprId> = (0..=max.index()).map(|i| ExprId(i as u32)).collect();
    for index in 0..=max.index() {
        if !reachable[index] {
            continue;
        }
        let id = ExprId(index as u32);
        let node = graph.node(id).clone();
        let new = match &node {
            Node::Const(_) | Node::Sym(_) => id,
            Node::Add(terms) => {
                // a term is taken apart if this sum is its only use
                let terms: Vec<(ExprId, bool)> = terms
                    .iter()
                    .map(|&t| (mapped[t.index()], uses[t.index()] == 1))
                    .collect();
                factor_sum(graph, terms, &uses)
            }
            _ => {
                let new_node = map_children(&node, |c| mapped[c.index()]);
                if new_node == node {
                    id
                } else {
                    graph.intern(new_node)
                }
            }
        };
        mapped[index] = new;
    }
    Rewritten {
        roots: roots.iter().map(|r| mapped[r.index()]).collect(),
        image: mapped,
    }
}

/// The sum of `terms` with common factors taken out of the terms marked free (products
/// computed for this sum only).
fn factor_sum(graph: &mut Graph, mut terms: Vec<(ExprId, bool)>, uses: &[u32]) -> ExprId {
    while let Some(common) = most_common_factor(graph, &terms) {
        let mut rests = Vec::new();
        let mut position = None;
        let mut kept = Vec::with_capacity(terms.len());
        for &(term, free) in &terms {
            let factors = match graph.node(term) {
                Node::Mul(factors) if free && factors.contains(&common) => factors.clone(),
                _ => {
                    kept.push((term, free));
                    continue;
                }
            };
            position.get_or_insert(kept.len());
            let rest: Vec<ExprId> = factors.iter().copied().filter(|&f| f != common).collect();
            let rest = match rest.len() {
                1 => rest[0],
                _ => graph.intern(Node::Mul(rest.into_boxed_slice())),
            };
            rests.push(rest);
        }
        // `-(f x) - (f y)` is `-(f (x + y))`, not `f (-x - y)`: an all-negative sum
        // costs a negation, a negated term in a sum is a subtraction
        let negated = rests.iter().all(|&rest| is_negative(graph, rest));
        if negated {
            for rest in &mut rests {
                *rest = negate(graph, *rest);
            }
        }
        // a rest the roots compute anyway (it has another use) stays whole
        let rests = rests
            .into_iter()
            .map(|rest| (rest, uses.get(rest.index()).is_none_or(|&n| n == 0)))
            .collect();
        let inner = factor_sum(graph, rests, uses);
        let mut factors = vec![common, inner];
        if negated {
            factors.push(graph.int(-1));
        }
        factors.sort_unstable();
        let product = graph.intern(Node::Mul(factors.into_boxed_slice()));
        kept.insert(position.unwrap_or(kept.len()), (product, false));
        terms = kept;
    }
    match terms.len() {
        1 => terms[0].0,
        _ => graph.intern(Node::Add(terms.iter().map(|&(t, _)| t).collect())),
    }
}

/// The non-constant factor that the most free product terms have (at least two; ties:
/// the smaller id).
fn most_common_factor(graph: &Graph, terms: &[(ExprId, bool)]) -> Option<ExprId> {
    let mut counts: IdMap<ExprId, u32> = IdMap::default();
    for &(term, free) in terms {
        if let (Node::Mul(factors), true) = (graph.node(term), free) {
            for &f in factors.iter() {
                if graph.as_const(f).is_none() {
                    *counts.entry(f).or_insert(0) += 1;
                }
            }
        }
    }
    counts
        .into_iter()
        .filter(|&(_, n)| n >= 2)
        .max_by_key(|&(f, n)| (n, Reverse(f)))
        .map(|(f, _)| f)
}

/// Whether `term` is a negative constant or a product with a negative coefficient.
fn is_negative(graph: &Graph, term: ExprId) -> bool {
    let negative = |t: ExprId| graph.as_const(t).is_some_and(|c| c.is_negative());
    match graph.node(term) {
        Node::Mul(factors) => factors.iter().any(|&f| negative(f)),
        _ => negative(term),
    }
}

/// `-term` for a term of [`is_negative`]: its coefficient negated (dropped where it
/// becomes one).
fn negate(graph: &mut Graph, term: ExprId) -> ExprId {
    if let Some(c) = graph.as_const(term) {
        return graph.num(-c);
    }
    let Node::Mul(factors) = graph.node(term).clone() else {
        unreachable!("a negative term is a constant or a product");
    };
    let mut negated = Vec::with_capacity(factors.len());
    for &f in factors.iter() {
        match graph.as_const(f) {
            Some(c) if (-c).is_one() => {}
            Some(c) => negated.push(graph.num(-c)),
            None => negated.push(f),
        }
    }
    negated.sort_unstable();
    match negated.len() {
        1 => negated[0],
        _ => graph.intern(Node::Mul(negated.into_boxed_slice())),
    }
}
