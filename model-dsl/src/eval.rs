//! Numeric evaluation of expressions to `f64` for a given symbol assignment.
//!
//! Used by tests (every transformation is checked against direct evaluation), by the
//! derivation's numeric checks (structural rank of the mass matrix), and by tools.
//! Evaluation walks the reachable nodes in id order, which is a topological order.
//!
//! It is plain real arithmetic rounded once per node (`x^e` is `powf`): it does not
//! follow how generated code computes a node ([`crate::cse`]'s lowering does, and
//! [`crate::cse::Schedule::eval`] evaluates that). The two agree to rounding, which
//! [`Graph::disagreement`] checks against [`Graph::rounding_scale`].

use crate::expr::{ExprId, Func1, Func2, Graph, Node, SymId};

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

/// Relative agreement of [`Graph::eval`] and a schedule's evaluation of the same
/// roots, as a multiple of the roots' [`Graph::rounding_scale`] (about 4500 ulp of it).
pub const AGREEMENT: f64 = 1e-12;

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
                values[index] = self.eval_node(id, &values, &value_of);
            }
        }
        ids.iter().map(|id| values[id.index()]).collect()
    }

    /// The scale of the rounding error of evaluating `ids` in any order of operations:
    /// the value of each root with every operand of a sum or product replaced by its
    /// absolute value, so that cancellation does not hide the rounding of the terms. A
    /// function or power adds its slope times the scale of its argument to its own
    /// magnitude (`|f(x)| + |f'(x)| m(x)`), and a select takes the side the graph's
    /// values select.
    pub fn rounding_scale(&self, ids: &[ExprId], value_of: impl Fn(SymId) -> f64) -> Vec<f64> {
        let Some(max) = ids.iter().max() else {
            return Vec::new();
        };
        let seen = self.reachable(ids);
        let mut values = vec![f64::NAN; max.index() + 1];
        let mut scales = vec![f64::NAN; max.index() + 1];
        for index in (0..=max.index()).filter(|&i| seen[i]) {
            let id = ExprId(index as u32);
            values[index] = self.eval_node(id, &values, &value_of);
            scales[index] = self.node_scale(id, &values, &scales);
        }
        ids.iter().map(|id| scales[id.index()]).collect()
    }

    /// [`Self::rounding_scale`] of one node given its children's values and scales.
    fn node_scale(&self, id: ExprId, values: &[f64], scales: &[f64]) -> f64 {
        let v = |c: &ExprId| values[c.index()];
        let m = |c: &ExprId| scales[c.index()];
        let value = values[id.index()].abs();
        // a slope times an exact argument's scale adds nothing (also where it is infinite)
        let spread = |slope: f64, scale: f64| if scale == 0.0 { 0.0 } else { slope * scale };
        match self.node(id) {
            Node::Const(_) | Node::Sym(_) => value,
            Node::Add(xs) => xs.iter().map(m).sum(),
            // an infinite factor makes the product's rounding unbounded, even beside a zero
            Node::Mul(xs) if xs.iter().any(|x| m(x).is_infinite()) => f64::INFINITY,
            Node::Mul(xs) => xs.iter().map(m).product(),
            Node::Pow(b, e) => {
                let (base, exponent) = (v(b), v(e));
                let slope = match exponent {
                    0.0 => 0.0,
                    _ => (exponent * base.powf(exponent - 1.0)).abs(),
                };
                let through_exponent = match self.node(*e) {
                    Node::Const(_) => 0.0,
                    _ if value == 0.0 => 0.0,
                    _ => spread((value * base.abs().ln()).abs(), m(e)),
                };
                value + spread(slope, m(b)) + through_exponent
            }
            Node::Fn1(f, x) => {
                let x_value = v(x);
                let slope = match f {
                    Func1::Sin => x_value.cos().abs(),
                    Func1::Cos => x_value.sin().abs(),
                    Func1::Tan => 1.0 + x_value.tan().powi(2),
                    Func1::Atan => 1.0 / (1.0 + x_value * x_value),
                    Func1::Exp => x_value.exp(),
                    Func1::Ln => 1.0 / x_value.abs(),
                    Func1::Abs => 1.0,
                    Func1::Tanh => 1.0 - x_value.tanh().powi(2),
                    Func1::Sign => 0.0,
                };
                value + spread(slope, m(x))
            }
            Node::Fn2(Func2::Atan2, y, x) => {
                let (y_value, x_value) = (v(y), v(x));
                let slope = 1.0 / (x_value * x_value + y_value * y_value);
                value + spread(slope, x_value.abs() * m(y) + y_value.abs() * m(x))
            }
            Node::Fn2(_, a, b) => m(a).max(m(b)),
            Node::Select(cmp, [l, r, t, e]) => {
                if cmp.holds(v(l), v(r)) {
                    m(t)
                } else {
                    m(e)
                }
            }
        }
    }

    /// Where `scheduled` (a schedule's values of `roots`) and this graph's evaluation of
    /// `roots` disagree by more than rounding: the first root whose values differ by more
    /// than [`AGREEMENT`] times its [`Self::rounding_scale`], or where exactly one is NaN.
    /// Only real arithmetic is compared: a root that reaches an infinite or NaN node (a
    /// division by zero, a root of a negative number) may differ, since IEEE special
    /// cases differ between equivalent operations (`powf(-inf, 0.5)` is `inf`,
    /// `sqrt(-inf)` NaN); and a scheduled NaN is accepted where some node the roots
    /// reach is NaN, which the lowering may read where the graph does not (`x^-1` as the
    /// square of a shared `x^(-1/2)`).
    pub fn disagreement(
        &self,
        roots: &[ExprId],
        value_of: impl Fn(SymId) -> f64,
        scheduled: &[f64],
    ) -> Option<String> {
        let max = roots.iter().max()?;
        let seen = self.reachable(roots);
        let mut values = vec![f64::NAN; max.index() + 1];
        // whether every node under each one (itself included) is finite
        let mut real = vec![false; max.index() + 1];
        for index in (0..=max.index()).filter(|&i| seen[i]) {
            let id = ExprId(index as u32);
            values[index] = self.eval_node(id, &values, &value_of);
            let mut finite = values[index].is_finite();
            self.for_each_child(id, |c| finite &= real[c.index()]);
            real[index] = finite;
        }
        let any_nan = (0..=max.index()).any(|i| seen[i] && values[i].is_nan());
        let scales = self.rounding_scale(roots, &value_of);
        for (i, (&root, (&s, &scale))) in
            roots.iter().zip(scheduled.iter().zip(&scales)).enumerate()
        {
            let d = values[root.index()];
            let agrees = if s == d || (s.is_nan() && d.is_nan()) || !real[root.index()] {
                true
            } else if s.is_nan() {
                any_nan
            } else {
                (s - d).abs() <= AGREEMENT * scale
            };
            if !agrees {
                return Some(format!(
                    "root {i}: schedule {s:?}, graph {d:?}, rounding scale {scale:?}"
                ));
            }
        }
        None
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
            Node::Pow(b, e) => v(b).powf(v(e)),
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

#[cfg(test)]
mod tests {
    use crate::expr::{Graph, SymKind};

    #[test]
    fn the_rounding_scale_survives_cancellation() {
        let mut g = Graph::new();
        let [x, y, w] = ["x", "y", "w"].map(|n| g.symbol(n, SymKind::Coord));
        let sum = g.add2(x, y);
        let cancelled = g.sub(sum, w);
        let y_sym = g.as_symbol(y).unwrap();
        let value_of = |s: crate::expr::SymId| if s == y_sym { 1e-3 } else { 1e8 };
        let [scale] = g.rounding_scale(&[cancelled], value_of)[..] else {
            unreachable!()
        };
        assert_eq!(scale, 2e8 + 1e-3, "|x| + |y| + |-w|");
        // the value is 1e-3 with an error of up to an ulp of 1e8: accepted
        let rounded = (1e8 + 1e-3) - 1e8;
        assert_eq!(g.disagreement(&[cancelled], value_of, &[rounded]), None);
        // a relative error of 1e-9 of the scale is not
        let wrong = 1e-3 + 1e-9 * scale;
        assert!(g.disagreement(&[cancelled], value_of, &[wrong]).is_some());
        // nor is a NaN where nothing is undefined
        assert!(g
            .disagreement(&[cancelled], value_of, &[f64::NAN])
            .is_some());
    }

    #[test]
    fn a_scheduled_nan_is_accepted_only_where_the_graph_is_undefined() {
        let mut g = Graph::new();
        let x = g.symbol("x", SymKind::Coord);
        let root = g.sqrt(x);
        let inverse = g.powi(x, -1);
        // at x = -2, sqrt(x) is NaN: x^-1 may read it (as the square of 1/sqrt(x))
        assert_eq!(
            g.disagreement(&[inverse, root], |_| -2.0, &[f64::NAN, f64::NAN]),
            None
        );
        assert!(g.disagreement(&[inverse], |_| -2.0, &[f64::NAN]).is_some());
    }
}
