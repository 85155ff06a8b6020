//! Canonicalising constructors: every node of a [`Graph`] is built here, so that
//! equal expressions get equal ids.
//!
//! The rules are local, cheap and value-preserving (up to floating-point rounding of
//! folded constants). Each one names the identity it uses:
//!
//! | rule | identity | where |
//! |---|---|---|
//! | flatten | `(a + b) + c = a + b + c`, same for `*` | [`Graph::add`], [`Graph::mul`] |
//! | order | operands sorted by id, so `a + b` and `b + a` are one node | add, mul, min, max |
//! | fold | constant operands are combined exactly where rational | all |
//! | collect terms | `2x + 3x = 5x`, `x + x = 2x` | add |
//! | collect powers | `x * x = x^2`, `x^a x^b = x^(a+b)` | mul |
//! | zero / one | `x + 0 = x`, `x * 0 = 0`, `x * 1 = x`, `x^0 = 1`, `x^1 = x` | add, mul, pow |
//! | distribute a number | `c (a + b) = c a + c b` for a numeric `c` only (SymPy's rule) | mul |
//! | power of power | `(x^a)^n = x^(a n)` for integer `n` | pow |
//! | power of product | `(x y)^n = x^n y^n` for integer `n` | pow |
//! | Pythagoras | `m sin²a + m cos²a = m` for equal coefficient `m` | add |
//! | parity | `sin(-x) = -sin x`, `cos(-x) = cos x` (and tan, atan, tanh, sign, abs) | fn1 |
//! | tangent of an arctangent | `tan(atan x) = x` | fn1 |
//! | trigonometry of an arctangent (a pass over finished roots, after differentiation) | `cos(atan x) = 1/sqrt(1 + x²)`, `sin(atan x) = x/sqrt(1 + x²)`; from `\|x\| = 1e100`, before `x²` could overflow, `1/\|x\|` and `sign x`, which those round to there | [`Graph::rewrite_trig_of_atan`] |
//! | identical branches | `select(c, a, a) = a`, `min(a, a) = a` | select, min, max |
//!
//! `x * x^-1` collects to `1`: like every computer-algebra system, the constructors treat
//! expressions as functions where they are defined. Nothing here rewrites globally, so
//! the cost of a construction is bounded by the size of its operands.

use std::collections::{BTreeMap, HashMap};

use crate::expr::{Cmp, ExprId, Func1, Func2, Graph, Node, SymId};
use crate::num::Num;

/// The magnitude from which `cos(atan y)` and `sin(atan y)` are `1/|y|` and `sign y`:
/// far above `1/sqrt(f64::EPSILON)`, where `1 + y²` rounds to `y²`, and low enough that
/// neither `y²` (overflow beyond `1.3e154`) nor the derivatives' `(1 + y²)^(-3/2)`
/// (underflow beyond `1e102`) leave the normal range below it.
const ATAN_SQUARE_BOUND: f64 = 1e100;

impl Graph {
    /// `Σ terms`, canonical.
    pub fn add(&mut self, terms: &[ExprId]) -> ExprId {
        let mut constant = Num::int(0);
        let mut coefficients: BTreeMap<ExprId, Num> = BTreeMap::new();
        let mut pending: Vec<ExprId> = terms.iter().rev().copied().collect();
        while let Some(term) = pending.pop() {
            match self.node(term) {
                Node::Const(c) => constant = constant + *c,
                Node::Add(xs) => pending.extend(xs.iter().rev().copied()),
                _ => {
                    let (c, rest) = self.split_coefficient(term);
                    let entry = coefficients.entry(rest).or_insert(Num::int(0));
                    *entry = *entry + c;
                }
            }
        }
        self.collect_pythagorean(&mut coefficients, &mut constant);
        let mut operands: Vec<ExprId> = Vec::with_capacity(coefficients.len() + 1);
        for (rest, c) in coefficients {
            if !c.is_zero() {
                operands.push(self.scale(c, rest));
            }
        }
        if !constant.is_zero() {
            operands.push(self.num(constant));
        }
        match operands.len() {
            0 => self.int(0),
            1 => operands[0],
            _ => {
                operands.sort();
                operands.dedup();
                self.intern(Node::Add(operands.into_boxed_slice()))
            }
        }
    }

