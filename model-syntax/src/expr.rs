//! Rust expressions (`syn::Expr`) to IR expressions. The expression language of a
//! model is a subset of Rust's: numbers, names, `name[index]`, unary minus, `+ - * /`,
//! parentheses, calls (`sin(x)`, `pow(x, 2)`), the `f64` methods that have a builtin
//! (`x.sin()`, `x.powi(2)`, `y.atan2(x)`) and `if a < b { .. } else { .. }`. Anything
//! else is an error at the offending token that says what to write instead.

use model_dsl::builtins::{self, Kind, BUILTINS};
use model_dsl::ir::{BinOp, Expr, ExprKind};
use model_dsl::Cmp;
use proc_macro2::Span;
use quote::ToTokens;
use syn::spanned::Spanned;
use syn::{Error, Result};

use crate::spans::SpanTable;

/// Why `^` is rejected: Rust reads `a ^ b * c` as `a ^ (b * c)`.
const CARET: &str = "`^` is XOR in Rust and binds weaker than `*`, so it cannot be a power; \
    write `x.powi(2)`, `x.powf(y)` or `pow(x, 2)`";

/// What the expression language has, for errors about what it does not have.
const LANGUAGE: &str = "write numbers, names, `name[index]`, `+ - * /`, calls like `sin(x)` \
    or `x.powi(2)`, and `if a < b { .. } else { .. }`";

/// Converts `expr`, recording the span of every node in `spans`.
pub(crate) fn lower_expr(expr: &syn::Expr, spans: &mut SpanTable) -> Result<Expr> {
    ExprLowering { spans }.expr(expr)
}

struct ExprLowering<'s> {
    spans: &'s mut SpanTable,
}

