//! Tests of the whole front end: the textbook models parse into the IR the builder makes,
//! the documented examples parse and resolve, errors point at the right tokens, and no
//! input makes the parser or the resolver panic.

// The workspace's derivation tests own this file and its formatting.
#[rustfmt::skip]
#[path = "../../../tests/derivation/models.rs"]
mod builder_models;
mod errors;
mod examples;
mod free_frame;
mod ir_parts;
mod no_panic;
mod sources;
mod textbook;

use proc_macro2::TokenStream;

use crate::lower::{parse_model, Parsed};

/// The tokens of `text`, with line/column spans.
fn tokens(text: &str) -> TokenStream {
    text.parse()
        .unwrap_or_else(|e| panic!("not Rust tokens: {e}\n{text}"))
}

/// Parses the model written in `text`.
fn parse(text: &str) -> syn::Result<Parsed> {
    parse_model(tokens(text))
}

/// Parses a model that must be valid.
fn parse_ok(text: &str) -> Parsed {
    parse(text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// The input of a macro invocation `model! { ... }` written in `text`.
fn invocation_input(text: &str) -> TokenStream {
    let invocation: syn::ItemMacro =
        syn::parse2(tokens(text)).unwrap_or_else(|e| panic!("not a macro invocation: {e}\n{text}"));
    invocation.mac.tokens
}
