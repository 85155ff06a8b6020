//! Productions shared by the items: names with an index, units, values, vectors.

use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::{bracketed, parenthesized, token, Error, Expr, Ident, LitInt, Result, Token};

use super::syntax::{end_of_group, expect, three};

/// `name` or `name[index]`. In a declaration the index is the index set the item ranges
/// over (`zu[corner]`); in a reference to a frame or point it is an index variable or a
/// member (`wheel[corner]`, `wheel[fl]`).
pub(crate) struct IndexedName {
    pub ident: Ident,
    pub index: Option<Ident>,
}

impl Parse for IndexedName {
    fn parse(input: ParseStream) -> Result<Self> {
        let ident = expect(input, "write a name here, like `zu` or `zu[corner]`")?;
        let index = if input.peek(token::Bracket) {
            let content;
            bracketed!(content in input);
            let index = expect(
                &content,
                "write one index name in the brackets: `zu[corner]`",
            )?;
            end_of_group(
                &content,
                "write one index name in the brackets: `zu[corner]`",
            )?;
            Some(index)
        } else {
            None
        };
        Ok(IndexedName { ident, index })
    }
}

/// A unit: `1` or unit names multiplied and divided, with integer powers and
/// parentheses: `kg`, `N*s/m`, `kg*m^2`, `m/s^2`, `1/s`.
pub(crate) struct Unit {
    /// The unit written without spaces: `N*s/m`.
    pub text: String,
}

impl Parse for Unit {
    fn parse(input: ParseStream) -> Result<Self> {
        let mut text = unit_factor(input)?;
        loop {
            if input.peek(Token![*]) {
                input.parse::<Token![*]>()?;
                text.push('*');
            } else if input.peek(Token![/]) {
                input.parse::<Token![/]>()?;
                text.push('/');
            } else {
                return Ok(Unit { text });
            }
            text.push_str(&unit_factor(input)?);
        }
    }
}

const UNIT_HINT: &str = "write a unit like `kg`, `N*s/m`, `kg*m^2` or `1`";

/// `1`, `name` or `(unit)`, with an optional `^n`.
fn unit_factor(input: ParseStream) -> Result<String> {
    let mut text = if input.peek(token::Paren) {
        let content;
        parenthesized!(content in input);
        let inner: Unit = content.parse()?;
        end_of_group(&content, UNIT_HINT)?;
        format!("({})", inner.text)
    } else if input.peek(LitInt) {
        let one: LitInt = input.parse()?;
        if one.to_string() != "1" {
            return Err(Error::new(one.span(), UNIT_HINT));
        }
        "1".to_owned()
    } else {
        expect::<Ident>(input, UNIT_HINT)?.to_string()
    };
    if input.peek(Token![^]) {
        input.parse::<Token![^]>()?;
        text.push('^');
        if input.peek(Token![-]) {
            input.parse::<Token![-]>()?;
            text.push('-');
        }
        let power: LitInt = expect(input, "write a whole-number power: `m^2`, `s^-1`")?;
        if !power.suffix().is_empty() {
            return Err(Error::new(
                power.span(),
                "write a whole-number power without a suffix: `m^2`",
            ));
        }
        text.push_str(power.base10_digits());
    }
    Ok(text)
}

/// A value given once (`expr`) or per member of the declaration's index set (`[e1, e2]`).
pub(crate) enum ValueDef {
    One(Box<Expr>),
    PerMember { span: Span, values: Vec<Expr> },
}

impl Parse for ValueDef {
    fn parse(input: ParseStream) -> Result<Self> {
        if !input.peek(token::Bracket) {
            return Ok(ValueDef::One(Box::new(input.parse()?)));
        }
        let content;
        let bracket = bracketed!(content in input);
        let values = Punctuated::<Expr, Token![,]>::parse_terminated(&content)?;
        Ok(ValueDef::PerMember {
            span: bracket.span.join(),
            values: values.into_iter().collect(),
        })
    }
}

/// `[x, y, z]`: three components.
pub(crate) struct Vec3Def {
    pub span: Span,
    pub components: Box<[Expr; 3]>,
}

impl Parse for Vec3Def {
    fn parse(input: ParseStream) -> Result<Self> {
        if !input.peek(token::Bracket) {
            return Err(input.error("write a vector as three components: `[x, y, z]`"));
        }
        let content;
        let bracket = bracketed!(content in input);
        Vec3Def::in_brackets(bracket.span.join(), &content)
    }
}

impl Vec3Def {
    /// The components inside brackets spanning `span`.
    pub(super) fn in_brackets(span: Span, content: ParseStream) -> Result<Vec3Def> {
        let components = three(
            span,
            Punctuated::<Expr, Token![,]>::parse_terminated(content)?,
        )?;
        Ok(Vec3Def {
            span,
            components: Box::new(components),
        })
    }
}
