//! Common-subexpression scheduling: from output expressions of a [`Graph`] to a
//! program without loops, a [`Schedule`]: a body of named temporaries (`let`s and `if`
//! blocks) followed by the outputs.
//!
//! The DAG already shares every repeated subexpression (hash-consing), so scheduling is
//! a count, not a search: a node reachable from the outputs becomes a temporary when the
//! emitted code refers to it more than once, or when inlining it would nest expressions
//! deeper than [`MAX_INLINE_DEPTH`]; every other node is inlined into its only parent.
//! Symbols and constants are never temporaries, nor are negations `-x` (a sum subtracts
//! `x` for free), and unreachable nodes are dropped.
//!
//! Selects are lazy. The selects with one condition (same [`Cmp`], same `lhs` and `rhs`
//! nodes) become one `if` block binding them all, `let (a, b) = if lhs < rhs { ..; (a1,
//! b1) } else { ..; (a2, b2) };`, and a temporary whose every use (transitively, from
//! the outputs) lies under one side of that condition is computed inside that side; what
//! both sides or anything else uses stays outside, before the block. The same rule
//! applies inside a side, so a select used on one side only forms its own block there.
//! A condition gets a block only if some temporary would be computed inside it (its
//! selects are then named, even if used once); others stay ordinary, possibly inlined,
//! `if` expressions. Selects of one condition share a block unless one depends on
//! another through something outside the block; a later block of the same condition
//! takes it then. Blocks and temporaries are ordered topologically, by node id where
//! dependencies allow, each block as early as its inputs allow.
//!
//! Each scheduled expression is stored [`Lowered`]: as the exact sequence of operations
//! the generated code performs (`x^2` as `x * x`, `x^-1` as `1.0 / x`, `x^(-1/2)` as
//! `1.0 / sqrt(x)` reusing a scheduled `sqrt(x)`, `x^-2`..`x^-4` as products of a
//! scheduled `1/x`, `x^-1` and `x^(-3/2)` as products of a scheduled `1/sqrt(x)`, a term
//! with a negative coefficient as a subtraction). [`crate::codegen`] prints that form,
//! [`Schedule::op_count`] counts it (every operation written, both sides of a branch;
//! [`Schedule::unconditional_op_count`] and [`Schedule::longest_path_op_count`] count
//! what every call and the most expensive call perform) and [`Schedule::eval`] computes
//! it, running only the side of a block its condition selects, so the numbers a test
//! gets from `eval` are those of the emitted code. The lowering only reorders or
//! re-signs operations where IEEE arithmetic gives bitwise the same result (swapping the
//! two operands of the first `+` or `*` of a chain, `a + (-2 b) = a - 2 b`,
//! `(-1 a) b = -(a b)`), and evaluation has no side effects, so computing a value inside
//! a branch or before it gives the same bits: a schedule evaluates exactly like
//! [`Graph::eval_many`].
//!
//! Nothing is ordered by hash-map iteration (node ids, sorted maps), so the same graph
//! and outputs always give the same schedule and the same names. Temporaries are
//! numbered in node-id order, wherever the body computes them.

