//! Common-subexpression scheduling: from output expressions of a [`Graph`] to a
//! straight-line program, a [`Schedule`] of named temporaries followed by the outputs.
//!
//! The DAG already shares every repeated subexpression (hash-consing), so scheduling is
//! a count, not a search: a node reachable from the outputs becomes a temporary when the
//! emitted code refers to it more than once, or when inlining it would nest expressions
//! deeper than [`MAX_INLINE_DEPTH`]; every other node is inlined into its only parent.
//! Symbols and constants are never temporaries, nor are negations `-x` (a sum subtracts
//! `x` for free), and unreachable nodes are dropped.
//!
//! Each scheduled expression is stored [`Lowered`]: as the exact sequence of operations
//! the generated code performs (`x^2` as `x * x`, `x^-1` as `1.0 / x`, `x^(-1/2)` as
//! `1.0 / sqrt(x)` reusing a scheduled `sqrt(x)`, `x^-2`..`x^-4` as products of a
//! scheduled `1/x`, `x^-1` and `x^(-3/2)` as products of a scheduled `1/sqrt(x)`, a term
//! with a negative coefficient as a subtraction). [`crate::codegen`] prints that form,
//! [`Schedule::op_count`] counts it and [`Schedule::eval`] computes it, so the numbers a
//! test gets from `eval` are those of the emitted code. The lowering only reorders or
//! re-signs operations where IEEE arithmetic gives bitwise the same result (swapping the
//! two operands of the first `+` or `*` of a chain, `a + (-2 b) = a - 2 b`,
//! `(-1 a) b = -(a b)`), so a schedule evaluates exactly like [`Graph::eval_many`].
//!
//! Everything is ordered by node id (a topological order), never by hash-map iteration,
//! so the same graph and outputs always give the same schedule and the same names.

use std::collections::BTreeMap;
use std::fmt;

use crate::eval::{apply_fn1, apply_fn2, apply_pow, half_power_whole};
use crate::expr::{Cmp, ExprId, Func1, Func2, Graph, Node, SymId};
use crate::num::Num;

/// Deepest nesting of inlined operations under the top operation of one emitted
/// expression; a node that would nest deeper is named instead, which keeps expressions
/// readable and bounds the recursion of every consumer (printing, `rustc`).
pub const MAX_INLINE_DEPTH: u32 = 12;

/// Longest symbol name copied into a temporary's name hint.
const MAX_HINT_NAME_LEN: usize = 24;

/// A function called by emitted code (through the caller's math module).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MathFn {
    Fn1(Func1),
    Fn2(Func2),
    /// `sqrt(x)`, for the exponents `1/2` and `-1/2`.
    Sqrt,
    /// `pow(x, y)`, for non-integer and non-constant exponents.
    Pow,
}

impl MathFn {
    /// Name of the function in the math module (and in operation counts).
    pub fn name(self) -> &'static str {
        match self {
            MathFn::Fn1(f) => f.name(),
            MathFn::Fn2(f) => f.name(),
            MathFn::Sqrt => "sqrt",
            MathFn::Pow => "pow",
        }
    }
}

/// One term of an emitted sum: `+ value` or `- value`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SignedTerm {
    pub negative: bool,
    pub value: Lowered,
}

/// A scheduled expression as the operations emitted code performs, left to right.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Lowered {
    /// A literal.
    Const(Num),
    /// A symbol, read however the caller says.
    Sym(SymId),
    /// The temporary at this index of [`Schedule::temporaries`].
    Temp(usize),
    /// `-x`.
    Neg(Box<Lowered>),
    /// `t0 ± t1 ± ...` (at least two terms), evaluated left to right.
    Sum(Vec<SignedTerm>),
    /// `f0 * f1 * ...` (at least two factors), evaluated left to right.
    Product(Vec<Lowered>),
    /// `1.0 / x`.
    Recip(Box<Lowered>),
    /// `name(args...)`.
    Call(MathFn, Vec<Lowered>),
    /// `powi(x, n)`: an integer power, by repeated squaring like `f64::powi`.
    Powi(Box<Lowered>, i32),
    /// `if lhs <cmp> rhs { then } else { otherwise }`: `[lhs, rhs, then, otherwise]`.
    Select(Cmp, Box<[Lowered; 4]>),
}

