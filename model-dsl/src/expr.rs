//! The hash-consed expression DAG: an append-only arena of [`Node`]s addressed by
//! copyable [`ExprId`]s, and the symbol table.
//!
//! Invariants (relied on by every other module):
//! - structurally equal nodes are one node, so structural equality is id equality;
//! - children always have smaller ids than their parents, so increasing id order is a
//!   valid evaluation order (egg's `RecExpr` rule);
//! - nodes are only created through the canonicalising constructors of
//!   [`crate::simplify`], so `a + b` and `b + a` are the same id; the one exception is
//!   [`crate::factor_sharing`], whose nested products and factored sums only scheduling
//!   and code generation see.

use std::collections::HashMap;
use std::fmt;

use crate::num::Num;

/// Handle of a node in a [`Graph`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ExprId(pub(crate) u32);

impl ExprId {
    /// Position in the arena (also a topological order).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Handle of a symbol in a [`Graph`]'s symbol table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SymId(pub(crate) u32);

impl SymId {
    /// Position in the symbol table.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// What a symbol stands for; decides how generated code reads it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SymKind {
    /// A model parameter (read from the params struct).
    Param,
    /// An external input (steer angle, road height, torque).
    Input,
    /// A generalized coordinate q.
    Coord,
    /// A generalized speed u.
    Speed,
    /// The time derivative u̇ of a generalized speed (appears while deriving).
    SpeedRate,
    /// Time.
    Time,
    /// A named intermediate or a free symbol of a function body.
    Intermediate,
    /// A parameter-only subexpression that generated code computes once per parameter
    /// set ([`crate::invariants`]).
    Invariant,
}

/// A named symbol.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Symbol {
    pub name: String,
    pub kind: SymKind,
}

/// Unary elementary functions. `sqrt` is `Pow(x, 1/2)` so that powers collect.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func1 {
    Sin,
    Cos,
    Tan,
    Atan,
    Exp,
    Ln,
    Abs,
    Tanh,
    Sign,
}

impl Func1 {
    /// Rust / libm name of the function.
    pub fn name(self) -> &'static str {
        match self {
            Func1::Sin => "sin",
            Func1::Cos => "cos",
            Func1::Tan => "tan",
            Func1::Atan => "atan",
            Func1::Exp => "exp",
            Func1::Ln => "ln",
            Func1::Abs => "abs",
            Func1::Tanh => "tanh",
            Func1::Sign => "sign",
        }
    }

    /// Every unary function, for tests and parsers.
    pub const ALL: [Func1; 9] = [
        Func1::Sin,
        Func1::Cos,
        Func1::Tan,
        Func1::Atan,
        Func1::Exp,
        Func1::Ln,
        Func1::Abs,
        Func1::Tanh,
        Func1::Sign,
    ];
}

/// Binary functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func2 {
    /// `atan2(y, x)`.
    Atan2,
    Min,
    Max,
}

impl Func2 {
    pub fn name(self) -> &'static str {
        match self {
            Func2::Atan2 => "atan2",
            Func2::Min => "min",
            Func2::Max => "max",
        }
    }
}

/// Comparison of a piecewise [`Node::Select`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Cmp {
    Lt,
    Le,
    Gt,
    Ge,
}

impl Cmp {
    pub fn holds(self, lhs: f64, rhs: f64) -> bool {
        match self {
            Cmp::Lt => lhs < rhs,
            Cmp::Le => lhs <= rhs,
            Cmp::Gt => lhs > rhs,
            Cmp::Ge => lhs >= rhs,
        }
    }

    pub fn symbol(self) -> &'static str {
        match self {
            Cmp::Lt => "<",
            Cmp::Le => "<=",
            Cmp::Gt => ">",
            Cmp::Ge => ">=",
        }
    }
}

/// One node of the DAG. Operands of `Add` and `Mul` are sorted by id and unique.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    Const(Num),
    Sym(SymId),
    Add(Box<[ExprId]>),
    Mul(Box<[ExprId]>),
    /// `base ^ exponent`.
    Pow(ExprId, ExprId),
    Fn1(Func1, ExprId),
    Fn2(Func2, ExprId, ExprId),
    /// `if lhs <cmp> rhs { then } else { otherwise }`: `[lhs, rhs, then, otherwise]`.
    Select(Cmp, [ExprId; 4]),
}

