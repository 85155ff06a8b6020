//! Where each temporary is computed: the block placement of lazy selects (the
//! innermost branch side enclosing every use) and the topological order of the body.

use std::cmp::Reverse;
use std::collections::{BTreeMap, BTreeSet, BinaryHeap, HashMap};

use crate::expr::{Cmp, ExprId, Graph, Node};

use super::lowered::for_each_temporary;
use super::lowering::Lowering;
use super::naming::{temporary_name, temporary_nodes};
use super::{Branch, BranchResult, Lowered, Output, Step, Temporary};

/// The condition of a select, `(cmp, lhs, rhs)`: selects with equal conditions share
/// an `if` block.
type Condition = (Cmp, ExprId, ExprId);

pub(super) fn select_key(graph: &Graph, id: ExprId) -> Option<Condition> {
    match graph.node(id) {
        Node::Select(cmp, [lhs, rhs, _, _]) => Some((*cmp, *lhs, *rhs)),
        _ => None,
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
    pub(super) fn new() -> Contexts {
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
pub(super) struct Program {
    pub(super) temporaries: Vec<Temporary>,
    pub(super) outputs: Vec<Output>,
    /// The condition of each temporary that is a select of a grouped condition.
    pub(super) condition_of: Vec<Option<Condition>>,
    /// Whether grouping named a node that would otherwise have been inlined.
    pub(super) named_any: bool,
    contexts: Contexts,
    /// The context of each temporary: the innermost branch side enclosing all its uses.
    context: Vec<usize>,
}

impl Program {
    /// The temporaries of `outputs` and their contexts, with the selects for which
    /// `grouped` holds named and grouped by condition, the temporaries named after
    /// `names` where they have one.
    pub(super) fn new(
        graph: &Graph,
        outputs: &[(String, ExprId)],
        names: &HashMap<ExprId, String>,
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
                name: temporary_name(graph, names, index, node),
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
    pub(super) fn keys_worth_a_block(&self) -> BTreeSet<Condition> {
        self.context
            .iter()
            .filter_map(|&c| self.contexts.conditions[c])
            .collect()
    }

    /// The statements computing the outputs' temporaries.
    pub(super) fn body(&self) -> Vec<Step> {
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
