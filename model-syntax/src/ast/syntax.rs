//! Parsing helpers of the grammar: expected tokens with messages that say what to
//! write, item ends, bracketed lists of three, and `key: value` fields.

use proc_macro2::Span;
use quote::ToTokens;
use syn::parse::{Parse, ParseBuffer, ParseStream};
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{braced, token, Error, Ident, Result, Token};

/// The three items of a bracketed list, or an error at the brackets.
pub(super) fn three<T>(span: Span, items: Punctuated<T, Token![,]>) -> Result<[T; 3]> {
    let found = items.len();
    <[T; 3]>::try_from(items.into_iter().collect::<Vec<T>>()).map_err(|_| {
        Error::new(
            span,
            format!("write exactly three components `[x, y, z]`; found {found}"),
        )
    })
}

/// Parses a `T`, or fails at the next token with `message`.
pub(super) fn expect<T: Parse>(input: ParseStream, message: &str) -> Result<T> {
    // A failed parse may have moved the cursor: report where `T` was expected.
    let here = input.fork();
    input.parse().map_err(|_| here.error(message))
}

/// The `;` that ends an item.
pub(super) fn end_item(input: ParseStream, item: &str) -> Result<()> {
    expect::<Token![;]>(input, &format!("end the `{item}` item with `;`")).map(drop)
}

/// An item that ends with braces may be followed by a `;`.
pub(super) fn end_braced_item(input: ParseStream) -> Result<()> {
    input.parse::<Option<Token![;]>>().map(drop)
}

/// Fails unless a delimited group has been read completely.
pub(super) fn end_of_group(content: ParseStream, message: &str) -> Result<()> {
    if content.is_empty() {
        Ok(())
    } else {
        Err(content.error(message))
    }
}

/// The braces of an item with fields.
pub(super) fn fields_group<'a>(input: ParseStream<'a>, item: &str) -> Result<ParseBuffer<'a>> {
    if !input.peek(token::Brace) {
        return Err(input.error(format!(
            "give the {item}'s fields in braces: `{{ key: value, ... }}`"
        )));
    }
    let content;
    braced!(content in input);
    Ok(content)
}

/// `key: value, key: value` in any order. `field` parses one field if it knows the key
/// at the cursor and returns whether it did.
pub(super) fn parse_fields(
    input: ParseStream,
    item: &str,
    expected: &str,
    mut field: impl FnMut(ParseStream) -> Result<bool>,
) -> Result<()> {
    while !input.is_empty() {
        if !field(input)? {
            return Err(match input.fork().parse::<Ident>() {
                Ok(key) => Error::new(
                    key.span(),
                    format!("unknown field `{key}` of a {item}; use {expected}"),
                ),
                Err(_) => input.error(format!("expected a field of a {item}: {expected}")),
            });
        }
        if !input.is_empty() {
            expect::<Token![,]>(input, "separate the fields with `,`")?;
        }
    }
    Ok(())
}

/// The `: value` of the field `key`, which may be given only once.
pub(super) fn field<K: ToTokens, T>(
    input: ParseStream,
    key: K,
    slot: &mut Option<T>,
    value: impl FnOnce(ParseStream) -> Result<T>,
) -> Result<bool> {
    let name = key.to_token_stream();
    if slot.is_some() {
        return Err(Error::new(
            key.span(),
            format!("`{name}` is given twice; keep one"),
        ));
    }
    expect::<Token![:]>(input, &format!("write `{name}: value`"))?;
    *slot = Some(value(input)?);
    Ok(true)
}