/// The arena: nodes, their hash-cons index, and the symbol table.
#[derive(Clone, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Node, ExprId>,
    symbols: Vec<Symbol>,
    symbol_index: HashMap<String, SymId>,
    pub(crate) derivative_memo: HashMap<(ExprId, SymId), ExprId>,
    /// The definition of each [`SymKind::Invariant`] symbol, for questions about its
    /// value (such as its sign) that its symbol alone cannot answer.
    invariant_definitions: HashMap<SymId, ExprId>,
}

impl Graph {
    pub fn new() -> Graph {
        Graph::default()
    }

    /// Number of nodes in the arena.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The id of the node at arena position `index` (ids are dense, in creation order,
    /// so `0..len()` is a topological order).
    pub fn id_at(&self, index: usize) -> ExprId {
        assert!(index < self.nodes.len(), "no node at {index}");
        ExprId(index as u32)
    }

    /// The node behind an id.
    pub fn node(&self, id: ExprId) -> &Node {
        &self.nodes[id.index()]
    }

    /// Calls `visit` with every child id of `id`.
    pub fn for_each_child(&self, id: ExprId, mut visit: impl FnMut(ExprId)) {
        match self.node(id) {
            Node::Const(_) | Node::Sym(_) => {}
            Node::Add(xs) | Node::Mul(xs) => xs.iter().copied().for_each(visit),
            Node::Pow(a, b) | Node::Fn2(_, a, b) => {
                visit(*a);
                visit(*b);
            }
            Node::Fn1(_, a) => visit(*a),
            Node::Select(_, xs) => xs.iter().copied().for_each(visit),
        }
    }

    /// The child ids of `id` as a vector (operand order).
    pub fn children(&self, id: ExprId) -> Vec<ExprId> {
        let mut res = Vec::new();
        self.for_each_child(id, |c| res.push(c));
        res
    }

    /// The id of `node` if the arena holds it (nothing is added).
    pub(crate) fn lookup(&self, node: &Node) -> Option<ExprId> {
        self.index.get(node).copied()
    }

