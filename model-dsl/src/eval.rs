//! Numeric evaluation of expressions to `f64` for a given symbol assignment.
//!
//! Used by tests (every transformation is checked against direct evaluation), by the
//! derivation's numeric checks (structural rank of the mass matrix), and by tools.
//! Evaluation walks the reachable nodes in id order, which is a topological order.

use crate::expr::{ExprId, Func1, Func2, Graph, Node, SymId};
use crate::num::Num;

/// `f(x)` for a unary function, with the conventions generated code uses:
/// `sign(0) = 0`, `ln` of a negative number is NaN.
pub fn apply_fn1(func: Func1, x: f64) -> f64 {
    match func {
        Func1::Sin => x.sin(),
        Func1::Cos => x.cos(),
        Func1::Tan => x.tan(),
        Func1::Atan => x.atan(),
        Func1::Exp => x.exp(),
        Func1::Ln => x.ln(),
        Func1::Abs => x.abs(),
        Func1::Tanh => x.tanh(),
        Func1::Sign => sign(x),
    }
}

/// `sign(x)`: -1, 0 or 1 (NaN for NaN), unlike `f64::signum` which gives 1 at +0.
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        x * 0.0
    }
}

/// `f(a, b)` for a binary function.
pub fn apply_fn2(func: Func2, a: f64, b: f64) -> f64 {
    match func {
        Func2::Atan2 => a.atan2(b),
        Func2::Min => a.min(b),
        Func2::Max => a.max(b),
    }
}

/// `base^exponent` as generated code computes it: `sqrt` for `1/2`, `1 / sqrt` for
/// `-1/2`, integer exponents through `powi`, `powf` otherwise.
pub fn apply_pow(base: f64, exponent: f64) -> f64 {
    if exponent == 0.5 {
        base.sqrt()
    } else if exponent == -0.5 {
        1.0 / base.sqrt()
    } else if let Some(whole) = half_power_whole(exponent) {
        half_power(base, whole, exponent < 0.0)
    } else if exponent.fract() == 0.0 && exponent.abs() <= 64.0 {
        base.powi(exponent as i32)
    } else {
        base.powf(exponent)
    }
}

/// `k` when `|exponent| = k + 1/2` with `k` in `1..=3`: the powers computed as
/// [`half_power`] rather than by `powf` (`σ^{3/2}` of a tire law, its derivatives).
pub(crate) fn half_power_whole(exponent: f64) -> Option<u32> {
    let whole = exponent.abs() - 0.5;
    (whole.fract() == 0.0 && (1.0..=3.0).contains(&whole)).then_some(whole as u32)
}

/// `x^(k + 1/2)` as `x * ... * x * sqrt(x)` (`k` copies of `x`, left to right), or one
/// over that if `reciprocal`: a multiplication and a square root instead of a `powf`.
pub(crate) fn half_power(base: f64, whole: u32, reciprocal: bool) -> f64 {
    let mut value = base;
    for _ in 1..whole {
        value *= base;
    }
    value *= base.sqrt();
    if reciprocal {
        1.0 / value
    } else {
        value
    }
}

impl Graph {
    /// Value of one expression; `value_of` gives the value of each symbol.
    pub fn eval(&self, id: ExprId, value_of: impl Fn(SymId) -> f64) -> f64 {
        self.eval_many(&[id], value_of)[0]
    }

    /// Values of many expressions at once, sharing common subexpressions.
    pub fn eval_many(&self, ids: &[ExprId], value_of: impl Fn(SymId) -> f64) -> Vec<f64> {
        let Some(max) = ids.iter().max() else {
            return Vec::new();
        };
        let seen = self.reachable(ids);
        let mut values = vec![f64::NAN; max.index() + 1];
        for index in 0..=max.index() {
            if seen[index] {
                let id = ExprId(index as u32);
                values[index] = match self.shared_reciprocal_power(id, |e| seen[e.index()]) {
                    Some((reciprocal, count)) => {
                        let r = values[reciprocal.index()];
                        (1..count).fold(r, |product, _| product * r)
                    }
                    None => self.eval_node(id, &values, &value_of),
                };
            }
        }
        ids.iter().map(|id| values[id.index()]).collect()
    }

    /// The node `base^exponent` if the arena holds it with an id below `before` (so
    /// that it is computed first).
    pub(crate) fn earlier_power(
        &self,
        base: ExprId,
        exponent: Num,
        before: ExprId,
    ) -> Option<ExprId> {
        let exponent = self.lookup(&Node::Const(exponent))?;
        self.lookup(&Node::Pow(base, exponent))
            .filter(|&power| power < before)
    }

    /// `(1/x, n)` when `id` is `x^-n` (`n` = 2..=4) and `1/x` is an earlier node that
    /// `live` marks, or `(x^(-1/2), m)` when `id` is `x^-1` (`m` = 2) or `x^(-k-1/2)`
    /// (`m` = 2k + 1, `k` = 1..=3) and `x^(-1/2)` is: such a power is computed as the product of `n` copies of that
    /// reciprocal (or reciprocal root) instead of dividing again (`live`: the nodes
    /// being computed). Evaluation and schedules both follow this rule, so they agree
    /// bitwise.
    pub(crate) fn shared_reciprocal_power(
        &self,
        id: ExprId,
        live: impl Fn(ExprId) -> bool,
    ) -> Option<(ExprId, u32)> {
        let Node::Pow(base, exponent) = self.node(id) else {
            return None;
        };
        let exponent = self.as_const(*exponent)?;
        let (factor, count) = match exponent.as_int() {
            Some(-1) => (Num::rational(-1, 2), 2),
            Some(n @ -4..=-2) => (Num::int(-1), n.unsigned_abs() as u32),
            Some(_) => return None,
            None => {
                let e = exponent.to_f64();
                let whole = half_power_whole(e).filter(|_| e < 0.0)?;
                (Num::rational(-1, 2), 2 * whole + 1)
            }
        };
        let reciprocal = self.earlier_power(*base, factor, id)?;
        live(reciprocal).then_some((reciprocal, count))
    }

    /// Value of one node given the values of its children in `values`.
    pub(crate) fn eval_node(
        &self,
        id: ExprId,
        values: &[f64],
        value_of: &impl Fn(SymId) -> f64,
    ) -> f64 {
        let v = |c: &ExprId| values[c.index()];
        match self.node(id) {
            Node::Const(c) => c.to_f64(),
            Node::Sym(s) => value_of(*s),
            Node::Add(xs) => xs.iter().map(v).sum(),
            Node::Mul(xs) => xs.iter().map(v).product(),
            Node::Pow(b, e) => apply_pow(v(b), v(e)),
            Node::Fn1(f, x) => apply_fn1(*f, v(x)),
            Node::Fn2(f, a, b) => apply_fn2(*f, v(a), v(b)),
            Node::Select(cmp, [l, r, t, e]) => {
                if cmp.holds(v(l), v(r)) {
                    v(t)
                } else {
                    v(e)
                }
            }
        }
    }
}
