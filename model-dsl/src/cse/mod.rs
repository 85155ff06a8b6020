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
//! the generated code performs, as `lowering` decides it (the one owner of how powers,
//! reciprocals, roots, signed terms and coefficients are computed). [`crate::codegen`]
//! prints that form, [`Schedule::op_count`] counts it (every operation written, both
//! sides of a branch; [`Schedule::unconditional_op_count`] and
//! [`Schedule::longest_path_op_count`] count what every call and the most expensive call
//! perform) and [`Schedule::eval`] computes it, running only the side of a block its
//! condition selects, so the numbers a test gets from `eval` are bitwise those of the
//! emitted code. [`Graph::eval`] is plain real arithmetic rounded per node, so the two
//! agree to rounding: within [`crate::eval::AGREEMENT`] times the root's
//! [`Graph::rounding_scale`].
//!
//! Modules: `lowering` (what each node computes), `naming` (which nodes are
//! temporaries and their names), `placement` (lazy selects' blocks and the body's
//! order), `count` (operation counts), `lowered` (the lowered form and its evaluation).
//!
//! Nothing is ordered by hash-map iteration (node ids, sorted maps), so the same graph
//! and outputs always give the same schedule and the same names. Temporaries are
//! numbered in node-id order, wherever the body computes them.

mod count;
mod lowered;
mod lowering;
mod naming;
mod placement;

pub use count::{Costs, OpCount};
pub use lowered::{Lowered, MathFn, SignedTerm};
pub(crate) use naming::{identifier_part, name_hint};

use std::collections::HashMap;

use crate::expr::{Cmp, ExprId, Graph, SymId};
use placement::{select_key, Program};

/// Deepest nesting of inlined operations under the top operation of one emitted
/// expression; a node that would nest deeper is named instead, which keeps expressions
/// readable and bounds the recursion of every consumer (printing, `rustc`).
pub const MAX_INLINE_DEPTH: u32 = 12;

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
        Schedule::with_names(graph, outputs, &HashMap::new())
    }

    /// [`Schedule::new`], with a temporary named `t{n}_{name}` after the DSL name
    /// `names` gives its node (`t67_fz_fl`), where it has one.
    pub fn with_names<S: Into<String>>(
        graph: &Graph,
        outputs: impl IntoIterator<Item = (S, ExprId)>,
        names: &HashMap<ExprId, String>,
    ) -> Schedule {
        let outputs: Vec<(String, ExprId)> = outputs
            .into_iter()
            .map(|(name, root)| (name.into(), root))
            .collect();
        // First with every select named, to find the conditions worth a block: those
        // with a temporary that only one side needs. Then with only their selects named
        // (the others stay inlined where they are used once).
        let every_select = |id: ExprId| select_key(graph, id).is_some();
        let trial = Program::new(graph, &outputs, names, every_select);
        let keys = trial.keys_worth_a_block();
        // without such conditions and with every select named anyway, no block forms
        // and the trial is the schedule
        let program = if keys.is_empty() && !trial.named_any {
            trial
        } else {
            let grouped = |id: ExprId| select_key(graph, id).is_some_and(|k| keys.contains(&k));
            Program::new(graph, &outputs, names, grouped)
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