impl ExprLowering<'_> {
    fn expr(&mut self, expr: &syn::Expr) -> Result<Expr> {
        match expr {
            syn::Expr::Lit(lit) => self.literal(&lit.lit),
            syn::Expr::Path(path) => {
                let name = single_name(path)?.to_string();
                Ok(self.node(ExprKind::Name(name), expr.span()))
            }
            syn::Expr::Index(index) => self.index(index),
            syn::Expr::Unary(unary) => self.unary(unary),
            syn::Expr::Binary(binary) => self.binary(binary),
            syn::Expr::Paren(paren) => self.expr(&paren.expr),
            syn::Expr::Group(group) => self.expr(&group.expr),
            syn::Expr::Call(call) => self.call(call),
            syn::Expr::MethodCall(call) => self.method_call(call),
            syn::Expr::If(if_else) => self.if_else(if_else),
            other => Err(unsupported(other)),
        }
    }

    /// An IR node located at `span`.
    fn node(&mut self, kind: ExprKind, span: Span) -> Expr {
        Expr::new(kind, Some(self.spans.insert(span)))
    }

    fn literal(&mut self, lit: &syn::Lit) -> Result<Expr> {
        let value = match lit {
            syn::Lit::Int(int) => {
                plain_number(int.suffix(), lit)?;
                int.base10_parse::<f64>()?
            }
            syn::Lit::Float(float) => {
                plain_number(float.suffix(), lit)?;
                float.base10_parse::<f64>()?
            }
            syn::Lit::Str(_) => {
                return Err(Error::new(
                    lit.span(),
                    "a string is not a value of a model; write a number or a name",
                ))
            }
            syn::Lit::Bool(_) => {
                return Err(Error::new(
                    lit.span(),
                    "`true` and `false` are not values of a model; write a number, or an `if` on a comparison",
                ))
            }
            _ => {
                return Err(Error::new(
                    lit.span(),
                    "write a number like `2`, `2.5` or `1e-3`",
                ))
            }
        };
        Ok(self.node(ExprKind::Num(value), lit.span()))
    }

    /// `zu[corner]` or `zu[fl]`, or a number with a unit: `1500.0 [N]`.
    fn index(&mut self, index: &syn::ExprIndex) -> Result<Expr> {
        if let syn::Expr::Lit(lit) = &*index.expr {
            let Expr {
                kind: ExprKind::Num(value),
                ..
            } = self.literal(&lit.lit)?
            else {
                return Err(unsupported(&index.expr));
            };
            let unit: String = quote::ToTokens::to_token_stream(&*index.index)
                .to_string()
                .chars()
                .filter(|c| !c.is_whitespace())
                .collect();
            return Ok(self.node(ExprKind::Quantity(value, unit), index.span()));
        }
        let name = match &*index.expr {
            syn::Expr::Path(path) => single_name(path)?,
            other => {
                return Err(Error::new(
                    other.span(),
                    "only a declared name can be indexed (`zu[corner]`), and only a number \
                     takes a unit in brackets (`1500.0 [N]`)",
                ))
            }
        };
        let member = match &*index.index {
            syn::Expr::Path(path) => single_name(path).ok(),
            _ => None,
        };
        let member = member.ok_or_else(|| {
            Error::new(
                index.index.span(),
                "index with an index variable or a member, like `zu[corner]` or `zu[fl]`",
            )
        })?;
        let kind = ExprKind::Index(name.to_string(), member.to_string());
        Ok(self.node(kind, index.span()))
    }

    fn unary(&mut self, unary: &syn::ExprUnary) -> Result<Expr> {
        match unary.op {
            syn::UnOp::Neg(_) => {
                let inner = self.expr(&unary.expr)?;
                Ok(self.node(ExprKind::Neg(Box::new(inner)), unary.span()))
            }
            syn::UnOp::Not(not) => Err(Error::new(
                not.span,
                "`!` is not part of the expression language; write an `if` on a comparison",
            )),
            syn::UnOp::Deref(star) => Err(Error::new(
                star.span,
                "remove the `*`: model values are numbers, not references",
            )),
            _ => Err(unsupported_at(unary.op.span())),
        }
    }

    fn binary(&mut self, binary: &syn::ExprBinary) -> Result<Expr> {
        let op = arithmetic(&binary.op)?;
        let lhs = self.expr(&binary.left)?;
        let rhs = self.expr(&binary.right)?;
        let kind = ExprKind::Binary(op, Box::new(lhs), Box::new(rhs));
        // at the operator: stable proc macros cannot join spans, so a whole-expression
        // span would be its first token, and a unit error "cannot add `f0` (N) and `z`
        // (m)" would point at `f0` rather than at the `+`
        Ok(self.node(kind, binary.op.span()))
    }

    /// `f(args)`; `pow(x, y)` is a power.
    fn call(&mut self, call: &syn::ExprCall) -> Result<Expr> {
        let syn::Expr::Path(path) = &*call.func else {
            return Err(Error::new(
                call.func.span(),
                "call a function by its name: `sin(x)`",
            ));
        };
        let name = single_name(path)?.to_string();
        let args = self.exprs(call.args.iter())?;
        if builtins::find(&name).is_some_and(|b| b.kind == Kind::Pow) {
            let [base, exponent] = <[Expr; 2]>::try_from(args).map_err(|_| {
                Error::new(
                    call.span(),
                    "`pow` takes a base and an exponent: `pow(x, 2)`",
                )
            })?;
            return Ok(self.power(base, exponent, call.span()));
        }
        Ok(self.node(ExprKind::Call(name, args), call.span()))
    }

    /// `x.sin()`, `y.atan2(x)`, `x.powi(2)`: the receiver becomes the first argument.
    fn method_call(&mut self, call: &syn::ExprMethodCall) -> Result<Expr> {
        if let Some(turbofish) = &call.turbofish {
            return Err(Error::new(
                turbofish.span(),
                "remove the type arguments: model methods take none",
            ));
        }
        let method = call.method.to_string();
        // at the method name, not the receiver (`z.sin()` is located at `sin`)
        let span = call.method.span();
        let receiver = self.expr(&call.receiver)?;
        let mut args = self.exprs(call.args.iter())?;
        let Some(builtin) = builtins::by_method(&method) else {
            return Err(unknown_method(&call.method));
        };
        // the receiver is the first argument
        method_arity(call, builtin.arity.0 - 1)?;
        if builtin.kind == Kind::Pow {
            let exponent = args.remove(0);
            if method == "powi" {
                check_powi_exponent(&exponent, &call.args)?;
            }
            return Ok(self.power(receiver, exponent, span));
        }
        args.insert(0, receiver);
        Ok(self.node(ExprKind::Call(builtin.name.to_owned(), args), span))
    }

    fn power(&mut self, base: Expr, exponent: Expr, span: Span) -> Expr {
        let kind = ExprKind::Binary(BinOp::Pow, Box::new(base), Box::new(exponent));
        self.node(kind, span)
    }

    fn exprs<'e>(&mut self, exprs: impl Iterator<Item = &'e syn::Expr>) -> Result<Vec<Expr>> {
        exprs.map(|e| self.expr(e)).collect()
    }

    /// `if lhs <cmp> rhs { then } else { otherwise }`; `else if` chains too.
    fn if_else(&mut self, if_else: &syn::ExprIf) -> Result<Expr> {
        let (cmp, lhs, rhs) = self.condition(&if_else.cond)?;
        let then = self.branch(&if_else.then_branch)?;
        let Some((_, otherwise)) = &if_else.else_branch else {
            return Err(Error::new(
                if_else.if_token.span,
                "add an `else { .. }` branch: an `if` in a model needs a value either way",
            ));
        };
        let otherwise = match &**otherwise {
            syn::Expr::Block(block) => self.branch(&block.block)?,
            chained => self.expr(chained)?,
        };
        let kind = ExprKind::If {
            cmp,
            lhs: Box::new(lhs),
            rhs: Box::new(rhs),
            then: Box::new(then),
            otherwise: Box::new(otherwise),
        };
        Ok(self.node(kind, if_else.span()))
    }

    /// `a < b`, `a <= b`, `a > b` or `a >= b`.
    fn condition(&mut self, cond: &syn::Expr) -> Result<(Cmp, Expr, Expr)> {
        match cond {
            syn::Expr::Paren(paren) => self.condition(&paren.expr),
            syn::Expr::Binary(binary) => {
                let cmp = comparison(&binary.op)?;
                Ok((cmp, self.expr(&binary.left)?, self.expr(&binary.right)?))
            }
            syn::Expr::Let(let_expr) => Err(Error::new(
                let_expr.let_token.span,
                "`if let` is not supported; compare with `<`, `<=`, `>` or `>=`",
            )),
            other => Err(Error::new(
                other.span(),
                "the condition of an `if` is one comparison: `if a < b { .. } else { .. }`",
            )),
        }
    }

    /// The value of `{ expr }`.
    fn branch(&mut self, block: &syn::Block) -> Result<Expr> {
        match block.stmts.as_slice() {
            [syn::Stmt::Expr(expr, None)] => self.expr(expr),
            [] => Err(Error::new(
                block.brace_token.span.join(),
                "write the branch's value in the braces",
            )),
            [syn::Stmt::Expr(_, Some(semi))] => Err(Error::new(
                semi.span,
                "remove the `;`: a branch ends with its value",
            )),
            [first, ..] => Err(Error::new(
                first.span(),
                "a branch holds one expression; declare intermediate values as model `let` items",
            )),
        }
    }
}

