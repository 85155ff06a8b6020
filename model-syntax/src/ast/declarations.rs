//! The items that declare scalars, values and functions: `index`, `param`, `input`,
//! `coord`, `state`, `speed`, `assume`, `gravity`, `let`, `fn` and `output`.

use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::{braced, bracketed, parenthesized, token, Expr, Ident, Result, Token};

use super::parts::{IndexedName, Unit, ValueDef};
use super::syntax::{end_braced_item, end_item, end_of_group, expect};
use crate::kw;

/// `index corner in [fl, fr, rl, rr];`
pub(crate) struct IndexDef {
    pub name: Ident,
    pub members: Vec<Ident>,
}

impl Parse for IndexDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::index>()?;
        let name = expect(
            input,
            "name the index set: `index corner in [fl, fr, rl, rr];`",
        )?;
        expect::<Token![in]>(
            input,
            "list the members: `index corner in [fl, fr, rl, rr];`",
        )?;
        if !input.peek(token::Bracket) {
            return Err(input.error("list the members in brackets: `[fl, fr, rl, rr]`"));
        }
        let content;
        bracketed!(content in input);
        let members = Punctuated::<Ident, Token![,]>::parse_terminated(&content)?;
        end_item(input, "index")?;
        Ok(IndexDef {
            name,
            members: members.into_iter().collect(),
        })
    }
}

/// `param ms: kg = 400.0;`, `param ms: kg = 2086.5 in 500.0..8000.0;`,
/// `param x[corner]: m = [1.2, 1.2, -1.5, -1.5];`,
/// `param law: choice { calspan, dugoff } = calspan;`
pub(crate) struct ParamDef {
    pub name: IndexedName,
    pub kind: ParamKind,
    pub default: ValueDef,
    /// `in lo..hi`: the allowed values, both ends included.
    pub range: Option<RangeDef>,
}

/// What a parameter's values are.
pub(crate) enum ParamKind {
    /// A number with a unit.
    Number(Unit),
    /// One of the named choices (its value is the index).
    Choice(Vec<Ident>),
}

/// `lo..hi`, `lo..` or `..hi` after `in`.
pub(crate) struct RangeDef {
    pub span: Span,
    pub min: Option<Expr>,
    pub max: Option<Expr>,
}

const RANGE_HINT: &str =
    "give the allowed values as a range that includes both ends: `in 500.0..8000.0`";

impl Parse for ParamDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::param>()?;
        let name = input.parse()?;
        let kind = if input.peek(Token![:]) && input.peek2(kw::choice) {
            input.parse::<Token![:]>()?;
            input.parse::<kw::choice>()?;
            if !input.peek(token::Brace) {
                return Err(input.error(
                    "list the choices in braces: `param law: choice { calspan, dugoff } = calspan;`",
                ));
            }
            let content;
            braced!(content in input);
            let choices = Punctuated::<Ident, Token![,]>::parse_terminated(&content)?;
            ParamKind::Choice(choices.into_iter().collect())
        } else {
            ParamKind::Number(unit_annotation(input, "param")?)
        };
        expect::<Token![=]>(
            input,
            "give the parameter a default value: `param ms: kg = 400.0;`",
        )?;
        let default = input.parse()?;
        let range = if input.peek(Token![in]) {
            input.parse::<Token![in]>()?;
            Some(range_def(input)?)
        } else {
            None
        };
        end_item(input, "param")?;
        Ok(ParamDef {
            name,
            kind,
            default,
            range,
        })
    }
}

