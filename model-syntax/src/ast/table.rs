//! `table damper(v: m/s) -> N = pchip { v: [..] (linear, linear), values: [..] }`: a
//! function given by breakpoints and values. What the numbers must satisfy (ascending,
//! sizes) is checked on the IR ([`model_dsl::ir::Table::check`]); here, the form.

use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::{bracketed, parenthesized, token, Error, Expr, Ident, Result, Token};

use super::declarations::FnArg;
use super::parts::Unit;
use super::syntax::{end_braced_item, expect, fields_group};
use crate::kw;

const METHOD_HINT: &str = "choose the interpolation after `=`: `linear` or `pchip` (one \
    argument) or `bilinear` (two): `table damper(v: m/s) -> N = pchip { ... }`";
const ENDS_HINT: &str = "after the breakpoints say what the table does below the first and \
    above the last, each `hold` or `linear`: `v: [-1.0, 0.0, 1.0] (hold, linear)`";

/// A `table` item.
pub(crate) struct TableDef {
    pub name: Ident,
    pub args: Vec<FnArg>,
    pub result_unit: Unit,
    /// `linear`, `pchip` or `bilinear`.
    pub method: Ident,
    /// One per argument, in the arguments' order.
    pub axes: Vec<TableAxisDef>,
    pub values_span: Span,
    /// One row (1-D) or one row per breakpoint of the first argument (2-D).
    pub values: Vec<Vec<Expr>>,
}

/// `v: [-1.0, 0.0, 1.0] (hold, linear)`.
pub(crate) struct TableAxisDef {
    pub name: Ident,
    pub breakpoints: Vec<Expr>,
    /// `hold` or `linear`, below and above.
    pub ends: [Ident; 2],
}

impl Parse for TableDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::table>()?;
        let name: Ident = expect(
            input,
            "name the table: `table damper(v: m/s) -> N = pchip { ... }`",
        )?;
        if !input.peek(token::Paren) {
            return Err(input.error("list the table's arguments with their units: `(v: m/s)`"));
        }
        let content;
        parenthesized!(content in input);
        let args: Vec<FnArg> = Punctuated::<FnArg, Token![,]>::parse_terminated(&content)?
            .into_iter()
            .collect();
        expect::<Token![->]>(input, "give the unit of the table's values: `-> N`")?;
        let result_unit = input.parse()?;
        expect::<Token![=]>(input, METHOD_HINT)?;
        let method: Ident = expect(input, METHOD_HINT)?;
        if !["linear", "pchip", "bilinear"].contains(&method.to_string().as_str()) {
            return Err(Error::new(method.span(), METHOD_HINT));
        }
        let fields = fields_group(input, "table")?;
        let mut axes: Vec<Option<TableAxisDef>> = args.iter().map(|_| None).collect();
        let mut values = None;
        while !fields.is_empty() {
            let key: Ident = expect(
                &fields,
                "give each argument's breakpoints and then `values`: `v: [..] (hold, hold), values: [..]`",
            )?;
            expect::<Token![:]>(&fields, &format!("write `{key}: [...]`"))?;
            if key == "values" {
                if values.is_some() {
                    return Err(Error::new(key.span(), "`values` is given twice; keep one"));
                }
                values = Some(value_rows(&fields)?);
            } else {
                let Some(position) = args.iter().position(|a| a.name == key) else {
                    return Err(Error::new(
                        key.span(),
                        format!(
                            "`{key}` is not an argument of table `{name}`; give the breakpoints \
                             of each argument and `values`"
                        ),
                    ));
                };
                if axes[position].is_some() {
                    return Err(Error::new(
                        key.span(),
                        format!("the breakpoints of `{key}` are given twice; keep one"),
                    ));
                }
                axes[position] = Some(axis(&fields, key)?);
            }
            if !fields.is_empty() {
                expect::<Token![,]>(&fields, "separate the fields with `,`")?;
            }
        }
        end_braced_item(input)?;
        let mut complete = Vec::new();
        for (arg, axis) in args.iter().zip(axes) {
            complete.push(axis.ok_or_else(|| {
                Error::new(
                    arg.name.span(),
                    format!(
                        "give the breakpoints of `{}`: `{}: [..] (hold, linear)`",
                        arg.name, arg.name
                    ),
                )
            })?);
        }
        let Some((values_span, values)) = values else {
            return Err(Error::new(
                name.span(),
                format!("give the values of table `{name}`: `values: [..]`"),
            ));
        };
        Ok(TableDef {
            name,
            args,
            result_unit,
            method,
            axes: complete,
            values_span,
            values,
        })
    }
}

/// `[b0, b1, ...] (end, end)` after `name:`.
fn axis(input: ParseStream, name: Ident) -> Result<TableAxisDef> {
    if !input.peek(token::Bracket) {
        return Err(input.error(format!(
            "list the breakpoints of `{name}` in brackets: `{name}: [-1.0, 0.0, 1.0] (hold, hold)`"
        )));
    }
    let content;
    bracketed!(content in input);
    let breakpoints = Punctuated::<Expr, Token![,]>::parse_terminated(&content)?
        .into_iter()
        .collect();
    if !input.peek(token::Paren) {
        return Err(input.error(ENDS_HINT));
    }
    let content;
    let parens = parenthesized!(content in input);
    let ends: Vec<Ident> = Punctuated::<Ident, Token![,]>::parse_terminated(&content)
        .map_err(|_| Error::new(parens.span.join(), ENDS_HINT))?
        .into_iter()
        .collect();
    let ends: [Ident; 2] = ends
        .try_into()
        .map_err(|_| Error::new(parens.span.join(), ENDS_HINT))?;
    for end in &ends {
        if end != "hold" && end != "linear" {
            return Err(Error::new(end.span(), ENDS_HINT));
        }
    }
    Ok(TableAxisDef {
        name,
        breakpoints,
        ends,
    })
}

/// `[v0, v1, ...]` or `[[v00, v01], [v10, v11]]`.
fn value_rows(input: ParseStream) -> Result<(Span, Vec<Vec<Expr>>)> {
    if !input.peek(token::Bracket) {
        return Err(
            input.error("list the values in brackets: `values: [..]`, or rows `[[..], [..]]`")
        );
    }
    let content;
    let bracket = bracketed!(content in input);
    let items: Vec<Expr> = Punctuated::<Expr, Token![,]>::parse_terminated(&content)?
        .into_iter()
        .collect();
    let rows = if !items.is_empty() && items.iter().all(|e| matches!(e, Expr::Array(_))) {
        items
            .into_iter()
            .map(|e| match e {
                Expr::Array(row) => row.elems.into_iter().collect(),
                _ => Vec::new(),
            })
            .collect()
    } else {
        vec![items]
    };
    Ok((bracket.span.join(), rows))
}
