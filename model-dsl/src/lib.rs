//! `model-dsl`: the symbolic engine and multibody derivation behind the `model!` macro.
//!
//! An ordinary library, so that every step of a derivation can be tested, printed and
//! reused at run time:
//!
//! - [`builtins`]: the one table of the language's builtin functions;
//! - [`expr`]: the hash-consed expression DAG ([`Graph`], [`ExprId`], symbols);
//! - [`simplify`]: canonicalising constructors (`add`, `mul`, `pow`, `sin`, ...);
//! - [`diff`]: memoised symbolic derivatives and Jacobians;
//! - [`eval`]: numeric evaluation;
//! - [`table`]: `table` lookups as piecewise expressions with exact slopes;
//! - [`invariants`]: parameter-only subexpressions hoisted into a per-parameter-set cache;
//! - [`factor_sharing`]: products sharing their common factor pairs, for scheduling;
//! - [`cse`]: scheduling of shared subexpressions into a straight-line program;
//! - [`emitted`]: the roots and schedules of the generated functions, their counts;
//! - [`codegen`]: Rust tokens of a schedule;
//! - [`emit_c`]: the C99 header and source of a model, from the same schedules;
//! - [`print`]: text, LaTeX and Markdown for people;
//! - [`num`]: exact rational / float constants;
//! - [`diag`]: diagnostics (errors are values, never panics).

pub mod algebra;
pub mod builtins;
pub mod chain_rule;
pub mod check;
pub mod codegen;
pub mod cse;
pub mod derive;
pub mod diag;
pub mod diff;
pub mod emit_c;
pub mod emitted;
pub mod eval;
pub mod expr;
pub mod factor_sharing;
pub mod generate;
pub mod invariants;
pub mod ir;
pub mod mechanics;
pub mod num;
pub mod print;
pub mod simplify;
pub mod table;
pub mod units;

pub use codegen::{emit, to_pretty_string};
pub use cse::{Branch, BranchResult, Costs, Lowered, OpCount, Output, Schedule, Step, Temporary};
pub use derive::{derive, Derivation, Method};
pub use diag::{Diagnostic, Severity, SpanId};
pub use expr::{Cmp, ExprId, Func1, Func2, Graph, Node, SymId, SymKind, Symbol};
pub use num::Num;
pub use print::{to_latex, to_markdown, to_text, Equation};
pub use units::{dimension, Dim};
