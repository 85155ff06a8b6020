//! Global rewrites that may grow expressions, for comparing and printing derivations
//! (never run on the hot path of a derivation).
//!
//! [`Graph::expand`] distributes products over sums and expands small positive integer
//! powers of sums, giving a polynomial normal form over the non-polynomial atoms
//! (symbols, `sin φ`, `1/m`, ...). Two polynomial expressions are equal exactly when
//! their difference expands to zero, which is how tests compare derived equations with
//! textbook ones.

use std::collections::HashMap;

use crate::expr::{ExprId, Graph, Node};

/// Largest integer power of a sum that [`Graph::expand`] multiplies out.
const MAX_EXPANDED_POWER: i64 = 4;

impl Graph {
    /// The expanded form of `root` (products distributed over sums).
    pub fn expand(&mut self, root: ExprId) -> ExprId {
        let mut memo: HashMap<ExprId, ExprId> = HashMap::new();
        let seen = self.reachable(&[root]);
        for index in 0..=root.index() {
            if !seen[index] {
                continue;
            }
            let id = ExprId(index as u32);
            let node = self.node(id).clone();
            let new = match &node {
                Node::Mul(xs) => {
                    let factors: Vec<ExprId> = xs.iter().map(|x| memo[x]).collect();
                    self.distribute(&factors)
                }
                Node::Pow(base, exponent) => {
                    let base = memo[base];
                    let n = self.as_const(memo[exponent]).and_then(|c| c.as_int());
                    match n {
                        Some(n)
                            if (2..=MAX_EXPANDED_POWER).contains(&n)
                                && matches!(self.node(base), Node::Add(_)) =>
                        {
                            let factors = vec![base; n as usize];
                            self.distribute(&factors)
                        }
                        _ => {
                            let exponent = memo[exponent];
                            self.pow(base, exponent)
                        }
                    }
                }
                _ => self.rebuild(&node, |c| memo[&c]),
            };
            memo.insert(id, new);
        }
        memo[&root]
    }

    /// `Π factors` with every sum multiplied out.
    fn distribute(&mut self, factors: &[ExprId]) -> ExprId {
        let mut terms: Vec<ExprId> = vec![self.int(1)];
        for &f in factors {
            let summands: Vec<ExprId> = match self.node(f) {
                Node::Add(xs) => xs.to_vec(),
                _ => vec![f],
            };
            let mut next = Vec::with_capacity(terms.len() * summands.len());
            for &t in &terms {
                for &s in &summands {
                    next.push(self.mul2(t, s));
                }
            }
            terms = next;
        }
        self.add(&terms)
    }

    /// Whether `a` and `b` have the same expanded form.
    pub fn equivalent(&mut self, a: ExprId, b: ExprId) -> bool {
        let difference = self.sub(a, b);
        let expanded = self.expand(difference);
        self.is_zero(expanded)
    }
}