    /// `a + b`.
    pub fn add2(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.add(&[a, b])
    }

    /// `a - b`.
    pub fn sub(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let minus_b = self.neg(b);
        self.add(&[a, minus_b])
    }

    /// `-a`.
    pub fn neg(&mut self, a: ExprId) -> ExprId {
        let minus_one = self.int(-1);
        self.mul(&[minus_one, a])
    }

    /// `Π factors`, canonical.
    pub fn mul(&mut self, factors: &[ExprId]) -> ExprId {
        let mut coefficient = Num::int(1);
        let mut exponents: BTreeMap<ExprId, Vec<ExprId>> = BTreeMap::new();
        let mut pending: Vec<ExprId> = factors.iter().rev().copied().collect();
        while let Some(factor) = pending.pop() {
            match self.node(factor) {
                Node::Const(c) => coefficient = coefficient * *c,
                Node::Mul(xs) => pending.extend(xs.iter().rev().copied()),
                Node::Pow(base, exponent) => {
                    exponents.entry(*base).or_default().push(*exponent);
                }
                _ => {
                    let one = self.int(1);
                    exponents.entry(factor).or_default().push(one);
                }
            }
        }
        if coefficient.is_zero() {
            return self.int(0);
        }
        let mut operands: Vec<ExprId> = Vec::with_capacity(exponents.len() + 1);
        for (base, exps) in exponents {
            let exponent = self.add(&exps);
            let power = self.pow(base, exponent);
            match self.node(power).clone() {
                Node::Const(c) => coefficient = coefficient * c,
                Node::Mul(xs) => {
                    for x in xs.iter().copied() {
                        match self.as_const(x) {
                            Some(c) => coefficient = coefficient * c,
                            None => operands.push(x),
                        }
                    }
                }
                _ => operands.push(power),
            }
        }
        // Again: a collected power can fold to 0, `((0^(-1/2))^(-1/2))^2 = 0^(1/2)`.
        if coefficient.is_zero() {
            return self.int(0);
        }
        if self.has_repeated_base(&operands) {
            // A collected power expanded (`sqrt(x y)^2 = x y`, `((x^2)^(1/2))^2 = x^2`)
            // into factors whose bases are already present: multiply again to collect.
            operands.push(self.num(coefficient));
            return self.mul(&operands);
        }
        if operands.is_empty() {
            return self.num(coefficient);
        }
        if coefficient.is_one() {
            if operands.len() == 1 {
                return operands[0];
            }
        } else if operands.len() == 1 {
            if let Node::Add(terms) = self.node(operands[0]).clone() {
                let c = self.num(coefficient);
                let scaled: Vec<ExprId> = terms.iter().map(|&t| self.mul(&[c, t])).collect();
                return self.add(&scaled);
            }
        }
        if !coefficient.is_one() {
            operands.push(self.num(coefficient));
        }
        operands.sort();
        self.intern(Node::Mul(operands.into_boxed_slice()))
    }

    /// Whether two factors have the same base, in the sense [`Graph::mul`] collects.
    fn has_repeated_base(&self, factors: &[ExprId]) -> bool {
        let mut bases: Vec<ExprId> = factors
            .iter()
            .map(|&f| match self.node(f) {
                Node::Pow(base, _) => *base,
                _ => f,
            })
            .collect();
        bases.sort();
        bases.windows(2).any(|pair| pair[0] == pair[1])
    }

    /// `a * b`.
    pub fn mul2(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.mul(&[a, b])
    }

    /// `a / b`.
    pub fn div(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let inverse = self.powi(b, -1);
        self.mul(&[a, inverse])
    }