use std::cmp::Reverse;
use std::collections::{BTreeMap, BTreeSet, BinaryHeap};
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
        self.eval_with(&|i| temporaries[i], value_of)
    }

    /// Value, reading temporary `i` as `temporary(i)`.
    fn eval_with(
        &self,
        temporary: &impl Fn(usize) -> f64,
        value_of: &impl Fn(SymId) -> f64,
    ) -> f64 {
        let eval = |v: &Lowered| v.eval_with(temporary, value_of);
        match self {
            Lowered::Const(c) => c.to_f64(),
            Lowered::Sym(s) => value_of(*s),
            Lowered::Temp(i) => temporary(*i),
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

    /// Adds the operations of this expression (not of the temporaries it reads) to `count`:
    /// every operation, or for a select only those of the side `paths` says.
    fn count_ops(&self, count: &mut OpCount, paths: Paths) {
        let count_ops = |v: &Lowered, count: &mut OpCount| v.count_ops(count, paths);
        match self {
            Lowered::Const(_) | Lowered::Sym(_) | Lowered::Temp(_) => {}
            Lowered::Neg(x) => {
                count.negs += 1;
                count_ops(x, count);
            }
            Lowered::Sum(terms) => {
                count.adds += terms.len() as u64 - 1;
                count.negs += u64::from(terms[0].negative);
                terms.iter().for_each(|t| count_ops(&t.value, count));
            }
            Lowered::Product(factors) => {
                count.muls += factors.len() as u64 - 1;
                factors.iter().for_each(|f| count_ops(f, count));
            }
            Lowered::Recip(x) => {
                count.divs += 1;
                count_ops(x, count);
            }
            Lowered::Call(func, args) => {
                *count.calls.entry(func.name()).or_insert(0) += 1;
                args.iter().for_each(|a| count_ops(a, count));
            }
            Lowered::Powi(x, _) => {
                *count.calls.entry("powi").or_insert(0) += 1;
                count_ops(x, count);
            }
            Lowered::Select(_, operands) => {
                let [lhs, rhs, then, otherwise] = &**operands;
                count.selects += 1;
                count_ops(lhs, count);
                count_ops(rhs, count);
                paths.add_sides(
                    count,
                    |side| count_ops(then, side),
                    |side| count_ops(otherwise, side),
                );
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

/// One statement of a schedule's body.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Step {
    /// `let name: f64 = value;` for the temporary at this index of
    /// [`Schedule::temporaries`].
    Let(usize),
    /// The selects of one condition, computed together.
    Branch(Branch),
}

/// `let (r0, r1, ..) = if lhs <cmp> rhs { then..; (a0, a1, ..) } else { otherwise..;
/// (b0, b1, ..) };`: the selects of one condition as one `if` block, with the temporaries
/// only one side needs computed inside that side.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Branch {
    pub cmp: Cmp,
    pub lhs: Lowered,
    pub rhs: Lowered,
    /// Steps run when the condition holds, before the results' `then` values.
    pub then: Vec<Step>,
    /// Steps run when it does not, before the results' `otherwise` values.
    pub otherwise: Vec<Step>,
    /// The select temporaries the block binds, in index order.
    pub results: Vec<BranchResult>,
}

/// A select temporary bound by a [`Branch`], with its value on either side.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BranchResult {
    /// Index in [`Schedule::temporaries`].
    pub temporary: usize,
    pub then: Lowered,
    pub otherwise: Lowered,
}

/// A program without loops: a body of `let` statements and `if` blocks computing the
/// temporaries, then the outputs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Schedule {
    temporaries: Vec<Temporary>,
    body: Vec<Step>,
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
        // First with every select named, to find the conditions worth a block: those
        // with a temporary that only one side needs. Then with only their selects named
        // (the others stay inlined where they are used once).
        let every_select = |id: ExprId| select_key(graph, id).is_some();
        let trial = Program::new(graph, &outputs, every_select);
        let keys = trial.keys_worth_a_block();
        // without such conditions and with every select named anyway, no block forms
        // and the trial is the schedule
        let program = if keys.is_empty() && !trial.named_any {
            trial
        } else {
            let grouped = |id: ExprId| select_key(graph, id).is_some_and(|k| keys.contains(&k));
            Program::new(graph, &outputs, grouped)
        };
        let body = program.body();
        Schedule {
            temporaries: program.temporaries,
            body,
            outputs: program.outputs,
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

    /// Every temporary, in node-id order (the order their names are numbered in; each
    /// reads only earlier ones). [`Schedule::body`] says where each is computed.
    pub fn temporaries(&self) -> &[Temporary] {
        &self.temporaries
    }

    /// The statements computing the temporaries, in evaluation order.
    pub fn body(&self) -> &[Step] {
        &self.body
    }

    /// Outputs in the order they were given.
    pub fn outputs(&self) -> &[Output] {
        &self.outputs
    }

    /// Evaluates the body, then the outputs, exactly as emitted code does: an `if` block
    /// runs only the side its condition selects, and the temporaries computed inside a
    /// side are gone after the block.
    ///
    /// # Panics
    /// If the body reads a temporary outside the scope it is computed in (a scheduling
    /// bug: the emitted code would not compile).
    pub fn eval(&self, value_of: impl Fn(SymId) -> f64) -> Vec<f64> {
        let mut values = vec![None; self.temporaries.len()];
        self.run(&self.body, &mut values, &value_of);
        self.outputs
            .iter()
            .map(|output| self.value(&output.value, &values, &value_of))
            .collect()
    }

    fn value(
        &self,
        value: &Lowered,
        values: &[Option<f64>],
        value_of: &impl Fn(SymId) -> f64,
    ) -> f64 {
        let temporary = |i: usize| {
            values[i]
                .unwrap_or_else(|| panic!("{} is read outside its scope", self.temporaries[i].name))
        };
        value.eval_with(&temporary, value_of)
    }

    fn run(&self, steps: &[Step], values: &mut [Option<f64>], value_of: &impl Fn(SymId) -> f64) {
        for step in steps {
            match step {
                Step::Let(i) => {
                    values[*i] = Some(self.value(&self.temporaries[*i].value, values, value_of));
                }
                Step::Branch(branch) => {
                    let lhs = self.value(&branch.lhs, values, value_of);
                    let rhs = self.value(&branch.rhs, values, value_of);
                    let holds = branch.cmp.holds(lhs, rhs);
                    let side = if holds {
                        &branch.then
                    } else {
                        &branch.otherwise
                    };
                    self.run(side, values, value_of);
                    let results: Vec<f64> = branch
                        .results
                        .iter()
                        .map(|r| {
                            let value = if holds { &r.then } else { &r.otherwise };
                            self.value(value, values, value_of)
                        })
                        .collect();
                    forget(side, values);
                    for (r, value) in branch.results.iter().zip(results) {
                        values[r.temporary] = Some(value);
                    }
                }
            }
        }
    }

    /// The operations the emitted code is written with (both sides of every branch).
    pub fn op_count(&self) -> OpCount {
        self.count(Paths::All)
    }

    /// The operations every evaluation performs: those outside every branch (conditions
    /// included, the sides of `if` blocks and of inlined selects not).
    pub fn unconditional_op_count(&self) -> OpCount {
        self.count(Paths::Unconditional)
    }

    /// The operations of the most expensive evaluation: at every branch, the side with
    /// more operations.
    pub fn longest_path_op_count(&self) -> OpCount {
        self.count(Paths::Longest)
    }

    /// All three counts.
    pub fn costs(&self) -> Costs {
        Costs {
            total: self.op_count(),
            unconditional: self.unconditional_op_count(),
            longest_path: self.longest_path_op_count(),
        }
    }

    fn count(&self, paths: Paths) -> OpCount {
        let mut count = OpCount::default();
        self.count_steps(&self.body, &mut count, paths);
        for output in &self.outputs {
            output.value.count_ops(&mut count, paths);
        }
        count
    }

    fn count_steps(&self, steps: &[Step], count: &mut OpCount, paths: Paths) {
        for step in steps {
            match step {
                Step::Let(i) => self.temporaries[*i].value.count_ops(count, paths),
                Step::Branch(branch) => {
                    count.selects += 1;
                    branch.lhs.count_ops(count, paths);
                    branch.rhs.count_ops(count, paths);
                    paths.add_sides(
                        count,
                        |count| {
                            self.count_steps(&branch.then, count, paths);
                            for result in &branch.results {
                                result.then.count_ops(count, paths);
                            }
                        },
                        |count| {
                            self.count_steps(&branch.otherwise, count, paths);
                            for result in &branch.results {
                                result.otherwise.count_ops(count, paths);
                            }
                        },
                    );
                }
            }
        }
    }
}

/// Marks the temporaries computed in `steps` (at any depth) as not computed.
fn forget(steps: &[Step], values: &mut [Option<f64>]) {
    for step in steps {
        match step {
            Step::Let(i) => values[*i] = None,
            Step::Branch(branch) => {
                forget(&branch.then, values);
                forget(&branch.otherwise, values);
                for r in &branch.results {
                    values[r.temporary] = None;
                }
            }
        }
    }
}

/// Which operations a count includes where the code branches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Paths {
    /// Both sides: the operations written.
    All,
    /// Neither side: the operations done on every evaluation.
    Unconditional,
    /// The side with more operations (the first on a tie).
    Longest,
}

impl Paths {
    /// Adds the operations of the sides of a branch, counted by `then` and `otherwise`.
    fn add_sides(
        self,
        count: &mut OpCount,
        then: impl FnOnce(&mut OpCount),
        otherwise: impl FnOnce(&mut OpCount),
    ) {
        match self {
            Paths::All => {
                then(count);
                otherwise(count);
            }
            Paths::Unconditional => {}
            Paths::Longest => {
                let (mut first, mut second) = (OpCount::default(), OpCount::default());
                then(&mut first);
                otherwise(&mut second);
                count.add(if second.total() > first.total() {
                    &second
                } else {
                    &first
                });
            }
        }
    }
}

/// The operation counts of a schedule.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Costs {
    /// [`Schedule::op_count`]: what the code is written with.
    pub total: OpCount,
    /// [`Schedule::unconditional_op_count`]: what every evaluation performs.
    pub unconditional: OpCount,
    /// [`Schedule::longest_path_op_count`]: the most expensive evaluation.
    pub longest_path: OpCount,
}