impl Lowered {
    /// Value, given the values of the temporaries computed so far and of the symbols.
    pub fn eval(&self, temporaries: &[f64], value_of: &impl Fn(SymId) -> f64) -> f64 {
        let eval = |v: &Lowered| v.eval(temporaries, value_of);
        match self {
            Lowered::Const(c) => c.to_f64(),
            Lowered::Sym(s) => value_of(*s),
            Lowered::Temp(i) => temporaries[*i],
            Lowered::Neg(x) => -eval(x),
            Lowered::Sum(terms) => {
                let signed = |t: &SignedTerm| (t.negative, eval(&t.value));
                let (first_negative, first) = signed(&terms[0]);
                let start = if first_negative { -first } else { first };
                terms[1..].iter().map(signed).fold(
                    start,
                    |acc, (negative, v)| {
                        if negative {
                            acc - v
                        } else {
                            acc + v
                        }
                    },
                )
            }
            Lowered::Product(factors) => factors[1..]
                .iter()
                .fold(eval(&factors[0]), |acc, f| acc * eval(f)),
            Lowered::Recip(x) => 1.0 / eval(x),
            Lowered::Call(func, args) => {
                let args: Vec<f64> = args.iter().map(eval).collect();
                match func {
                    MathFn::Fn1(f) => apply_fn1(*f, args[0]),
                    MathFn::Fn2(f) => apply_fn2(*f, args[0], args[1]),
                    MathFn::Sqrt => args[0].sqrt(),
                    MathFn::Pow => apply_pow(args[0], args[1]),
                }
            }
            Lowered::Powi(x, n) => eval(x).powi(*n),
            Lowered::Select(cmp, operands) => {
                let [lhs, rhs, then, otherwise] = &**operands;
                if cmp.holds(eval(lhs), eval(rhs)) {
                    eval(then)
                } else {
                    eval(otherwise)
                }
            }
        }
    }

    /// Adds the operations of this expression (not of the temporaries it reads) to `count`.
    fn count_ops(&self, count: &mut OpCount) {
        match self {
            Lowered::Const(_) | Lowered::Sym(_) | Lowered::Temp(_) => {}
            Lowered::Neg(x) => {
                count.negs += 1;
                x.count_ops(count);
            }
            Lowered::Sum(terms) => {
                count.adds += terms.len() as u64 - 1;
                count.negs += u64::from(terms[0].negative);
                terms.iter().for_each(|t| t.value.count_ops(count));
            }
            Lowered::Product(factors) => {
                count.muls += factors.len() as u64 - 1;
                factors.iter().for_each(|f| f.count_ops(count));
            }
            Lowered::Recip(x) => {
                count.divs += 1;
                x.count_ops(count);
            }
            Lowered::Call(func, args) => {
                *count.calls.entry(func.name()).or_insert(0) += 1;
                args.iter().for_each(|a| a.count_ops(count));
            }
            Lowered::Powi(x, _) => {
                *count.calls.entry("powi").or_insert(0) += 1;
                x.count_ops(count);
            }
            Lowered::Select(_, operands) => {
                count.selects += 1;
                operands.iter().for_each(|o| o.count_ops(count));
            }
        }
    }
}

/// A named intermediate value: `let name: f64 = value;`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Temporary {
    /// The node it computes.
    pub node: ExprId,
    /// `t{n}` or `t{n}_{hint}`, unique in the schedule.
    pub name: String,
    pub value: Lowered,
}

/// One result of the schedule.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Output {
    /// The caller's name for it (a state derivative, a Jacobian entry, ...).
    pub name: String,
    /// The expression it is the value of.
    pub root: ExprId,
    pub value: Lowered,
}