    /// Interns a node that is already canonical. Only `simplify` calls this, and
    /// `factor_sharing` for the non-canonical nodes it builds for scheduling.
    pub(crate) fn intern(&mut self, node: Node) -> ExprId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = ExprId(u32::try_from(self.nodes.len()).expect("expression arena overflow"));
        self.nodes.push(node.clone());
        self.index.insert(node, id);
        id
    }

    /// The constant `value` (exact when it is a small integer or simple fraction).
    pub fn constant(&mut self, value: f64) -> ExprId {
        self.num(Num::from_f64(value))
    }

    /// The constant `n`.
    pub fn num(&mut self, n: Num) -> ExprId {
        self.intern(Node::Const(n))
    }

    /// The integer constant `n`.
    pub fn int(&mut self, n: i64) -> ExprId {
        self.num(Num::int(n))
    }

    /// Declares (or finds) the symbol `name`; returns its expression.
    ///
    /// Names are unique: asking again for a known name returns the existing symbol,
    /// whatever `kind` says (callers check kinds where it matters).
    pub fn symbol(&mut self, name: &str, kind: SymKind) -> ExprId {
        let sym = self.symbol_id(name, kind);
        self.intern(Node::Sym(sym))
    }

    /// Declares (or finds) the symbol `name` and returns its symbol id.
    pub fn symbol_id(&mut self, name: &str, kind: SymKind) -> SymId {
        if let Some(&sym) = self.symbol_index.get(name) {
            return sym;
        }
        let sym = SymId(u32::try_from(self.symbols.len()).expect("symbol table overflow"));
        self.symbols.push(Symbol {
            name: name.to_owned(),
            kind,
        });
        self.symbol_index.insert(name.to_owned(), sym);
        sym
    }

    /// The expression of a known symbol.
    pub fn sym(&mut self, sym: SymId) -> ExprId {
        self.intern(Node::Sym(sym))
    }

    /// Looks a symbol up by name.
    pub fn find_symbol(&self, name: &str) -> Option<SymId> {
        self.symbol_index.get(name).copied()
    }

    /// Symbol metadata.
    pub fn symbol_info(&self, sym: SymId) -> &Symbol {
        &self.symbols[sym.index()]
    }

    /// Records that invariant symbol `sym` stands for `definition`.
    pub(crate) fn define_invariant(&mut self, sym: SymId, definition: ExprId) {
        self.invariant_definitions.insert(sym, definition);
    }

    /// What invariant symbol `sym` stands for, if it is one.
    pub(crate) fn invariant_definition(&self, sym: SymId) -> Option<ExprId> {
        self.invariant_definitions.get(&sym).copied()
    }

    /// All symbols, in declaration order.
    pub fn symbols(&self) -> impl Iterator<Item = (SymId, &Symbol)> {
        self.symbols
            .iter()
            .enumerate()
            .map(|(i, s)| (SymId(i as u32), s))
    }

    /// `Some(c)` if `id` is a constant.
    pub fn as_const(&self, id: ExprId) -> Option<Num> {
        match self.node(id) {
            Node::Const(c) => Some(*c),
            _ => None,
        }
    }

    /// `Some(sym)` if `id` is a symbol.
    pub fn as_symbol(&self, id: ExprId) -> Option<SymId> {
        match self.node(id) {
            Node::Sym(s) => Some(*s),
            _ => None,
        }
    }

    pub fn is_zero(&self, id: ExprId) -> bool {
        self.as_const(id).is_some_and(Num::is_zero)
    }

    pub fn is_one(&self, id: ExprId) -> bool {
        self.as_const(id).is_some_and(Num::is_one)
    }

    /// The nodes reachable from `roots` that `skip` does not exclude, children before
    /// parents (ascending ids). The search stops at skipped nodes, so its cost is the size
    /// of the part of the graph not yet processed, not of the whole arena.
    pub fn postorder(&self, roots: &[ExprId], skip: impl Fn(ExprId) -> bool) -> Vec<ExprId> {
        let mut seen: std::collections::HashSet<ExprId> = std::collections::HashSet::new();
        let mut stack: Vec<ExprId> = roots.iter().copied().filter(|&r| !skip(r)).collect();
        let mut res = Vec::new();
        while let Some(id) = stack.pop() {
            if !seen.insert(id) {
                continue;
            }
            res.push(id);
            self.for_each_child(id, |c| {
                if !seen.contains(&c) && !skip(c) {
                    stack.push(c);
                }
            });
        }
        res.sort_unstable();
        res
    }

    /// Marks every node reachable from `roots` (a dense bitmap over the arena).
    pub fn reachable(&self, roots: &[ExprId]) -> Vec<bool> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<ExprId> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            self.for_each_child(id, |c| {
                if !seen[c.index()] {
                    stack.push(c);
                }
            });
        }
        seen
    }

    /// Whether `id` depends on the symbol `sym`.
    pub fn depends_on(&self, id: ExprId, sym: SymId) -> bool {
        let seen = self.reachable(&[id]);
        seen.iter()
            .enumerate()
            .any(|(i, &r)| r && matches!(self.nodes[i], Node::Sym(s) if s == sym))
    }

    /// The symbols `id` depends on, sorted by symbol id.
    pub fn free_symbols(&self, roots: &[ExprId]) -> Vec<SymId> {
        let seen = self.reachable(roots);
        let mut res: Vec<SymId> = seen
            .iter()
            .enumerate()
            .filter_map(|(i, &r)| match (&self.nodes[i], r) {
                (Node::Sym(s), true) => Some(*s),
                _ => None,
            })
            .collect();
        res.sort();
        res
    }

    /// Number of nodes in the tree of `id` when shared subexpressions are counted once per
    /// use (what a naive printer would emit), saturating at `u64::MAX`.
    pub fn tree_size(&self, id: ExprId) -> u64 {
        let mut sizes: HashMap<ExprId, u64> = HashMap::new();
        let seen = self.reachable(&[id]);
        for (i, &r) in seen.iter().enumerate() {
            if !r {
                continue;
            }
            let node_id = ExprId(i as u32);
            let mut size = 1u64;
            self.for_each_child(node_id, |c| size = size.saturating_add(sizes[&c]));
            sizes.insert(node_id, size);
        }
        sizes[&id]
    }
}

impl fmt::Debug for Graph {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Graph")
            .field("nodes", &self.nodes.len())
            .field("symbols", &self.symbols.len())
            .finish()
    }
}