    /// `base ^ n` for an integer `n`.
    pub fn powi(&mut self, base: ExprId, n: i64) -> ExprId {
        let exponent = self.int(n);
        self.pow(base, exponent)
    }

    /// `sqrt(x)`, represented as `x^(1/2)`.
    pub fn sqrt(&mut self, x: ExprId) -> ExprId {
        let half = self.num(Num::rational(1, 2));
        self.pow(x, half)
    }

    /// `base ^ exponent`, canonical.
    pub fn pow(&mut self, base: ExprId, exponent: ExprId) -> ExprId {
        let exponent_const = self.as_const(exponent);
        if let Some(e) = exponent_const {
            if e.is_zero() {
                return self.int(1);
            }
            if e.is_one() {
                return base;
            }
        }
        if let Some(b) = self.as_const(base) {
            if b.is_one() && b.is_exact() {
                return base;
            }
            if let Some(e) = exponent_const {
                if b.is_zero() && !e.is_negative() {
                    return self.int(0);
                }
                if let Some(folded) = fold_power(b, e) {
                    return self.num(folded);
                }
            }
        }
        let integer_exponent = exponent_const.and_then(Num::as_int);
        if let Some(n) = integer_exponent {
            match self.node(base).clone() {
                Node::Pow(inner_base, inner_exponent) => {
                    let n_expr = self.int(n);
                    let combined = self.mul(&[inner_exponent, n_expr]);
                    return self.pow(inner_base, combined);
                }
                Node::Mul(xs) => {
                    let powers: Vec<ExprId> = xs.iter().map(|&x| self.powi(x, n)).collect();
                    return self.mul(&powers);
                }
                _ => {}
            }
        }
        self.intern(Node::Pow(base, exponent))
    }

    /// A unary elementary function, canonical.
    pub fn fn1(&mut self, func: Func1, x: ExprId) -> ExprId {
        if let Some(c) = self.as_const(x) {
            return self.fold_fn1(func, c);
        }
        let (c, _) = self.split_coefficient(x);
        if c.is_negative() {
            let minus_x = self.neg(x);
            match func {
                Func1::Sin | Func1::Tan | Func1::Atan | Func1::Tanh | Func1::Sign => {
                    let f = self.fn1(func, minus_x);
                    return self.neg(f);
                }
                Func1::Cos | Func1::Abs => return self.fn1(func, minus_x),
                Func1::Exp | Func1::Ln => {}
            }
        }
        if func == Func1::Abs {
            if let Node::Fn1(Func1::Abs, _) = self.node(x) {
                return x;
            }
        }
        if let (Func1::Tan, Node::Fn1(Func1::Atan, y)) = (func, self.node(x)) {
            return *y;
        }
        self.intern(Node::Fn1(func, x))
    }

    /// `roots` with every `cos(atan y)` and `sin(atan y)` rewritten without
    /// transcendental functions ([`Self::trig_of_atan`]), and the image of each node that
    /// changed, in id order. A pass rather than a constructor rule, so that derivatives
    /// are taken of the trigonometric form: `d sin(atan y)/dy` is
    /// `cos(atan y) / (1 + y²)`, where differentiating `y / sqrt(1 + y²)` would give a
    /// difference of two terms that cancel for large `y`.
    pub fn rewrite_trig_of_atan(
        &mut self,
        roots: &[ExprId],
    ) -> (Vec<ExprId>, Vec<(ExprId, ExprId)>) {
        let mut image: HashMap<ExprId, ExprId> = HashMap::new();
        let mut changed = Vec::new();
        for id in self.postorder(roots, |_| false) {
            let node = self.node(id).clone();
            let new = match node {
                Node::Fn1(func @ (Func1::Cos | Func1::Sin), original) => {
                    let angle = image[&original];
                    match *self.node(angle) {
                        Node::Fn1(Func1::Atan, y) => self.trig_of_atan(func, y),
                        _ if angle == original => id,
                        _ => self.fn1(func, angle),
                    }
                }
                _ => {
                    let mut same = true;
                    self.for_each_child(id, |child| same &= image[&child] == child);
                    if same {
                        id
                    } else {
                        self.rebuild(&node, |child| image[&child])
                    }
                }
            };
            if new != id {
                changed.push((id, new));
            }
            image.insert(id, new);
        }
        changed.sort();
        (roots.iter().map(|r| image[r]).collect(), changed)
    }

