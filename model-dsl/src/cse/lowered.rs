//! [`Lowered`]: a scheduled expression as the exact operations emitted code performs,
//! and its evaluation.

use crate::builtins;
use crate::eval::{apply_fn1, apply_fn2};
use crate::expr::{Cmp, Func1, Func2, SymId};
use crate::num::Num;

/// A function called by emitted code (through the caller's math module).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MathFn {
    Fn1(Func1),
    Fn2(Func2),
    /// `sqrt(x)`, for the exponents `1/2` and `-1/2`.
    Sqrt,
    /// `pow(x, y)`, for non-integer and non-constant exponents.
    Pow,
}

impl MathFn {
    /// Name of the function in the math module (and in operation counts).
    pub fn name(self) -> &'static str {
        match self {
            MathFn::Fn1(f) => builtins::of_fn1(f).name,
            MathFn::Fn2(f) => builtins::of_fn2(f).name,
            MathFn::Sqrt => "sqrt",
            MathFn::Pow => "pow",
        }
    }

    /// What generated C calls for it: the C column of its row of the builtins table.
    pub fn c_call(self) -> builtins::CCall {
        match self {
            MathFn::Fn1(f) => builtins::of_fn1(f).c,
            MathFn::Fn2(f) => builtins::of_fn2(f).c,
            MathFn::Sqrt | MathFn::Pow => {
                builtins::find(self.name())
                    .expect("sqrt and pow are builtins")
                    .c
            }
        }
    }
}

/// One term of an emitted sum: `+ value` or `- value`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SignedTerm {
    pub negative: bool,
    pub value: Lowered,
}

/// A scheduled expression as the operations emitted code performs, left to right.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Lowered {
    /// A literal.
    Const(Num),
    /// A symbol, read however the caller says.
    Sym(SymId),
    /// The temporary at this index of [`Schedule::temporaries`].
    Temp(usize),
    /// `-x`.
    Neg(Box<Lowered>),
    /// `t0 ± t1 ± ...` (at least two terms), evaluated left to right.
    Sum(Vec<SignedTerm>),
    /// `f0 * f1 * ...` (at least two factors), evaluated left to right.
    Product(Vec<Lowered>),
    /// `1.0 / x`.
    Recip(Box<Lowered>),
    /// `name(args...)`.
    Call(MathFn, Vec<Lowered>),
    /// `powi(x, n)`: an integer power, by repeated squaring like `f64::powi`.
    Powi(Box<Lowered>, i32),
    /// `if lhs <cmp> rhs { then } else { otherwise }`: `[lhs, rhs, then, otherwise]`.
    Select(Cmp, Box<[Lowered; 4]>),
}

impl Lowered {
    /// Value, given the values of the temporaries computed so far and of the symbols.
    pub fn eval(&self, temporaries: &[f64], value_of: &impl Fn(SymId) -> f64) -> f64 {
        self.eval_with(&|i| temporaries[i], value_of)
    }

    /// Value, reading temporary `i` as `temporary(i)`.
    pub(super) fn eval_with(
        &self,
        temporary: &impl Fn(usize) -> f64,
        value_of: &impl Fn(SymId) -> f64,
    ) -> f64 {
        let eval = |v: &Lowered| v.eval_with(temporary, value_of);
        match self {
            Lowered::Const(c) => c.to_f64(),
            Lowered::Sym(s) => value_of(*s),
            Lowered::Temp(i) => temporary(*i),
            Lowered::Neg(x) => -eval(x),
            Lowered::Sum(terms) => {
                let signed = |t: &SignedTerm| (t.negative, eval(&t.value));
                let (first_negative, first) = signed(&terms[0]);
                let start = if first_negative { -first } else { first };
                terms[1..].iter().map(signed).fold(
                    start,
                    |acc, (negative, v)| {
                        if negative {
                            acc - v
                        } else {
                            acc + v
                        }
                    },
                )
            }
            Lowered::Product(factors) => factors[1..]
                .iter()
                .fold(eval(&factors[0]), |acc, f| acc * eval(f)),
            Lowered::Recip(x) => 1.0 / eval(x),
            Lowered::Call(func, args) => {
                let args: Vec<f64> = args.iter().map(eval).collect();
                match func {
                    MathFn::Fn1(f) => apply_fn1(*f, args[0]),
                    MathFn::Fn2(f) => apply_fn2(*f, args[0], args[1]),
                    MathFn::Sqrt => args[0].sqrt(),
                    MathFn::Pow => args[0].powf(args[1]),
                }
            }
            Lowered::Powi(x, n) => eval(x).powi(*n),
            Lowered::Select(cmp, operands) => {
                let [lhs, rhs, then, otherwise] = &**operands;
                if cmp.holds(eval(lhs), eval(rhs)) {
                    eval(then)
                } else {
                    eval(otherwise)
                }
            }
        }
    }
}

/// Calls `visit` for every temporary `value` reads (once per reference).
pub(super) fn for_each_temporary(value: &Lowered, visit: &mut impl FnMut(usize)) {
    match value {
        Lowered::Const(_) | Lowered::Sym(_) => {}
        Lowered::Temp(i) => visit(*i),
        Lowered::Neg(x) | Lowered::Recip(x) | Lowered::Powi(x, _) => for_each_temporary(x, visit),
        Lowered::Sum(terms) => terms
            .iter()
            .for_each(|t| for_each_temporary(&t.value, visit)),
        Lowered::Product(values) | Lowered::Call(_, values) => {
            values.iter().for_each(|v| for_each_temporary(v, visit))
        }
        Lowered::Select(_, operands) => operands.iter().for_each(|o| for_each_temporary(o, visit)),
    }
}