impl fmt::Display for Costs {
    /// The total by kind, then the other two counts where the code branches.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.total)?;
        if self.unconditional != self.total {
            write!(
                f,
                "; {} unconditional, {} on the longest path",
                self.unconditional.total(),
                self.longest_path.total()
            )?;
        }
        Ok(())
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
    /// Adds `other`'s operations to these.
    pub fn add(&mut self, other: &OpCount) {
        self.adds += other.adds;
        self.muls += other.muls;
        self.divs += other.divs;
        self.negs += other.negs;
        self.selects += other.selects;
        for (name, n) in &other.calls {
            *self.calls.entry(name).or_insert(0) += n;
        }
    }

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
/// first), for a half-integer power of `base` or its reciprocal root to reuse.
fn square_root_node(graph: &Graph, base: ExprId, before: ExprId) -> Option<ExprId> {
    graph.earlier_power(base, Num::rational(1, 2), before)
}

/// What the emitted code of power `id` reads for `sqrt(base)`: the reachable square
/// root node it reuses, else `base` (it calls `sqrt` itself).
fn emitted_root(graph: &Graph, reachable: &[bool], base: ExprId, id: ExprId) -> ExprId {
    square_root_node(graph, base, id)
        .filter(|root| reachable[root.index()])
        .unwrap_or(base)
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
            visit(emitted_root(graph, reachable, base, id));
        }
        Some((base, PowerForm::Sqrt { reciprocal: true })) => {
            visit(emitted_root(graph, reachable, base, id))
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
/// Also named are the nodes `named` says (the selects of the conditions grouped into
/// `if` blocks); the flag says whether that named any node not named otherwise.
fn temporary_nodes(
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

    /// `sqrt(base)` for power `id`: the scheduled square root it reuses, else a call.
    fn root(&self, id: ExprId, base: ExprId, base_value: Lowered) -> Lowered {
        match square_root_node(self.graph, base, id)
            .and_then(|root| self.temporary_of[root.index()])
        {
            Some(index) => Lowered::Temp(index),
            None => Lowered::Call(MathFn::Sqrt, vec![base_value]),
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
            // `x^(1/2)` itself finds no earlier root, so it calls `sqrt`
            PowerForm::Sqrt { reciprocal } => (self.root(id, base, base_value), reciprocal),
            PowerForm::HalfPower { whole, reciprocal } => {
                let root = self.root(id, base, base_value.clone());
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

/// The condition of a select, `(cmp, lhs, rhs)`: selects with equal conditions share
/// an `if` block.
type Condition = (Cmp, ExprId, ExprId);

fn select_key(graph: &Graph, id: ExprId) -> Option<Condition> {
    match graph.node(id) {
        Node::Select(cmp, [lhs, rhs, _, _]) => Some((*cmp, *lhs, *rhs)),
        _ => None,
    }
}

/// Calls `visit` for every temporary `value` reads (once per reference).
fn for_each_temporary(value: &Lowered, visit: &mut impl FnMut(usize)) {
    match value {
        Lowered::Const(_) | Lowered::Sym(_) => {}
        Lowered::Temp(i) => visit(*i),
        Lowered::Neg(x) | Lowered::Recip(x) | Lowered::Powi(x, _) => for_each_temporary(x, visit),
        Lowered::Sum(terms) => terms
            .iter()
            .for_each(|t| for_each_temporary(&t.value, visit)),
        Lowered::Product(values) | Lowered::Call(_, values) => {
            values.iter().for_each(|v| for_each_temporary(v, visit))
        }
        Lowered::Select(_, operands) => operands.iter().for_each(|o| for_each_temporary(o, visit)),
    }
}

/// The context of the top of the body.
const TOP: usize = 0;

/// Where temporaries are computed: paths of branch sides (`(condition, then?)`) from the
/// top of the body, interned as a tree whose root is [`TOP`].
struct Contexts {
    /// Parent and depth of each context (the root is its own parent).
    nodes: Vec<(usize, u32)>,
    /// The condition of the branch each context is a side of.
    conditions: Vec<Option<Condition>>,
    children: BTreeMap<(usize, Condition, bool), usize>,
}

impl Contexts {
    fn new() -> Contexts {
        Contexts {
            nodes: vec![(TOP, 0)],
            conditions: vec![None],
            children: BTreeMap::new(),
        }
    }

    /// The `then` (or else) side of the block of `condition` in context `at`.
    fn side(&mut self, at: usize, condition: Condition, then: bool) -> usize {
        if let Some(&child) = self.children.get(&(at, condition, then)) {
            return child;
        }
        let child = self.nodes.len();
        self.nodes.push((at, self.nodes[at].1 + 1));
        self.conditions.push(Some(condition));
        self.children.insert((at, condition, then), child);
        child
    }

    fn find_side(&self, at: usize, condition: Condition, then: bool) -> Option<usize> {
        self.children.get(&(at, condition, then)).copied()
    }

    /// The innermost context enclosing both (the longest common path).
    fn meet(&self, mut a: usize, mut b: usize) -> usize {
        while self.nodes[a].1 > self.nodes[b].1 {
            a = self.nodes[a].0;
        }
        while self.nodes[b].1 > self.nodes[a].1 {
            b = self.nodes[b].0;
        }
        while a != b {
            a = self.nodes[a].0;
            b = self.nodes[b].0;
        }
        a
    }

    /// Whether `outer` is `inner` or encloses it.
    fn encloses(&self, outer: usize, mut inner: usize) -> bool {
        while self.nodes[inner].1 > self.nodes[outer].1 {
            inner = self.nodes[inner].0;
        }
        inner == outer
    }
}

/// Lowered temporaries and outputs, and where each temporary is needed.
struct Program {
    temporaries: Vec<Temporary>,
    outputs: Vec<Output>,
    /// The condition of each temporary that is a select of a grouped condition.
    condition_of: Vec<Option<Condition>>,
    /// Whether grouping named a node that would otherwise have been inlined.
    named_any: bool,
    contexts: Contexts,
    /// The context of each temporary: the innermost branch side enclosing all its uses.
    context: Vec<usize>,
}

impl Program {
    /// The temporaries of `outputs` and their contexts, with the selects for which
    /// `grouped` holds named and grouped by condition.
    fn new(
        graph: &Graph,
        outputs: &[(String, ExprId)],
        grouped: impl Fn(ExprId) -> bool,
    ) -> Program {
        let roots: Vec<ExprId> = outputs.iter().map(|&(_, root)| root).collect();
        let (nodes, named_any) = temporary_nodes(graph, &roots, &grouped);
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
        let outputs: Vec<Output> = outputs
            .iter()
            .map(|(name, root)| Output {
                name: name.clone(),
                root: *root,
                value: lowering.operand(*root),
            })
            .collect();
        let condition_of: Vec<Option<Condition>> = temporaries
            .iter()
            .map(|t| select_key(graph, t.node).filter(|_| grouped(t.node)))
            .collect();
        let mut program = Program {
            temporaries,
            outputs,
            condition_of,
            named_any,
            contexts: Contexts::new(),
            context: Vec::new(),
        };
        program.find_contexts();
        program
    }

    /// The context of every temporary, users before what they use: an output is used
    /// at the top, the `then` operand of a grouped select in its block's `then` side,
    /// anything else where its user is computed.
    fn find_contexts(&mut self) {
        let mut context: Vec<Option<usize>> = vec![None; self.temporaries.len()];
        let contexts = &mut self.contexts;
        for output in &self.outputs {
            note_uses(&output.value, TOP, &mut context, contexts);
        }
        for i in (0..self.temporaries.len()).rev() {
            // a temporary nothing reads (none is expected) stays at the top
            let here = *context[i].get_or_insert(TOP);
            match (self.condition_of[i], &self.temporaries[i].value) {
                (Some(condition), Lowered::Select(_, operands)) => {
                    let [lhs, rhs, then, otherwise] = &**operands;
                    note_uses(lhs, here, &mut context, contexts);
                    note_uses(rhs, here, &mut context, contexts);
                    let then_side = contexts.side(here, condition, true);
                    note_uses(then, then_side, &mut context, contexts);
                    let else_side = contexts.side(here, condition, false);
                    note_uses(otherwise, else_side, &mut context, contexts);
                }
                (_, value) => note_uses(value, here, &mut context, contexts),
            }
        }
        self.context = context.into_iter().map(|c| c.unwrap_or(TOP)).collect();
    }

    /// The conditions some temporary would be computed inside a side of.
    fn keys_worth_a_block(&self) -> BTreeSet<Condition> {
        self.context
            .iter()
            .filter_map(|&c| self.contexts.conditions[c])
            .collect()
    }

    /// The statements computing the outputs' temporaries.
    fn body(&self) -> Vec<Step> {
        let needed: Vec<&Lowered> = self.outputs.iter().map(|o| &o.value).collect();
        self.steps(TOP, &needed)
    }

    /// The temporaries of context `here` that `value` reads, directly or through
    /// temporaries of sides inside `here`; and whether it reads any of the latter.
    fn reads_at(&self, here: usize, value: &Lowered) -> (BTreeSet<usize>, bool) {
        let mut reads = BTreeSet::new();
        let mut inside = BTreeSet::new();
        let mut stack = vec![value];
        while let Some(value) = stack.pop() {
            for_each_temporary(value, &mut |i| {
                let context = self.context[i];
                if context == here {
                    reads.insert(i);
                } else if !self.contexts.encloses(context, here) && inside.insert(i) {
                    stack.push(&self.temporaries[i].value);
                }
            });
        }
        (reads, !inside.is_empty())
    }

    /// The statements of context `here` computing what the `needed` values read: its
    /// temporaries and the blocks of the grouped selects computed in it, in a
    /// topological order (by index where dependencies allow), each block placed as
    /// early as its inputs allow. All selects of one condition with a temporary only a
    /// side needs go into one block, unless one depends on another through something
    /// outside the block (then a later block of the same condition takes it).
    fn steps(&self, here: usize, needed: &[&Lowered]) -> Vec<Step> {
        // what is computed here, with what each reads here
        let mut reads: BTreeMap<usize, (BTreeSet<usize>, bool)> = BTreeMap::new();
        let mut stack: Vec<usize> = Vec::new();
        for value in needed {
            stack.extend(self.reads_at(here, value).0);
        }
        while let Some(i) = stack.pop() {
            if reads.contains_key(&i) {
                continue;
            }
            let (read, inside) = self.reads_at(here, &self.temporaries[i].value);
            stack.extend(read.iter().copied());
            reads.insert(i, (read, inside));
        }
        let items: Vec<usize> = reads.keys().copied().collect();
        let position: BTreeMap<usize, usize> =
            items.iter().enumerate().map(|(p, &i)| (i, p)).collect();
        let depends_on: Vec<Vec<usize>> = items
            .iter()
            .map(|i| reads[i].0.iter().map(|r| position[r]).collect())
            .collect();
        let blocked: BTreeSet<Condition> = items
            .iter()
            .filter(|i| reads[i].1)
            .filter_map(|&i| self.condition_of[i])
            .collect();

        // units: single temporaries, and groups of selects of one condition
        let mut unit_of: Vec<usize> = (0..items.len()).collect();
        let mut members: Vec<Vec<usize>> = (0..items.len()).map(|p| vec![p]).collect();
        let mut groups: BTreeMap<Condition, Vec<usize>> = BTreeMap::new();
        for (p, &i) in items.iter().enumerate() {
            let Some(condition) = self.condition_of[i].filter(|c| blocked.contains(c)) else {
                continue;
            };
            let open = groups.entry(condition).or_default();
            let independent = |g: usize| {
                !reaches(&depends_on, &unit_of, &members, g, p)
                    && !reaches(&depends_on, &unit_of, &members, p, g)
            };
            match open.iter().copied().find(|&g| independent(g)) {
                Some(g) => {
                    unit_of[p] = g;
                    members[p].clear();
                    members[g].push(p);
                }
                None => open.push(p),
            }
        }

        // units in topological order, the lowest first member first (Kahn)
        let mut waiting_for = vec![0usize; items.len()];
        let mut dependents: Vec<Vec<usize>> = vec![Vec::new(); items.len()];
        for unit in (0..items.len()).filter(|&u| !members[u].is_empty()) {
            let inputs: BTreeSet<usize> = members[unit]
                .iter()
                .flat_map(|&p| depends_on[p].iter().map(|&d| unit_of[d]))
                .filter(|&u| u != unit)
                .collect();
            waiting_for[unit] = inputs.len();
            for input in inputs {
                dependents[input].push(unit);
            }
        }
        let mut ready: BinaryHeap<Reverse<usize>> = (0..items.len())
            .filter(|&u| !members[u].is_empty() && waiting_for[u] == 0)
            .map(Reverse)
            .collect();
        let mut steps = Vec::new();
        while let Some(Reverse(unit)) = ready.pop() {
            let temporaries: Vec<usize> = members[unit].iter().map(|&p| items[p]).collect();
            match self.condition_of[temporaries[0]].filter(|c| blocked.contains(c)) {
                Some(condition) => self.push_block(here, condition, &temporaries, &mut steps),
                None => steps.push(Step::Let(temporaries[0])),
            }
            for &dependent in &dependents[unit] {
                waiting_for[dependent] -= 1;
                if waiting_for[dependent] == 0 {
                    ready.push(Reverse(dependent));
                }
            }
        }
        debug_assert!(
            waiting_for.iter().all(|&w| w == 0),
            "the units form no cycle"
        );
        steps
    }

    /// The block of `condition` in context `here` computing the selects `results`, or
    /// the selects as plain `let`s where neither side computes anything of its own.
    fn push_block(
        &self,
        here: usize,
        condition: Condition,
        results: &[usize],
        steps: &mut Vec<Step>,
    ) {
        let operands = |i: usize| match &self.temporaries[i].value {
            Lowered::Select(_, operands) => &**operands,
            _ => unreachable!("a grouped temporary is a select"),
        };
        let side = |then: bool| {
            let needed: Vec<&Lowered> = results
                .iter()
                .map(|&i| &operands(i)[if then { 2 } else { 3 }])
                .collect();
            match self.contexts.find_side(here, condition, then) {
                Some(side) => self.steps(side, &needed),
                None => Vec::new(),
            }
        };
        let (then, otherwise) = (side(true), side(false));
        if then.is_empty() && otherwise.is_empty() {
            steps.extend(results.iter().map(|&i| Step::Let(i)));
            return;
        }
        let [lhs, rhs, _, _] = operands(results[0]);
        steps.push(Step::Branch(Branch {
            cmp: condition.0,
            lhs: lhs.clone(),
            rhs: rhs.clone(),
            then,
            otherwise,
            results: results
                .iter()
                .map(|&i| {
                    let [_, _, then, otherwise] = operands(i);
                    BranchResult {
                        temporary: i,
                        then: then.clone(),
                        otherwise: otherwise.clone(),
                    }
                })
                .collect(),
        }));
    }
}

/// Records that `value`, computed in context `at`, uses the temporaries it reads: the
/// context of each becomes the innermost one enclosing `at` and its earlier uses.
fn note_uses(value: &Lowered, at: usize, context: &mut [Option<usize>], contexts: &Contexts) {
    for_each_temporary(value, &mut |i| {
        context[i] = Some(match context[i] {
            None => at,
            Some(other) => contexts.meet(other, at),
        })
    });
}

/// Whether unit `from` depends on unit `to` (through at least one dependency), where
/// `members` lists the items of each unit and `depends_on` what each item reads.
fn reaches(
    depends_on: &[Vec<usize>],
    unit_of: &[usize],
    members: &[Vec<usize>],
    from: usize,
    to: usize,
) -> bool {
    let mut seen = vec![false; members.len()];
    let mut stack = vec![from];
    while let Some(unit) = stack.pop() {
        for &item in &members[unit] {
            for &input in &depends_on[item] {
                let input_unit = unit_of[input];
                if input_unit == to {
                    return true;
                }
                if input_unit != unit && !seen[input_unit] {
                    seen[input_unit] = true;
                    stack.push(input_unit);
                }
            }
        }
    }
    false
}
