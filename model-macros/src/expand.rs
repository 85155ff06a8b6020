//! Assembles the macro's output: parse the DSL, derive the model with model-dsl, and
//! emit its items, or the errors (every one, at its span) with a stub of the public
//! surface so that one mistake does not cascade into errors in the code that uses it.

use model_dsl::generate::{model_items, Runtime, Surface};
use model_dsl::{Diagnostic, Method, Severity};
use proc_macro2::{Span, TokenStream};
use quote::{quote, quote_spanned, ToTokens};

use model_syntax::{parse_model, to_syn_error, Parsed, SpanTable};

/// The whole expansion of `model! { ... }`.
pub(crate) fn expand_model(input: TokenStream) -> TokenStream {
    let source = input.to_string();
    let parsed = match parse_model(input) {
        Ok(parsed) => parsed,
        Err(error) => return error.to_compile_error(),
    };
    match model_dsl::derive(&parsed.model, Method::Kane) {
        Ok(derivation) => {
            let items = model_items(&derivation, &surface(&parsed, source), &runtime());
            let warnings = warnings(&derivation.warnings, &parsed.spans);
            quote! { #items #warnings }
        }
        Err(diagnostics) => {
            let errors = to_syn_error(&diagnostics, &parsed.spans, parsed.ident.span())
                .map(|e| e.to_compile_error())
                .unwrap_or_default();
            let warnings = warnings(&diagnostics, &parsed.spans);
            let stub = stub(&parsed);
            quote! { #errors #warnings #stub }
        }
    }
}

fn runtime() -> Runtime {
    Runtime {
        path: quote! { ::vehicle },
    }
}

fn surface(parsed: &Parsed, source: String) -> Surface {
    let attrs = &parsed.attrs;
    Surface {
        ident: parsed.ident.clone(),
        vis: parsed.vis.to_token_stream(),
        attrs: quote! { #(#attrs)* },
        source,
    }
}

/// Warnings as uses of a deprecated constant spanned at the declaration concerned: the
/// one way a proc macro can make rustc print a warning on stable.
fn warnings(diagnostics: &[Diagnostic], spans: &SpanTable) -> TokenStream {
    diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Warning)
        .map(|d| {
            let span = d
                .span
                .and_then(|s| spans.get(s))
                .unwrap_or_else(Span::call_site);
            let note = &d.message;
            let name = quote_spanned! {span=> model_warning };
            quote! {
                const _: () = {
                    #[deprecated(note = #note)]
                    #[allow(non_upper_case_globals)]
                    const model_warning: () = ();
                    #name
                };
            }
        })
        .collect()
}

/// The public surface of a model that failed to derive: the struct and its params with
/// the derives of the real ones, so code naming or constructing them (`M::default()`)
/// reports no further errors.
fn stub(parsed: &Parsed) -> TokenStream {
    let vis = &parsed.vis;
    let ident = &parsed.ident;
    let params = quote::format_ident!("{}Params", ident);
    quote! {
        #[derive(Clone, Debug, Default, PartialEq)]
        #vis struct #ident { params: #params }
        #[allow(dead_code)]
        impl #ident {
            #vis fn new(params: #params) -> Self { Self { params } }
            #vis fn params(&self) -> &#params { &self.params }
        }
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        #vis struct #params {}
    }
}
