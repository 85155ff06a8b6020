//! Symbolic differentiation on the DAG, memoised per `(node, symbol)`.
//!
//! Derivatives are built with the canonical constructors, so they share nodes with the
//! expressions they came from (`d/dx sin(x) = cos(x)` reuses `x`; `d/dx tan(x)` reuses
//! `tan(x)`). The pass walks the reachable nodes in id order, so deep expressions cost
//! no recursion.
//!
//! Non-smooth functions get one-sided derivatives, chosen so that generated Jacobians are
//! defined everywhere:
//! - `d abs(x) = sign(x) dx`, which is 0 at `x = 0` (the mean of the one-sided slopes);
//! - `d sign(x) = 0` (the jump at 0 has no derivative; 0 is the value on both sides);
//! - `d min(a, b) = da` where `a <= b`, else `db` (ties take the first operand by id);
//! - `d max(a, b) = da` where `a >= b`, else `db`;
//! - `d select(l < r, t, e) = select(l < r, dt, de)`: the derivative of the branch taken,
//!   i.e. the one-sided derivative from the side the comparison selects;
//! - `d 0^e = 0`: zero to a variable power is piecewise constant (0, 1 or infinite).

use std::collections::HashMap;

use crate::expr::{Cmp, ExprId, Func1, Func2, Graph, Node, SymId};

impl Graph {
    /// `∂ expr / ∂ wrt`.
    pub fn derivative(&mut self, expr: ExprId, wrt: SymId) -> ExprId {
        if let Some(&d) = self.derivative_memo.get(&(expr, wrt)) {
            return d;
        }
        let memo = &self.derivative_memo;
        let pending = self.postorder(&[expr], |id| memo.contains_key(&(id, wrt)));
        for id in pending {
            let d = self.derivative_node(id, wrt);
            self.derivative_memo.insert((id, wrt), d);
        }
        self.derivative_memo[&(expr, wrt)]
    }

    /// `[∂ outputs[i] / ∂ wrt[j]]`, row-major.
    pub fn jacobian(&mut self, outputs: &[ExprId], wrt: &[SymId]) -> Vec<Vec<ExprId>> {
        outputs
            .iter()
            .map(|&f| wrt.iter().map(|&s| self.derivative(f, s)).collect())
            .collect()
    }

    /// Total derivative `Σ_s ∂expr/∂s · rate(s)` over the given `(symbol, rate)` pairs,
    /// e.g. the time derivative with `q̇ = u` and `u̇` symbols.
    pub fn total_derivative(&mut self, expr: ExprId, rates: &[(SymId, ExprId)]) -> ExprId {
        let terms: Vec<ExprId> = rates
            .iter()
            .map(|&(s, rate)| {
                let partial = self.derivative(expr, s);
                self.mul2(partial, rate)
            })
            .collect();
        self.add(&terms)
    }

    /// The derivative of one node whose children are already differentiated.
    pub(crate) fn derivative_node(&mut self, id: ExprId, wrt: SymId) -> ExprId {
        let node = self.node(id).clone();
        let mut d: HashMap<ExprId, ExprId> = HashMap::new();
        self.for_each_child(id, |c| {
            d.insert(c, self.derivative_memo[&(c, wrt)]);
        });
        let mut children_zero = true;
        self.for_each_child(id, |c| children_zero &= self.is_zero(d[&c]));
        match node {
            Node::Const(_) => self.int(0),
            Node::Sym(s) => self.int(i64::from(s == wrt)),
            _ if children_zero => self.int(0),
            Node::Add(xs) => {
                let ds: Vec<ExprId> = xs.iter().map(|x| d[x]).collect();
                self.add(&ds)
            }
            Node::Mul(xs) => {
                let mut terms = Vec::with_capacity(xs.len());
                for (i, x) in xs.iter().enumerate() {
                    if self.is_zero(d[x]) {
                        continue;
                    }
                    let mut factors: Vec<ExprId> = xs
                        .iter()
                        .enumerate()
                        .filter(|&(j, _)| j != i)
                        .map(|(_, &y)| y)
                        .collect();
                    factors.push(d[x]);
                    terms.push(self.mul(&factors));
                }
                self.add(&terms)
            }
            Node::Pow(base, _) if self.is_zero(base) => self.int(0),
            Node::Pow(base, exponent) => {
                let (db, de) = (d[&base], d[&exponent]);
                if self.is_zero(de) {
                    // e b^(e-1) db
                    let minus_one = self.int(-1);
                    let e_minus_one = self.add2(exponent, minus_one);
                    let power = self.pow(base, e_minus_one);
                    self.mul(&[exponent, power, db])
                } else {
                    // b^e (de ln|b| + e db / b). Where b < 0, b^e is real only at integer
                    // e, so the de term can only matter where de = 0 (a piecewise constant
                    // exponent); ln|b| makes it vanish there instead of giving NaN.
                    let abs_base = self.abs(base);
                    let ln_base = self.ln(abs_base);
                    let first = self.mul2(de, ln_base);
                    let ratio = self.div(db, base);
                    let second = self.mul2(exponent, ratio);
                    let sum = self.add2(first, second);
                    self.mul2(id, sum)
                }
            }
            Node::Fn1(func, x) => {
                let dx = d[&x];
                let outer = match func {
                    Func1::Sin => self.cos(x),
                    Func1::Cos => {
                        let s = self.sin(x);
                        self.neg(s)
                    }
                    Func1::Tan => {
                        let squared = self.powi(id, 2);
                        let one = self.int(1);
                        self.add2(one, squared)
                    }
                    Func1::Atan => {
                        let squared = self.powi(x, 2);
                        let one = self.int(1);
                        let denominator = self.add2(one, squared);
                        self.powi(denominator, -1)
                    }
                    Func1::Exp => id,
                    Func1::Ln => self.powi(x, -1),
                    Func1::Abs => self.sign(x),
                    Func1::Tanh => {
                        let squared = self.powi(id, 2);
                        let one = self.int(1);
                        self.sub(one, squared)
                    }
                    Func1::Sign => self.int(0),
                };
                self.mul2(outer, dx)
            }
            Node::Fn2(Func2::Atan2, y, x) => {
                // (x dy - y dx) / (x² + y²)
                let (dy, dx) = (d[&y], d[&x]);
                let a = self.mul2(x, dy);
                let b = self.mul2(y, dx);
                let numerator = self.sub(a, b);
                let x2 = self.powi(x, 2);
                let y2 = self.powi(y, 2);
                let denominator = self.add2(x2, y2);
                self.div(numerator, denominator)
            }
            Node::Fn2(Func2::Min, a, b) => {
                let (da, db) = (d[&a], d[&b]);
                self.select(Cmp::Le, a, b, da, db)
            }
            Node::Fn2(Func2::Max, a, b) => {
                let (da, db) = (d[&a], d[&b]);
                self.select(Cmp::Ge, a, b, da, db)
            }
            Node::Select(cmp, [l, r, t, e]) => {
                let (dt, de) = (d[&t], d[&e]);
                self.select(cmp, l, r, dt, de)
            }
        }
    }
}
