//! Lowering of a [`Schedule`] to Rust tokens: its body (one `let` per temporary, one
//! `let (..) = if .. { .. } else { .. };` per block of selects, the temporaries of a
//! side inside it), then one caller-written statement per output.
//!
//! The caller decides everything that depends on where the code goes:
//! - how a symbol is read (`p.ms`, `x[IDX_ZS]`), through a closure;
//! - how an output is written (`res[3] = value;`), through a closure;
//! - which module provides the math functions, through a path (`::vehicle::math`), so
//!   that generated code needs no `std`. The module must provide, for `f64`:
//!   `sin cos tan atan exp ln abs tanh sign sqrt` (one argument), `atan2 min max pow`
//!   (two), and `powi(x, n: i32)`, with the conventions of [`crate::eval`] (`sign(0) = 0`,
//!   `powi` as `f64::powi`, `pow` as `f64::powf`).
//!
//! The code is the [`Lowered`] form of the schedule printed as is, so it performs the
//! operations [`Schedule::eval`] performs, in the same order (a block binds one result
//! as `f64`, several as an untyped tuple: each element is an `f64` expression). Every compound operand is
//! parenthesised (`a - (2.0 * b)`, `(-2.0) * x`); chains of one operator are written
//! flat (`a + b - c` is `(a + b) - c` in Rust too). Constants are printed with the
//! shortest digits that read back as the same `f64`.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

use crate::cse::{Branch, Lowered, Output, Schedule, SignedTerm, Step};
use crate::expr::{Cmp, SymId};

/// The statements computing `schedule`: its body (`let tN: f64 = ...;` for each
/// temporary, `let (tA, tB) = if ... { ... } else { ... };` for each block), then
/// `output(index, output, value)` for each output, where `value` is an unparenthesised
/// expression (wrap it in parentheses to use it as an operand).
pub fn emit(
    schedule: &Schedule,
    math: &TokenStream,
    symbol: impl FnMut(SymId) -> TokenStream,
    mut output: impl FnMut(usize, &Output, TokenStream) -> TokenStream,
) -> TokenStream {
    let temporaries: Vec<Ident> = schedule
        .temporaries()
        .iter()
        .map(|t| Ident::new(&t.name, Span::call_site()))
        .collect();
    let mut printer = Printer {
        math,
        temporaries: &temporaries,
        symbol,
    };
    let mut tokens = printer.steps(schedule, schedule.body());
    for (index, out) in schedule.outputs().iter().enumerate() {
        let value = printer.expr(&out.value);
        tokens.extend(output(index, out, value));
    }
    tokens
}

