//! How emitted code computes each node: the one place that decides the operations of
//! powers, reciprocals and roots, sums with negative terms, products with coefficients
//! and selects. [`Schedule::eval`](super::Schedule::eval) evaluates the result and
//! [`crate::codegen`] prints it, so both perform what is decided here.
//!
//! Powers with a constant exponent ([`PowerForm`]):
//! - `x^2`, `x^3` as `x * x`, `x * x * x`; `x^-1`..`x^-3` as `1.0 / x`, `1.0 / (x * x)`, ...;
//! - `x^(1/2)` as `sqrt(x)`, `x^(-1/2)` as `1.0 / sqrt(x)` (dividing by the graph's
//!   `x^(1/2)` when that is scheduled);
//! - `x^(k+1/2)` (`k` = 1..=3) as `x * .. * x * sqrt(x)`, `x^-(k+1/2)` as one over that,
//!   reusing a scheduled `x^(1/2)`;
//! - other integer exponents up to 64 through `powi`, the rest through `pow`;
//! - from a shared reciprocal ([`shared_reciprocal_power`]): `x^-2`..`x^-4` as products
//!   of a scheduled `1/x`, `x^-(k+1/2)` as products of a scheduled `1/sqrt(x)`, and
//!   `x^-1` as the square of a scheduled `1/sqrt(x)` only where `x` cannot be negative
//!   ([`never_negative`]: below zero the square root is NaN while `1/x` is not).
//!
//! Sums subtract their negative terms (a leading negative term swaps with a positive
//! second one); products drop coefficients of `±1` (`-1` as a negation) and put a
//! coefficient in second place first. These only reorder or re-sign operations where
//! IEEE arithmetic gives bitwise the same result.

use crate::expr::{ExprId, Func1, Graph, Node};
use crate::num::Num;

use super::{Lowered, MathFn, SignedTerm};

/// How a power with a constant exponent is emitted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum PowerForm {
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
    pub(super) fn of_node(graph: &Graph, node: ExprId) -> Option<(ExprId, PowerForm)> {
        match graph.node(node) {
            Node::Pow(base, exponent) => {
                let e = graph.as_const(*exponent)?;
                Some((*base, PowerForm::of(e.to_f64())))
            }
            _ => None,
        }
    }

    /// What the emitted code computes, for a temporary's name: `sqrt`, `rsqrt`, `inv`,
    /// `sq`, `cube` or `pow`.
    pub(super) fn hint(self) -> &'static str {
        match self {
            PowerForm::Sqrt { reciprocal: false } => "sqrt",
            PowerForm::Sqrt { reciprocal: true } => "rsqrt",
            PowerForm::Repeated {
                reciprocal: true, ..
            } => "inv",
            PowerForm::Repeated { count: 2, .. } => "sq",
            PowerForm::Repeated { count: 3, .. } => "cube",
            _ => "pow",
        }
    }
}

/// `k` when `|exponent| = k + 1/2` with `k` in `1..=3`: the powers computed with a
/// square root and multiplications rather than by `pow` (`σ^{3/2}` of a tire law, its
/// derivatives).
fn half_power_whole(exponent: f64) -> Option<u32> {
    let whole = exponent.abs() - 0.5;
    (whole.fract() == 0.0 && (1.0..=3.0).contains(&whole)).then_some(whole as u32)
}

/// The node `base^exponent` if the arena holds it with an id below `before` (so that
/// it is computed first).
fn earlier_power(graph: &Graph, base: ExprId, exponent: Num, before: ExprId) -> Option<ExprId> {
    let exponent = graph.lookup(&Node::Const(exponent))?;
    graph
        .lookup(&Node::Pow(base, exponent))
        .filter(|&power| power < before)
}