    /// `cos(atan y)` or `sin(atan y)` without the transcendental functions:
    /// `1/sqrt(1 + y²)` and `y/sqrt(1 + y²)` below [`ATAN_SQUARE_BOUND`], `1/|y|` and
    /// `sign y` from there on, where `1 + y²` rounds to `y²` (so both sides are the exact
    /// value rounded) and beyond `1.3e154`, where `y²` would overflow to infinity.
    fn trig_of_atan(&mut self, func: Func1, y: ExprId) -> ExprId {
        let one = self.int(1);
        let y2 = self.powi(y, 2);
        let radicand = self.add2(one, y2);
        let minus_half = self.num(Num::rational(-1, 2));
        let reciprocal_root = self.pow(radicand, minus_half);
        let abs_y = self.abs(y);
        let (moderate, large) = if func == Func1::Cos {
            (reciprocal_root, self.powi(abs_y, -1))
        } else {
            (self.mul2(y, reciprocal_root), self.sign(y))
        };
        let bound = self.constant(ATAN_SQUARE_BOUND);
        self.select(Cmp::Lt, abs_y, bound, moderate, large)
    }

    pub fn sin(&mut self, x: ExprId) -> ExprId {
        self.fn1(Func1::Sin, x)
    }

    pub fn cos(&mut self, x: ExprId) -> ExprId {
        self.fn1(Func1::Cos, x)
    }

    pub fn tan(&mut self, x: ExprId) -> ExprId {
        self.fn1(Func1::Tan, x)
    }

    pub fn atan(&mut self, x: ExprId) -> ExprId {
        self.fn1(Func1::Atan, x)
    }

    pub fn exp(&mut self, x: ExprId) -> ExprId {
        self.fn1(Func1::Exp, x)
    }

    pub fn ln(&mut self, x: ExprId) -> ExprId {
        self.fn1(Func1::Ln, x)
    }

    pub fn abs(&mut self, x: ExprId) -> ExprId {
        self.fn1(Func1::Abs, x)
    }

    pub fn tanh(&mut self, x: ExprId) -> ExprId {
        self.fn1(Func1::Tanh, x)
    }

    pub fn sign(&mut self, x: ExprId) -> ExprId {
        self.fn1(Func1::Sign, x)
    }

