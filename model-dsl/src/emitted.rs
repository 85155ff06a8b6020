//! The expressions the generated functions evaluate and their schedules: the roots of
//! `rhs`, the Jacobians and the outputs in one graph ([`FunctionRoots`]), the
//! derivation's with the parameter invariants hoisted and factors shared ([`Emitted`]),
//! the schedules of those roots and of the parameter cache ([`Schedules`]), and their
//! operation counts ([`Figures`]). [`crate::generate`] turns them into items.

use std::collections::{BTreeSet, HashMap};

use crate::cse::{OpCount, Schedule};
use crate::derive::Derivation;
use crate::expr::{ExprId, Graph, SymId};
use crate::factor_sharing::{share_products_traced, share_sum_factors_traced};
use crate::invariants;

/// Size and cost figures of the generated functions: the operations each is written
/// with ([`Schedule::op_count`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Figures {
    pub rhs: OpCount,
    pub jacobian_x: OpCount,
    pub jacobian_u: OpCount,
    pub outputs: OpCount,
    /// The operations each performs on every call, outside every branch
    /// ([`Schedule::unconditional_op_count`]).
    pub unconditional: FunctionCounts,
    /// The operations of each one's most expensive call
    /// ([`Schedule::longest_path_op_count`]).
    pub longest_path: FunctionCounts,
}

/// One count per generated function.
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionCounts {
    pub rhs: OpCount,
    pub jacobian_x: OpCount,
    pub jacobian_u: OpCount,
    pub outputs: OpCount,
}

/// Operation counts of the generated functions (also embedded as a constant).
pub fn figures(d: &Derivation) -> Figures {
    let schedules = Schedules::new(d);
    let counts = |count: fn(&Schedule) -> OpCount| FunctionCounts {
        rhs: count(&schedules.rhs),
        jacobian_x: count(&schedules.jacobian_x),
        jacobian_u: count(&schedules.jacobian_u),
        outputs: count(&schedules.outputs),
    };
    Figures {
        rhs: schedules.rhs.op_count(),
        jacobian_x: schedules.jacobian_x.op_count(),
        jacobian_u: schedules.jacobian_u.op_count(),
        outputs: schedules.outputs.op_count(),
        unconditional: counts(Schedule::unconditional_op_count),
        longest_path: counts(Schedule::longest_path_op_count),
    }
}

/// The roots of the six generated functions in one graph.
#[derive(Clone, Debug)]
pub struct FunctionRoots {
    /// `ẋ`, one per state.
    pub rhs: Vec<ExprId>,
    /// The entries of `∂ẋ/∂x` that are not identically zero, row-major, with their
    /// `(row, column)`.
    pub jacobian_x: Vec<((usize, usize), ExprId)>,
    /// Same for `∂ẋ/∂u`.
    pub jacobian_u: Vec<((usize, usize), ExprId)>,
    /// The outputs, in declaration order.
    pub outputs: Vec<ExprId>,
    /// The entries of `∂y/∂x` that are not identically zero, row-major.
    pub output_jacobian_x: Vec<((usize, usize), ExprId)>,
    /// Same for `∂y/∂u`.
    pub output_jacobian_u: Vec<((usize, usize), ExprId)>,
    /// Same for `∂ẋ/∂p` (columns in parameter order).
    pub jacobian_p: Vec<((usize, usize), ExprId)>,
    /// Same for `∂y/∂p`.
    pub output_jacobian_p: Vec<((usize, usize), ExprId)>,
}

impl FunctionRoots {
    /// Every root: rhs, `jacobian_x`, `jacobian_u`, outputs, `output_jacobian_x`,
    /// `output_jacobian_u`, `jacobian_p`, `output_jacobian_p`, in that order (the order
    /// [`Self::map`] visits them).
    fn all(&self) -> Vec<ExprId> {
        let entries =
            |e: &[((usize, usize), ExprId)]| e.iter().map(|&(_, r)| r).collect::<Vec<_>>();
        [
            self.rhs.clone(),
            entries(&self.jacobian_x),
            entries(&self.jacobian_u),
            self.outputs.clone(),
            entries(&self.output_jacobian_x),
            entries(&self.output_jacobian_u),
            entries(&self.jacobian_p),
            entries(&self.output_jacobian_p),
        ]
        .concat()
    }

    /// The same functions with each one's roots rewritten by `rewrite` (one call per
    /// function in [`Self::all`]'s order, so that sharing never crosses functions).
    fn map(&self, mut rewrite: impl FnMut(&[ExprId]) -> Vec<ExprId>) -> FunctionRoots {
        let rhs = rewrite(&self.rhs);
        let jacobian_x = map_entries(&self.jacobian_x, &mut rewrite);
        let jacobian_u = map_entries(&self.jacobian_u, &mut rewrite);
        let outputs = rewrite(&self.outputs);
        let output_jacobian_x = map_entries(&self.output_jacobian_x, &mut rewrite);
        let output_jacobian_u = map_entries(&self.output_jacobian_u, &mut rewrite);
        let jacobian_p = map_entries(&self.jacobian_p, &mut rewrite);
        let output_jacobian_p = map_entries(&self.output_jacobian_p, &mut rewrite);
        FunctionRoots {
            rhs,
            jacobian_x,
            jacobian_u,
            outputs,
            output_jacobian_x,
            output_jacobian_u,
            jacobian_p,
            output_jacobian_p,
        }
    }
}

