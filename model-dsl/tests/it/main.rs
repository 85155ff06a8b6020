//! Integration tests of the symbolic engine.

mod canonical;
mod chain_rule;
mod codegen_compiled;
mod codegen_snapshots;
mod derivative_rules;
mod factor_sharing;
mod invariant_hoisting;
mod printing;
mod properties;
mod schedule_branches;
mod schedule_properties;
mod schedule_sharing;
mod trig_rewrites;
