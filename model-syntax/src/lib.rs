//! The `model!` language: the syn grammar of the DSL ([`ast`]), its lowering into the
//! model IR ([`model_dsl::ir::Model`], [`lower`]) with a [`SpanId`](model_dsl::SpanId)
//! on every declaration and expression, and the mapping of `model-dsl` diagnostics back
//! to spanned `syn` errors ([`spans`]).
//!
//! An ordinary library (a proc-macro crate can export nothing but macros), so that the
//! parser can be tested and fuzzed as a function, and tools and benches can derive a
//! model that was compiled by the macro again at run time ([`parse_model_text`]). The language itself is
//! documented in the `model-macros` crate.

mod ast;
mod expr;
mod kw;
mod lower;
mod spans;
#[cfg(test)]
mod tests;

pub use lower::{parse_model, Parsed};
pub use spans::{to_syn_error, SpanTable};

/// Parses a model declaration given as text (the contents of a `model! { ... }`, as a
/// generated model keeps them in `Model::SOURCE`), so that a compiled model can also be
/// derived at run time. Spans are those of the text, not of a source file.
pub fn parse_model_text(text: &str) -> syn::Result<Parsed> {
    let tokens: proc_macro2::TokenStream = text.parse()?;
    parse_model(tokens)
}