/// The name of a path that is one identifier.
fn single_name(path: &syn::ExprPath) -> Result<&syn::Ident> {
    match (&path.qself, path.path.get_ident()) {
        (None, Some(ident)) => Ok(ident),
        _ => Err(Error::new(
            path.span(),
            "write a single name; paths like `a::b` are not names of a model",
        )),
    }
}

/// Numbers are plain: `2.5`, not `2.5f32`.
fn plain_number(suffix: &str, lit: &syn::Lit) -> Result<()> {
    if suffix.is_empty() {
        Ok(())
    } else {
        Err(Error::new(
            lit.span(),
            format!("remove the `{suffix}` suffix: model numbers are plain numbers"),
        ))
    }
}

fn arithmetic(op: &syn::BinOp) -> Result<BinOp> {
    let message = match op {
        syn::BinOp::Add(_) => return Ok(BinOp::Add),
        syn::BinOp::Sub(_) => return Ok(BinOp::Sub),
        syn::BinOp::Mul(_) => return Ok(BinOp::Mul),
        syn::BinOp::Div(_) => return Ok(BinOp::Div),
        syn::BinOp::BitXor(_) => CARET.to_owned(),
        syn::BinOp::Lt(_) | syn::BinOp::Le(_) | syn::BinOp::Gt(_) | syn::BinOp::Ge(_) => {
            "a comparison goes only in the condition of `if a < b { .. } else { .. }`".to_owned()
        }
        syn::BinOp::Eq(_) | syn::BinOp::Ne(_) => equality_message(op),
        syn::BinOp::And(_) | syn::BinOp::Or(_) => {
            "`&&` and `||` are not supported; nest `if`s instead".to_owned()
        }
        other if is_assignment(other) => format!(
            "`{}` assigns, and a model expression cannot; declare a `let` item instead",
            other.to_token_stream()
        ),
        other => format!(
            "`{}` is not an operator of a model; use `+`, `-`, `*`, `/` or `x.powi(n)`",
            other.to_token_stream()
        ),
    };
    Err(Error::new(op.span(), message))
}

