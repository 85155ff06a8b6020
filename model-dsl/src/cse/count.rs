//! Operation counts of a [`Schedule`]: every operation written, those every call
//! performs, and those of the most expensive call.

use std::collections::BTreeMap;
use std::fmt;

use super::{Lowered, Schedule, Step};

impl Lowered {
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

impl Schedule {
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