/// The range after `in`: Rust's range syntax, read as a closed interval.
fn range_def(input: ParseStream) -> Result<RangeDef> {
    let here = input.fork();
    let expr: Expr = input.parse().map_err(|_| here.error(RANGE_HINT))?;
    match expr {
        Expr::Range(range) => {
            if matches!(range.limits, syn::RangeLimits::Closed(_)) {
                return Err(syn::Error::new_spanned(
                    &range,
                    "write the range as `lo..hi`: a parameter's range always includes both ends",
                ));
            }
            if range.start.is_none() && range.end.is_none() {
                return Err(syn::Error::new_spanned(&range, RANGE_HINT));
            }
            Ok(RangeDef {
                span: syn::spanned::Spanned::span(&range),
                min: range.start.map(|e| *e),
                max: range.end.map(|e| *e),
            })
        }
        other => Err(syn::Error::new_spanned(other, RANGE_HINT)),
    }
}

/// `: unit` after a declared name.
fn unit_annotation(input: ParseStream, item: &str) -> Result<Unit> {
    expect::<Token![:]>(
        input,
        &format!("give the {item} a unit after a colon: `{item} name: m`"),
    )?;
    input.parse()
}

/// `input zr: m;`
pub(crate) struct InputDef {
    pub name: IndexedName,
    pub unit: Unit,
}

impl Parse for InputDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::input>()?;
        let name = input.parse()?;
        let unit = unit_annotation(input, "input")?;
        end_item(input, "input")?;
        Ok(InputDef { name, unit })
    }
}

/// `coord zs: m;` or `coord x: m, rate: vx * cos(psi);`
pub(crate) struct CoordDef {
    pub name: IndexedName,
    pub unit: Unit,
    pub rate: Option<Expr>,
}

impl Parse for CoordDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::coord>()?;
        let name = input.parse()?;
        let unit = unit_annotation(input, "coord")?;
        let rate = if input.peek(Token![,]) {
            input.parse::<Token![,]>()?;
            expect::<kw::rate>(
                input,
                "give the rate after the comma: `, rate: vx * cos(psi)`",
            )?;
            expect::<Token![:]>(input, "write `rate: expression`")?;
            Some(input.parse()?)
        } else {
            None
        };
        end_item(input, "coord")?;
        Ok(CoordDef { name, unit, rate })
    }
}

/// `state alpha: rad, rate: (vy - vx * alpha) / sigma;`
pub(crate) struct StateDef {
    pub name: IndexedName,
    pub unit: Unit,
    pub rate: Expr,
}

impl Parse for StateDef {
    fn parse(input: ParseStream) -> Result<Self> {
        const HINT: &str =
            "give the state its rate: `state alpha: rad, rate: (vy - vx * alpha) / sigma;`";
        input.parse::<kw::state>()?;
        let name = input.parse()?;
        let unit = unit_annotation(input, "state")?;
        expect::<Token![,]>(input, HINT)?;
        expect::<kw::rate>(input, HINT)?;
        expect::<Token![:]>(input, "write `rate: expression`")?;
        let rate = input.parse()?;
        end_item(input, "state")?;
        Ok(StateDef { name, unit, rate })
    }
}

/// `speed vx: m/s;`
pub(crate) struct SpeedDef {
    pub name: IndexedName,
    pub unit: Unit,
}

impl Parse for SpeedDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::speed>()?;
        let name = input.parse()?;
        let unit = unit_annotation(input, "speed")?;
        end_item(input, "speed")?;
        Ok(SpeedDef { name, unit })
    }
}

/// `assume small(phi, theta);`
pub(crate) struct AssumeDef {
    pub small: Vec<Ident>,
}

impl Parse for AssumeDef {
    fn parse(input: ParseStream) -> Result<Self> {
        const HINT: &str = "the only assumption is `small`: `assume small(phi, theta);`";
        input.parse::<kw::assume>()?;
        expect::<kw::small>(input, HINT)?;
        if !input.peek(token::Paren) {
            return Err(input.error(HINT));
        }
        let content;
        parenthesized!(content in input);
        let names = Punctuated::<Ident, Token![,]>::parse_terminated(&content)?;
        end_item(input, "assume")?;
        Ok(AssumeDef {
            small: names.into_iter().collect(),
        })
    }
}

/// `gravity g;`
pub(crate) struct GravityDef {
    pub span: Span,
    pub g: Expr,
}

