//! Source locations of a parsed model: the IR refers to places in the macro input by
//! [`SpanId`]s, and the [`SpanTable`] maps them back to the `Span`s of the tokens, so
//! that diagnostics of `model-dsl` become compile errors at the right tokens.

use std::collections::HashSet;

use model_dsl::diag::{Diagnostic, SpanId};
use proc_macro2::Span;

/// The span of every [`SpanId`] of one model: `SpanId(n)` is the `n`-th span.
#[derive(Clone, Debug, Default)]
pub struct SpanTable {
    spans: Vec<Span>,
}

impl SpanTable {
    /// Records `span` and returns its id.
    pub fn insert(&mut self, span: Span) -> SpanId {
        let id = u32::try_from(self.spans.len()).expect("a model has fewer than 2^32 tokens");
        self.spans.push(span);
        SpanId(id)
    }

    /// The span of `id`, if it was recorded here.
    pub fn get(&self, id: SpanId) -> Option<Span> {
        usize::try_from(id.0)
            .ok()
            .and_then(|n| self.spans.get(n))
            .copied()
    }
}

/// One compile error combining every error of `diags`, each at its span (or at
/// `fallback` when it has none); `None` if there are no errors. Warnings are left out,
/// and so are repeats: an item over an index set is checked once per member, and its
/// errors would otherwise appear once per member at the same tokens.
pub fn to_syn_error(diags: &[Diagnostic], spans: &SpanTable, fallback: Span) -> Option<syn::Error> {
    let mut seen = HashSet::new();
    diags
        .iter()
        .filter(|d| d.is_error() && seen.insert((&d.message, d.span)))
        .map(|d| {
            let span = d.span.and_then(|id| spans.get(id)).unwrap_or(fallback);
            syn::Error::new(span, &d.message)
        })
        .reduce(|mut all, next| {
            all.combine(next);
            all
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_map_back_to_their_spans() {
        let mut spans = SpanTable::default();
        let first = spans.insert(Span::call_site());
        let second = spans.insert(Span::mixed_site());
        assert_eq!((first, second), (SpanId(0), SpanId(1)));
        assert!(spans.get(second).is_some());
        assert!(spans.get(SpanId(2)).is_none());
    }

    #[test]
    fn errors_are_combined_and_warnings_and_repeats_left_out() {
        let mut spans = SpanTable::default();
        let id = spans.insert(Span::call_site());
        let diags = [
            Diagnostic::error("unknown name `kss`").at(Some(id)),
            Diagnostic::warning("parameter `cs` is never used"),
            Diagnostic::error("unknown frame `chassis`"),
            Diagnostic::error("unknown name `kss`").at(Some(id)),
            Diagnostic::error("located in another table").at(Some(SpanId(7))),
        ];
        let error = to_syn_error(&diags, &spans, Span::call_site()).expect("three errors");
        let messages: Vec<String> = error.into_iter().map(|e| e.to_string()).collect();
        assert_eq!(
            messages,
            [
                "unknown name `kss`",
                "unknown frame `chassis`",
                "located in another table"
            ]
        );
        let warnings = [Diagnostic::warning("parameter `cs` is never used")];
        assert!(to_syn_error(&warnings, &spans, Span::call_site()).is_none());
    }
}