/// Matrix entries with their roots rewritten by one call of `rewrite`.
fn map_entries(
    entries: &[((usize, usize), ExprId)],
    rewrite: &mut impl FnMut(&[ExprId]) -> Vec<ExprId>,
) -> Vec<((usize, usize), ExprId)> {
    let roots: Vec<ExprId> = entries.iter().map(|&(_, e)| e).collect();
    entries
        .iter()
        .map(|&(ij, _)| ij)
        .zip(rewrite(&roots))
        .collect()
}

/// The expressions the generated functions evaluate, in a graph of their own: the
/// derivation's with the parameter invariants hoisted ([`crate::invariants`]), then
/// with `cos(atan y)` and `sin(atan y)` algebraic ([`Graph::rewrite_trig_of_atan`]) and
/// shared factors ([`crate::factor_sharing`]). Tests check both steps: putting
/// the invariants' definitions back into [`Emitted::hoisted`] gives the derivation's
/// expressions node for node, and the generated code evaluates [`Emitted::shared`].
#[derive(Clone, Debug)]
pub struct Emitted {
    /// The derivation's graph with the invariant symbols and the sharing's nodes added.
    pub graph: Graph,
    /// Each invariant symbol and its definition (parameters only).
    pub invariants: Vec<(SymId, ExprId)>,
    /// The derivation's expressions with the invariants hoisted.
    pub hoisted: FunctionRoots,
    /// [`Self::hoisted`] with the trigonometry of arctangents rewritten, the frequent
    /// factor pairs of products and the common factors of sums computed once, per
    /// function: what the code evaluates. Equal to the hoisted expressions up to the
    /// rounding of the rewrites and the regrouping.
    pub shared: FunctionRoots,
    /// The DSL's name of each node that is a `let` value or a `fn` result
    /// ([`crate::mechanics::System::names`]; the first name of a node wins), and of
    /// what hoisting and sharing rewrote each into.
    pub names: HashMap<ExprId, String>,
}

/// The expressions the generated functions of `d` evaluate.
pub fn emitted(d: &Derivation) -> Emitted {
    let mut graph = d.system.graph.clone();
    let ss = &d.state_space;
    let jacobian_x = non_zero_entries(&graph, &ss.jacobian_x);
    let jacobian_u = non_zero_entries(&graph, &ss.jacobian_u);
    let derived = FunctionRoots {
        rhs: ss.rhs.clone(),
        jacobian_x,
        jacobian_u,
        outputs: ss.outputs.clone(),
        output_jacobian_x: non_zero_entries(&graph, &ss.output_jacobian_x),
        output_jacobian_u: non_zero_entries(&graph, &ss.output_jacobian_u),
        jacobian_p: non_zero_entries(&graph, &ss.jacobian_p),
        output_jacobian_p: non_zero_entries(&graph, &ss.output_jacobian_p),
    };
    // one hoisting for all functions, so that they read one cache
    let params: BTreeSet<SymId> = d.system.params.iter().map(|p| p.scalar.sym).collect();
    // the first name of a node wins
    let mut names: HashMap<ExprId, String> = HashMap::new();
    for (name, e) in d.system.names.iter().rev() {
        names.insert(*e, name.clone());
    }
    let (all_hoisted, invariants) =
        invariants::hoist_named(&mut graph, &derived.all(), |s| params.contains(&s), &names);
    carry_names(
        &mut names,
        invariants.image.iter().map(|(&old, &new)| (old, new)),
    );
    let mut rest = all_hoisted.as_slice();
    let hoisted = derived.map(|roots| {
        let (these, tail) = rest.split_at(roots.len());
        rest = tail;
        these.to_vec()
    });
    let shared = hoisted.map(|roots| {
        let (roots, trig) = graph.rewrite_trig_of_atan(roots);
        carry_names(&mut names, trig.into_iter());
        let products = share_products_traced(&mut graph, &roots);
        let sums = share_sum_factors_traced(&mut graph, &products.roots);
        for image in [&products.image, &sums.image] {
            let moved = image
                .iter()
                .enumerate()
                .map(|(i, &new)| (ExprId(i as u32), new));
            carry_names(&mut names, moved);
        }
        sums.roots
    });
    Emitted {
        graph,
        invariants: invariants.definitions,
        hoisted,
        shared,
        names,
    }
}

/// Names the rewrite `new` of each named `old` node after it, unless it has a name.
fn carry_names(names: &mut HashMap<ExprId, String>, moves: impl Iterator<Item = (ExprId, ExprId)>) {
    let carried: Vec<(ExprId, String)> = moves
        .filter(|(old, new)| old != new && !names.contains_key(new))
        .filter_map(|(old, new)| names.get(&old).map(|n| (new, n.clone())))
        .collect();
    for (new, name) in carried {
        names.entry(new).or_insert(name);
    }
}