impl Parse for GravityDef {
    fn parse(input: ParseStream) -> Result<Self> {
        let keyword = input.parse::<kw::gravity>()?;
        let g = input.parse()?;
        end_item(input, "gravity")?;
        Ok(GravityDef {
            span: keyword.span,
            g,
        })
    }
}

/// `let fz[corner] = fz0[corner] + kt * (zr[corner] - zu[corner]);` or
/// `let x[corner] = [a, a, -b, -b];`
pub(crate) struct LetDef {
    pub name: IndexedName,
    pub value: ValueDef,
}

impl Parse for LetDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<Token![let]>()?;
        let name = input.parse()?;
        expect::<Token![=]>(input, "give the value: `let name = expression;`")?;
        let value = input.parse()?;
        end_item(input, "let")?;
        Ok(LetDef { name, value })
    }
}

/// `fn lateral(alpha: rad, fz: N) -> N { let c = c0 * fz; c * alpha }`
pub(crate) struct FnDef {
    pub name: Ident,
    pub args: Vec<FnArg>,
    pub result_unit: Unit,
    pub lets: Vec<FnLet>,
    pub body: Expr,
}

/// `alpha: rad`
pub(crate) struct FnArg {
    pub name: Ident,
    pub unit: Unit,
}

impl Parse for FnArg {
    fn parse(input: ParseStream) -> Result<Self> {
        let name = expect(input, "name the argument: `alpha: rad`")?;
        expect::<Token![:]>(input, "give the argument a unit: `alpha: rad`")?;
        let unit = input.parse()?;
        Ok(FnArg { name, unit })
    }
}

/// `let c = c0 * fz;` inside a function.
pub(crate) struct FnLet {
    pub name: Ident,
    pub value: Expr,
}

impl Parse for FnLet {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<Token![let]>()?;
        let name = expect(input, "name the value: `let c = c0 * fz;`")?;
        expect::<Token![=]>(input, "give the value: `let c = c0 * fz;`")?;
        let value = input.parse()?;
        expect::<Token![;]>(input, "end the `let` with `;`")?;
        Ok(FnLet { name, value })
    }
}

impl Parse for FnDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<Token![fn]>()?;
        let name = expect(
            input,
            "name the function: `fn lateral(alpha: rad) -> N { ... }`",
        )?;
        if !input.peek(token::Paren) {
            return Err(input.error("list the arguments with their units: `(alpha: rad, fz: N)`"));
        }
        let content;
        parenthesized!(content in input);
        let args = Punctuated::<FnArg, Token![,]>::parse_terminated(&content)?;
        expect::<Token![->]>(input, "give the result's unit: `-> N`")?;
        let result_unit = input.parse()?;
        if !input.peek(token::Brace) {
            return Err(
                input.error("write the function body in braces: `{ let c = c0 * fz; c * alpha }`")
            );
        }
        let body;
        braced!(body in input);
        let mut lets = Vec::new();
        while body.peek(Token![let]) {
            lets.push(body.parse()?);
        }
        if body.is_empty() {
            return Err(body
                .error("end the function body with its value: `{ let c = c0 * fz; c * alpha }`"));
        }
        let value = body.parse()?;
        if body.peek(Token![;]) {
            return Err(body.error("remove the `;`: the function's last expression is its value"));
        }
        end_of_group(
            &body,
            "the function's value must come last; move the `let`s before it",
        )?;
        end_braced_item(input)?;
        Ok(FnDef {
            name,
            args: args.into_iter().collect(),
            result_unit,
            lets,
            body: value,
        })
    }
}

/// `output body_accel = der(zs_dot);`
pub(crate) struct OutputDef {
    pub name: IndexedName,
    pub value: Expr,
}

impl Parse for OutputDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::output>()?;
        let name = input.parse()?;
        expect::<Token![=]>(input, "give the output's value: `output roll = phi;`")?;
        let value = input.parse()?;
        end_item(input, "output")?;
        Ok(OutputDef { name, value })
    }
}