    /// A binary function, canonical.
    pub fn fn2(&mut self, func: Func2, a: ExprId, b: ExprId) -> ExprId {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b)) {
            let (x, y) = (x.to_f64(), y.to_f64());
            let value = match func {
                Func2::Atan2 => x.atan2(y),
                Func2::Min => x.min(y),
                Func2::Max => x.max(y),
            };
            return self.constant(value);
        }
        match func {
            Func2::Atan2 => self.intern(Node::Fn2(func, a, b)),
            Func2::Min | Func2::Max => {
                if a == b {
                    return a;
                }
                let (lo, hi) = if a < b { (a, b) } else { (b, a) };
                self.intern(Node::Fn2(func, lo, hi))
            }
        }
    }

    pub fn atan2(&mut self, y: ExprId, x: ExprId) -> ExprId {
        self.fn2(Func2::Atan2, y, x)
    }

    pub fn min(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.fn2(Func2::Min, a, b)
    }

    pub fn max(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.fn2(Func2::Max, a, b)
    }

    /// `if lhs <cmp> rhs { then } else { otherwise }`, canonical.
    pub fn select(
        &mut self,
        cmp: Cmp,
        lhs: ExprId,
        rhs: ExprId,
        then: ExprId,
        otherwise: ExprId,
    ) -> ExprId {
        if then == otherwise {
            return then;
        }
        if let (Some(l), Some(r)) = (self.as_const(lhs), self.as_const(rhs)) {
            return if cmp.holds(l.to_f64(), r.to_f64()) {
                then
            } else {
                otherwise
            };
        }
        self.intern(Node::Select(cmp, [lhs, rhs, then, otherwise]))
    }

    /// Replaces symbols by expressions everywhere in `roots`, rebuilding through the
    /// canonical constructors (so the result is simplified again).
    pub fn substitute(&mut self, roots: &[ExprId], map: &HashMap<SymId, ExprId>) -> Vec<ExprId> {
        let mut memo: HashMap<ExprId, ExprId> = HashMap::new();
        roots
            .iter()
            .map(|&r| self.substitute_one(r, map, &mut memo))
            .collect()
    }

    fn substitute_one(
        &mut self,
        root: ExprId,
        map: &HashMap<SymId, ExprId>,
        memo: &mut HashMap<ExprId, ExprId>,
    ) -> ExprId {
        for id in self.postorder(&[root], |id| memo.contains_key(&id)) {
            let node = self.node(id).clone();
            let new = match node {
                Node::Sym(s) => map.get(&s).copied().unwrap_or(id),
                _ => self.rebuild(&node, |c| memo[&c]),
            };
            memo.insert(id, new);
        }
        memo[&root]
    }

    /// Builds `node` again through the constructors with its children mapped by `child`.
    pub fn rebuild(&mut self, node: &Node, mut child: impl FnMut(ExprId) -> ExprId) -> ExprId {
        match node {
            Node::Const(c) => self.num(*c),
            Node::Sym(s) => self.sym(*s),
            Node::Add(xs) => {
                let ys: Vec<ExprId> = xs.iter().map(|&x| child(x)).collect();
                self.add(&ys)
            }
            Node::Mul(xs) => {
                let ys: Vec<ExprId> = xs.iter().map(|&x| child(x)).collect();
                self.mul(&ys)
            }
            Node::Pow(b, e) => {
                let (b, e) = (child(*b), child(*e));
                self.pow(b, e)
            }
            Node::Fn1(f, x) => {
                let x = child(*x);
                self.fn1(*f, x)
            }
            Node::Fn2(f, a, b) => {
                let (a, b) = (child(*a), child(*b));
                self.fn2(*f, a, b)
            }
            Node::Select(cmp, [l, r, t, e]) => {
                let (l, r, t, e) = (child(*l), child(*r), child(*t), child(*e));
                self.select(*cmp, l, r, t, e)
            }
        }
    }

    /// Splits `term` into a numeric coefficient and the rest: `3 x y -> (3, x y)`.
    pub fn split_coefficient(&mut self, term: ExprId) -> (Num, ExprId) {
        match self.node(term) {
            Node::Const(c) => {
                let c = *c;
                (c, self.int(1))
            }
            Node::Mul(xs) => {
                let xs = xs.clone();
                let Some(pos) = xs.iter().position(|&x| self.as_const(x).is_some()) else {
                    return (Num::int(1), term);
                };
                let c = self.as_const(xs[pos]).unwrap_or(Num::int(1));
                let rest: Vec<ExprId> = xs
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| i != pos)
                    .map(|(_, &x)| x)
                    .collect();
                let rest = match rest.len() {
                    1 => rest[0],
                    _ => self.intern(Node::Mul(rest.into_boxed_slice())),
                };
                (c, rest)
            }
            _ => (Num::int(1), term),
        }
    }

    /// `c * rest` where `rest` has no numeric factor.
    fn scale(&mut self, c: Num, rest: ExprId) -> ExprId {
        if c.is_one() && c.is_exact() {
            return rest;
        }
        if self.is_one(rest) {
            return self.num(c);
        }
        let c_expr = self.num(c);
        let mut operands: Vec<ExprId> = match self.node(rest) {
            Node::Mul(xs) => xs.to_vec(),
            _ => vec![rest],
        };
        operands.push(c_expr);
        operands.sort();
        self.intern(Node::Mul(operands.into_boxed_slice()))
    }

    /// Applies `m sin²a + m cos²a = m` to collected terms.
    fn collect_pythagorean(
        &mut self,
        coefficients: &mut BTreeMap<ExprId, Num>,
        constant: &mut Num,
    ) {
        let candidates: Vec<(ExprId, Num, Vec<ExprId>, usize, ExprId)> = coefficients
            .iter()
            .filter_map(|(&rest, &c)| {
                let factors = match self.node(rest) {
                    Node::Mul(xs) => xs.to_vec(),
                    _ => vec![rest],
                };
                let pos = factors
                    .iter()
                    .position(|&f| self.sin_squared_argument(f).is_some())?;
                let angle = self.sin_squared_argument(factors[pos])?;
                Some((rest, c, factors, pos, angle))
            })
            .collect();
        for (rest, c, mut factors, pos, angle) in candidates {
            let cos = self.cos(angle);
            factors[pos] = self.powi(cos, 2);
            let partner = self.mul(&factors);
            if coefficients.get(&partner) != Some(&c) || coefficients.get(&rest) != Some(&c) {
                continue;
            }
            coefficients.remove(&partner);
            coefficients.remove(&rest);
            factors.remove(pos);
            let common = self.mul(&factors);
            match self.as_const(common) {
                Some(k) => *constant = *constant + k * c,
                None => {
                    let entry = coefficients.entry(common).or_insert(Num::int(0));
                    *entry = *entry + c;
                }
            }
        }
    }

    fn sin_squared_argument(&self, factor: ExprId) -> Option<ExprId> {
        let Node::Pow(base, exponent) = self.node(factor) else {
            return None;
        };
        let two = self.as_const(*exponent)?.as_int()? == 2;
        match self.node(*base) {
            Node::Fn1(Func1::Sin, angle) if two => Some(*angle),
            _ => None,
        }
    }

    fn fold_fn1(&mut self, func: Func1, c: Num) -> ExprId {
        let zero = c.is_zero() && c.is_exact();
        match func {
            Func1::Sin | Func1::Tan | Func1::Atan | Func1::Tanh if zero => self.int(0),
            Func1::Cos | Func1::Exp if zero => self.int(1),
            Func1::Ln if c.is_one() && c.is_exact() => self.int(0),
            Func1::Abs if c.is_exact() => {
                let value = if c.is_negative() { -c } else { c };
                self.num(value)
            }
            Func1::Sign => {
                let value = c.to_f64();
                self.int(if value > 0.0 {
                    1
                } else if value < 0.0 {
                    -1
                } else {
                    0
                })
            }
            _ => {
                let value = crate::eval::apply_fn1(func, c.to_f64());
                self.constant(value)
            }
        }
    }
}

/// Folds `b^e` for constants where the result is exact, or where either is inexact
/// (rounded as evaluation rounds it). An exact base to an integer power always folds,
/// to a double if the rational overflows (as [`Num::mul`] does, so that `c c = c^2`),
/// except where that is infinite: `0^-1` stays a power.
fn fold_power(b: Num, e: Num) -> Option<Num> {
    if let Some(n) = e.as_int() {
        let res = b.powi(n);
        return (!b.is_exact() || res.to_f64().is_finite()).then_some(res);
    }
    if let (Num::Rational(bn, bd), Num::Rational(1, 2)) = (b, e) {
        let root = |v: i64| -> Option<i64> {
            let r = (v as f64).sqrt().round() as i64;
            (r >= 0 && r.checked_mul(r) == Some(v)).then_some(r)
        };
        if bn >= 0 {
            if let (Some(rn), Some(rd)) = (root(bn), root(bd)) {
                return Some(Num::rational(rn, rd));
            }
        }
        return None;
    }
    (!b.is_exact() || !e.is_exact()).then(|| Num::from_f64(b.to_f64().powf(e.to_f64())))
}