/// A straight-line program: temporaries in evaluation order, then the outputs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Schedule {
    temporaries: Vec<Temporary>,
    outputs: Vec<Output>,
}

impl Schedule {
    /// The schedule computing the named `outputs` (in the given order).
    pub fn new<S: Into<String>>(
        graph: &Graph,
        outputs: impl IntoIterator<Item = (S, ExprId)>,
    ) -> Schedule {
        let outputs: Vec<(String, ExprId)> = outputs
            .into_iter()
            .map(|(name, root)| (name.into(), root))
            .collect();
        let roots: Vec<ExprId> = outputs.iter().map(|&(_, root)| root).collect();
        let nodes = temporary_nodes(graph, &roots);
        let mut lowering = Lowering {
            graph,
            temporary_of: vec![None; roots.iter().max().map_or(0, |m| m.index() + 1)],
        };
        let mut temporaries = Vec::with_capacity(nodes.len());
        for (index, &node) in nodes.iter().enumerate() {
            temporaries.push(Temporary {
                node,
                name: temporary_name(graph, index, node),
                value: lowering.definition(node),
            });
            lowering.temporary_of[node.index()] = Some(index);
        }
        let outputs = outputs
            .into_iter()
            .map(|(name, root)| Output {
                name,
                root,
                value: lowering.operand(root),
            })
            .collect();
        Schedule {
            temporaries,
            outputs,
        }
    }

    /// The schedule computing `roots`, named `out0`, `out1`, ...
    pub fn from_roots(graph: &Graph, roots: &[ExprId]) -> Schedule {
        let named = roots
            .iter()
            .enumerate()
            .map(|(i, &root)| (format!("out{i}"), root));
        Schedule::new(graph, named)
    }

    /// Temporaries in evaluation order (each reads only earlier ones).
    pub fn temporaries(&self) -> &[Temporary] {
        &self.temporaries
    }

    /// Outputs in the order they were given.
    pub fn outputs(&self) -> &[Output] {
        &self.outputs
    }

    /// Evaluates the temporaries in order, then the outputs, exactly as emitted code does.
    pub fn eval(&self, value_of: impl Fn(SymId) -> f64) -> Vec<f64> {
        let mut values = Vec::with_capacity(self.temporaries.len());
        for temporary in &self.temporaries {
            let value = temporary.value.eval(&values, &value_of);
            values.push(value);
        }
        self.outputs
            .iter()
            .map(|output| output.value.eval(&values, &value_of))
            .collect()
    }

    /// The operations the emitted code performs.
    pub fn op_count(&self) -> OpCount {
        let mut count = OpCount::default();
        let temporaries = self.temporaries.iter().map(|t| &t.value);
        let outputs = self.outputs.iter().map(|o| &o.value);
        temporaries
            .chain(outputs)
            .for_each(|v| v.count_ops(&mut count));
        count
    }
}

/// Operations of a schedule, by kind.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub adds: u64,
    pub muls: u64,
    pub divs: u64,
    /// Negations (`-x`), sign flips that are usually free.
    pub negs: u64,
    /// Comparisons with a branch (`if a < b { .. } else { .. }`).
    pub selects: u64,
    /// Function calls by name (`sin`, `sqrt`, `powi`, ...).
    pub calls: BTreeMap<&'static str, u64>,
}

impl OpCount {
    /// Number of function calls of every kind.
    pub fn call_count(&self) -> u64 {
        self.calls.values().sum()
    }

    /// Every operation, calls included.
    pub fn total(&self) -> u64 {
        self.adds + self.muls + self.divs + self.negs + self.selects + self.call_count()
    }
}

impl fmt::Display for OpCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} ops: {} add/sub, {} mul, {} div, {} neg, {} select, {} calls",
            self.total(),
            self.adds,
            self.muls,
            self.divs,
            self.negs,
            self.selects,
            self.call_count()
        )?;
        if !self.calls.is_empty() {
            let calls: Vec<String> = self
                .calls
                .iter()
                .map(|(name, n)| format!("{name} {n}"))
                .collect();
            write!(f, " ({})", calls.join(", "))?;
        }
        Ok(())
    }
}