/// `(1/x, n)` when `id` is `x^-n` (`n` = 2..=4) and `1/x` is an earlier node that
/// `live` marks, or `(x^(-1/2), m)` when `id` is `x^-1` (`m` = 2) or `x^(-k-1/2)` (`m` =
/// 2k + 1, `k` = 1..=3) and `x^(-1/2)` is: such a power is computed as the product of
/// `n` copies of that reciprocal (or reciprocal root) instead of dividing again
/// (`live`: the nodes being computed).
fn shared_reciprocal_power(
    graph: &Graph,
    id: ExprId,
    live: impl Fn(ExprId) -> bool,
) -> Option<(ExprId, u32)> {
    let Node::Pow(base, exponent) = graph.node(id) else {
        return None;
    };
    let exponent = graph.as_const(*exponent)?;
    let (factor, count) = match exponent.as_int() {
        Some(-1) if never_negative(graph, *base, NEVER_NEGATIVE_DEPTH) => (Num::rational(-1, 2), 2),
        Some(-1) => return None,
        Some(n @ -4..=-2) => (Num::int(-1), n.unsigned_abs() as u32),
        Some(_) => return None,
        None => {
            let e = exponent.to_f64();
            let whole = half_power_whole(e).filter(|_| e < 0.0)?;
            (Num::rational(-1, 2), 2 * whole + 1)
        }
    };
    let reciprocal = earlier_power(graph, *base, factor, id)?;
    live(reciprocal).then_some((reciprocal, count))
}

/// How deep [`never_negative`] looks below a node before it answers "unknown".
const NEVER_NEGATIVE_DEPTH: u32 = 8;

/// Whether `id` is `+0.0`, positive or NaN for every value of its symbols (never
/// `-0.0`, so that its square root is never negative either), by its structure:
/// non-negative constants, even integer powers, `exp`, `abs`, constant powers, sums and
/// products of such (`1 + x²`, `1/sqrt(1 + x²)`), and invariants whose definitions are
/// such. `false` means "not known", looking at most `depth` levels down.
fn never_negative(graph: &Graph, id: ExprId, depth: u32) -> bool {
    let below = |child: ExprId| depth > 0 && never_negative(graph, child, depth - 1);
    match graph.node(id) {
        Node::Const(c) => c.to_f64().is_sign_positive(),
        Node::Pow(base, exponent) => graph
            .as_const(*exponent)
            .is_some_and(|e| e.as_int().is_some_and(|n| n % 2 == 0) || below(*base)),
        Node::Fn1(Func1::Exp | Func1::Abs, _) => true,
        Node::Sym(sym) => graph.invariant_definition(*sym).is_some_and(&below),
        Node::Add(children) | Node::Mul(children) => children.iter().all(|&c| below(c)),
        _ => false,
    }
}

/// The graph's `base^(1/2)` when it exists with an id below `before` (so it is computed
/// first), for a half-integer power of `base` or its reciprocal root to reuse.
fn square_root_node(graph: &Graph, base: ExprId, before: ExprId) -> Option<ExprId> {
    earlier_power(graph, base, Num::rational(1, 2), before)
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
pub(super) fn for_each_emitted_operand(
    graph: &Graph,
    reachable: &[bool],
    id: ExprId,
    mut visit: impl FnMut(ExprId),
) {
    if let Some((reciprocal, count)) = shared_reciprocal_power(graph, id, |e| reachable[e.index()])
    {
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

/// Lowers nodes, reading the temporaries named so far.
pub(super) struct Lowering<'g> {
    pub(super) graph: &'g Graph,
    pub(super) temporary_of: Vec<Option<usize>>,
}

impl Lowering<'_> {
    /// A reference to `id` from a parent: its temporary, or its inlined definition.
    pub(super) fn operand(&self, id: ExprId) -> Lowered {
        match self.temporary_of[id.index()] {
            Some(index) => Lowered::Temp(index),
            None => self.definition(id),
        }
    }

    /// What computes `id` from its operands.
    pub(super) fn definition(&self, id: ExprId) -> Lowered {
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
        if let Some((reciprocal, count)) = shared_reciprocal_power(self.graph, id, scheduled) {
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