/// `tokens` as formatted Rust source, inside a `fn generated() { ... }` wrapper. Parsing
/// them as a Rust file is also the check that they are valid Rust.
pub fn to_pretty_string(tokens: &TokenStream) -> Result<String, syn::Error> {
    let file: syn::File = syn::parse2(quote! { fn generated() { #tokens } })?;
    Ok(prettyplease::unparse(&file))
}

/// `value` as an `f64` literal that reads back as exactly `value` (a negative value is
/// `-` followed by a literal; NaN and infinities are the `f64` constants).
pub fn float_literal(value: f64) -> TokenStream {
    if value.is_nan() {
        return quote!(f64::NAN);
    }
    let magnitude = if value.is_infinite() {
        quote!(f64::INFINITY)
    } else {
        // `{:?}` is the shortest round-trip form and always a valid float literal
        // (`0.3333333333333333`, `2.0`, `1e300`).
        let text = format!("{:?}", value.abs());
        let literal = text
            .parse::<Literal>()
            .unwrap_or_else(|_| Literal::f64_unsuffixed(value.abs()));
        quote!(#literal)
    };
    if value.is_sign_negative() {
        quote!(-#magnitude)
    } else {
        magnitude
    }
}

/// Prints [`Lowered`] expressions.
struct Printer<'a, F> {
    math: &'a TokenStream,
    temporaries: &'a [Ident],
    symbol: F,
}

impl<F: FnMut(SymId) -> TokenStream> Printer<'_, F> {
    /// `let name: f64 = value;` per temporary; a block binds its results as a tuple
    /// (or as one `f64`), each side ending in the results' values on that side.
    fn steps(&mut self, schedule: &Schedule, steps: &[Step]) -> TokenStream {
        let mut tokens = TokenStream::new();
        for step in steps {
            match step {
                Step::Let(i) => {
                    let name = &self.temporaries[*i];
                    let value = self.expr(&schedule.temporaries()[*i].value);
                    tokens.extend(quote! { let #name: f64 = #value; });
                }
                Step::Branch(branch) => tokens.extend(self.branch(schedule, branch)),
            }
        }
        tokens
    }

    fn branch(&mut self, schedule: &Schedule, branch: &Branch) -> TokenStream {
        let (lhs, rhs) = (self.operand(&branch.lhs), self.operand(&branch.rhs));
        let cmp = comparison(branch.cmp);
        let then = self.steps(schedule, &branch.then);
        let otherwise = self.steps(schedule, &branch.otherwise);
        let names: Vec<Ident> = branch
            .results
            .iter()
            .map(|r| self.temporaries[r.temporary].clone())
            .collect();
        let then_values: Vec<TokenStream> =
            branch.results.iter().map(|r| self.expr(&r.then)).collect();
        let otherwise_values: Vec<TokenStream> = branch
            .results
            .iter()
            .map(|r| self.expr(&r.otherwise))
            .collect();
        if let ([name], [then_value], [otherwise_value]) =
            (&names[..], &then_values[..], &otherwise_values[..])
        {
            quote! {
                let #name: f64 = if #lhs #cmp #rhs {
                    #then #then_value
                } else {
                    #otherwise #otherwise_value
                };
            }
        } else {
            quote! {
                let (#(#names),*) = if #lhs #cmp #rhs {
                    #then (#(#then_values),*)
                } else {
                    #otherwise (#(#otherwise_values),*)
                };
            }
        }
    }

    /// `value` as an expression, without outer parentheses.
    fn expr(&mut self, value: &Lowered) -> TokenStream {
        let math = self.math;
        match value {
            Lowered::Const(c) => float_literal(c.to_f64()),
            Lowered::Sym(s) => (self.symbol)(*s),
            Lowered::Temp(i) => {
                let name = &self.temporaries[*i];
                quote!(#name)
            }
            Lowered::Neg(x) => {
                let x = self.operand(x);
                quote!(-#x)
            }
            Lowered::Sum(terms) => self.sum(terms),
            Lowered::Product(factors) => {
                let mut tokens = self.operand(&factors[0]);
                for factor in &factors[1..] {
                    let factor = self.operand(factor);
                    tokens.extend(quote!(* #factor));
                }
                tokens
            }
            Lowered::Recip(x) => {
                let x = self.operand(x);
                quote!(1.0 / #x)
            }
            Lowered::Call(func, args) => {
                let name = Ident::new(func.name(), Span::call_site());
                let args: Vec<TokenStream> = args.iter().map(|a| self.expr(a)).collect();
                quote!(#math::#name(#(#args),*))
            }
            Lowered::Powi(x, n) => {
                let x = self.expr(x);
                let magnitude = Literal::i32_unsuffixed(n.abs());
                let n = if *n < 0 {
                    quote!(-#magnitude)
                } else {
                    quote!(#magnitude)
                };
                quote!(#math::powi(#x, #n))
            }
            Lowered::Select(cmp, operands) => {
                let [lhs, rhs, then, otherwise] = &**operands;
                let (lhs, rhs) = (self.operand(lhs), self.operand(rhs));
                let (then, otherwise) = (self.expr(then), self.expr(otherwise));
                let cmp = comparison(*cmp);
                quote!(if #lhs #cmp #rhs { #then } else { #otherwise })
            }
        }
    }

    /// `value` as an operand of an operator: parenthesised unless atomic.
    fn operand(&mut self, value: &Lowered) -> TokenStream {
        let tokens = self.expr(value);
        if is_atomic(value) {
            tokens
        } else {
            quote!((#tokens))
        }
    }

    fn sum(&mut self, terms: &[SignedTerm]) -> TokenStream {
        let mut tokens = TokenStream::new();
        for (position, term) in terms.iter().enumerate() {
            let operand = self.operand(&term.value);
            tokens.extend(match (position, term.negative) {
                (0, false) => operand,
                (_, true) => quote!(-#operand),
                (_, false) => quote!(+ #operand),
            });
        }
        tokens
    }
}

/// Whether `value` prints as a single token tree or a call (no parentheses needed).
fn is_atomic(value: &Lowered) -> bool {
    match value {
        Lowered::Const(c) => !c.to_f64().is_sign_negative() || c.to_f64().is_nan(),
        Lowered::Sym(_) | Lowered::Temp(_) | Lowered::Call(..) | Lowered::Powi(..) => true,
        Lowered::Neg(_)
        | Lowered::Sum(_)
        | Lowered::Product(_)
        | Lowered::Recip(_)
        | Lowered::Select(..) => false,
    }
}

fn comparison(cmp: Cmp) -> TokenStream {
    match cmp {
        Cmp::Lt => quote!(<),
        Cmp::Le => quote!(<=),
        Cmp::Gt => quote!(>),
        Cmp::Ge => quote!(>=),
    }
}