/// How a power with a constant exponent is emitted (mirrors [`apply_pow`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum PowerForm {
    /// `x * x` (`count` copies of the base), under `1.0 / ...` if `reciprocal`.
    Repeated { count: u32, reciprocal: bool },
    /// `sqrt(x)`, or `1.0 / sqrt(x)`; the reciprocal divides by the graph's `x^(1/2)`
    /// when that is scheduled (bitwise the same).
    Sqrt { reciprocal: bool },
    /// `x * ... * x * sqrt(x)` (`whole` copies of the base), under `1.0 / ...` if
    /// `reciprocal`; the `sqrt(x)` is the graph's `x^(1/2)` when that is scheduled.
    HalfPower { whole: u32, reciprocal: bool },
    /// `powi(x, n)`.
    Powi(i32),
    /// `pow(x, e)`.
    Pow,
}

impl PowerForm {
    fn of(exponent: f64) -> PowerForm {
        if exponent.abs() == 0.5 {
            return PowerForm::Sqrt {
                reciprocal: exponent < 0.0,
            };
        }
        if let Some(whole) = half_power_whole(exponent) {
            return PowerForm::HalfPower {
                whole,
                reciprocal: exponent < 0.0,
            };
        }
        if exponent.fract() != 0.0 || exponent.abs() > 64.0 {
            return PowerForm::Pow;
        }
        let n = exponent as i32;
        match n.unsigned_abs() {
            count @ 1..=3 => PowerForm::Repeated {
                count,
                reciprocal: n < 0,
            },
            _ => PowerForm::Powi(n),
        }
    }

    /// The form of `node` if it is a power with a constant exponent.
    fn of_node(graph: &Graph, node: ExprId) -> Option<(ExprId, PowerForm)> {
        match graph.node(node) {
            Node::Pow(base, exponent) => {
                let e = graph.as_const(*exponent)?;
                Some((*base, PowerForm::of(e.to_f64())))
            }
            _ => None,
        }
    }
}

/// The graph's `base^(1/2)` when it exists with an id below `before` (so it is computed
/// first), for a half-integer power of `base` to reuse.
fn square_root_node(graph: &Graph, base: ExprId, before: ExprId) -> Option<ExprId> {
    graph.earlier_power(base, Num::rational(1, 2), before)
}

