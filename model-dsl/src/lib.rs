//! `model-dsl`: the symbolic engine and multibody derivation behind the `model!` macro.
//!
//! An ordinary library, so that every step of a derivation can be tested, printed and
//! reused at run time:
//!
//! - [`expr`]: the hash-consed expression DAG ([`Graph`], [`ExprId`], symbols);
//! - [`simplify`]: canonicalising constructors (`add`, `mul`, `pow`, `sin`, ...);
//! - [`diff`]: memoised symbolic derivatives and Jacobians;
//! - [`eval`]: numeric evaluation;
//! - [`num`]: exact rational / float constants;
//! - [`diag`]: diagnostics (errors are values, never panics).

pub mod diag;
pub mod diff;
pub mod eval;
pub mod expr;
pub mod num;
pub mod simplify;
pub mod units;

pub use diag::{Diagnostic, Severity, SpanId};
pub use expr::{Cmp, ExprId, Func1, Func2, Graph, Node, SymId, SymKind, Symbol};
pub use num::Num;
pub use units::{dimension, Dim};