fn comparison(op: &syn::BinOp) -> Result<Cmp> {
    match op {
        syn::BinOp::Lt(_) => Ok(Cmp::Lt),
        syn::BinOp::Le(_) => Ok(Cmp::Le),
        syn::BinOp::Gt(_) => Ok(Cmp::Gt),
        syn::BinOp::Ge(_) => Ok(Cmp::Ge),
        syn::BinOp::Eq(_) | syn::BinOp::Ne(_) => Err(Error::new(op.span(), equality_message(op))),
        _ => Err(Error::new(
            op.span(),
            "the condition of an `if` is one comparison with `<`, `<=`, `>` or `>=`",
        )),
    }
}

fn equality_message(op: &syn::BinOp) -> String {
    format!(
        "`{}` is not supported: real numbers are rarely exactly equal; compare with `<`, `<=`, `>` or `>=`",
        op.to_token_stream()
    )
}

fn is_assignment(op: &syn::BinOp) -> bool {
    op.to_token_stream().to_string().ends_with('=')
}

/// Fails unless the method call has `count` arguments.
fn method_arity(call: &syn::ExprMethodCall, count: usize) -> Result<()> {
    if call.args.len() == count {
        return Ok(());
    }
    let example = match count {
        0 => format!("x.{}()", call.method),
        _ => format!("x.{}(y)", call.method),
    };
    let takes = if count == 0 {
        "no arguments"
    } else {
        "one argument"
    };
    Err(Error::new(
        call.paren_token.span.join(),
        format!("`.{}()` takes {takes}: `{example}`", call.method),
    ))
}

fn unknown_method(method: &syn::Ident) -> Error {
    let known: Vec<String> = BUILTINS
        .iter()
        .flat_map(|b| b.methods)
        .map(|m| format!("`.{m}()`"))
        .collect();
    Error::new(
        method.span(),
        format!(
            "unknown method `.{method}()`; use one of {}, or call a model `fn` as `{method}(x, ..)`",
            known.join(", ")
        ),
    )
}

/// An error for an expression outside the language, saying what to write instead.
fn unsupported(expr: &syn::Expr) -> Error {
    let message = match expr {
        syn::Expr::Closure(_) => "closures are not part of a model; declare a model `fn` instead",
        syn::Expr::Block(_) => "braces group nothing in an expression; use parentheses `( .. )`",
        syn::Expr::Array(_) => {
            "a list of values goes only where an item takes one, like `at: [x, y, z]`"
        }
        syn::Expr::Tuple(_) => "a tuple is not a value of a model; write one expression",
        syn::Expr::Field(_) => "fields are not part of a model; write a declared name",
        syn::Expr::Cast(_) => "remove the cast: every model value is a real number",
        syn::Expr::Macro(_) => {
            "macros are not expanded inside `model!`; write the expression itself"
        }
        syn::Expr::Match(_) => "use `if a < b { .. } else { .. }` instead of `match`",
        syn::Expr::Assign(_) => "a model expression cannot assign; declare a `let` item instead",
        syn::Expr::Reference(_) => "remove the `&`: model values are numbers, not references",
        syn::Expr::Let(_) => "`let` is a model item, not an expression: `let name = value;`",
        _ => return unsupported_at(expr.span()),
    };
    Error::new(expr.span(), message)
}

fn unsupported_at(span: Span) -> Error {
    Error::new(
        span,
        format!("this is not part of the expression language of a model; {LANGUAGE}"),
    )
}

/// The largest |n| of `x.powi(n)`: integer powers are lowered to products, and a power
/// beyond it of a physical quantity is a mistake (`powf` takes any exponent).
const MAX_POWI: f64 = 64.0;

/// Refuses a literal `powi` exponent beyond ±[`MAX_POWI`], at the exponent.
fn check_powi_exponent(
    exponent: &Expr,
    tokens: &syn::punctuated::Punctuated<syn::Expr, syn::token::Comma>,
) -> Result<()> {
    let value = match &exponent.kind {
        ExprKind::Num(n) => Some(*n),
        ExprKind::Neg(inner) => match inner.kind {
            ExprKind::Num(n) => Some(-n),
            _ => None,
        },
        _ => None,
    };
    match value {
        Some(n) if n.abs() > MAX_POWI => Err(Error::new_spanned(
            tokens,
            format!(
                "`powi` exponent {n} is beyond ±{MAX_POWI}: integer powers become products; \
                 write `powf` for a large exponent"
            ),
        )),
        _ => Ok(()),
    }
}