/// Calls `visit` once per reference the emitted code of `id` makes to each child (and
/// to the square root or reciprocal a power reuses, when `reachable` from the roots).
fn for_each_emitted_operand(
    graph: &Graph,
    reachable: &[bool],
    id: ExprId,
    mut visit: impl FnMut(ExprId),
) {
    if let Some((reciprocal, count)) = graph.shared_reciprocal_power(id, |e| reachable[e.index()]) {
        (0..count).for_each(|_| visit(reciprocal));
        return;
    }
    match PowerForm::of_node(graph, id) {
        Some((base, PowerForm::Repeated { count, .. })) => (0..count).for_each(|_| visit(base)),
        Some((base, PowerForm::HalfPower { whole, .. })) => {
            (0..whole).for_each(|_| visit(base));
            match square_root_node(graph, base, id).filter(|root| reachable[root.index()]) {
                Some(root) => visit(root),
                None => visit(base),
            }
        }
        Some((base, PowerForm::Sqrt { reciprocal: true })) => {
            match square_root_node(graph, base, id).filter(|root| reachable[root.index()]) {
                Some(root) => visit(root),
                None => visit(base),
            }
        }
        _ => graph.for_each_child(id, visit),
    }
}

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
fn temporary_nodes(graph: &Graph, roots: &[ExprId]) -> Vec<ExprId> {
    let Some(max) = roots.iter().max() else {
        return Vec::new();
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
    for &id in live.iter().filter(|&&id| !is_leaf(graph.node(id))) {
        let mut depth = 1;
        graph.for_each_child(id, |child| {
            depth = depth.max(inline_depth[child.index()] + 1)
        });
        let shared = uses[id.index()] > 1 && !is_negation(graph, id);
        if shared || depth > MAX_INLINE_DEPTH {
            temporaries.push(id);
        } else {
            inline_depth[id.index()] = depth;
        }
    }
    temporaries
}

/// `t{index}`, with a hint of what the node computes where one is cheap to give.
fn temporary_name(graph: &Graph, index: usize, node: ExprId) -> String {
    match name_hint(graph, node) {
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
            let what = match PowerForm::of_node(graph, node) {
                Some((_, PowerForm::Sqrt { reciprocal: false })) => "sqrt",
                Some((_, PowerForm::Sqrt { reciprocal: true })) => "rsqrt",
                Some((
                    _,
                    PowerForm::Repeated {
                        reciprocal: true, ..
                    },
                )) => "inv",
                Some((_, PowerForm::Repeated { count: 2, .. })) => "sq",
                Some((_, PowerForm::Repeated { count: 3, .. })) => "cube",
                _ => "pow",
            };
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
fn identifier_part(name: &str) -> String {
    name.chars()
        .filter(|c| c.is_ascii_alphanumeric() || *c == '_')
        .map(|c| c.to_ascii_lowercase())
        .take(MAX_HINT_NAME_LEN)
        .collect()
}

/// Lowers nodes, reading the temporaries named so far.
struct Lowering<'g> {
    graph: &'g Graph,
    temporary_of: Vec<Option<usize>>,
}

impl Lowering<'_> {
    /// A reference to `id` from a parent: its temporary, or its inlined definition.
    fn operand(&self, id: ExprId) -> Lowered {
        match self.temporary_of[id.index()] {
            Some(index) => Lowered::Temp(index),
            None => self.definition(id),
        }
    }

    /// What computes `id` from its operands.
    fn definition(&self, id: ExprId) -> Lowered {
        match self.graph.node(id) {
            Node::Const(c) => Lowered::Const(*c),
            Node::Sym(s) => Lowered::Sym(*s),
            Node::Add(terms) => self.sum(terms),
            Node::Mul(factors) => self.product(factors, false),
            Node::Pow(base, exponent) => match self.graph.as_const(*exponent) {
                Some(e) => self.power(id, *base, e),
                None => Lowered::Call(
                    MathFn::Pow,
                    vec![self.operand(*base), self.operand(*exponent)],
                ),
            },
            Node::Fn1(f, x) => Lowered::Call(MathFn::Fn1(*f), vec![self.operand(*x)]),
            Node::Fn2(f, a, b) => {
                Lowered::Call(MathFn::Fn2(*f), vec![self.operand(*a), self.operand(*b)])
            }
            Node::Select(cmp, operands) => {
                Lowered::Select(*cmp, Box::new(operands.map(|o| self.operand(o))))
            }
        }
    }

    /// `Σ terms` with negative terms subtracted; a leading negative term swaps places
    /// with a positive second one (`-a + b` is `b - a` bitwise).
    fn sum(&self, terms: &[ExprId]) -> Lowered {
        let mut signed: Vec<SignedTerm> = terms.iter().map(|&t| self.signed_term(t)).collect();
        if signed.len() >= 2 && signed[0].negative && !signed[1].negative {
            signed.swap(0, 1);
        }
        Lowered::Sum(signed)
    }

    /// A term of a sum, with its sign taken out where it is a negative constant or an
    /// inlined product with a negative coefficient.
    fn signed_term(&self, id: ExprId) -> SignedTerm {
        let inlined = self.temporary_of[id.index()].is_none();
        let positive = |value| SignedTerm {
            negative: false,
            value,
        };
        let negative = |value| SignedTerm {
            negative: true,
            value,
        };
        match self.graph.node(id) {
            Node::Const(c) if c.is_negative() => negative(Lowered::Const(-*c)),
            Node::Mul(factors) if inlined && self.has_negative_coefficient(factors) => {
                negative(self.product(factors, true))
            }
            _ => positive(self.operand(id)),
        }
    }

    fn has_negative_coefficient(&self, factors: &[ExprId]) -> bool {
        factors
            .iter()
            .any(|&f| self.graph.as_const(f).is_some_and(|c| c.is_negative()))
    }

    /// `Π factors` in operand order, negated if `negate`. A coefficient of `±1` is
    /// dropped (`-1` as a negation); a negation is absorbed by a negative coefficient;
    /// a coefficient in second place moves to the front (`x * 2` is `2 * x` bitwise).
    fn product(&self, factors: &[ExprId], negate: bool) -> Lowered {
        let mut negate = negate;
        let mut lowered = Vec::with_capacity(factors.len());
        for &factor in factors {
            let Some(c) = self.graph.as_const(factor) else {
                lowered.push(self.operand(factor));
                continue;
            };
            let mut value = c;
            if negate && value.is_negative() {
                value = -value;
                negate = false;
            }
            if (-value).is_one() {
                negate = !negate;
            } else if !value.is_one() {
                lowered.push(Lowered::Const(value));
            }
        }
        if lowered.len() >= 2 && matches!(lowered[1], Lowered::Const(_)) {
            lowered.swap(0, 1);
        }
        let body = match lowered.len() {
            0 => Lowered::Const(Num::int(1)),
            1 => lowered.remove(0),
            _ => Lowered::Product(lowered),
        };
        match (negate, body) {
            (false, body) => body,
            (true, Lowered::Const(c)) => Lowered::Const(-c),
            (true, body) => Lowered::Neg(Box::new(body)),
        }
    }

    /// `base ^ exponent` (node `id`) for a constant exponent.
    fn power(&self, id: ExprId, base: ExprId, exponent: Num) -> Lowered {
        // a reachable reciprocal is used at least twice, hence scheduled
        let scheduled = |e: ExprId| self.temporary_of[e.index()].is_some();
        if let Some((reciprocal, count)) = self.graph.shared_reciprocal_power(id, scheduled) {
            return Lowered::Product(vec![self.operand(reciprocal); count as usize]);
        }
        let base_value = self.operand(base);
        let (value, reciprocal) = match PowerForm::of(exponent.to_f64()) {
            PowerForm::Repeated { count, reciprocal } => {
                let value = match count {
                    1 => base_value,
                    _ => Lowered::Product(vec![base_value; count as usize]),
                };
                (value, reciprocal)
            }
            PowerForm::Sqrt { reciprocal } => {
                let scheduled_root = reciprocal
                    .then(|| square_root_node(self.graph, base, id))
                    .flatten()
                    .and_then(|root| self.temporary_of[root.index()]);
                match scheduled_root {
                    Some(index) => (Lowered::Temp(index), true),
                    None => (Lowered::Call(MathFn::Sqrt, vec![base_value]), reciprocal),
                }
            }
            PowerForm::HalfPower { whole, reciprocal } => {
                let scheduled_root = square_root_node(self.graph, base, id)
                    .and_then(|root| self.temporary_of[root.index()]);
                let root = match scheduled_root {
                    Some(index) => Lowered::Temp(index),
                    None => Lowered::Call(MathFn::Sqrt, vec![base_value.clone()]),
                };
                let mut factors = vec![base_value; whole as usize];
                factors.push(root);
                (Lowered::Product(factors), reciprocal)
            }
            PowerForm::Powi(n) => (Lowered::Powi(Box::new(base_value), n), false),
            PowerForm::Pow => {
                let args = vec![base_value, Lowered::Const(exponent)];
                (Lowered::Call(MathFn::Pow, args), false)
            }
        };
        if reciprocal {
            Lowered::Recip(Box::new(value))
        } else {
            value
        }
    }
}
