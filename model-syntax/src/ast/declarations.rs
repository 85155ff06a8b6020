//! The items that declare scalars, values and functions: `index`, `param`, `input`,
//! `coord`, `speed`, `assume`, `gravity`, `let`, `fn` and `output`.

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

/// `param ms: kg = 400.0;`, `param x[corner]: m = [1.2, 1.2, -1.5, -1.5];`
pub(crate) struct ParamDef {
    pub name: IndexedName,
    pub unit: Unit,
    pub default: ValueDef,
}

impl Parse for ParamDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::param>()?;
        let name = input.parse()?;
        let unit = unit_annotation(input, "param")?;
        expect::<Token![=]>(
            input,
            "give the parameter a default value: `param ms: kg = 400.0;`",
        )?;
        let default = input.parse()?;
        end_item(input, "param")?;
        Ok(ParamDef {
            name,
            unit,
            default,
        })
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