/// The schedules of the six generated functions and of the parameter cache they read:
/// what the generated code computes, operation for operation ([`Schedule::eval`]).
pub struct Schedules {
    /// The graph of the [`Emitted`] expressions; the schedules' roots live here.
    pub graph: Graph,
    /// The parameter-only subexpressions, one output per invariant symbol (named as
    /// the symbol), computed when the parameters are set.
    pub invariants: Schedule,
    pub rhs: Schedule,
    pub jacobian_x: Schedule,
    pub jacobian_u: Schedule,
    pub outputs: Schedule,
    pub output_jacobian_x: Schedule,
    pub output_jacobian_u: Schedule,
    /// `∂ẋ/∂p`, the parameter sensitivities.
    pub jacobian_p: Schedule,
    pub output_jacobian_p: Schedule,
    /// `(row, column)` of each scheduled `jacobian_x` output.
    pub jacobian_x_entries: Vec<(usize, usize)>,
    pub jacobian_u_entries: Vec<(usize, usize)>,
    pub output_jacobian_x_entries: Vec<(usize, usize)>,
    pub output_jacobian_u_entries: Vec<(usize, usize)>,
    pub jacobian_p_entries: Vec<(usize, usize)>,
    pub output_jacobian_p_entries: Vec<(usize, usize)>,
}

impl Schedules {
    /// The schedules of `d`'s generated functions.
    pub fn new(d: &Derivation) -> Schedules {
        let Emitted {
            graph,
            invariants,
            shared,
            names: dsl_names,
            ..
        } = emitted(d);
        let names = state_names(d);
        let invariants = Schedule::with_names(
            &graph,
            invariants
                .iter()
                .map(|&(sym, definition)| (graph.symbol_info(sym).name.clone(), definition)),
            &dsl_names,
        );
        let rhs = Schedule::with_names(
            &graph,
            names
                .iter()
                .zip(&shared.rhs)
                .map(|(n, &e)| (format!("d_{n}"), e)),
            &dsl_names,
        );
        let outputs = Schedule::with_names(
            &graph,
            d.system
                .outputs
                .iter()
                .zip(&shared.outputs)
                .map(|(o, &e)| (o.name.clone(), e)),
            &dsl_names,
        );
        Schedules {
            invariants,
            rhs,
            jacobian_x: entry_schedule(&graph, &shared.jacobian_x, "dx", &dsl_names),
            jacobian_u: entry_schedule(&graph, &shared.jacobian_u, "du", &dsl_names),
            outputs,
            output_jacobian_x: entry_schedule(
                &graph,
                &shared.output_jacobian_x,
                "dy_dx",
                &dsl_names,
            ),
            output_jacobian_u: entry_schedule(
                &graph,
                &shared.output_jacobian_u,
                "dy_du",
                &dsl_names,
            ),
            jacobian_p: entry_schedule(&graph, &shared.jacobian_p, "dp", &dsl_names),
            output_jacobian_p: entry_schedule(
                &graph,
                &shared.output_jacobian_p,
                "dy_dp",
                &dsl_names,
            ),
            jacobian_p_entries: shared.jacobian_p.iter().map(|&(ij, _)| ij).collect(),
            output_jacobian_p_entries: shared.output_jacobian_p.iter().map(|&(ij, _)| ij).collect(),
            jacobian_x_entries: shared.jacobian_x.iter().map(|&(ij, _)| ij).collect(),
            jacobian_u_entries: shared.jacobian_u.iter().map(|&(ij, _)| ij).collect(),
            output_jacobian_x_entries: shared.output_jacobian_x.iter().map(|&(ij, _)| ij).collect(),
            output_jacobian_u_entries: shared.output_jacobian_u.iter().map(|&(ij, _)| ij).collect(),
            graph,
        }
    }
}

/// The entries of `matrix` that are not identically zero, row-major, with their
/// `(row, column)`.
fn non_zero_entries(graph: &Graph, matrix: &[Vec<ExprId>]) -> Vec<((usize, usize), ExprId)> {
    matrix
        .iter()
        .enumerate()
        .flat_map(|(i, row)| row.iter().enumerate().map(move |(j, &e)| ((i, j), e)))
        .filter(|&(_, e)| !graph.is_zero(e))
        .collect()
}

/// A schedule of matrix entries, named `{tag}_{row}_{column}`.
fn entry_schedule(
    graph: &Graph,
    entries: &[((usize, usize), ExprId)],
    tag: &str,
    names: &HashMap<ExprId, String>,
) -> Schedule {
    let named = entries
        .iter()
        .map(|&((i, j), root)| (format!("{tag}_{i}_{j}"), root));
    Schedule::with_names(graph, named, names)
}

/// Names of the states: coordinates, then speeds.
pub(crate) fn state_names(d: &Derivation) -> Vec<String> {
    d.system
        .coords
        .iter()
        .map(|c| c.scalar.name.clone())
        .chain(d.system.speeds.iter().map(|s| s.scalar.name.clone()))
        .collect()
}
