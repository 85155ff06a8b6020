//! Diagnostics: errors and warnings as values, never panics.
//!
//! Every check and derivation step reports problems as [`Diagnostic`]s. A diagnostic may
//! name the declaration it concerns through a [`SpanId`], an opaque number the caller
//! (the `model!` macro) attached to that declaration, so it can point at the DSL text.

use std::fmt;

/// Opaque reference to a place in the caller's source (the macro keeps the real spans).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SpanId(pub u32);

/// How serious a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Severity {
    /// The model cannot be derived.
    Error,
    /// The model is derived, but something is probably not what the author meant.
    Warning,
}

/// One problem, with a message for a mechanical engineer and where it comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    pub severity: Severity,
    /// Lower case, no trailing period, says what to do where it can.
    pub message: String,
    /// The declaration the problem is about, if known.
    pub span: Option<SpanId>,
}

impl Diagnostic {
    /// An error with no location.
    pub fn error(message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            message: message.into(),
            span: None,
        }
    }

    /// A warning with no location.
    pub fn warning(message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            message: message.into(),
            span: None,
        }
    }

    /// The same diagnostic, located at `span` (kept if already located).
    pub fn at(mut self, span: Option<SpanId>) -> Diagnostic {
        self.span = self.span.or(span);
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kind = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        write!(f, "{kind}: {}", self.message)
    }
}

impl std::error::Error for Diagnostic {}
