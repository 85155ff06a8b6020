//! Integration tests of the symbolic engine.

mod canonical;
mod derivative_rules;
mod properties;
