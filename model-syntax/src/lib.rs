//! The `model!` language: the syn grammar of the DSL ([`ast`]), its lowering into the
//! model IR ([`model_dsl::ir::Model`], [`lower`]) with a [`SpanId`](model_dsl::SpanId)
//! on every declaration and expression, and the mapping of `model-dsl` diagnostics back
//! to spanned `syn` errors ([`spans`]).
//!
//! An ordinary library (a proc-macro crate can export nothing but macros), so that the
//! parser can be tested and fuzzed as a function, and tools and benches can derive a
//! model declared in Rust source at run time ([`find_model`]). The language itself is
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

/// Finds the `model! { ... }` invocation declaring `name` in a Rust source file and
/// parses it, so that a model compiled by the macro can also be derived at run time.
pub fn find_model(source: &str, name: &str) -> syn::Result<Parsed> {
    let file = syn::parse_file(source)?;
    for item in file.items {
        if let syn::Item::Macro(m) = item {
            let is_model = m
                .mac
                .path
                .segments
                .last()
                .is_some_and(|s| s.ident == "model");
            if !is_model {
                continue;
            }
            let parsed = parse_model(m.mac.tokens.clone())?;
            if parsed.ident == name {
                return Ok(parsed);
            }
        }
    }
    Err(syn::Error::new(
        proc_macro2::Span::call_site(),
        format!("no `model!` declaring `{name}` in this source"),
    ))
}
